// Block Cholesky of a block-tridiagonal SPD matrix (see the header for the layout).
#include "occnav/solver/block_tridiagonal.hpp"

#include <cmath>

namespace occnav::solver {

namespace {

static_assert(kNx == 5, "the kernels below are written for 5×5 blocks");
constexpr int kN = kNx;

// In place: the lower triangle of `s` becomes its Cholesky factor L (s = L·Lᵀ; the strict upper
// triangle is set to 0), inv(i) = 1 / L(i, i). Column by column (left-looking) in the square-root-
// free form: the columns hold u(i, j) = L(i, j)·L(j, j) with pivots d_j = L(j, j)², so that
// u(i, j) = s(i, j) − Σ_m u(i, m)·u(j, m)/d_m needs one division per column on the chain from
// column to column, and the five square roots that scale u to L come last, independent of each
// other. Returns false when a pivot is not positive (or NaN): s is not positive definite.
inline bool cholesky_5x5(StageMat& s, StageVec& inv) {
  double dinv[kN];
  #pragma GCC unroll 5
  for (int j = 0; j < kN; ++j) {
    double w[kN];  // w_m = u(j, m)/d_m
    double dj = s(j, j);
    #pragma GCC unroll 5
    for (int m = 0; m < j; ++m) {
      w[m] = s(j, m) * dinv[m];
      dj -= s(j, m) * w[m];
    }
    if (!(dj > 0.0)) return false;
    dinv[j] = 1.0 / dj;
    s(j, j) = dj;
    #pragma GCC unroll 5
    for (int i = j + 1; i < kN; ++i) {
      double v = s(i, j);
      #pragma GCC unroll 5
      for (int m = 0; m < j; ++m) v -= s(i, m) * w[m];
      s(i, j) = v;
      s(j, i) = 0.0;
    }
  }
  #pragma GCC unroll 5
  for (int j = 0; j < kN; ++j) {
    const double r = std::sqrt(dinv[j]);  // 1/L(j, j)
    inv(j) = r;
    s(j, j) *= r;  // d_j/√d_j = L(j, j)
    #pragma GCC unroll 5
    for (int i = j + 1; i < kN; ++i) s(i, j) *= r;
  }
  return true;
}

// m = L⁻¹ for the lower-triangular L with reciprocal pivots inv: column j by forward
// substitution (the five columns are independent of each other).
inline void lower_inverse(const StageMat& l, const StageVec& inv, StageMat& m) {
  m.setZero();
  #pragma GCC unroll 5
  for (int j = 0; j < kN; ++j) {
    m(j, j) = inv(j);
    #pragma GCC unroll 5
    for (int i = j + 1; i < kN; ++i) {
      double v = 0.0;
      #pragma GCC unroll 5
      for (int q = j; q < i; ++q) v += l(i, q) * m(q, j);
      m(i, j) = -v * inv(i);
    }
  }
}

// y = L⁻¹·r with the stored inverse (lower triangular).
inline void lower_apply(const StageMat& li, StageVec& y) {
  StageVec r = y;
  #pragma GCC unroll 5
  for (int i = 0; i < kN; ++i) {
    double v = 0.0;
    #pragma GCC unroll 5
    for (int q = 0; q <= i; ++q) v += li(i, q) * r(q);
    y(i) = v;
  }
}

// y = L⁻ᵀ·r with the stored inverse.
inline void upper_apply(const StageMat& li, StageVec& y) {
  StageVec r = y;
  #pragma GCC unroll 5
  for (int i = 0; i < kN; ++i) {
    double v = 0.0;
    #pragma GCC unroll 5
    for (int q = i; q < kN; ++q) v += li(q, i) * r(q);
    y(i) = v;
  }
}

// The sub-diagonal blocks E_k of a branch's Newton matrix are upper triangular (lagrangian.cpp:
// C_acc couples v and ω with themselves, H_kin stage k's rows with stage k−1's state columns at or
// after them), and then so is every C_k = E_k·L_{k−1}^{−T} (row i of C_k solves a lower
// triangular system whose right side is zero before column i). kUpper skips those zeros.
template <bool kUpper>
bool factor(const StageMat* d, const StageMat* e, int n, double damping, BlockTridiagonalFactor& f) {
  f.n = 0;
  f.upper_c = kUpper;
  StageVec inv;
  for (int k = 0; k < n; ++k) {
    StageMat s = d[k];
    #pragma GCC unroll 5
    for (int i = 0; i < kN; ++i) s(i, i) += damping;
    if (k > 0) {
      // C_k = E_k·L_{k−1}⁻ᵀ: c(i, j) = Σ_q E_k(i, q)·L_{k−1}⁻¹(j, q), q ≤ j (and q ≥ i when E_k is
      // upper triangular, so C_k(i, j < i) = 0)
      const StageMat& lip = f.l_inv[k - 1];
      StageMat& c = f.c[k];
      const StageMat& ek = e[k];
      #pragma GCC unroll 5
      for (int i = 0; i < kN; ++i) {
        const int lo = kUpper ? i : 0;
        #pragma GCC unroll 5
        for (int j = 0; j < lo; ++j) c(i, j) = 0.0;
        #pragma GCC unroll 5
        for (int j = lo; j < kN; ++j) {
          double v = 0.0;
          #pragma GCC unroll 5
          for (int q = lo; q <= j; ++q) v += ek(i, q) * lip(j, q);
          c(i, j) = v;
        }
      }
      // Schur complement D_k − C_k·C_kᵀ, lower triangle (the factorisation reads only that)
      #pragma GCC unroll 5
      for (int i = 0; i < kN; ++i)
        #pragma GCC unroll 5
        for (int j = 0; j <= i; ++j) {
          double v = 0.0;
          #pragma GCC unroll 5
          for (int m = kUpper ? i : 0; m < kN; ++m) v += c(i, m) * c(j, m);
          s(i, j) -= v;
        }
    }
    if (!cholesky_5x5(s, inv)) return false;
    lower_inverse(s, inv, f.l_inv[k]);  // L_k itself is not kept: every later use is of L_k⁻¹
  }
  f.n = n;
  return true;
}

template <bool kUpper>
void solve(const BlockTridiagonalFactor& f, const StageVec* b, StageVec* x) {
  const int n = f.n;
  // Forward: L_k·y_k = b_k − C_k·y_{k−1}
  for (int k = 0; k < n; ++k) {
    StageVec r = b[k];
    if (k > 0) {
      const StageMat& c = f.c[k];
      const StageVec& y = x[k - 1];
      #pragma GCC unroll 5
      for (int i = 0; i < kN; ++i) {
        double v = 0.0;
        #pragma GCC unroll 5
        for (int m = kUpper ? i : 0; m < kN; ++m) v += c(i, m) * y(m);
        r(i) -= v;
      }
    }
    lower_apply(f.l_inv[k], r);
    x[k] = r;
  }
  // Backward: L_kᵀ·x_k = y_k − C_{k+1}ᵀ·x_{k+1}
  for (int k = n - 1; k >= 0; --k) {
    StageVec r = x[k];
    if (k + 1 < n) {
      const StageMat& c = f.c[k + 1];
      const StageVec& xn = x[k + 1];
      #pragma GCC unroll 5
      for (int i = 0; i < kN; ++i) {
        double v = 0.0;
        #pragma GCC unroll 5
        for (int m = 0; m < (kUpper ? i + 1 : kN); ++m) v += c(m, i) * xn(m);
        r(i) -= v;
      }
    }
    upper_apply(f.l_inv[k], r);
    x[k] = r;
  }
}

bool strictly_lower_zero(const StageMat* e, int n) {
  for (int k = 1; k < n; ++k)
    for (int j = 0; j < kN; ++j)
      for (int i = j + 1; i < kN; ++i)
        if (e[k](i, j) != 0.0) return false;
  return true;
}

}  // namespace

bool factor_block_tridiagonal(const StageMat* d, const StageMat* e, int n, double damping,
                              BlockTridiagonalFactor& f) {
  return strictly_lower_zero(e, n) ? factor<true>(d, e, n, damping, f) : factor<false>(d, e, n, damping, f);
}

void solve_block_tridiagonal(const BlockTridiagonalFactor& f, const StageVec* b, StageVec* x) {
  if (f.upper_c)
    solve<true>(f, b, x);
  else
    solve<false>(f, b, x);
}

}  // namespace occnav::solver
