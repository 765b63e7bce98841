// hamilton/axis_angle.hpp: rotations by an axis and an angle, the article's setFromAxisAngle,
// and the angle between two rotations. Layer 7: includes quaternion.hpp and math/.
#pragma once

#include <limits>
#include <optional>
#include <type_traits>

#include "concepts.hpp"
#include "detail/norm.hpp"
#include "detail/rotation_angle.hpp"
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
// The largest finite value: -largest_finite <= x <= largest_finite tests x finite with comparisons
// only, which constant evaluation allows on NaN.
template<class T> inline constexpr T largest_finite = std::numeric_limits<T>::max();

// The axis is a direction: every component finite (not NaN), and not all zero. Comparisons
// only, which constant evaluation allows on NaN.
template<class T> constexpr bool is_direction(const vec3<T>& a) { return is_finite(a) && !is_zero(a); }

// The uncommon inputs, out of the common path: huge, tiny or subnormal axes, scaled by a power
// of two first (see unit_scale_shift) so that |axis| is finite and of full precision; a NaN
// or infinite angle, whose sine and cosine are NaN: four NaNs, with no arithmetic on them
// (constant evaluation refuses it); and, if a precondition handler returns, a zero or NaN axis
// gives u = NaN (as axis/|axis| would: 0/0), an infinite one the direction of its infinite
// components (C's Annex G reads an infinite value as a direction: ±1 where a component is ±inf,
// 0 elsewhere, normalized).
template<class T> [[gnu::cold, gnu::noinline]] constexpr quaternion<T> from_uncommon_axis_angle(const vec3<T>& axis, const T& angle) {
  namespace fp = math::detail;
  constexpr T nan = std::numeric_limits<T>::quiet_NaN();
  const bool direction = is_direction(axis);
  HAMILTON_EXPECTS(direction, "from_axis_angle: the axis is zero, infinite or NaN");
  if (!fp::is_finite(angle)) return {nan, nan, nan, nan};
  const math::sincos_result<T> half = math::sincos(angle / T(2));
  if (direction) [[likely]] {
    // The common path's formula on the axis scaled (exactly) so that its largest component is in
    // [1, 2): the bits of the same direction at ordinary size
    const int k = unit_scale_shift(largest_magnitude(axis.x, axis.y, axis.z));
    const vec3<T> a{scaled_by(axis.x, k), scaled_by(axis.y, k), scaled_by(axis.z, k)};
    const T f = half.sin / norm(a);
    return {half.cos, a.x * f, a.y * f, a.z * f};
  }
  if (fp::is_nan(axis.x) || fp::is_nan(axis.y) || fp::is_nan(axis.z) || (axis.x == T(0) && axis.y == T(0) && axis.z == T(0)))
    return {half.cos, nan, nan, nan};
  const vec3<T> d{sign_at_infinity(axis.x), sign_at_infinity(axis.y), sign_at_infinity(axis.z)};
  const T n = math::sqrt(squared_norm(d));
  return {half.cos, d.x / n * half.sin, d.y / n * half.sin, d.z / n * half.sin};
}

// cos(θ/2) + u sin(θ/2), u = axis/|axis|. The common inputs (a finite angle, an axis in the plain
// range) take one test and the plain |axis| (root_of_plain_sum), and u sin(θ/2) as axis (sin(θ/2)/|axis|):
// one division, not three; a unit axis (|axis|² = 1 exactly) comes through exactly. The others
// from_uncommon_axis_angle, which also checks the precondition: a common axis meets it.
template<class T> HAMILTON_INLINE constexpr quaternion<T> axis_angle_quaternion(const vec3<T>& axis, const T& angle) {
  const T s = plain_sum_of_squares(axis.x, axis.y, axis.z);
  if (is_plain_sum(s) && -largest_finite<T> <= angle && angle <= largest_finite<T>) [[likely]] {
    const math::sincos_result<T> half = math::sincos(angle / T(2));
    const T f = half.sin / root_of_plain_sum(s);
    return {half.cos, axis.x * f, axis.y * f, axis.z * f};
  }
  return from_uncommon_axis_angle(axis, angle);
}
}  // namespace detail

/** The unit quaternion cos(θ/2) + u sin(θ/2) of the rotation by θ about the axis u = axis/|axis|
 *  (which need not be unit: huge and subnormal axes work too). A unit axis comes through
 *  exactly. Precondition: the axis is finite and not zero (a NaN or infinite component violates
 *  it, and fails constant evaluation there); `try_from_axis_angle` is the checked form.
 *  `from_axis_angle(vec3<double>{0, 0, 1}, pi / 2)` turns x into y.
 *  Special values: a ±0 component gives a zero of u of that sign; a NaN or infinite angle gives
 *  NaN in all four components (also in constant evaluation). If a precondition handler returns: a zero or NaN axis gives
 *  (cos(θ/2), NaN, NaN, NaN); an infinite one turns about the direction of its infinite
 *  components, as C's Annex G reads an infinite value: (inf, 1, 0) is the axis (1, 0, 0), and
 *  (inf, −inf, 0) is (1, −1, 0)/√2. */
