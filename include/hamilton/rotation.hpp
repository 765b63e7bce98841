// hamilton/rotation.hpp: the rotation algebra that needs no square root: the sandwich q v q̄,
// the rotation of a vector by a unit or any non-zero quaternion, and the rotation matrix.
// Layer 7: includes quaternion.hpp and matrix.hpp. Active rotations, right-handed axes.
#pragma once

#include <concepts>
#include <cstddef>
#include <type_traits>

#include "concepts.hpp"
#include "detail/range.hpp"
#include "detail/scalar.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace hamilton {

/** The vector part of q v q̄, which is |q|² times the rotation of v by q; no division, so exact
 *  over any ring. With q = w + u: (w² − u·u) v + 2 (u·v) u + 2 w (u × v). */
template<ring_scalar T> HAMILTON_INLINE constexpr vec3<T> sandwich(const quaternion<T>& q, const vec3<T>& v) {
  const vec3<T> u = vec(q);
  return v * T(q.w * q.w - dot(u, u)) + u * T(T(2) * dot(u, v)) + cross(u, v) * T(T(2) * q.w);
}

/** The matrix S of v ↦ q v q̄, so that `S * v == sandwich(q, v)`: |q|² times the rotation
 *  matrix, exact over any ring. */
template<ring_scalar T> constexpr mat3<T> sandwich_matrix(const quaternion<T>& q) {
  const T ww = q.w * q.w, xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const T xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z, wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  const T two(2);
  return {{{T(ww + xx - yy - zz), T(two * (xy - wz)), T(two * (xz + wy))},
           {T(two * (xy + wz)), T(ww - xx + yy - zz), T(two * (yz - wx))},
           {T(two * (xz - wy)), T(two * (yz + wx)), T(ww - xx - yy + zz)}}};
}

namespace detail {
template<class T> HAMILTON_INLINE constexpr vec3<T> unchecked_rotate(const quaternion<T>& q, const vec3<T>& v) {
  const vec3<T> u = vec(q);
  const vec3<T> t = cross(u, v) * T(2);
  return v + t * q.w + cross(u, t);
}
// Pre-doubled: with X = 2x, Y = 2y, Z = 2z, the products X x, Y x, ..., Z w are 2 x x, 2 x y, ...
// exactly (but in the subnormal range, where they keep a bit more), so 1 − (Y y + Z z) is
// 1 − 2(y² + z²): twelve multiplications where the written form takes eighteen.
template<class T> HAMILTON_INLINE constexpr mat3<T> unchecked_to_matrix(const quaternion<T>& q) {
  const T two(2), one(1), X = two * q.x, Y = two * q.y, Z = two * q.z, xX = X * q.x, yY = Y * q.y, zZ = Z * q.z,
          xY = Y * q.x, xZ = Z * q.x, yZ = Z * q.y, wX = X * q.w, wY = Y * q.w, wZ = Z * q.w;
  return {{{T(one - T(yY + zZ)), T(xY - wZ), T(xZ + wY)},
           {T(xY + wZ), T(one - T(xX + zZ)), T(yZ - wX)},
           {T(xZ - wY), T(yZ + wX), T(one - T(xX + yY))}}};
}
}  // namespace detail

/** The rotation of v by a unit quaternion q, q v q̄, in the two-cross-product form
 *  t = 2 u × v, v' = v + w t + u × t. `rotate(p * q, v) == rotate(p, rotate(q, v))`.
 *  Precondition: |q|² = 1 (exactly for exact scalars; within 2⁻²⁶ in double, 2⁻¹² in float);
 *  if a handler returns, the same formula applied to q as it is. NaN in q or v passes the check
 *  and gives NaN; an infinite component gives inf or NaN components, as the formula does. */
template<ring_scalar T> HAMILTON_INLINE constexpr vec3<T> rotate(const quaternion<T>& q, const vec3<T>& v) {
  HAMILTON_EXPECTS_VALUE(detail::is_unit_squared_norm(squared_norm(q)), "rotate: q is not a unit quaternion", "|q|^2",
                         squared_norm(q));
  return detail::unchecked_rotate(q, v);
}

