// hamilton/interpolation.hpp: lerp, nlerp and slerp of quaternions, the article's blending.
// Layer 7: includes quaternion.hpp and math/.
#pragma once

#include <type_traits>

#include "concepts.hpp"
#include "detail/scalar.hpp"
#include "detail/sinc.hpp"
#include "math/inverse_trig.hpp"
#include "quaternion.hpp"

namespace hamilton {

/** (1 − t) p + t q, componentwise: exactly p at t = 0 and exactly q at t = 1. */
template<ring_scalar T>
constexpr quaternion<T> lerp(const quaternion<T>& p, const quaternion<T>& q, const std::type_identity_t<T>& t) {
  return p * T(T(1) - t) + q * t;
}

/** normalize((1 − t) p + t q'), where q' is q or −q, whichever is nearer p (the shorter arc):
 *  cheap, the right path, but not at constant speed. Precondition: the blend is not zero. */
template<real_field_scalar T>
constexpr quaternion<T> nlerp(const quaternion<T>& p, const quaternion<T>& q, const std::type_identity_t<T>& t) {
  return normalize(lerp(p, dot(p, q) < T(0) ? -q : q, t));
}

/** Spherical linear interpolation from unit p (t = 0) to unit q (t = 1) along the shorter arc,
 *  at constant angular speed: (sin((1−t)Ω) p + sin(tΩ) q') / sin Ω, with q' = ±q and Ω the angle
 *  between p and q'. Ω is taken as 2 atan2(|p − q'|, |p + q'|), which is accurate for nearly
 *  equal quaternions and never feeds acos a dot product rounded past 1; the coefficients are
 *  ratios of sin(x)/x, so nearly equal quaternions give no 0/0. Exactly p at t = 0 and exactly
 *  q' at t = 1 (q' = q when dot(p, q) ≥ 0). Precondition: p and q are unit. */
template<real_field_scalar T>
constexpr quaternion<T> slerp(const quaternion<T>& p, const quaternion<T>& q, const std::type_identity_t<T>& t) {
  HAMILTON_EXPECTS(detail::is_unit_squared_norm(squared_norm(p)) && detail::is_unit_squared_norm(squared_norm(q)),
                   "the quaternions are unit quaternions");
  const quaternion<T> r = dot(p, q) < T(0) ? -q : q;
  if (t == T(0)) return p;
  if (t == T(1)) return r;
  const T omega = T(2) * math::atan2(norm(p - r), norm(p + r));
  const T s = T(1) - t;
  const T sinc_omega = detail::sinc(omega);
  return p * T(s * detail::sinc(s * omega) / sinc_omega) + r * T(t * detail::sinc(t * omega) / sinc_omega);
}

}  // namespace hamilton
