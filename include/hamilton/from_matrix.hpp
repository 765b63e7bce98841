// hamilton/from_matrix.hpp: the unit quaternion of a rotation matrix, also of one that has drifted
// from orthogonality (the nearest rotation), and that nearest rotation matrix itself.
// Layer 7: includes quaternion.hpp, matrix.hpp and math/.
#pragma once

#include <limits>
#include <optional>

#include "concepts.hpp"
#include "detail/scalar.hpp"
#include "math/sqrt.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"

namespace hamilton {
namespace detail {
// Every entry of A in [−2, 2], by comparisons only, so that huge, infinite and NaN entries fail
// without arithmetic (which constant evaluation refuses on them)
template<class T> constexpr bool entries_in_near_range(const mat3<T>& a) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!(T(-2) <= a.m[i][j] && a.m[i][j] <= T(2))) return false;
  return true;
}
// The Gram matrix AᵀA: entry (i, j) the dot product of columns i and j, the same sums in the same
// order as transpose(a) * a, each of the symmetric pair formed once (written out: g++ -O2 kept
// the loops, through memory)
template<class T> HAMILTON_INLINE constexpr mat3<T> gram_matrix(const mat3<T>& a) {
  const vec3<T> c0 = column(a, 0), c1 = column(a, 1), c2 = column(a, 2);
  const T g01 = dot(c0, c1), g02 = dot(c0, c2), g12 = dot(c1, c2);
  return {{{dot(c0, c0), g01, g02}, {g01, dot(c1, c1), g12}, {g02, g12, dot(c2, c2)}}};
}
// Every entry of G − I within ±bound for the Gram matrix G = AᵀA and a bound >= 0 (0 for an
// orthogonal A; a NaN entry fails it): a test an entry, each a branch that is predicted taken
template<class T> HAMILTON_INLINE constexpr bool is_orthogonal_within(const mat3<T>& g, const T& bound) {
  auto within = [&](const T& e) { return e <= bound && -bound <= e; };
  return within(T(g.m[0][0] - T(1))) && within(T(g.m[1][1] - T(1))) && within(T(g.m[2][2] - T(1))) && within(g.m[0][1]) &&
         within(g.m[0][2]) && within(g.m[1][2]);
}
// is_near_rotation (below) of A with entries in [−2, 2] and its Gram matrix AᵀA, already formed
template<class T> constexpr bool is_near_rotation_given_gram(const mat3<T>& a, const mat3<T>& gram) {
  if (!(determinant(a) > T(0))) return false;
  for (int i = 0; i < 3; ++i) {
    T row = T(0);
    for (int j = 0; j < 3; ++j) row = T(row + absolute(T(gram.m[i][j] - (i == j ? T(1) : T(0)))));
    if (!(row <= T(1) / T(2))) return false;
  }
  return true;
}
// Close enough to a rotation for from_matrix: every entry in [−2, 2] (compared first, so that
// huge, infinite and NaN entries fail without arithmetic, which constant evaluation refuses on
// them), det > 0, and every row of AᵀA − I summing to at most 1/2 in magnitude: that norm bounds
// the symmetric AᵀA − I's eigenvalues, so the singular values are in [√(1/2), √(3/2)], where
// Newton–Schulz converges in at most 6 steps. (A bound on each entry alone would not do: it
// admits nearly singular matrices.) A matrix orthogonal to rounding (defect <= 4 eps: its
// entries within √(1 + 4 eps) of 0, its row sums at most 12 eps) is near a rotation exactly when
// det > 0, which is all that from_matrix's fast path tests.
template<class T> constexpr bool is_near_rotation(const mat3<T>& a) {
  return entries_in_near_range(a) && is_near_rotation_given_gram(a, gram_matrix(a));
}

