// hamilton/vector.hpp: vec3, the three-component vector that rotations act on.
// Layer 5: includes concepts.hpp and detail/norm.hpp (math/sqrt.hpp).
#pragma once

#include <concepts>
#include <limits>
#include <optional>
#include <type_traits>

#include "concepts.hpp"
#include "detail/norm.hpp"
#include "detail/scalar.hpp"
#include "math/sqrt.hpp"

namespace hamilton {

/** A vector of three scalars: `vec3<double>{1, 0, 0}`. An aggregate. */
template<class T>
struct vec3 {
  T x, y, z;
};

template<class T> vec3(T, T, T) -> vec3<T>;

// Comparison: written out, not defaulted, so that an expression-template T (gmpxx) works.
template<ring_scalar T>
HAMILTON_INLINE constexpr bool operator==(const vec3<T>& a, const vec3<T>& b) {
  return bool(a.x == b.x) && bool(a.y == b.y) && bool(a.z == b.z);
}

// Vector space operations over a ring
template<ring_scalar T> HAMILTON_INLINE constexpr vec3<T> operator+(const vec3<T>& a) { return a; }
template<ring_scalar T> HAMILTON_INLINE constexpr vec3<T> operator-(const vec3<T>& a) { return {T(-a.x), T(-a.y), T(-a.z)}; }
template<ring_scalar T> HAMILTON_INLINE constexpr vec3<T> operator+(const vec3<T>& a, const vec3<T>& b) { return {T(a.x + b.x), T(a.y + b.y), T(a.z + b.z)}; }
template<ring_scalar T> HAMILTON_INLINE constexpr vec3<T> operator-(const vec3<T>& a, const vec3<T>& b) { return {T(a.x - b.x), T(a.y - b.y), T(a.z - b.z)}; }
// With a scalar: mixed types compute in the wider one, and do not compile where that would
// narrow (see detail::mixed_scalar_t): `vec3<int>{1, 2, 3} * 0.5` is a vec3<double>.
template<ring_scalar T, detail::scalar_operand<T> U>
HAMILTON_INLINE constexpr vec3<detail::mixed_scalar_t<T, U>> operator*(const vec3<T>& a, const U& s) {
  using C = detail::mixed_scalar_t<T, U>;
  const C c = C(s);
  return {C(C(a.x) * c), C(C(a.y) * c), C(C(a.z) * c)};
}
template<ring_scalar T, detail::scalar_operand<T> U>
HAMILTON_INLINE constexpr vec3<detail::mixed_scalar_t<T, U>> operator*(const U& s, const vec3<T>& a) {
  using C = detail::mixed_scalar_t<T, U>;
  const C c = C(s);
  return {C(c * C(a.x)), C(c * C(a.y)), C(c * C(a.z))};
}
/** a / s, componentwise. Precondition: s != 0 (if a handler returns: the IEEE quotients in
 *  floating point, zero for exact scalars). */
template<ring_scalar T, detail::scalar_operand<T> U>
  requires field_scalar<detail::mixed_scalar_t<T, U>>
HAMILTON_INLINE constexpr vec3<detail::mixed_scalar_t<T, U>> operator/(const vec3<T>& a, const U& s) {
  using C = detail::mixed_scalar_t<T, U>;
  const C c = C(s);
  if (!HAMILTON_CHECK(!(c == C(0)), "operator/: the vector's divisor is zero")) {
    if constexpr (is_exact_scalar<C>) return {C(0), C(0), C(0)};
  }
  return {C(C(a.x) / c), C(C(a.y) / c), C(C(a.z) / c)};
}
template<ring_scalar T> HAMILTON_INLINE constexpr vec3<T>& operator+=(vec3<T>& a, const vec3<T>& b) { return a = a + b; }
template<ring_scalar T> HAMILTON_INLINE constexpr vec3<T>& operator-=(vec3<T>& a, const vec3<T>& b) { return a = a - b; }
template<ring_scalar T, detail::scalar_operand<T> U> requires std::same_as<detail::mixed_scalar_t<T, U>, T>
HAMILTON_INLINE constexpr vec3<T>& operator*=(vec3<T>& a, const U& s) { return a = a * s; }
template<field_scalar T, detail::scalar_operand<T> U> requires std::same_as<detail::mixed_scalar_t<T, U>, T>
HAMILTON_INLINE constexpr vec3<T>& operator/=(vec3<T>& a, const U& s) { return a = a / s; }

/** a·b = ax bx + ay by + az bz. */
template<ring_scalar T> HAMILTON_INLINE constexpr T dot(const vec3<T>& a, const vec3<T>& b) { return T(a.x * b.x + a.y * b.y + a.z * b.z); }
/** a × b, right-handed: `cross(x, y) == z`. */
template<ring_scalar T> HAMILTON_INLINE constexpr vec3<T> cross(const vec3<T>& a, const vec3<T>& b) {
  return {T(a.y * b.z - a.z * b.y), T(a.z * b.x - a.x * b.z), T(a.x * b.y - a.y * b.x)};
}
/** |a|² = a·a, exact over an exact ring. */
template<ring_scalar T> HAMILTON_INLINE constexpr T squared_norm(const vec3<T>& a) { return dot(a, a); }

/** |a|, without overflow or underflow for huge or tiny a; +inf if a component is infinite,
 *  else NaN if one is NaN. */
template<real_field_scalar T> HAMILTON_INLINE constexpr T norm(const vec3<T>& a) { return detail::norm_of(a.x, a.y, a.z, T(0)); }
namespace detail {
// Every component finite (not inf, not NaN), by comparisons only, which constant evaluation
// allows on NaN
template<class T> constexpr bool is_finite(const vec3<T>& a) {
  constexpr T inf = std::numeric_limits<T>::infinity();
  return -inf < a.x && a.x < inf && -inf < a.y && a.y < inf && -inf < a.z && a.z < inf;
}
template<class T> HAMILTON_INLINE constexpr bool is_zero(const vec3<T>& a) { return bool(a.x == T(0)) && bool(a.y == T(0)) && bool(a.z == T(0)); }
// NaN anywhere gives NaN; else the direction of the infinite components (as normalize of a
// quaternion: ±1 where a component is ±inf, 0 elsewhere, normalized).
template<class T> constexpr vec3<T> normalize_non_finite(const vec3<T>& a) {
  namespace fp = math::detail;
  if (fp::is_nan(a.x) || fp::is_nan(a.y) || fp::is_nan(a.z)) {
    constexpr T n = std::numeric_limits<T>::quiet_NaN();
    return {n, n, n};
  }
  const vec3<T> u{sign_at_infinity(a.x), sign_at_infinity(a.y), sign_at_infinity(a.z)};
  const T n = math::sqrt(squared_norm(u));
  return {u.x / n, u.y / n, u.z / n};
}
// The uncommon inputs: s / |s| for s = a 2^k, scaled where |a| would overflow or be subnormal
// (see normalizing_exponent); inf and NaN apart.
template<class T> [[gnu::cold, gnu::noinline]] constexpr vec3<T> normalize_uncommon(const vec3<T>& a) {
  const T m = largest_magnitude(a.x, a.y, a.z);
  if (!math::detail::is_finite(m)) return normalize_non_finite(a);
  const int k = normalizing_exponent(m);
  const vec3<T> s{scaled_by(a.x, k), scaled_by(a.y, k), scaled_by(a.z, k)};
  const T n = norm(s);
  return {s.x / n, s.y / n, s.z / n};
}
// a / |a|: the plain formula where |a|² is in the plain range (the same bits), the rest apart.
template<class T> HAMILTON_INLINE constexpr vec3<T> unchecked_normalize(const vec3<T>& a) {
  const T s = plain_sum_of_squares(a.x, a.y, a.z);
  if (is_plain_sum(s)) [[likely]] {
    const T n = root_of_plain_sum(s);
    return {a.x / n, a.y / n, a.z / n};
  }
  return normalize_uncommon(a);
}
}  // namespace detail

/** a / |a|, also for a near overflow or subnormal. Precondition: a != 0; `try_normalize` is the
 *  checked form (if a handler returns: NaN components). An infinite a gives the direction of
 *  its infinite components (`{inf, 1, 0}` gives (1, 0, 0)); a NaN component gives NaN ones. */
template<real_field_scalar T> HAMILTON_INLINE constexpr vec3<T> normalize(const vec3<T>& a) {
  if (!HAMILTON_CHECK(!detail::is_zero(a), "normalize: the vector is zero")) {
    constexpr T n = std::numeric_limits<T>::quiet_NaN();
    return {n, n, n};
  }
  return detail::unchecked_normalize(a);
}
/** a / |a|, or nullopt when a == 0. */
template<real_field_scalar T> constexpr std::optional<vec3<T>> try_normalize(const vec3<T>& a) {
  if (detail::is_zero(a)) return std::nullopt;
  return detail::unchecked_normalize(a);
}

}  // namespace hamilton
