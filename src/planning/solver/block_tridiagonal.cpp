// Block Cholesky of a block-tridiagonal SPD matrix (see the header for the layout).
#include "occnav/planning/solver/block_tridiagonal.hpp"

#include <Eigen/Cholesky>

namespace occnav::solver {

bool factor_block_tridiagonal(const StageMat* d, const StageMat* e, int n, double damping,
                              BlockTridiagonalFactor& f) {
  f.n = 0;
  for (int k = 0; k < n; ++k) {
    StageMat s = d[k];
    s.diagonal().array() += damping;
    if (k > 0) {
      // C_k·L_{k−1}ᵀ = E_k  ⇒  C_kᵀ = L_{k−1}^{−1}·E_kᵀ
      f.c[k] = f.l[k - 1].triangularView<Eigen::Lower>().solve(e[k].transpose()).transpose();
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