// The orthogonal polar factor of A, its nearest orthogonal matrix in the Frobenius norm, a rotation
// for det A > 0 (Higham, "Functions of Matrices", 2008, ch. 8), by the Newton–Schulz iteration
// X ← X (3I − XᵀX)/2, which needs no inverse and converges quadratically for ‖XᵀX − I‖ < 1
// (the defect d becomes about 3d²/4). Stops when XᵀX is I within 4 eps (A orthogonal to rounding:
// no step at all, the common case), or after the step from a defect below √eps, which leaves one
// of about eps; at most 8 steps (6 from the precondition's worst case, singular values √(1/2) or
// √(3/2)).
template<class T> constexpr mat3<T> orthogonal_polar_factor_given_gram(const mat3<T>& a, mat3<T> gram) {
  constexpr T eps = std::numeric_limits<T>::epsilon();
  constexpr T root_eps = std::numeric_limits<T>::digits > 24 ? T(0x1p-26) : T(0x1p-12);
  mat3<T> x = a;
  for (int step = 0; step < 8; ++step) {
    if (step > 0) gram = gram_matrix(x);
    if (is_orthogonal_within(gram, T(4) * eps)) break;
    const bool last = is_orthogonal_within(gram, root_eps);
    mat3<T> b{};  // (3I − XᵀX)/2
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) b.m[i][j] = ((i == j ? T(3) : T(0)) - gram.m[i][j]) / T(2);
    x = x * b;
    if (last) break;
  }
  return x;
}
template<class T> constexpr mat3<T> orthogonal_polar_factor(const mat3<T>& a) {
  return orthogonal_polar_factor_given_gram(a, gram_matrix(a));
}

// Shepperd's method (Shepperd 1978, "Quaternion from rotation matrix", J. Guidance and Control
// 1(3)) for an orthogonal R: of 4w² = 1 + tr, 4x² = 1 + r00 − r11 − r22, 4y² and 4z² (summing to
// 4) the largest, the one of the largest of tr, r00, r11 and r22, is at least 1, so its root is
// taken without cancellation and the other three components come from sums and differences of
// off-diagonal entries divided by it. The sign makes w >= 0.
template<class T> HAMILTON_INLINE constexpr quaternion<T> shepperd(const mat3<T>& r) {
  const T r00 = r.m[0][0], r11 = r.m[1][1], r22 = r.m[2][2];
  const T tr = T(r00 + r11 + r22);
  quaternion<T> q;
  if (tr >= r00 && tr >= r11 && tr >= r22) {
    const T w = math::sqrt(T(T(1) + tr)) / T(2), f = T(1) / (T(4) * w);
    q = {w, T((r.m[2][1] - r.m[1][2]) * f), T((r.m[0][2] - r.m[2][0]) * f), T((r.m[1][0] - r.m[0][1]) * f)};
  } else if (r00 >= r11 && r00 >= r22) {
    const T x = math::sqrt(T(T(1) + r00 - r11 - r22)) / T(2), f = T(1) / (T(4) * x);
    q = {T((r.m[2][1] - r.m[1][2]) * f), x, T((r.m[0][1] + r.m[1][0]) * f), T((r.m[0][2] + r.m[2][0]) * f)};
  } else if (r11 >= r22) {
    const T y = math::sqrt(T(T(1) - r00 + r11 - r22)) / T(2), f = T(1) / (T(4) * y);
    q = {T((r.m[0][2] - r.m[2][0]) * f), T((r.m[0][1] + r.m[1][0]) * f), y, T((r.m[1][2] + r.m[2][1]) * f)};
  } else {
    const T z = math::sqrt(T(T(1) - r00 - r11 + r22)) / T(2), f = T(1) / (T(4) * z);
    q = {T((r.m[1][0] - r.m[0][1]) * f), T((r.m[0][2] + r.m[2][0]) * f), T((r.m[1][2] + r.m[2][1]) * f), z};
  }
  return q.w < T(0) ? -q : q;
}
}  // namespace detail

/** The rotation matrix nearest to m in the Frobenius norm: m's orthogonal polar factor (m itself
 *  when it is orthogonal to rounding), by the Newton–Schulz iteration X ← X (3I − XᵀX)/2.
 *  Precondition: m is near a rotation: det m > 0 and each row of mᵀm − I summing to at most 1/2
 *  in magnitude, so its singular values are in [√(1/2), √(3/2)] (if a handler returns: NaN
 *  entries); try_from_matrix tests the same. */
template<real_field_scalar T> constexpr mat3<T> nearest_rotation(const mat3<T>& m) {
  if (!HAMILTON_CHECK(detail::is_near_rotation(m), "nearest_rotation: the matrix is not near a rotation")) {
    constexpr T nan = std::numeric_limits<T>::quiet_NaN();
    return {{{nan, nan, nan}, {nan, nan, nan}, {nan, nan, nan}}};
  }
  return detail::orthogonal_polar_factor(m);
}

