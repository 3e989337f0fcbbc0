// Block Cholesky of a block-tridiagonal SPD matrix (see the header for the layout).
#include "occnav/solver/block_tridiagonal.hpp"

#include <Eigen/Cholesky>

namespace occnav::solver {

namespace {

static_assert(kNx == 5, "lower_solve_5x5 is written for 5×5 blocks");

// X = L⁻¹·B for a lower-triangular 5×5 L. The same operations, in the same order, as
// `L.triangularView<Eigen::Lower>().solve(B)` of Eigen 3.4 in this build (SSE2, no FMA,
// -ffp-contract=off: internal::triangular_solve_matrix with a 4-wide panel), so results are
// bit-identical, without its generic blocked path (packing, gebp kernel), which cost ~15% of a
// cmpc plan() in callgrind. Panel rows 0–3: column-oriented substitution with reciprocal pivots;
// row 4: minus the dot product of L(4, 0..3) and the solved rows, accumulated from 0 in order (the
// gebp kernel's scalar one-row path), then times the reciprocal pivot.
StageMat lower_solve_5x5(const StageMat& l, const StageMat& b) {
  StageMat x = b;
  for (int i = 0; i < 4; ++i) {
    const double a = 1.0 / l(i, i);
    for (int j = 0; j < 5; ++j) {
      x(i, j) *= a;
      const double xi = x(i, j);
      for (int r = i + 1; r < 4; ++r) x(r, j) -= xi * l(r, i);
    }
  }
  for (int j = 0; j < 5; ++j) {
    double c = 0.0;
    for (int p = 0; p < 4; ++p) c = l(4, p) * x(p, j) + c;
    x(4, j) += -1.0 * c;
  }
  const double a4 = 1.0 / l(4, 4);
  for (int j = 0; j < 5; ++j) x(4, j) *= a4;
  return x;
}

}  // namespace

bool factor_block_tridiagonal(const StageMat* d, const StageMat* e, int n, double damping,
                              BlockTridiagonalFactor& f) {
  f.n = 0;
  for (int k = 0; k < n; ++k) {
    StageMat s = d[k];
    s.diagonal().array() += damping;
    if (k > 0) {
      // C_k·L_{k−1}ᵀ = E_k  ⇒  C_kᵀ = L_{k−1}^{−1}·E_kᵀ
      f.c[k] = lower_solve_5x5(f.l[k - 1], e[k].transpose()).transpose();
      // Schur complement: L_k·L_kᵀ = D_k − C_k·C_kᵀ
      s.noalias() -= f.c[k] * f.c[k].transpose();
    }
    Eigen::LLT<StageMat> llt(s);
    if (llt.info() != Eigen::Success) return false;
    f.l[k] = llt.matrixL();
  }
  f.n = n;
  return true;
}
void solve_block_tridiagonal(const BlockTridiagonalFactor& f, const StageVec* b, StageVec* x) {
  const int n = f.n;
  // Forward: L_k·y_k = b_k − C_k·y_{k−1}
  for (int k = 0; k < n; ++k) {
    StageVec r = b[k];
    if (k > 0) r.noalias() -= f.c[k] * x[k - 1];
    x[k] = f.l[k].triangularView<Eigen::Lower>().solve(r);
  }
  // Backward: L_kᵀ·x_k = y_k − C_{k+1}ᵀ·x_{k+1}
  for (int k = n - 1; k >= 0; --k) {
    StageVec r = x[k];
    if (k + 1 < n) r.noalias() -= f.c[k + 1].transpose() * x[k + 1];
    x[k] = f.l[k].transpose().triangularView<Eigen::Upper>().solve(r);
  }
}

}  // namespace occnav::solver
