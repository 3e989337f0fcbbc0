// Symmetric positive-definite block-tridiagonal systems with 5×5 blocks: the Newton matrix of one
// branch in stage ordering (problem.hpp). Block Cholesky factorisation H = L·Lᵀ with L block lower
// bidiagonal, O(N) work, no heap. The 5×5 kernels (Cholesky of a pivot block, C_k, the Schur
// complement) are written out with fixed trip counts. Each L_k⁻¹ is formed once, beside the next
// stage's work, and stored: C_{k+1} = E_{k+1}·L_k⁻ᵀ and the two substitutions of a solve are then
// products with it, independent dot products instead of chains of five dependent steps (a solve
// is latency-bound: each stage waits on the one before).
//
//       ⎡ D_0  E_1ᵀ             ⎤            ⎡ L_0               ⎤
//   H = ⎢ E_1  D_1  E_2ᵀ        ⎥ ,     L =  ⎢ C_1  L_1          ⎥
//       ⎢      E_2  D_2   ⋱     ⎥            ⎢      C_2  L_2     ⎥
//       ⎣            ⋱    D_N−1 ⎦            ⎣            ⋱   ⋱  ⎦
//
// E_k is the block of row-stage k and column-stage k−1 (E_0 is unused). When every E_k is upper
// triangular (a branch's Newton matrix always is) the factorisation skips the zeros this implies.
#pragma once

#include "occnav/solver/problem.hpp"

namespace occnav::solver {

// Factor and solve storage for one horizon (caller-owned, e.g. part of a solver workspace).
struct BlockTridiagonalFactor {
  std::array<StageMat, kMaxHorizon> l_inv{};  // inverses L_k⁻¹ of the diagonal factors (lower triangular)
  std::array<StageMat, kMaxHorizon> c{};      // sub-diagonal factors C_k = E_k·L_{k−1}^{−T}
  int n = 0;                              // number of block rows of the last factorisation
  bool upper_c = false;                   // every C_k upper triangular (the solves skip its zeros)
};

// Factors H + damping·I (blocks d[0..n), e[1..n)). Returns false, leaving `f` unusable, when a
// pivot block is not positive definite (the caller raises the damping and retries).
bool factor_block_tridiagonal(const StageMat* d, const StageMat* e, int n, double damping,
                              BlockTridiagonalFactor& f);

// Solves (H + damping·I)·x = b with a factor from factor_block_tridiagonal; x may alias b.
void solve_block_tridiagonal(const BlockTridiagonalFactor& f, const StageVec* b, StageVec* x);

}  // namespace occnav::solver
