// hamilton/motion.hpp: integrating an angular velocity, q̇ = ½ q ω, with the exact exponential, and
// the angular velocity that takes one orientation to another. Layer 7: includes rotation_vector.hpp.
#pragma once

#include "concepts.hpp"
#include "quaternion.hpp"
#include "rotation_vector.hpp"
#include "vector.hpp"

namespace hamilton {

/** One step of q̇ = ½ q ω for the body-frame angular velocity ω (rad/s, in the rotating body's
 *  axes) held constant over dt: q · exp(ω dt / 2) = q · from_rotation_vector(ω dt), the exact
 *  solution, not a first-order step (so |q| stays 1 to rounding, and N steps of a constant ω are
 *  the closed form q · from_rotation_vector(N ω dt) within N times a few ulps). For a world-frame
 *  ω, `from_rotation_vector(ω * dt) * q`. Example: `q = integrate(q, gyro, 0.01);` */
template<real_field_scalar T>
HAMILTON_INLINE constexpr quaternion<T> integrate(const quaternion<T>& q, const vec3<T>& omega, const T& dt) {
  return q * from_rotation_vector(vec3<T>{T(omega.x * dt), T(omega.y * dt), T(omega.z * dt)});
}

/** The constant body-frame angular velocity that takes q0 to q1 in time dt, integrate's inverse:
 *  to_rotation_vector(q̄0 q1) / dt, the shorter way round (an angle in [0, π]: q1 and −q1 give the
 *  same ω). Precondition: q0 and q1 unit (as for to_rotation_vector: q̄0 q1 is then unit) and
 *  dt != 0 (if a handler returns: the IEEE quotient). */
template<real_field_scalar T>
constexpr vec3<T> angular_velocity(const quaternion<T>& q0, const quaternion<T>& q1, const T& dt) {
  HAMILTON_EXPECTS(!(dt == T(0)), "angular_velocity: dt is zero");
  const vec3<T> r = to_rotation_vector(conjugate(q0) * q1);
  return {T(r.x / dt), T(r.y / dt), T(r.z / dt)};
}

}  // namespace hamilton