namespace detail {
// from_matrix of a matrix that is not orthogonal to rounding (see from_matrix): one that has
// drifted (the check, then Newton–Schulz, one Gram matrix for both), or one not near a rotation at
// all (a reflection, a scaled one, a NaN, infinite or huge entry: the check fails). Out of line, so
// that the fast path keeps nothing for it (its Gram matrix is formed again here, the same bits).
template<class T> [[gnu::noinline]] constexpr quaternion<T> from_drifted_matrix(const mat3<T>& m) {
  if (!HAMILTON_CHECK(entries_in_near_range(m), "from_matrix: the matrix is not near a rotation")) return all_nan<T>();
  const mat3<T> gram = gram_matrix(m);
  if (!HAMILTON_CHECK(is_near_rotation_given_gram(m, gram), "from_matrix: the matrix is not near a rotation"))
    return all_nan<T>();
  return shepperd(orthogonal_polar_factor_given_gram(m, gram));
}
// try_from_matrix off its fast path, as from_drifted_matrix
template<class T>
[[gnu::noinline]] constexpr std::optional<quaternion<T>> try_from_drifted_matrix(const mat3<T>& m) {
  if (!entries_in_near_range(m)) return std::nullopt;
  const mat3<T> gram = gram_matrix(m);
  if (!is_near_rotation_given_gram(m, gram)) return std::nullopt;
  return shepperd(orthogonal_polar_factor_given_gram(m, gram));
}
}  // namespace detail

/** The unit quaternion q with w >= 0 of the rotation matrix m, `to_matrix(q) == m`: robust for
 *  every rotation, 180° turns and the identity included (Shepperd's choice of the largest of
 *  1 + tr, 1 + 2m₀₀ − tr, ...: no cancellation). A matrix that has drifted from orthogonality
 *  (float round-off, a sensor) gives the quaternion of its nearest rotation (nearest_rotation:
 *  the orthogonal polar factor, nearest in the Frobenius norm); one orthogonal to rounding takes
 *  no iteration. `from_matrix(to_matrix(q)) == ±q` within a few ulps (tests/toolkit.cpp).
 *  Precondition: m is near a rotation (det m > 0, each row of mᵀm − I summing to at most 1/2 in
 *  magnitude; if a handler returns: NaN components); `try_from_matrix` is the checked form.
 *  Fast path: the Gram matrix mᵀm once; orthogonal to rounding (every entry of mᵀm − I within
 *  4 eps: the common case, and then m is near a rotation exactly when det m > 0, the only test
 *  left for the check), Shepperd's formulas in line; anything else (drifted, not near a rotation,
 *  NaN or infinite entries, whose Gram matrix fails the test) out of line, but not cold: the
 *  rounding of a rotation matrix fails the 4 eps test often enough (to_matrix of a normalized q
 *  6.5% of the time, a product of two rotation matrices 18%, measured on random rotations), and
 *  takes one Newton–Schulz step. The same bits as the check, the Newton–Schulz loop and Shepperd
 *  one after the other. */
template<real_field_scalar T> HAMILTON_INLINE constexpr quaternion<T> from_matrix(const mat3<T>& m) {
  // Constant evaluation refuses arithmetic on huge, infinite and NaN entries: they fail the check first
  if (__builtin_is_constant_evaluated() && !detail::entries_in_near_range(m)) return detail::from_drifted_matrix(m);
  const mat3<T> gram = detail::gram_matrix(m);
  if (detail::is_orthogonal_within(gram, T(4) * std::numeric_limits<T>::epsilon())) {
    if (!HAMILTON_CHECK(determinant(m) > T(0), "from_matrix: the matrix is not near a rotation")) return detail::all_nan<T>();
    return detail::shepperd(m);
  }
  return detail::from_drifted_matrix(m);
}
/** from_matrix(m), or nullopt when m is not near a rotation: det m <= 0 (a reflection, a singular
 *  matrix), a row of mᵀm − I summing to more than 1/2 in magnitude (a scaled, sheared or nearly
 *  singular matrix), or an entry outside [−2, 2] (huge, infinite or NaN: also in constant
 *  evaluation, with comparisons only). The same fast path as from_matrix. */
template<real_field_scalar T> constexpr std::optional<quaternion<T>> try_from_matrix(const mat3<T>& m) {
  if (__builtin_is_constant_evaluated() && !detail::entries_in_near_range(m)) return std::nullopt;  // no arithmetic on them
  const mat3<T> gram = detail::gram_matrix(m);
  if (detail::is_orthogonal_within(gram, T(4) * std::numeric_limits<T>::epsilon())) {
    if (!(determinant(m) > T(0))) return std::nullopt;
    return detail::shepperd(m);
  }
  return detail::try_from_drifted_matrix(m);
}

}  // namespace hamilton
