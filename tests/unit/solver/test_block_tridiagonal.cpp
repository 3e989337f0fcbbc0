// The block-tridiagonal Cholesky equals a dense Eigen LDLT solve.
#include "occnav/solver/block_tridiagonal.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <random>

namespace occnav::solver {
namespace {

TEST(BlockTridiagonal, MatchesDenseLdltOnRandomSpdMatrix) {
  std::mt19937 rng(7);
  std::normal_distribution<double> nd;
  for (int n : {1, 2, 7, 24, kMaxHorizon}) {
    std::array<StageMat, kMaxHorizon> d, e;
    std::array<StageVec, kMaxHorizon> b, x;
    // H = AᵀA + I with A block lower bidiagonal: SPD and block-tridiagonal by construction.
    std::array<StageMat, kMaxHorizon> a_diag, a_sub;
    for (int k = 0; k < n; ++k) {
      a_diag[k] = StageMat::NullaryExpr([&](Eigen::Index, Eigen::Index) { return nd(rng); });
      a_sub[k] = StageMat::NullaryExpr([&](Eigen::Index, Eigen::Index) { return nd(rng); });
      b[k] = StageVec::NullaryExpr([&](Eigen::Index) { return nd(rng); });
    }
    // A's block row k: a_sub[k] at column k−1, a_diag[k] at column k.
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(5 * n, 5 * n);
    for (int k = 0; k < n; ++k) {
      A.block<5, 5>(5 * k, 5 * k) = a_diag[k];
      if (k > 0) A.block<5, 5>(5 * k, 5 * (k - 1)) = a_sub[k];
    }
    const Eigen::MatrixXd H = A.transpose() * A + Eigen::MatrixXd::Identity(5 * n, 5 * n);
    for (int k = 0; k < n; ++k) {
      d[k] = H.block<5, 5>(5 * k, 5 * k);
      if (k > 0) e[k] = H.block<5, 5>(5 * k, 5 * (k - 1));
    }
    // Everything outside the three block diagonals is zero.
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        if (std::abs(i - j) > 1) {
          ASSERT_EQ((H.block<5, 5>(5 * i, 5 * j).norm()), 0.0);
        }
      }

    const double damping = 0.25;
    BlockTridiagonalFactor f;
    ASSERT_TRUE(factor_block_tridiagonal(d.data(), e.data(), n, damping, f));
    EXPECT_EQ(f.upper_c, n == 1) << "dense sub-diagonal blocks: the general path";
    // Each stored inverse is lower triangular and inverts its diagonal factor: the 5×5 diagonal
    // block of the dense Cholesky factor of H + damping·I (Eigen's LLT; the block Cholesky is the
    // same factorisation).
    const Eigen::MatrixXd l_dense = (H + damping * Eigen::MatrixXd::Identity(5 * n, 5 * n)).llt().matrixL();
    for (int k = 0; k < n; ++k) {
      const StageMat lk = l_dense.block<5, 5>(5 * k, 5 * k);
      EXPECT_LT((f.l_inv[k] * lk - StageMat::Identity()).cwiseAbs().maxCoeff(), 1e-12) << "stage " << k;
      for (int i = 0; i < 5; ++i)
        for (int j = i + 1; j < 5; ++j) EXPECT_EQ(f.l_inv[k](i, j), 0.0);
    }
    solve_block_tridiagonal(f, b.data(), x.data());

    Eigen::VectorXd rhs(5 * n);
    for (int k = 0; k < n; ++k) rhs.segment<5>(5 * k) = b[k];
    const Eigen::MatrixXd Hd = H + damping * Eigen::MatrixXd::Identity(5 * n, 5 * n);
    const Eigen::VectorXd ref = Hd.ldlt().solve(rhs);
    double err = 0.0;
    for (int k = 0; k < n; ++k) err = std::max(err, (x[k] - ref.segment<5>(5 * k)).cwiseAbs().maxCoeff());
    EXPECT_LT(err, 1e-9 * std::max(1.0, ref.cwiseAbs().maxCoeff())) << "n = " << n;
  }
}

// Upper-triangular sub-diagonal blocks (the shape of a branch's Newton matrix): the factorisation
// takes its shortcut (upper_c) and still equals the dense solve.
TEST(BlockTridiagonal, UpperTriangularSubDiagonalMatchesDenseSolve) {
  std::mt19937 rng(13);
  std::normal_distribution<double> nd;
  const int n = 24;
  std::array<StageMat, kMaxHorizon> d, e;
  std::array<StageVec, kMaxHorizon> b, x;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(5 * n, 5 * n);
  for (int k = 0; k < n; ++k) {
    const StageMat g = StageMat::NullaryExpr([&](Eigen::Index, Eigen::Index) { return nd(rng); });
    d[k] = g * g.transpose() + 12.0 * StageMat::Identity();  // dominant: H is SPD
    e[k] = StageMat::NullaryExpr([&](Eigen::Index, Eigen::Index) { return nd(rng); }).triangularView<Eigen::Upper>();
    b[k] = StageVec::NullaryExpr([&](Eigen::Index) { return nd(rng); });
    H.block<5, 5>(5 * k, 5 * k) = d[k];
    if (k > 0) {
      H.block<5, 5>(5 * k, 5 * (k - 1)) = e[k];
      H.block<5, 5>(5 * (k - 1), 5 * k) = e[k].transpose();
    }
  }
  BlockTridiagonalFactor f;
  ASSERT_TRUE(factor_block_tridiagonal(d.data(), e.data(), n, 0.0, f));
  EXPECT_TRUE(f.upper_c);
  solve_block_tridiagonal(f, b.data(), x.data());
  Eigen::VectorXd rhs(5 * n);
  for (int k = 0; k < n; ++k) rhs.segment<5>(5 * k) = b[k];
  const Eigen::VectorXd ref = H.ldlt().solve(rhs);
  double err = 0.0;
  for (int k = 0; k < n; ++k) err = std::max(err, (x[k] - ref.segment<5>(5 * k)).cwiseAbs().maxCoeff());
  EXPECT_LT(err, 1e-10 * std::max(1.0, ref.cwiseAbs().maxCoeff()));
}

TEST(BlockTridiagonal, ReportsIndefiniteMatrix) {
  std::array<StageMat, 2> d{StageMat::Identity(), -StageMat::Identity()}, e{StageMat::Zero(), StageMat::Zero()};
  BlockTridiagonalFactor f;
  EXPECT_FALSE(factor_block_tridiagonal(d.data(), e.data(), 2, 0.0, f));
  EXPECT_TRUE(factor_block_tridiagonal(d.data(), e.data(), 2, 2.0, f));  // damping rescues it
}

}  // namespace
}  // namespace occnav::solver
