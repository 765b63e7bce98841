// hamilton/interpolation.hpp: lerp, nlerp and slerp of quaternions, the article's blending.
// Layer 7: includes quaternion.hpp and math/.
#pragma once

#include <type_traits>

#include "concepts.hpp"
#include "detail/scalar.hpp"
#include "detail/sinc.hpp"
#include "detail/norm.hpp"
#include "detail/rotation_angle.hpp"
#include "math/inverse_trig.hpp"
#include "math/sqrt.hpp"
#include "math/trig.hpp"
#include "quaternion.hpp"
#include "rotation_vector.hpp"

namespace hamilton {

/** (1 − t) p + t q, componentwise: exactly p at t = 0 and exactly q at t = 1. */
template<ring_scalar T>
HAMILTON_INLINE constexpr quaternion<T> lerp(const quaternion<T>& p, const quaternion<T>& q, const std::type_identity_t<T>& t) {
  if constexpr (detail::simd_scalar<T>) {
    if (!__builtin_is_constant_evaluated()) return detail::simd_blend(p, T(T(1) - t), q, t);
  }
  return p * T(T(1) - t) + q * t;
}

/** normalize((1 − t) p + t q'), where q' is q or −q, whichever is nearer p (the shorter arc):
 *  cheap, the right path, but not at constant speed. Precondition: the blend is not zero (as
 *  for `normalize`). */
//  (1 − t) p + t (−q) is computed as (1 − t) p + (−t) q, the same bits.
template<real_field_scalar T>
HAMILTON_INLINE constexpr quaternion<T> nlerp(const quaternion<T>& p, const quaternion<T>& q, const std::type_identity_t<T>& t) {
  const T s = T(1) - t, u = dot(p, q) < T(0) ? T(-t) : t;
  if constexpr (detail::simd_scalar<T>) {
    if (!__builtin_is_constant_evaluated()) return normalize(detail::simd_blend(p, s, q, u));
  }
  return normalize(p * s + q * u);
}

namespace detail {
// The uncommon inputs of slerp, out of line: p and r = ±q nearly equal (Ω below about 2⁻⁷) and
// inputs far from unit (a handler returned). The coefficients as ratios of sin(x)/x, which have
// no 0/0 at Ω = 0 and lose nothing to cancellation, with overflow-safe norms.
template<class T>
[[gnu::cold, gnu::noinline]] constexpr quaternion<T> slerp_uncommon(const quaternion<T>& p, const quaternion<T>& r, const T& t) {
  const T omega = T(2) * math::atan2(norm(p - r), norm(p + r));
  const T s = T(1) - t;
  const T sinc_omega = sinc(omega);
  return p * T(s * sinc(s * omega) / sinc_omega) + r * T(t * sinc(t * omega) / sinc_omega);
}
// |p − r|² from which slerp takes its common path: 2⁻¹⁶, so that Ω ≥ 2⁻⁷ there and sin Ω ≥ 2⁻⁸
template<class T> inline constexpr T slerp_common_floor = T(1) / T(65536);
}  // namespace detail

/** Spherical linear interpolation from unit p (t = 0) to unit q (t = 1) along the shorter arc,
 *  at constant angular speed: (sin((1−t)Ω) p + sin(tΩ) q') / sin Ω, with q' = ±q and Ω the angle
 *  between p and q'. Ω is taken as 2 atan2(|p − q'|, |p + q'|), which is accurate for nearly
 *  equal quaternions and never feeds acos a dot product rounded past 1.
 *  Computed with one sincos: with a = |p − q'|, b = |p + q'| (so sin(Ω/2) : cos(Ω/2) = a : b),
 *  sin Ω = 2ab/(a² + b²) and cos Ω = (b² − a²)/(a² + b²) exactly, so the coefficients are
 *  sin(tΩ)/sin Ω = sin(tΩ) (a² + b²)/(2ab) and sin((1−t)Ω)/sin Ω = cos(tΩ) − cos Ω sin(tΩ)/sin Ω
 *  = cos(tΩ) − sin(tΩ) (b² − a²)/(2ab), with one division; for nearly equal
 *  quaternions (Ω below 2⁻⁷), ratios of sin(x)/x, so that nothing cancels and there is no 0/0.
 *  Endpoints: exactly p at t = 0, and exactly q' at t = 1, where q' is q or −q, whichever is
 *  nearer p (q' = q when dot(p, q) ≥ 0; −q and q are the same rotation). A t outside [0, 1]
 *  extrapolates along the same great circle (t = 2 turns past q' by Ω again; t = −1 turns back
 *  from p by Ω). Precondition: p and q are unit, as for `rotate` (if a handler returns: the same
 *  formula, with overflow-safe norms). NaN in p, q or t gives NaN components. */
template<real_field_scalar T>
constexpr quaternion<T> slerp(const quaternion<T>& p, const quaternion<T>& q, const std::type_identity_t<T>& t) {
  // One report a call: q is checked where p passed.
  if (HAMILTON_CHECK_VALUE(detail::is_unit_squared_norm(squared_norm(p)), "slerp: p is not a unit quaternion", "|p|^2",
                           squared_norm(p)))
    HAMILTON_EXPECTS_VALUE(detail::is_unit_squared_norm(squared_norm(q)), "slerp: q is not a unit quaternion", "|q|^2",
                           squared_norm(q));
  const quaternion<T> r = dot(p, q) < T(0) ? -q : q;
  if (t == T(0)) return p;
  if (t == T(1)) return r;
  // The common case, one test: |p − r|² at least slerp_common_floor and |p + r|² in the plain
  // range (detail/norm.hpp), so that neither overflows and Ω is far from 0
  const quaternion<T> d = p - r, e = p + r;
  const T a2 = detail::plain_squared_norm(d), b2 = detail::plain_squared_norm(e);
  if (detail::slerp_common_floor<T> <= a2 && a2 < detail::plain_ceiling<T> && detail::is_plain_sum(b2)) [[likely]] {
    // a2 and b2 are finite, positive and normal here: their roots need no test
    const T a = detail::root_of_plain_sum(a2), b = detail::root_of_plain_sum(b2), h2 = a2 + b2;
    T omega;  // 2 atan2(a, b): for double with one division (detail/rotation_angle.hpp; float's atan2 has one)
    if constexpr (std::is_same_v<T, double>)
      omega = detail::twice_atan2<double>(a, b, math::detail::sqrt_of_positive(h2));
    else
      omega = T(2) * math::atan2(a, b);
    // sin Ω = 2ab/h2 and cos Ω = (b2 − a2)/h2: c_r = sin(tΩ) h2/(2ab), c_p = cos(tΩ) − sin(tΩ) (b2 − a2)/(2ab),
    // with one division, computed while sincos is
    const T k = T(1) / T(T(T(2) * a) * b);
    const math::sincos_result<T> turn = math::sincos(t * omega);
    const T cr = turn.sin * T(h2 * k);
    return p * T(turn.cos - turn.sin * T(T(b2 - a2) * k)) + r * cr;
  }
  return detail::slerp_uncommon(p, r, t);
}

/** Shoemake's spherical quadrangle interpolation ("Animating rotation with quaternion curves",
 *  SIGGRAPH 1985): slerp(slerp(p, q, t), slerp(a, b, t), 2t(1 − t)), from p at t = 0 to q (or
 *  −q, slerp's shorter arc) at t = 1, bent by the control points a and b. With a and b the
 *  squad_tangent of the keys, consecutive segments join with a continuous angular velocity (C¹).
 *  Preconditions: p, a, b, q unit (slerp's). */
template<real_field_scalar T>
constexpr quaternion<T> squad(const quaternion<T>& p, const quaternion<T>& a, const quaternion<T>& b, const quaternion<T>& q,
                              const std::type_identity_t<T>& t) {
  return slerp(slerp(p, q, t), slerp(a, b, t), T(T(2) * t) * T(T(1) - t));
}

/** squad's control point at the key `current` between `previous` and `next`:
 *  current · exp(−(log(current⁻¹ next) + log(current⁻¹ previous))/4) (Shoemake), with the logs
 *  taken the short way round (of ±, through to_rotation_vector: log q = r/2), so that the keys'
 *  signs do not matter. For the first and last key, pass the key itself as its missing neighbour.
 *  Preconditions: the three are unit (as for to_rotation_vector). */
template<real_field_scalar T>
constexpr quaternion<T> squad_tangent(const quaternion<T>& previous, const quaternion<T>& current, const quaternion<T>& next) {
  const quaternion<T> inverse_current = conjugate(current);
  const vec3<T> a = to_rotation_vector(inverse_current * next), b = to_rotation_vector(inverse_current * previous);
  return current * from_rotation_vector(vec3<T>{T(-(a.x + b.x) / T(4)), T(-(a.y + b.y) / T(4)), T(-(a.z + b.z) / T(4))});
}

}  // namespace hamilton
