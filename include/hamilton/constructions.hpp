// hamilton/constructions.hpp: rotations made from vectors (the shortest arc from one direction to
// another, a camera's look-at) and taken apart about an axis (swing and twist). Layer 7: includes
// quaternion.hpp, vector.hpp, axis_angle.hpp and from_matrix.hpp.
#pragma once

#include <limits>
#include <optional>

#include "axis_angle.hpp"
#include "concepts.hpp"
#include "detail/norm.hpp"
#include "detail/scalar.hpp"
#include "from_matrix.hpp"
#include "math/sqrt.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace hamilton {
namespace detail {
// A unit vector perpendicular to the unit vector a: a × e normalized, e the coordinate axis of a's
// smallest component in magnitude (the first of equal ones), so that |a × e| ≥ √(2/3).
template<class T> constexpr vec3<T> perpendicular_of_unit(const vec3<T>& a) {
  const T ax = absolute(a.x), ay = absolute(a.y), az = absolute(a.z);
  const vec3<T> p = ax <= ay && ax <= az ? vec3<T>{T(0), a.z, T(T(0) - a.y)}   // a × (1, 0, 0), with +0 for 0
                    : ay <= az           ? vec3<T>{T(T(0) - a.z), T(0), a.x}   // a × (0, 1, 0)
                                         : vec3<T>{a.y, T(T(0) - a.x), T(0)};  // a × (0, 0, 1)
  return unchecked_normalize(p);
}

// The shortest-arc rotation from the unit vector a to the unit vector b, by θ = angle(a, b) about
// a × b: with h = a + b and d = a − b, |h| = 2 cos(θ/2) and |d| = 2 sin(θ/2), each with an absolute
// error of a few eps for every θ (where one of them is small, its vector is a difference of nearly
// equal components, exact by Sterbenz), so q = (|h|, |d| n)/√(|h|² + |d|²) with n the unit axis.
// The axis a × b is formed as a × h when |h| ≤ |d| (nearly opposite vectors) and as d × a
// otherwise (nearly parallel ones): the product with the short, exact difference, accurate to a
// few eps relative to |h| or |d|. It is then made perpendicular to a by two Gram–Schmidt steps
// (Kahan's "twice is enough", in Parlett, "The Symmetric Eigenvalue Problem", 1980), so that even an axis that is
// only rounding (b = −a but for an ulp of length) is a perpendicular of a, for which the half turn
// takes a to b within those few eps. Where b = −a to rounding (|h| <= 4 eps: then every
// perpendicular axis takes a to b within |h|) or the axis is zero (b = a exactly, or a product
// that cancelled), perpendicular_of_unit(a): the half turn about it for b ≈ −a, nothing for b = a.
template<class T> constexpr quaternion<T> unit_vectors_rotation(const vec3<T>& a, const vec3<T>& b) {
  const vec3<T> h = a + b, d = a - b;
  const T nh = norm(h), nd = norm(d);
  vec3<T> c = nh <= nd ? cross(a, h) : cross(d, a);
  c = c - a * dot(c, a);
  c = c - a * dot(c, a);
  const vec3<T> n = is_zero(c) || nh <= 4 * std::numeric_limits<T>::epsilon() ? perpendicular_of_unit(a) : unchecked_normalize(c);
  const T r = T(1) / math::sqrt(nh * nh + nd * nd), s = nd * r;
  return {T(nh * r), T(n.x * s), T(n.y * s), T(n.z * s)};
}

// The half-way vector of u and v with |u|² = su and |v|² = sv in the plain range: â = u (1/|u|),
// b̂ = v (1/|v|) (each within 3u of unit length and direction), h = â + b̂ (each component within u
// of itself: exact by Sterbenz where they cancel) and |h|².
template<class T> struct half_way {
  vec3<T> a, h;
  T squared_norm_h;
};
template<class T> HAMILTON_INLINE constexpr half_way<T> half_way_of_plain(const vec3<T>& u, const vec3<T>& v, const T& su, const T& sv) {
  const T ru = T(1) / root_of_plain_sum(su), rv = T(1) / root_of_plain_sum(sv);
  const vec3<T> a{T(u.x * ru), T(u.y * ru), T(u.z * ru)}, h{T(a.x + T(v.x * rv)), T(a.y + T(v.y * rv)), T(a.z + T(v.z * rv))};
  return {a, h, squared_norm(h)};
}
// The bisector form applies where |h|² >= 64 eps: |h| >= 8 √eps, not nearly opposite.
template<class T> inline constexpr T bisector_floor = T(64) * std::numeric_limits<T>::epsilon();
// The rotation from â to b̂ by their half-way vector h = â + b̂: (|h|/2, (â × h)/|h|), scaled by
// |h| to (|h|²/2, â × h) and normalized, one square root. |h|/2 = cos(θ/2) within a few u
// absolute for every θ, and â × h = â × b̂ formed with the short h is accurate to a few u
// relative to |h| near opposite vectors, absolutely near parallel ones; it is perpendicular to â
// and (in exact arithmetic) to b̂. Its length is |â| |h| sin∠(â, h), where ∠(â, h) = θ/2 up to the
// tilt τ <= 6u/|h| of h from the bisector that the lengths' rounding makes: only τ² enters where
// ∠(â, h) is near a right angle, and |h| >= 8 √eps keeps τ²/2 below u/8. So q is unit within a few
// eps and takes â to b̂ within a few eps, the axis perpendicular to both.
template<class T> HAMILTON_INLINE constexpr quaternion<T> bisector_rotation(const half_way<T>& p) {
  const vec3<T> c = cross(p.a, p.h);
  const T w = p.squared_norm_h * T(0.5);
  const T r = T(1) / root_of_plain_sum(sum_of_squares(w, c.x, c.y, c.z));
  return {T(w * r), T(c.x * r), T(c.y * r), T(c.z * r)};
}
// u scaled by the power of two that brings its largest magnitude into [1, 2) (a subnormal one to
// at least 2): the same direction, its |u|² in the plain range, exactly (for finite non-zero u).
template<class T> constexpr vec3<T> unit_scaled(const vec3<T>& u) {
  const int k = unit_scale_shift(largest_magnitude(u.x, u.y, u.z));
  namespace fp = math::detail;
  return {fp::scale_by_power_of_two(u.x, k), fp::scale_by_power_of_two(u.y, k), fp::scale_by_power_of_two(u.z, k)};
}
// from_two_vectors' uncommon inputs, out of line: a length outside the plain range (huge, tiny,
// subnormal), scaled by a power of two into it, which gives the bits of the common path for the
// scaled vectors; nearly opposite directions (|h|² < 64 eps), and zero, infinite or NaN vectors
// (a violated precondition), by the robust construction from the normalized vectors.
// (The components by value: no store of u and v on the common path.)
template<class T> [[gnu::cold, gnu::noinline]] constexpr quaternion<T> two_vectors_uncommon(T ux, T uy, T uz, T vx, T vy, T vz) {
  const vec3<T> u{ux, uy, uz}, v{vx, vy, vz};
  if (is_direction(u) && is_direction(v)) {
    const vec3<T> a = unit_scaled(u), b = unit_scaled(v);
    const half_way<T> p = half_way_of_plain(a, b, squared_norm(a), squared_norm(b));
    if (p.squared_norm_h >= bisector_floor<T>) return bisector_rotation(p);
  }
  return unit_vectors_rotation(unchecked_normalize(u), unchecked_normalize(v));
}

// The common case of from_two_vectors, two tests: |u|² and |v|² in the plain range, and u and v
// not nearly opposite (|h|² >= 64 eps): the bisector form, three square roots and three
// divisions. The rest apart (two_vectors_uncommon): the same rotation within a few eps.
template<class T> HAMILTON_INLINE constexpr quaternion<T> two_vectors_rotation(const vec3<T>& u, const vec3<T>& v) {
  const T su = plain_sum_of_squares(u.x, u.y, u.z), sv = plain_sum_of_squares(v.x, v.y, v.z);
  if (is_plain_sum(su) && is_plain_sum(sv)) [[likely]] {
    const half_way<T> p = half_way_of_plain(u, v, su, sv);
    if (p.squared_norm_h >= bisector_floor<T>) [[likely]] return bisector_rotation(p);
  }
  return two_vectors_uncommon(u.x, u.y, u.z, v.x, v.y, v.z);
}
}  // namespace detail