template<real_field_scalar T>
constexpr quaternion<T> from_axis_angle(const vec3<T>& axis, const std::type_identity_t<T>& angle) {
  return detail::axis_angle_quaternion(axis, angle);
}
/** from_axis_angle(axis, angle), or nullopt when the axis is zero, infinite or has a NaN
 *  component (that is, where from_axis_angle's precondition fails). */
template<real_field_scalar T>
constexpr std::optional<quaternion<T>> try_from_axis_angle(const vec3<T>& axis, const std::type_identity_t<T>& angle) {
  if (!detail::is_direction(axis)) return std::nullopt;
  return detail::axis_angle_quaternion(axis, angle);
}

/** cos(θ/2) + axis sin(θ/2) for a unit axis, taken as it is (Eigen's and GLM's contract: no
 *  normalization, so a few multiplications fewer than from_axis_angle). Precondition: |axis|² = 1
 *  within rotate's tolerance (2⁻²⁶ in double, 2⁻¹² in float); if a handler returns, the same
 *  formula, whose result is then not unit. A NaN or infinite angle gives NaN components (at run
 *  time; constant evaluation refuses it). */
template<real_field_scalar T>
HAMILTON_INLINE constexpr quaternion<T> from_unit_axis_angle(const vec3<T>& axis, const std::type_identity_t<T>& angle) {
  HAMILTON_EXPECTS_VALUE(detail::is_unit_squared_norm(squared_norm(axis)), "from_unit_axis_angle: the axis is not unit",
                         "|axis|^2", squared_norm(axis));
  const math::sincos_result<T> half = math::sincos(angle / T(2));
  return {half.cos, axis.x * half.sin, axis.y * half.sin, axis.z * half.sin};
}

namespace detail {
// to_axis_angle's uncommon inputs, out of the common path: a zero, huge, tiny, infinite or NaN q,
// or a vector part whose squares underflow: the overflow-safe |v| and atan2.
template<class T> [[gnu::cold, gnu::noinline]] constexpr axis_angle<T> to_axis_angle_uncommon(const quaternion<T>& q) {
  const vec3<T> v = vec(q);
  const T s = norm(v);
  const T angle = T(2) * math::atan2(s, q.w);
  if (!(s > T(0))) return {{T(1), T(0), T(0)}, angle};
  const T f = T(1) / s;
  return {{v.x * f, v.y * f, v.z * f}, angle};
}

// The common path of both, in double (a float q's components converted exactly): s2 = |v|²,
// r2 = |q|², each in the plain range; the angle by twice_atan2, the axis as v (1/|v|),
// rounded once to T.
template<class T>
HAMILTON_INLINE constexpr axis_angle<T> plain_axis_angle(double x, double y, double z, double w, double s2, double r2) {
  const double s = math::detail::sqrt_of_positive(s2);
  const T angle = T(twice_atan2<T>(s, w, math::detail::sqrt_of_positive(r2)));
  if (!(s2 > 0.0)) return {{T(1), T(0), T(0)}, angle};
  const double f = 1.0 / s;
  return {{T(x * f), T(y * f), T(z * f)}, angle};
}
}  // namespace detail

/** The axis and angle of a unit quaternion: angle = 2 atan2(|v|, w) in [0, 2π], axis = v/|v|
 *  (x when the rotation is the identity). `to_axis_angle(from_axis_angle(u, θ))` gives u and θ
 *  back for θ in [0, 2π) (the axis as v (1/|v|), within 2 ulps). Precondition: q is unit (as for `rotate`; an infinite component
 *  violates it). Special values: signed zeros follow atan2 (w = −1 with a zero vector part is
 *  the angle 2π, axis x); a NaN component passes the check and gives a NaN angle (with the axis
 *  x if the NaN is in the vector part).
 *  Method (float and double): the half-angle identity tan(φ/2) = sin φ/(1 + cos φ), which takes
 *  one division and no reduction of atan's argument (see detail::twice_atan2); other scalars,
 *  and zero, huge, tiny, infinite or NaN quaternions: the overflow-safe |v| and atan2. */
