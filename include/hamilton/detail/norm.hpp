// hamilton/detail/norm.hpp: the overflow-safe Euclidean norm of up to four real components.
// Layer 3 detail: includes math/sqrt.hpp and detail/scalar.hpp. Not public API.
#pragma once

#include <limits>
#include <type_traits>

#include "../math/detail/fp.hpp"
#include "../math/sqrt.hpp"
#include "scalar.hpp"

namespace hamilton {
namespace detail {
// The k for which m 2^k is in [1, 2), for a finite normal m > 0 (for a subnormal m, a k that
// makes it normal and at least 2).
template<class T> constexpr int unit_scale_shift(const T& m) {
  namespace fp = math::detail;
  const int e = fp::exponent_field(m) - fp::ieee<T>::bias;
  return e < 1 - fp::ieee<T>::bias ? fp::ieee<T>::bias + fp::ieee<T>::mantissa_bits : -e;
}

// The plain range of the norm and of the formulas built on it, with E = plain_exponent (459 in
// double, 40 in float). Components below 2^E in magnitude have squares, sums of four squares
// and products of two such sums far from overflow. A computed sum of up to four squares is
// below 8m² (at most 4m², rounded up by less than a factor 2) for the largest component m, so
// one of at least plain_floor = 2^(5 − 2E) has m above 2^(1 − E), far from underflow. There the
// plain formulas are as accurate as the scaled ones, and m's exponent is in (−E, E), where
// norm_of has always computed the plain sum: the same bits.
template<class T> inline constexpr int plain_exponent = math::detail::ieee<T>::bias / 2 - math::detail::ieee<T>::mantissa_bits;
template<class T> inline constexpr T plain_bound = math::detail::power_of_two<T>(plain_exponent<T>);
template<class T> inline constexpr T plain_floor = math::detail::power_of_two<T>(5 - 2 * plain_exponent<T>);

// Every component is below plain_bound in magnitude, so also finite and not NaN: comparisons
// only, which constant evaluation allows on a NaN (it refuses arithmetic on one).
template<class T, class... U> HAMILTON_INLINE constexpr bool below_plain_bound(const T& a, const U&... rest) {
  return ((-plain_bound<T> < a && a < plain_bound<T>) && ... && (-plain_bound<T> < T(rest) && T(rest) < plain_bound<T>));
}

// a² + b² (+ c²), left to right as a vec3's dot; of four components, in pairs as a quaternion's:
// (a² + c²) + (b² + d²).
template<class T> HAMILTON_INLINE constexpr T sum_of_squares(const T& a, const T& b) { return a * a + b * b; }
template<class T> HAMILTON_INLINE constexpr T sum_of_squares(const T& a, const T& b, const T& c) { return a * a + b * b + c * c; }
template<class T> HAMILTON_INLINE constexpr T sum_of_squares(const T& a, const T& b, const T& c, const T& d) {
  return (a * a + c * c) + (b * b + d * d);
}

// The plain range as a test of a computed sum of squares s: plain_floor <= s < plain_ceiling =
// 2^(2E). A square below 2^(2E) is that of a component below 2^E = plain_bound (rounding is
// monotone, and s is at least each of its squares), so this one test of two comparisons says all
// that below_plain_bound and the floor say, where they would take ten; an inf or NaN s fails it.
template<class T> inline constexpr T plain_ceiling = math::detail::power_of_two<T>(2 * plain_exponent<T>);
template<class T> HAMILTON_INLINE constexpr bool is_plain_sum(const T& s) { return plain_floor<T> <= s && s < plain_ceiling<T>; }

// sum_of_squares(a, b, ...), for the plain-range test is_plain_sum: at run time computed
// directly (an overflow gives inf, which fails the test); in constant evaluation, which refuses
// an overflow (GCC) or a NaN (Clang), 0 unless every component is below plain_bound, where the
// sum is safe (0 fails the test too). The same inputs pass the test in both.
template<class T, class... U> HAMILTON_INLINE constexpr T plain_sum_of_squares(const T& a, const U&... rest) {
  if (__builtin_is_constant_evaluated() && !below_plain_bound(a, rest...)) return T(0);
  return sum_of_squares(a, T(rest)...);
}

// The common case of a norm, one test and no scaling: a caller tests is_plain_sum(s) for its
// sum of squares s (plain_sum_of_squares) and, where it holds, takes root_of_plain_sum(s); else
// (zero, tiny, huge, inf or NaN) its uncommon path. The root needs no test of its own, s being
// finite, positive and normal: for float and double sqrt_of_positive (math::sqrt's value there),
// and in constant evaluation exactly 1, with no square root, where s is 1 (the same bits, about
// 60 Clang steps fewer).
template<class T> HAMILTON_INLINE constexpr T root_of_plain_sum(const T& s) {
  if (__builtin_is_constant_evaluated() && s == T(1)) return s;
  if constexpr (is_ieee_scalar<T>) return math::detail::sqrt_of_positive(s);
  else return math::sqrt(s);
}

// The uncommon cases of the norm: an infinite component gives +inf, else a NaN gives NaN, with
// no arithmetic on either (constant evaluation refuses it); zero gives 0; else the components
// are scaled by a power of two (exactly) so that the squares neither overflow nor underflow,
// unless the largest one is in the plain range after all.
template<class T> [[gnu::cold, gnu::noinline]] constexpr T norm_of_uncommon(const T& a, const T& b, const T& c, const T& d) {
  namespace fp = math::detail;
  if (fp::is_inf(a) || fp::is_inf(b) || fp::is_inf(c) || fp::is_inf(d)) return std::numeric_limits<T>::infinity();
  if (fp::is_nan(a) || fp::is_nan(b) || fp::is_nan(c) || fp::is_nan(d)) return std::numeric_limits<T>::quiet_NaN();
  const T m = largest_magnitude(a, b, c, d);
  if (m == T(0)) return T(0);
  const int e = fp::exponent_field(m) - fp::ieee<T>::bias;
  if (e > -plain_exponent<T> && e < plain_exponent<T>) return math::sqrt(sum_of_squares(a, b, c, d));
  const int shift = unit_scale_shift(m);
  const T sa = fp::scale_by_power_of_two(a, shift), sb = fp::scale_by_power_of_two(b, shift),
          sc = fp::scale_by_power_of_two(c, shift), sd = fp::scale_by_power_of_two(d, shift);
  return fp::scale_by_power_of_two(math::sqrt(sum_of_squares(sa, sb, sc, sd)), -shift);
}

// |q| = √(a² + b² + c² + d²), without overflow or underflow: the plain root where |q|² is in the
// plain range, else the uncommon cases (+inf for an infinite component, else NaN for a NaN).
template<class T> HAMILTON_INLINE constexpr T norm_of(const T& a, const T& b, const T& c, const T& d) {
  const T s = plain_sum_of_squares(a, b, c, d);
  return is_plain_sum(s) ? root_of_plain_sum(s) : norm_of_uncommon(a, b, c, d);
}

// ±1 for ±inf, ±0 (the sign of c) for anything else: a component of the direction of an
// infinite value, as C's Annex G reads it (from_axis_angle, angular_distance).
template<class T> constexpr T sign_at_infinity(const T& c) {
  return math::detail::copy_sign(math::detail::is_inf(c) ? T(1) : T(0), c);
}

// The power of two 2^k that brings components of largest magnitude m where their norm is
// finite and keeps full precision, before they are divided by it (normalize, from_axis_angle):
// 0 in the ordinary range; -e for m in the top binade [2^bias, max] (the norm, up to 2m, could
// overflow); bias + mantissa_bits for a subnormal m (the norm would keep a subnormal's few
// bits; scaling up is exact); 0 for inf and NaN, which propagate as they are.
template<class T> constexpr int normalizing_exponent(const T& m) {
  namespace fp = math::detail;
  if (!fp::is_finite(m)) return 0;
  const int field = fp::exponent_field(m);
  if (field == 0) return fp::ieee<T>::bias + fp::ieee<T>::mantissa_bits;
  if (field >= 2 * fp::ieee<T>::bias) return fp::ieee<T>::bias - field;
  return 0;
}
// c 2^k, with c itself for k = 0 (the ordinary range computes the same bits as without scaling).
template<class T> HAMILTON_INLINE constexpr T scaled_by(const T& c, int k) { return k == 0 ? c : math::detail::scale_by_power_of_two(c, k); }
}  // namespace detail

}  // namespace hamilton