/** The rotation by the smallest angle that takes the direction of u to that of v: by
 *  θ = angle(u, v) in [0, π] about u × v, a unit quaternion (Eigen's `setFromTwoVectors`, GLM's
 *  `rotation`). Any non-zero lengths, huge and subnormal ones too (u and v are normalized first).
 *  Robust where u × v is small: the half angle's cosine is |û + v̂|/2 and the axis is formed
 *  perpendicular to û (as û × (û + v̂) where that is accurate, by Gram–Schmidt steps for nearly
 *  opposite vectors, with sin(θ/2) = |û − v̂|/2 there), so that rotate(q, û) == v̂ within a few eps
 *  for every pair (see detail::two_vectors_rotation and detail::unit_vectors_rotation). For
 *  opposite directions (v̂ = −û to rounding: |û + v̂| <= 4 eps, as for every v = −c u), where
 *  every perpendicular axis is a shortest arc, the axis is the deterministic û × e normalized, e
 *  the coordinate axis of û's smallest component in magnitude (the first of equal ones):
 *  `from_two_vectors(x, -x)` is the half turn about x × y = z, the quaternion k.
 *  Precondition: u and v are finite and not zero (if a handler returns: NaN components);
 *  `try_from_two_vectors` is the checked form. */
template<real_field_scalar T> constexpr quaternion<T> from_two_vectors(const vec3<T>& u, const vec3<T>& v) {
  if (!HAMILTON_CHECK(detail::is_direction(u) && detail::is_direction(v), "from_two_vectors: u or v is zero, infinite or NaN"))
    return detail::all_nan<T>();
  return detail::two_vectors_rotation(u, v);
}
/** from_two_vectors(u, v), or nullopt when u or v is zero, infinite or NaN. */
template<real_field_scalar T> constexpr std::optional<quaternion<T>> try_from_two_vectors(const vec3<T>& u, const vec3<T>& v) {
  if (!(detail::is_direction(u) && detail::is_direction(v))) return std::nullopt;
  return detail::two_vectors_rotation(u, v);
}