template<real_field_scalar T> constexpr axis_angle<T> to_axis_angle(const quaternion<T>& q) {
  HAMILTON_EXPECTS_VALUE(detail::is_unit_squared_norm(squared_norm(q)), "to_axis_angle: q is not a unit quaternion", "|q|^2",
                         squared_norm(q));
  if constexpr (std::is_same_v<T, double>) {
    // The plain range for |q|² and for |v|² (or v = 0 exactly), so that s and r are accurate
    if (__builtin_is_constant_evaluated() && !detail::below_plain_bound(q.w, q.x, q.y, q.z)) return detail::to_axis_angle_uncommon(q);
    const double s2 = detail::sum_of_squares(q.x, q.y, q.z), r2 = s2 + q.w * q.w;
    if (detail::is_plain_sum(r2) && (s2 >= detail::plain_floor<double> || (q.x == 0.0 && q.y == 0.0 && q.z == 0.0))) [[likely]] {
      return detail::plain_axis_angle<double>(q.x, q.y, q.z, q.w, s2, r2);
    }
    return detail::to_axis_angle_uncommon(q);
  } else if constexpr (std::is_same_v<T, float>) {
    // In double, where the squares of finite floats neither overflow nor underflow: every q but
    // zero, infinite and NaN ones (an r2 of 0, inf or NaN; in constant evaluation, which refuses
    // arithmetic on NaN, the components are tested first)
    constexpr float big = std::numeric_limits<float>::max();
    if (__builtin_is_constant_evaluated() &&
        !(-big <= q.w && q.w <= big && -big <= q.x && q.x <= big && -big <= q.y && q.y <= big && -big <= q.z && q.z <= big))
      return detail::to_axis_angle_uncommon(q);
    const double x = double(q.x), y = double(q.y), z = double(q.z), w = double(q.w);
    const double s2 = detail::sum_of_squares(x, y, z), r2 = s2 + w * w;
    if (!(r2 > 0.0 && r2 <= std::numeric_limits<double>::max())) [[unlikely]] return detail::to_axis_angle_uncommon(q);
    return detail::plain_axis_angle<float>(x, y, z, w, s2, r2);
  } else {
    return detail::to_axis_angle_uncommon(q);
  }
}

namespace detail {
// A quaternion of q's direction whose largest component is in [1, 2]: for a finite q, q scaled
// by a power of two (see unit_exponent); for an infinite one (no NaN), the direction of its
// infinite components, as C's Annex G reads an infinite value.
template<class T> constexpr quaternion<T> scaled_direction(const quaternion<T>& q) {
  namespace fp = math::detail;
  if (!fp::is_inf(q.w) && !fp::is_inf(q.x) && !fp::is_inf(q.y) && !fp::is_inf(q.z)) return scaled(q, unit_exponent(q));
  return {sign_at_infinity(q.w), sign_at_infinity(q.x), sign_at_infinity(q.y), sign_at_infinity(q.z)};
}
// 2 atan2(|vec(p̄q)|, |Re(p̄q)|), where p̄q neither overflows nor underflows.
template<class T> constexpr T angle_of_quotient(const quaternion<T>& p, const quaternion<T>& q) {
  const quaternion<T> d = conjugate(p) * q;
  return T(2) * math::atan2(norm(vec(d)), math::detail::abs(d.w));
}
// The uncommon inputs of angular_distance, out of the common path: zero (the precondition),
// NaN, infinite, huge or tiny components.
template<class T> constexpr T angular_distance_uncommon(const quaternion<T>& p, const quaternion<T>& q) {
  HAMILTON_EXPECTS(!is_zero(p) && !is_zero(q), "angular_distance: p or q is zero");
  namespace fp = math::detail;
  if (fp::is_nan(p.w) || fp::is_nan(p.x) || fp::is_nan(p.y) || fp::is_nan(p.z) || fp::is_nan(q.w) || fp::is_nan(q.x) ||
      fp::is_nan(q.y) || fp::is_nan(q.z))
    return std::numeric_limits<T>::quiet_NaN();
  return angle_of_quotient(scaled_direction(p), scaled_direction(q));
}
}  // namespace detail

/** The angle in [0, π] of the rotation that takes p to q, 2 atan2(|vec(p̄q)|, |Re(p̄q)|), which
 *  does not depend on the norms of p and q: they need not be unit. `angular_distance(p, -p) == 0`,
 *  `angular_distance(p, 2 * q) == angular_distance(p, q)`. Precondition: p and q are not zero.
 *  Huge and tiny p and q work (scaled by powers of two, exactly); signs of zero do not matter; a
 *  NaN component gives NaN; an infinite quaternion stands for the direction of its infinite
 *  components (C's Annex G: (inf, 1, 0, 0) is the direction 1). If a precondition handler
 *  returns: 0 for a zero p or q. */
template<real_field_scalar T> constexpr T angular_distance(const quaternion<T>& p, const quaternion<T>& q) {
  if (!detail::below_plain_bound(p.w, p.x, p.y, p.z, q.w, q.x, q.y, q.z) || squared_norm(p) < detail::plain_floor<T> ||
      squared_norm(q) < detail::plain_floor<T>) [[unlikely]]
    return detail::angular_distance_uncommon(p, q);
  return detail::angle_of_quotient(p, q);
}

}  // namespace hamilton