/** rotate(q, in[i]) into out[i] for every i (a point cloud, the vertices of a mesh): the same
 *  bits as the calls one at a time, with q's precondition checked once (where checks are on),
 *  in a loop that compilers vectorize. in and out are contiguous ranges of vec3<T> (a built-in
 *  array, or a std::span, std::vector or std::array: anything with data() and size()); they may
 *  be the same range (in place), else must not overlap. `rotate(q, points, points);`
 *  Preconditions: q is unit (as for `rotate`); out.size() == in.size() (if a handler returns,
 *  the first min of the two). */
template<ring_scalar T, detail::contiguous_range_of<const vec3<T>> In, class Out>
  requires detail::contiguous_range_of<std::remove_reference_t<Out>, vec3<T>>
constexpr void rotate(const quaternion<T>& q, const In& in, Out&& out) {
  HAMILTON_EXPECTS_VALUE(detail::is_unit_squared_norm(squared_norm(q)), "rotate: q is not a unit quaternion", "|q|^2",
                         squared_norm(q));
  const std::size_t in_size = detail::range_size(in), out_size = detail::range_size(out);
  HAMILTON_EXPECTS(out_size == in_size, "rotate: out and in differ in size");
  const std::size_t n = in_size < out_size ? in_size : out_size;
  const vec3<T>* source = detail::range_data(in);
  vec3<T>* target = detail::range_data(out);
  for (std::size_t i = 0; i < n; ++i) {
    const vec3<T> r = detail::unchecked_rotate(q, source[i]);
    target[i].x = r.x;
    target[i].y = r.y;
    target[i].z = r.z;
  }
}

/** The rotation matrix R of a unit quaternion, `R * v == rotate(q, v)`:
 *  [1−2(y²+z²), 2(xy−wz), 2(xz+wy); 2(xy+wz), 1−2(x²+z²), 2(yz−wx); 2(xz−wy), 2(yz+wx), 1−2(x²+y²)].
 *  Precondition: |q|² = 1, as for `rotate` (if a handler returns: the same formula). */
template<ring_scalar T> HAMILTON_INLINE constexpr mat3<T> to_matrix(const quaternion<T>& q) {
  HAMILTON_EXPECTS_VALUE(detail::is_unit_squared_norm(squared_norm(q)), "to_matrix: q is not a unit quaternion", "|q|^2",
                         squared_norm(q));
  return detail::unchecked_to_matrix(q);
}

namespace detail {
// q scaled by an exact power of two so that |q|² can be formed without overflow or underflow
// (float and double; other scalars are returned as they are). Its rotation is q's.
template<class T> constexpr quaternion<T> rescaled(const quaternion<T>& q) {
  if constexpr (!is_ieee_scalar<T>) return q;
  else return scaled(q, unit_exponent(q));
}
}  // namespace detail

/** The rotation of v by any non-zero quaternion, q v q⁻¹ = sandwich(q, v) / |q|²: exact over
 *  an exact field (rationals), and scaled first in floating point so that huge and tiny q
 *  work. Precondition: q != 0 (if a handler returns: NaN components in floating point, zero
 *  for exact scalars). */
template<field_scalar T> constexpr vec3<T> rotate_exact(const quaternion<T>& q, const vec3<T>& v) {
  if (!HAMILTON_CHECK(!detail::is_zero(q), "rotate_exact: q is zero")) {
    if constexpr (is_exact_scalar<T>) return {T(0), T(0), T(0)};
  }
  const quaternion<T> s = detail::rescaled(q);
  return sandwich(s, v) / squared_norm(s);
}

/** The rotation matrix of any non-zero quaternion, sandwich_matrix(q) / |q|², so that
 *  `to_matrix_exact(q) * v == rotate_exact(q, v)`. Precondition: q != 0 (if a handler returns:
 *  NaN entries in floating point, zero for exact scalars). */
template<field_scalar T> constexpr mat3<T> to_matrix_exact(const quaternion<T>& q) {
  if (!HAMILTON_CHECK(!detail::is_zero(q), "to_matrix_exact: q is zero")) {
    if constexpr (is_exact_scalar<T>) return mat3<T>{};
  }
  const quaternion<T> s = detail::rescaled(q);
  const mat3<T> m = sandwich_matrix(s);
  const T n = squared_norm(s);
  return mat3<T>::from_rows(row(m, 0) / n, row(m, 1) / n, row(m, 2) / n);
}

}  // namespace hamilton
