// hamilton/detail/symmetric_eigen.hpp: the eigenvalues and eigenvectors of a real symmetric 4×4
// matrix by the cyclic Jacobi method, constexpr; what mean and align_vectors solve. Not public
// API. Layer 3 detail: includes math/sqrt.hpp.
#pragma once

#include <limits>

#include "../math/sqrt.hpp"

namespace hamilton::detail {

template<class T> struct symmetric4 {
  T a[4][4];
};

// The spectral decomposition A = V diag(values) Vᵀ; vectors[i][k] is component i of the k-th
// eigenvector (the columns of V), and values[k] its eigenvalue, in no particular order.
template<class T> struct symmetric4_eigen {
  T values[4];
  T vectors[4][4];
  int sweeps;  // Jacobi sweeps taken (a test reads it)
};

// The cyclic Jacobi method (Golub and Van Loan, "Matrix Computations", 4th ed., 2013, §8.5.2–8.5.3):
// sweeps of six plane rotations, (p, q) = (0,1), (0,2), (0,3), (1,2), (1,3), (2,3), each of which
// zeroes a_pq with t = tan θ the smaller root of t² + 2τt − 1 = 0, τ = (a_qq − a_pp) / (2 a_pq)
// (|θ| ≤ π/4), and updates the diagonal by ∓t a_pq (Rutishauser's form, which loses nothing to
// cancellation). Convergence criterion: stop before a sweep when off(A)² = Σ_{p≠q} a_pq² is at
// most (eps/4)² ‖A‖²_F, where the rotations have made A diagonal to working precision (the
// eigenvalues then move by less than eps ‖A‖_F / 4, Weyl; the eigenvectors by that over the gap);
// the convergence is quadratic (a 4×4 takes 3 to 6 sweeps); at most 16 sweeps. In the common
// range the rotation comes from d = a_qq − a_pp and e = 2 a_pq without τ's quotient: two roots and
// one reciprocal (which saves a division in the chain of dependent operations, about 15% of a mean
// of 16); tiny or huge d and e take τ = d/e itself, or t = e/(2d) where |e| <= eps |d| (so that
// d/e, which a subnormal e could take to infinity, is not formed), so no overflow or NaN arises
// for finite entries (the callers scale them to at most a few units).
template<class T> constexpr symmetric4_eigen<T> jacobi_eigen(symmetric4<T> m) {
  constexpr T eps = std::numeric_limits<T>::epsilon();
  constexpr T big_tau = T(1) / eps;  // beyond it, √(1 + τ²) = |τ| to rounding
  // the range where d² + e² and (|d| + r)² + e² neither underflow nor overflow
  constexpr T small = std::numeric_limits<T>::digits > 24 ? T(0x1p-450) : T(0x1p-50);
  constexpr T large = std::numeric_limits<T>::digits > 24 ? T(0x1p450) : T(0x1p50);
  T (&a)[4][4] = m.a;
  symmetric4_eigen<T> r{{a[0][0], a[1][1], a[2][2], a[3][3]}, {{T(1), T(0), T(0), T(0)}, {T(0), T(1), T(0), T(0)}, {T(0), T(0), T(1), T(0)}, {T(0), T(0), T(0), T(1)}}, 0};
  T (&v)[4][4] = r.vectors;
  for (; r.sweeps < 16; ++r.sweeps) {
    T off = T(0), diagonal = T(0);
    for (int p = 0; p < 4; ++p) {
      diagonal = T(diagonal + a[p][p] * a[p][p]);
      for (int q = p + 1; q < 4; ++q) off = T(off + a[p][q] * a[p][q]);
    }
    off = T(off + off);
    if (off <= (eps * eps / T(16)) * T(diagonal + off)) break;
    for (int p = 0; p < 3; ++p)
      for (int q = p + 1; q < 4; ++q) {
        const T apq = a[p][q];
        if (apq == T(0)) continue;
        const T d = T(a[q][q] - a[p][p]), e = T(T(2) * apq);
        const T ad = d < T(0) ? T(-d) : d, ae = e < T(0) ? T(-e) : e;
        T t, c, s;
        if (ae > small && ae < large && ad < large) [[likely]] {
          // t = sign(d) e / (|d| + r), r = √(d² + e²) (τ = d / e above, times |e| over |e|), so
          // c = (|d| + r) / √((|d| + r)² + e²) and s = t c: two roots and one quotient
          const T h = T(ad + math::sqrt(T(d * d + e * e)));
          const T f = T(1) / math::sqrt(T(h * h + e * e));
          c = T(h * f);
          s = d < T(0) ? T(-e * f) : T(e * f);
          t = d < T(0) ? T(-e / h) : T(e / h);
        } else if (ae <= ad * eps) {
          // |τ| >= 1/eps: t = 1/(2τ) = e/(2d) to rounding, without τ = d/e, which may overflow
          // for a tiny e (constant evaluation refuses an infinity)
          t = T(e / (T(2) * d));
          c = T(1) / math::sqrt(T(T(1) + t * t));
          s = T(t * c);
        } else {  // tiny or huge entries, |τ| < 1/eps: τ itself, whose square is then below 1/eps²
          const T tau = d / e;
          const T magnitude = tau < T(0) ? T(-tau) : tau;
          t = magnitude > big_tau ? T(T(1) / (T(2) * magnitude)) : T(T(1) / T(magnitude + math::sqrt(T(T(1) + tau * tau))));
          if (tau < T(0)) t = -t;
          c = T(1) / math::sqrt(T(T(1) + t * t));
          s = T(t * c);
        }
        a[p][p] = T(a[p][p] - t * apq);
        a[q][q] = T(a[q][q] + t * apq);
        a[p][q] = a[q][p] = T(0);
        for (int k = 0; k < 4; ++k) {
          if (k != p && k != q) {
            const T akp = a[k][p], akq = a[k][q];
            a[k][p] = a[p][k] = T(c * akp - s * akq);
            a[k][q] = a[q][k] = T(s * akp + c * akq);
          }
          const T vkp = v[k][p], vkq = v[k][q];
          v[k][p] = T(c * vkp - s * vkq);
          v[k][q] = T(s * vkp + c * vkq);
        }
      }
  }
  for (int k = 0; k < 4; ++k) r.values[k] = a[k][k];
  return r;
}

// The index of the largest eigenvalue (the first of equals) and the largest of the others
template<class T> struct top_eigenpair {
  int index;
  T largest, second;
};
template<class T> constexpr top_eigenpair<T> top_of(const symmetric4_eigen<T>& e) {
  int top = 0;
  for (int k = 1; k < 4; ++k)
    if (e.values[k] > e.values[top]) top = k;
  T second = -std::numeric_limits<T>::max();
  for (int k = 0; k < 4; ++k)
    if (k != top && e.values[k] > second) second = e.values[k];
  return {top, e.values[top], second};
}

}  // namespace hamilton::detail
