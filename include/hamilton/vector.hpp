// hamilton/vector.hpp: vec3, the three-component vector that rotations act on.
// Layer 5: includes concepts.hpp and detail/norm.hpp (math/sqrt.hpp).
#pragma once

#include <optional>
#include <type_traits>

#include "concepts.hpp"
#include "detail/norm.hpp"

namespace hamilton {

/** A vector of three scalars: `vec3<double>{1, 0, 0}`. An aggregate. */
template<class T>
struct vec3 {
  T x, y, z;
};

template<class T> vec3(T, T, T) -> vec3<T>;

// Comparison: written out, not defaulted, so that an expression-template T (gmpxx) works.
template<ring_scalar T>
constexpr bool operator==(const vec3<T>& a, const vec3<T>& b) {
  return bool(a.x == b.x) && bool(a.y == b.y) && bool(a.z == b.z);
}

// Vector space operations over a ring
template<ring_scalar T> constexpr vec3<T> operator+(const vec3<T>& a) { return a; }
template<ring_scalar T> constexpr vec3<T> operator-(const vec3<T>& a) { return {T(-a.x), T(-a.y), T(-a.z)}; }
template<ring_scalar T> constexpr vec3<T> operator+(const vec3<T>& a, const vec3<T>& b) { return {T(a.x + b.x), T(a.y + b.y), T(a.z + b.z)}; }
template<ring_scalar T> constexpr vec3<T> operator-(const vec3<T>& a, const vec3<T>& b) { return {T(a.x - b.x), T(a.y - b.y), T(a.z - b.z)}; }
template<ring_scalar T> constexpr vec3<T> operator*(const vec3<T>& a, const std::type_identity_t<T>& s) { return {T(a.x * s), T(a.y * s), T(a.z * s)}; }
template<ring_scalar T> constexpr vec3<T> operator*(const std::type_identity_t<T>& s, const vec3<T>& a) { return {T(s * a.x), T(s * a.y), T(s * a.z)}; }
/** a / s, componentwise. Precondition: s != 0. */
template<field_scalar T> constexpr vec3<T> operator/(const vec3<T>& a, const std::type_identity_t<T>& s) {
  HAMILTON_EXPECTS(!(s == T(0)), "the divisor is not zero");
  return {T(a.x / s), T(a.y / s), T(a.z / s)};
}
template<ring_scalar T> constexpr vec3<T>& operator+=(vec3<T>& a, const vec3<T>& b) { return a = a + b; }
template<ring_scalar T> constexpr vec3<T>& operator-=(vec3<T>& a, const vec3<T>& b) { return a = a - b; }
template<ring_scalar T> constexpr vec3<T>& operator*=(vec3<T>& a, const std::type_identity_t<T>& s) { return a = a * s; }

/** a·b = ax bx + ay by + az bz. */
template<ring_scalar T> constexpr T dot(const vec3<T>& a, const vec3<T>& b) { return T(a.x * b.x + a.y * b.y + a.z * b.z); }
/** a × b, right-handed: `cross(x, y) == z`. */
template<ring_scalar T> constexpr vec3<T> cross(const vec3<T>& a, const vec3<T>& b) {
  return {T(a.y * b.z - a.z * b.y), T(a.z * b.x - a.x * b.z), T(a.x * b.y - a.y * b.x)};
}
/** |a|² = a·a, exact over an exact ring. */
template<ring_scalar T> constexpr T squared_norm(const vec3<T>& a) { return dot(a, a); }

/** |a|, without overflow or underflow for huge or tiny a. */
template<real_field_scalar T> constexpr T norm(const vec3<T>& a) { return detail::norm_of(a.x, a.y, a.z, T(0)); }
namespace detail {
// s / |s| for s = a 2^k, scaled where |a| would overflow or be subnormal (see normalizing_exponent).
template<class T> constexpr vec3<T> unchecked_normalize(const vec3<T>& a) {
  const int k = normalizing_exponent(largest_magnitude(a.x, a.y, a.z));
  const vec3<T> s{scaled_by(a.x, k), scaled_by(a.y, k), scaled_by(a.z, k)};
  const T n = norm(s);
  return {s.x / n, s.y / n, s.z / n};
}
}  // namespace detail

/** a / |a|, also for a near overflow or subnormal. Precondition: a != 0; `try_normalize` is the
 *  checked form. */
template<real_field_scalar T> constexpr vec3<T> normalize(const vec3<T>& a) {
  HAMILTON_EXPECTS(!(a == vec3<T>{T(0), T(0), T(0)}), "the vector is not zero");
  return detail::unchecked_normalize(a);
}
/** a / |a|, or nullopt when a == 0. */
template<real_field_scalar T> constexpr std::optional<vec3<T>> try_normalize(const vec3<T>& a) {
  if (a == vec3<T>{T(0), T(0), T(0)}) return std::nullopt;
  return detail::unchecked_normalize(a);
}

}  // namespace hamilton
