// hamilton/axis_angle.hpp: rotations by an axis and an angle, the article's setFromAxisAngle,
// and the angle between two rotations. Layer 7: includes quaternion.hpp and math/.
#pragma once

#include <optional>
#include <type_traits>

#include "concepts.hpp"
#include "detail/norm.hpp"
#include "detail/scalar.hpp"
#include "math/inverse_trig.hpp"
#include "math/trig.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace hamilton {

/** A rotation as a unit axis and an angle in radians (right-handed: counterclockwise when the
 *  axis points at the viewer). */
template<class T>
struct axis_angle {
  vec3<T> axis;
  T angle;
};

namespace detail {
template<class T> constexpr quaternion<T> unchecked_from_axis_angle(const vec3<T>& axis, const T& angle) {
  // u = axis/|axis| first, so that a unit axis comes through exactly; scaled by a power of two
  // first where |axis| would overflow or be subnormal (see normalizing_exponent)
  const int k = normalizing_exponent(largest_magnitude(axis.x, axis.y, axis.z));
  const vec3<T> a{scaled_by(axis.x, k), scaled_by(axis.y, k), scaled_by(axis.z, k)};
  const T n = norm(a);
  const math::sincos_result<T> half = math::sincos(angle / T(2));
  return {half.cos, a.x / n * half.sin, a.y / n * half.sin, a.z / n * half.sin};
}
}  // namespace detail

/** The unit quaternion cos(θ/2) + u sin(θ/2) of the rotation by θ about the axis u = axis/|axis|
 *  (which need not be unit). Precondition: axis != 0; `try_from_axis_angle` is the checked
 *  form. `from_axis_angle(vec3<double>{0, 0, 1}, pi / 2)` turns x into y. */
template<real_field_scalar T>
constexpr quaternion<T> from_axis_angle(const vec3<T>& axis, const std::type_identity_t<T>& angle) {
  HAMILTON_EXPECTS(!(axis == vec3<T>{T(0), T(0), T(0)}), "the rotation axis is not zero");
  return detail::unchecked_from_axis_angle(axis, angle);
}
/** from_axis_angle(axis, angle), or nullopt when axis == 0. */
template<real_field_scalar T>
constexpr std::optional<quaternion<T>> try_from_axis_angle(const vec3<T>& axis, const std::type_identity_t<T>& angle) {
  if (axis == vec3<T>{T(0), T(0), T(0)}) return std::nullopt;
  return detail::unchecked_from_axis_angle(axis, angle);
}

/** The axis and angle of a unit quaternion: angle = 2 atan2(|v|, w) in [0, 2π], axis = v/|v|
 *  (x when the rotation is the identity). `to_axis_angle(from_axis_angle(u, θ))` gives u and θ
 *  back for θ in [0, 2π). Precondition: q is unit (as for `rotate`). */
template<real_field_scalar T> constexpr axis_angle<T> to_axis_angle(const quaternion<T>& q) {
  HAMILTON_EXPECTS(detail::is_unit_squared_norm(squared_norm(q)), "the quaternion is a unit quaternion");
  const vec3<T> v = vec(q);
  const T s = norm(v);
  const T angle = T(2) * math::atan2(s, q.w);
  if (!(s > T(0))) return {{T(1), T(0), T(0)}, angle};
  return {{v.x / s, v.y / s, v.z / s}, angle};
}

/** The angle in [0, π] of the rotation that takes unit p to unit q, 2 atan2(|vec(p̄q)|, |Re(p̄q)|):
 *  `angular_distance(p, -p) == 0`. Precondition: p and q are unit. */
template<real_field_scalar T> constexpr T angular_distance(const quaternion<T>& p, const quaternion<T>& q) {
  HAMILTON_EXPECTS(detail::is_unit_squared_norm(squared_norm(p)) && detail::is_unit_squared_norm(squared_norm(q)),
                   "the quaternions are unit quaternions");
  const quaternion<T> d = conjugate(p) * q;
  return T(2) * math::atan2(norm(vec(d)), math::detail::abs(d.w));
}

}  // namespace hamilton
