// hamilton/rotation_vector.hpp: rotation vectors θu (axis times angle, the exponential map of the
// rotations) to and from unit quaternions. Layer 7: includes quaternion.hpp, vector.hpp and math/.
#pragma once

#include <limits>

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
}  // namespace detail

/** The unit quaternion of the rotation by θ = |r| about r/|r|: cos(θ/2) + r sin(θ/2)/θ, the
 *  exponential map exp(r/2) (SciPy's `Rotation.from_rotvec`; Eigen's `AngleAxis(θ, r/θ)`).
 *  Accurate near 0 (sin(θ/2)/θ by its series below θ = 2⁻⁷: no 0/0, the relative error of the
 *  vector part an ulp or two at θ = 1e-10) and for huge and subnormal r (an overflow-safe |r|).
 *  The zero vector gives the identity, keeping r's signed zeros. Any θ: one of more than π
 *  turns the long way (to_rotation_vector gives back the short one).
 *  Precondition: |r| is finite (a NaN or infinite component violates it; if a handler returns:
 *  NaN components). `from_rotation_vector(vec3<double>{0, 0, pi / 2})` turns x into y. */
template<real_field_scalar T> constexpr quaternion<T> from_rotation_vector(const vec3<T>& r) {
  const T theta = norm(r);
  HAMILTON_EXPECTS_VALUE(theta <= std::numeric_limits<T>::max(), "from_rotation_vector: |r| is not finite", "|r|", theta);
  const T x = theta / T(2);
  const math::sincos_result<T> half = math::sincos(x);
  // sin(θ/2)/θ: for x < 2^-8 (1 − x²/6 + x⁴/120)/2, else the quotient (θ = 2x exactly there)
  T f;
  if (x < detail::series_below<T>) {
    const T z = x * x;
    f = (T(1) - z / T(6) + z * z / T(120)) / T(2);
  } else {
    f = half.sin / theta;
  }
  return {half.cos, r.x * f, r.y * f, r.z * f};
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