namespace detail {
// f̂, û and f̂ × û for look_at; `valid` when forward and up are finite and non-zero and f̂ × û is
// more than rounding (|f̂ × û| > 4 eps: not parallel). The checks and the rotation share them.
template<class T> struct look_at_frame {
  vec3<T> f, u, right;
  bool valid;
};
template<class T> constexpr look_at_frame<T> make_look_at_frame(const vec3<T>& forward, const vec3<T>& up) {
  if (!(is_direction(forward) && is_direction(up))) return {{}, {}, {}, false};
  const vec3<T> f = unchecked_normalize(forward), u = unchecked_normalize(up), s = cross(f, u);
  constexpr T e = 4 * std::numeric_limits<T>::epsilon();
  return {f, u, s, squared_norm(s) > e * e};
}
// The camera's axes as the columns of a rotation: right = f̂ × û (made perpendicular to f̂ again),
// true up = right × f̂, and −f̂; from_matrix takes the nearest rotation of what rounding left.
template<class T> constexpr quaternion<T> look_at_rotation(const look_at_frame<T>& frame) {
  const vec3<T>& f = frame.f;
  vec3<T> right = unchecked_normalize(frame.right);
  right = unchecked_normalize(right - f * dot(right, f));
  const vec3<T> true_up = cross(right, f);
  const mat3<T> m{{{right.x, true_up.x, T(-f.x)}, {right.y, true_up.y, T(-f.y)}, {right.z, true_up.z, T(-f.z)}}};
  return shepperd(orthogonal_polar_factor(m));
}
}  // namespace detail

/** The orientation of a camera looking along `forward` with `up` above it, in OpenGL's camera
 *  convention (gluLookAt's): the rotation that takes −z to forward's direction and +y to the
 *  direction of up's part perpendicular to forward, so +x to forward × up (the camera's right).
 *  conjugate(q) is the view rotation (world to camera). Any non-zero lengths.
 *  Precondition: forward and up are finite, non-zero and not parallel (|f̂ × û| > 4 eps; if a
 *  handler returns: NaN components); `try_look_at` is the checked form. */
template<real_field_scalar T> constexpr quaternion<T> look_at(const vec3<T>& forward, const vec3<T>& up) {
  const detail::look_at_frame<T> frame = detail::make_look_at_frame(forward, up);
  if (!HAMILTON_CHECK(frame.valid, "look_at: forward or up is zero, infinite or NaN, or they are parallel")) return detail::all_nan<T>();
  return detail::look_at_rotation(frame);
}
/** look_at(forward, up), or nullopt when forward or up is zero, infinite or NaN, or they are
 *  parallel (|f̂ × û| <= 4 eps). */
template<real_field_scalar T> constexpr std::optional<quaternion<T>> try_look_at(const vec3<T>& forward, const vec3<T>& up) {
  const detail::look_at_frame<T> frame = detail::make_look_at_frame(forward, up);
  if (!frame.valid) return std::nullopt;
  return detail::look_at_rotation(frame);
}

/** The parts of a rotation about an axis: q == swing * twist, twist a rotation about the axis and
 *  swing one about an axis perpendicular to it. */
template<class T>
struct swing_twist_decomposition {
  quaternion<T> swing;
  quaternion<T> twist;
};

/** q = swing · twist with twist the rotation of q about `axis` (its component along it: twist =
 *  (w, (v·â) â)/|(w, (v·â) â)|, â = axis/|axis|) and swing = q · conj(twist), whose vector part is
 *  perpendicular to â (exactly, but for rounding: its dot product with â is w(v·â) − w(v·â)).
 *  Where the twist angle is undefined (w = 0 and v ⟂ â: a half turn about a perpendicular axis)
 *  twist is the identity and swing is q. For a unit q both parts are unit and swing · twist is q
 *  within a few eps; the twist's w may be negative (it is q's own, the sign not changed).
 *  Precondition: axis is finite and not zero (if a handler returns: NaN components). */
template<real_field_scalar T>
constexpr swing_twist_decomposition<T> swing_twist(const quaternion<T>& q, const vec3<T>& axis) {
  if (!HAMILTON_CHECK(detail::is_direction(axis), "swing_twist: the axis is zero, infinite or NaN"))
    return {detail::all_nan<T>(), detail::all_nan<T>()};
  const vec3<T> a = detail::unchecked_normalize(axis);
  const T p = dot(vec(q), a);
  const quaternion<T> t{q.w, T(a.x * p), T(a.y * p), T(a.z * p)};
  if (detail::is_zero(t)) return {q, quaternion<T>::identity()};
  const quaternion<T> twist = detail::unchecked_normalize(t);
  return {q * conjugate(twist), twist};
}

}  // namespace hamilton
