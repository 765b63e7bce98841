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
 *  cheap, the right path, but not at constant speed. Precondition: the blend is not zero (as
 *  for `normalize`). */
template<real_field_scalar T>
constexpr quaternion<T> nlerp(const quaternion<T>& p, const quaternion<T>& q, const std::type_identity_t<T>& t) {
  return normalize(lerp(p, dot(p, q) < T(0) ? -q : q, t));
}

/** Spherical linear interpolation from unit p (t = 0) to unit q (t = 1) along the shorter arc,
 *  at constant angular speed: (sin((1−t)Ω) p + sin(tΩ) q') / sin Ω, with q' = ±q and Ω the angle
 *  between p and q'. Ω is taken as 2 atan2(|p − q'|, |p + q'|), which is accurate for nearly
 *  equal quaternions and never feeds acos a dot product rounded past 1; the coefficients are
 *  ratios of sin(x)/x, so nearly equal quaternions give no 0/0.
 *  Endpoints: exactly p at t = 0, and exactly q' at t = 1, where q' is q or −q, whichever is
 *  nearer p (q' = q when dot(p, q) ≥ 0; −q and q are the same rotation). A t outside [0, 1]
 *  extrapolates along the same great circle (t = 2 turns past q' by Ω again; t = −1 turns back
 *  from p by Ω). Precondition: p and q are unit, as for `rotate` (if a handler returns: the same
 *  formula). NaN in p, q or t gives NaN components. */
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
  const T omega = T(2) * math::atan2(norm(p - r), norm(p + r));
  const T s = T(1) - t;
  const T sinc_omega = detail::sinc(omega);
  return p * T(s * detail::sinc(s * omega) / sinc_omega) + r * T(t * detail::sinc(t * omega) / sinc_omega);
}

}  // namespace hamilton
