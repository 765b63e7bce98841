// hamilton/rotation_vector.hpp: rotation vectors θu (axis times angle, the exponential map of the
// rotations) to and from unit quaternions. Layer 7: includes quaternion.hpp, vector.hpp and math/.
#pragma once

#include <limits>
#include <type_traits>

#include "concepts.hpp"
#include "detail/scalar.hpp"
#include "math/inverse_trig.hpp"
#include "math/trig.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace hamilton {
namespace detail {
// Below this x the series of sin(x)/x and of atan(x)/x replace the quotients (2^-8: their first
// omitted terms, x^6/5040 and x^8/9, are below 2^-60 there)
template<class T> inline constexpr T series_below = T(1) / T(256);

// cos(θ/2) + r sin(θ/2)/θ from θ = |r| (finite): for x = θ/2 < 2^-8 sin(θ/2)/θ is
// (1 − x²/6 + x⁴/120)/2, else the quotient (θ = 2x exactly there).
template<class T> HAMILTON_INLINE constexpr quaternion<T> rotation_of_angle(const vec3<T>& r, const T& theta) {
  const T x = theta / T(2);
  math::sincos_result<T> half;
  if constexpr (std::is_same_v<T, float>) {
    // math::sincos(x) for 0 <= x < π/4 (the common θ < π/2), where its reduction gives r = x and
    // quadrant 0: the two kernels in double, each rounded once (the same bits), without the
    // reduction and the quadrant's placement in the integer registers
    if (double(x) < math::detail::pio4_below) {
      const math::detail::float_sin_cos k = math::detail::float_kernels_both(double(x));
      half = {float(k.sin), float(k.cos)};
    } else {
      half = math::sincos(x);
    }
  } else {
    half = math::sincos(x);
  }
  T f;
  if (x < series_below<T>) {
    const T z = x * x;
    f = (T(1) - z / T(6) + z * z / T(120)) / T(2);
  } else {
    f = half.sin / theta;
  }
  return {half.cos, r.x * f, r.y * f, r.z * f};
}
// from_rotation_vector of every r: the overflow-safe |r| (zero, subnormal and huge r), and the
// precondition's check (a NaN or infinite component).
template<class T> constexpr quaternion<T> rotation_vector_general(const vec3<T>& r) {
  const T theta = norm(r);
  HAMILTON_EXPECTS_VALUE(theta <= std::numeric_limits<T>::max(), "from_rotation_vector: |r| is not finite", "|r|", theta);
  return rotation_of_angle(r, theta);
}
// The same, out of line, for from_rotation_vector's uncommon inputs
// (the components by value: no store of r on the common path)
template<class T> [[gnu::cold, gnu::noinline]] constexpr quaternion<T> rotation_vector_uncommon(T x, T y, T z) {
  return rotation_vector_general(vec3<T>{x, y, z});
}
}  // namespace detail

/** The unit quaternion of the rotation by θ = |r| about r/|r|: cos(θ/2) + r sin(θ/2)/θ, the
 *  exponential map exp(r/2) (SciPy's `Rotation.from_rotvec`; Eigen's `AngleAxis(θ, r/θ)`).
 *  Accurate near 0 (sin(θ/2)/θ by its series below θ = 2⁻⁷: no 0/0, the relative error of the
 *  vector part an ulp or two at θ = 1e-10) and for huge and subnormal r (an overflow-safe |r|).
 *  The zero vector gives the identity, keeping r's signed zeros. Any θ: one of more than π
 *  turns the long way (to_rotation_vector gives back the short one).
 *  Precondition: |r| is finite (a NaN or infinite component violates it; if a handler returns:
 *  NaN components). `from_rotation_vector(vec3<double>{0, 0, pi / 2})` turns x into y. */
template<real_field_scalar T> HAMILTON_INLINE constexpr quaternion<T> from_rotation_vector(const vec3<T>& r) {
  if constexpr (detail::is_ieee_scalar<T>) {
    // The common case, one test: |r|² in the plain range, where |r| is its root (summed as norm
    // sums it, the same bits); tiny (not zero), huge, infinite and NaN r out of line.
    const T s = detail::plain_sum_of_squares(r.x, r.y, r.z, T(0));
    if (detail::is_plain_sum(s)) [[likely]] return detail::rotation_of_angle(r, detail::root_of_plain_sum(s));
    // r = 0 (a gyro at rest) in line too: the series at θ = 0, (1, r/2), r's signed zeros kept,
    // as the general path gives. (Not s == 0: constant evaluation makes s 0 for a huge r too.)
    if (r.x == T(0) && r.y == T(0) && r.z == T(0)) return detail::rotation_of_angle(r, T(0));
    return detail::rotation_vector_uncommon(r.x, r.y, r.z);
  } else {
    return detail::rotation_vector_general(r);
  }
}

/** The rotation vector θu of a unit quaternion: θ in [0, π] the angle, u the unit axis; the same
 *  for q and −q but at w = ±0 (taken from the one with w ≥ 0: 2 log q; SciPy's `as_rotvec`,
 *  Eigen's `AngleAxis(q)`), so that `to_rotation_vector(from_rotation_vector(r)) == r` within a
 *  few ulps for |r| ≤ π. θu = v θ/|v| with θ = 2 atan2(|v|, w); near the identity θ/|v| = (2/w) atan(t)/t,
 *  t = |v|/w, by its series below t = 2⁻⁸ (no 0/0, accurate at 1e-10 rad); at θ = π exactly
 *  (w = ±0) the sign of v is kept. The identity gives the zero vector (v's signed zeros, doubled).
 *  Unlike `to_axis_angle`, whose angle is in [0, 2π] and which tells q from −q.
 *  Precondition: q is unit (as for `rotate`; if a handler returns: the same formula, scale-free
 *  but for overflow and underflow (a subnormal w) and q = 0, whose vector is NaN). */
template<real_field_scalar T> constexpr vec3<T> to_rotation_vector(const quaternion<T>& q) {
  HAMILTON_EXPECTS_VALUE(detail::is_unit_squared_norm(squared_norm(q)), "to_rotation_vector: q is not a unit quaternion",
                         "|q|^2", squared_norm(q));
  const bool negative = q.w < T(0);
  const T w = negative ? T(-q.w) : q.w;
  const vec3<T> v = negative ? vec3<T>{T(-q.x), T(-q.y), T(-q.z)} : vec(q);
  const T s = norm(v);
  T f;  // θ/|v|
  if (s < w * detail::series_below<T>) {
    // atan(t)/t = 1 − t²/3 + t⁴/5 − t⁶/7, first omitted term t⁸/9 < 2^-67 (for s = 0: 2/w)
    const T t = s / w, z = t * t;
    f = T(2) / w * (T(1) + z * (T(-1) / T(3) + z * (T(1) / T(5) - z / T(7))));
  } else {
    f = T(2) * math::atan2(s, w) / s;
  }
  return {v.x * f, v.y * f, v.z * f};
}

}  // namespace hamilton
