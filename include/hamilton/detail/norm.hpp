// hamilton/detail/norm.hpp: the overflow-safe Euclidean norm of up to four real components.
// Layer 3 detail: includes math/sqrt.hpp and detail/scalar.hpp. Not public API.
#pragma once

#include <limits>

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

// |q| = √(a² + b² + c² + d²): the plain form where the largest component m is safely in range,
// else with the components scaled by a power of two (exactly) so that the squares neither
// overflow nor underflow. An infinite component gives +inf, else a NaN gives NaN, with no
// arithmetic on either (constant evaluation refuses it).
template<class T> constexpr T norm_of(const T& a, const T& b, const T& c, const T& d) {
  namespace fp = math::detail;
  if (fp::is_inf(a) || fp::is_inf(b) || fp::is_inf(c) || fp::is_inf(d)) return std::numeric_limits<T>::infinity();
  if (fp::is_nan(a) || fp::is_nan(b) || fp::is_nan(c) || fp::is_nan(d)) return std::numeric_limits<T>::quiet_NaN();
  const T m = largest_magnitude(a, b, c, d);
  constexpr int limit = fp::ieee<T>::bias / 2 - fp::ieee<T>::mantissa_bits;  // 2^±limit squared is far from the edges
  if (m == T(0)) return T(0);
  const int e = fp::exponent_field(m) - fp::ieee<T>::bias;
  if (e > -limit && e < limit) return math::sqrt(a * a + b * b + c * c + d * d);
  const int shift = unit_scale_shift(m);
  const T sa = fp::scale_by_power_of_two(a, shift), sb = fp::scale_by_power_of_two(b, shift),
          sc = fp::scale_by_power_of_two(c, shift), sd = fp::scale_by_power_of_two(d, shift);
  return fp::scale_by_power_of_two(math::sqrt(sa * sa + sb * sb + sc * sc + sd * sd), -shift);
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
template<class T> constexpr T scaled_by(const T& c, int k) { return k == 0 ? c : math::detail::scale_by_power_of_two(c, k); }
}  // namespace detail

}  // namespace hamilton
