// hamilton/quaternion.hpp: quaternion<T>, the algebra a + bi + cj + dk with
// i² = j² = k² = ijk = −1, stored scalar first (w, x, y, z).
// Layer 6: includes concepts.hpp, vector.hpp, complex.hpp, detail/scalar.hpp.
#pragma once

#include <optional>
#include <type_traits>

#include "complex.hpp"
#include "concepts.hpp"
#include "detail/scalar.hpp"
#include "detail/norm.hpp"
#include "vector.hpp"

namespace hamilton {

/** The quaternion w + xi + yj + zk over a ring T. An aggregate, scalar first:
 *  `quaternion<int>{1, 2, 3, 4}` is 1 + 2i + 3j + 4k. */
template<class T>
struct quaternion {
  T w, x, y, z;

  static constexpr quaternion zero() { return {T(0), T(0), T(0), T(0)}; }
  static constexpr quaternion one() { return {T(1), T(0), T(0), T(0)}; }
  /** The identity rotation, which is `one()`. */
  static constexpr quaternion identity() { return one(); }
  static constexpr quaternion i() { return {T(0), T(1), T(0), T(0)}; }
  static constexpr quaternion j() { return {T(0), T(0), T(1), T(0)}; }
  static constexpr quaternion k() { return {T(0), T(0), T(0), T(1)}; }
};

template<class T> quaternion(T, T, T, T) -> quaternion<T>;

// Parts
/** The real (scalar) part w. */
template<ring_scalar T> constexpr T real(const quaternion<T>& q) { return q.w; }
/** The vector (imaginary) part (x, y, z). */
template<ring_scalar T> constexpr vec3<T> vec(const quaternion<T>& q) { return {q.x, q.y, q.z}; }
/** The quaternion w + v. */
template<ring_scalar T> constexpr quaternion<T> make_quaternion(const T& w, const vec3<T>& v) { return {w, v.x, v.y, v.z}; }
/** The pure quaternion 0 + v, as which a vector is rotated. */
template<ring_scalar T> constexpr quaternion<T> pure(const vec3<T>& v) { return {T(0), v.x, v.y, v.z}; }

// Comparison, also with a real scalar s, which is s + 0i + 0j + 0k.
template<ring_scalar T> constexpr bool operator==(const quaternion<T>& p, const quaternion<T>& q) {
  return bool(p.w == q.w) && bool(p.x == q.x) && bool(p.y == q.y) && bool(p.z == q.z);
}
template<ring_scalar T> constexpr bool operator==(const quaternion<T>& q, const std::type_identity_t<T>& s) {
  return q == quaternion<T>{s, T(0), T(0), T(0)};
}

// Ring operations
template<ring_scalar T> constexpr quaternion<T> operator+(const quaternion<T>& q) { return q; }
template<ring_scalar T> constexpr quaternion<T> operator-(const quaternion<T>& q) { return {T(-q.w), T(-q.x), T(-q.y), T(-q.z)}; }
template<ring_scalar T> constexpr quaternion<T> operator+(const quaternion<T>& p, const quaternion<T>& q) {
  return {T(p.w + q.w), T(p.x + q.x), T(p.y + q.y), T(p.z + q.z)};
}
template<ring_scalar T> constexpr quaternion<T> operator-(const quaternion<T>& p, const quaternion<T>& q) {
  return {T(p.w - q.w), T(p.x - q.x), T(p.y - q.y), T(p.z - q.z)};
}
/** The Hamilton product, which does not commute: `i * j == k`, `j * i == -k`.
 *  (p.w + p.v)(q.w + q.v) = p.w q.w − p.v·q.v + p.w q.v + q.w p.v + p.v × q.v. */
template<ring_scalar T> constexpr quaternion<T> operator*(const quaternion<T>& p, const quaternion<T>& q) {
  return {T(p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z),
          T(p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y),
          T(p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x),
          T(p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w)};
}

// With a real scalar, which commutes with every quaternion
template<ring_scalar T> constexpr quaternion<T> operator+(const quaternion<T>& q, const std::type_identity_t<T>& s) { return {T(q.w + s), q.x, q.y, q.z}; }
template<ring_scalar T> constexpr quaternion<T> operator+(const std::type_identity_t<T>& s, const quaternion<T>& q) { return {T(s + q.w), q.x, q.y, q.z}; }
template<ring_scalar T> constexpr quaternion<T> operator-(const quaternion<T>& q, const std::type_identity_t<T>& s) { return {T(q.w - s), q.x, q.y, q.z}; }
template<ring_scalar T> constexpr quaternion<T> operator-(const std::type_identity_t<T>& s, const quaternion<T>& q) { return {T(s - q.w), T(-q.x), T(-q.y), T(-q.z)}; }
template<ring_scalar T> constexpr quaternion<T> operator*(const quaternion<T>& q, const std::type_identity_t<T>& s) {
  return {T(q.w * s), T(q.x * s), T(q.y * s), T(q.z * s)};
}
template<ring_scalar T> constexpr quaternion<T> operator*(const std::type_identity_t<T>& s, const quaternion<T>& q) {
  return {T(s * q.w), T(s * q.x), T(s * q.y), T(s * q.z)};
}
/** q / s. Precondition: s != 0. */
template<field_scalar T> constexpr quaternion<T> operator/(const quaternion<T>& q, const std::type_identity_t<T>& s) {
  HAMILTON_EXPECTS(!(s == T(0)), "the divisor is not zero");
  return {T(q.w / s), T(q.x / s), T(q.y / s), T(q.z / s)};
}

/** q̄ = w − xi − yj − zk; `conjugate(p * q) == conjugate(q) * conjugate(p)`. */
template<ring_scalar T> constexpr quaternion<T> conjugate(const quaternion<T>& q) { return {q.w, T(-q.x), T(-q.y), T(-q.z)}; }
/** The four-dimensional inner product p.w q.w + p.x q.x + p.y q.y + p.z q.z. */
template<ring_scalar T> constexpr T dot(const quaternion<T>& p, const quaternion<T>& q) {
  return T(p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z);
}
/** |q|² = q q̄ = w² + x² + y² + z²; `squared_norm(p * q) == squared_norm(p) * squared_norm(q)`. */
template<ring_scalar T> constexpr T squared_norm(const quaternion<T>& q) { return dot(q, q); }

namespace detail {
template<class T> constexpr bool is_zero(const quaternion<T>& q) {
  return bool(q.w == T(0)) && bool(q.x == T(0)) && bool(q.y == T(0)) && bool(q.z == T(0));
}
// For floating point, the k that puts q's largest component in [1, 2) (0 when it is zero, inf
// or NaN), so that s = q 2^k, computed exactly (but for components 2^1000 times smaller than
// the largest), has |s|² in [1, 4]: it neither overflows nor underflows.
template<class T> constexpr int unit_exponent(const quaternion<T>& q) {
  const T m = largest_magnitude(q.w, q.x, q.y, q.z);
  return math::detail::is_finite(m) && m != T(0) ? unit_scale_shift(m) : 0;
}
template<class T> constexpr quaternion<T> scaled(const quaternion<T>& q, int k) {
  return {scaled_by(q.w, k), scaled_by(q.x, k), scaled_by(q.y, k), scaled_by(q.z, k)};
}
// q⁻¹ for q != 0. Exact scalars: q̄ / |q|². Floating point: q⁻¹ = (s̄ / |s|²) 2^k with
// s = q 2^k as above, rounded once more only if the result is subnormal.
template<class T> constexpr quaternion<T> unchecked_inverse(const quaternion<T>& q) {
  if constexpr (is_exact_scalar<T>) {
    const T n = squared_norm(q);
    return {T(q.w / n), T(-q.x / n), T(-q.y / n), T(-q.z / n)};
  } else {
    const int k = unit_exponent(q);
    const quaternion<T> s = scaled(q, k);
    const T n = squared_norm(s);
    return scaled(quaternion<T>{s.w / n, -s.x / n, -s.y / n, -s.z / n}, k);
  }
}
}  // namespace detail

/** q⁻¹ = q̄ / |q|², so that `q * inverse(q) == 1`. Needs a field: `inverse(quaternion<int>)` does
 *  not compile. Precondition: q != 0; `try_inverse` is the checked form. */
template<field_scalar T> constexpr quaternion<T> inverse(const quaternion<T>& q) {
  HAMILTON_EXPECTS(!detail::is_zero(q), "the quaternion is not zero");
  return detail::unchecked_inverse(q);
}
/** q⁻¹, or nullopt when q == 0. */
template<field_scalar T> constexpr std::optional<quaternion<T>> try_inverse(const quaternion<T>& q) {
  if (detail::is_zero(q)) return std::nullopt;
  return detail::unchecked_inverse(q);
}
/** Right division p / q = p q⁻¹ (so `(p / q) * q == p`). Precondition: q != 0. */
template<field_scalar T> constexpr quaternion<T> operator/(const quaternion<T>& p, const quaternion<T>& q) {
  HAMILTON_EXPECTS(!detail::is_zero(q), "the divisor is not zero");
  return p * detail::unchecked_inverse(q);
}
/** s / q = s q⁻¹. Precondition: q != 0. */
template<field_scalar T> constexpr quaternion<T> operator/(const std::type_identity_t<T>& s, const quaternion<T>& q) {
  return quaternion<T>{s, T(0), T(0), T(0)} / q;
}

template<ring_scalar T> constexpr quaternion<T>& operator+=(quaternion<T>& p, const quaternion<T>& q) { return p = p + q; }
template<ring_scalar T> constexpr quaternion<T>& operator-=(quaternion<T>& p, const quaternion<T>& q) { return p = p - q; }
/** p *= q is p = p * q: q multiplies on the right. */
template<ring_scalar T> constexpr quaternion<T>& operator*=(quaternion<T>& p, const quaternion<T>& q) { return p = p * q; }
template<field_scalar T> constexpr quaternion<T>& operator/=(quaternion<T>& p, const quaternion<T>& q) { return p = p / q; }
template<ring_scalar T> constexpr quaternion<T>& operator*=(quaternion<T>& q, const std::type_identity_t<T>& s) { return q = q * s; }

// Norm and normalization, over a real field
/** |q| = √(w² + x² + y² + z²), without overflow or underflow for huge or tiny q. */
template<real_field_scalar T> constexpr T norm(const quaternion<T>& q) { return detail::norm_of(q.w, q.x, q.y, q.z); }

namespace detail {
// s / |s| for s = q 2^k, the power of two that keeps |s| finite and of full precision when |q|
// would overflow or be subnormal (k = 0 otherwise, the plain q / |q|).
template<class T> constexpr quaternion<T> unchecked_normalize(const quaternion<T>& q) {
  const quaternion<T> s = scaled(q, normalizing_exponent(largest_magnitude(q.w, q.x, q.y, q.z)));
  const T n = norm(s);
  return {s.w / n, s.x / n, s.y / n, s.z / n};
}
}  // namespace detail

/** q / |q|, the unit quaternion of q's direction, also for q near overflow or subnormal.
 *  Precondition: q != 0; `try_normalize` is the checked form. NaN components give NaN. */
template<real_field_scalar T> constexpr quaternion<T> normalize(const quaternion<T>& q) {
  HAMILTON_EXPECTS(!detail::is_zero(q), "the quaternion is not zero");
  return detail::unchecked_normalize(q);
}
/** q / |q|, or nullopt when q == 0. */
template<real_field_scalar T> constexpr std::optional<quaternion<T>> try_normalize(const quaternion<T>& q) {
  if (detail::is_zero(q)) return std::nullopt;
  return detail::unchecked_normalize(q);
}

// The complex plane inside the quaternions, as the 1–i plane
/** re + im i as a quaternion: `to_quaternion(complex<int>::i()) == quaternion<int>::i()`. */
template<ring_scalar T> constexpr quaternion<T> to_quaternion(const complex<T>& c) { return {c.re, c.im, T(0), T(0)}; }
/** w + xi, or nullopt when q has a j or k part. */
template<ring_scalar T> constexpr std::optional<complex<T>> try_to_complex(const quaternion<T>& q) {
  if (!(bool(q.y == T(0)) && bool(q.z == T(0)))) return std::nullopt;
  return complex<T>{q.w, q.x};
}
/** w + xi. Precondition: y == z == 0; `try_to_complex` is the checked form. */
template<ring_scalar T> constexpr complex<T> to_complex(const quaternion<T>& q) {
  HAMILTON_EXPECTS(bool(q.y == T(0)) && bool(q.z == T(0)), "the quaternion lies in the 1-i plane");
  return {q.w, q.x};
}

/** Quaternion literals: `2_i` is `quaternion<long long>{0, 2, 0, 0}`, `0.5_j` is
 *  `quaternion<double>{0, 0, 0.5, 0}`; `1 + 2_i + 3_j + 4_k` reads as written. */
namespace literals {
constexpr quaternion<long long> operator""_i(unsigned long long n) { return {0, static_cast<long long>(n), 0, 0}; }
constexpr quaternion<long long> operator""_j(unsigned long long n) { return {0, 0, static_cast<long long>(n), 0}; }
constexpr quaternion<long long> operator""_k(unsigned long long n) { return {0, 0, 0, static_cast<long long>(n)}; }
constexpr quaternion<double> operator""_i(long double v) { return {0.0, static_cast<double>(v), 0.0, 0.0}; }
constexpr quaternion<double> operator""_j(long double v) { return {0.0, 0.0, static_cast<double>(v), 0.0}; }
constexpr quaternion<double> operator""_k(long double v) { return {0.0, 0.0, 0.0, static_cast<double>(v)}; }
}  // namespace literals

}  // namespace hamilton
