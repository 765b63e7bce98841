// hamilton/complex.hpp: complex<T>, the algebra of the plane: `i * i == -1`.
// Layer 6: includes concepts.hpp and detail/scalar.hpp; never <complex>.
#pragma once

#include <optional>
#include <type_traits>

#include "concepts.hpp"
#include "detail/scalar.hpp"

namespace hamilton {

/** The complex number re + im i over a ring T. An aggregate: `complex<int>{3, 4}`. */
template<class T>
struct complex {
  T re, im;

  static constexpr complex zero() { return {T(0), T(0)}; }
  static constexpr complex one() { return {T(1), T(0)}; }
  static constexpr complex i() { return {T(0), T(1)}; }
};

template<class T> complex(T, T) -> complex<T>;

template<ring_scalar T> constexpr T real(const complex<T>& a) { return a.re; }
template<ring_scalar T> constexpr T imag(const complex<T>& a) { return a.im; }

// Comparison, also with a real scalar s, which is s + 0i.
template<ring_scalar T> constexpr bool operator==(const complex<T>& a, const complex<T>& b) {
  return bool(a.re == b.re) && bool(a.im == b.im);
}
template<ring_scalar T> constexpr bool operator==(const complex<T>& a, const std::type_identity_t<T>& s) {
  return bool(a.re == s) && bool(a.im == T(0));
}

// Ring operations
template<ring_scalar T> constexpr complex<T> operator+(const complex<T>& a) { return a; }
template<ring_scalar T> constexpr complex<T> operator-(const complex<T>& a) { return {T(-a.re), T(-a.im)}; }
template<ring_scalar T> constexpr complex<T> operator+(const complex<T>& a, const complex<T>& b) { return {T(a.re + b.re), T(a.im + b.im)}; }
template<ring_scalar T> constexpr complex<T> operator-(const complex<T>& a, const complex<T>& b) { return {T(a.re - b.re), T(a.im - b.im)}; }
/** (a + bi)(c + di) = (ac − bd) + (ad + bc)i. */
template<ring_scalar T> constexpr complex<T> operator*(const complex<T>& a, const complex<T>& b) {
  return {T(a.re * b.re - a.im * b.im), T(a.re * b.im + a.im * b.re)};
}

// With a real scalar
template<ring_scalar T> constexpr complex<T> operator+(const complex<T>& a, const std::type_identity_t<T>& s) { return {T(a.re + s), a.im}; }
template<ring_scalar T> constexpr complex<T> operator+(const std::type_identity_t<T>& s, const complex<T>& a) { return {T(s + a.re), a.im}; }
template<ring_scalar T> constexpr complex<T> operator-(const complex<T>& a, const std::type_identity_t<T>& s) { return {T(a.re - s), a.im}; }
template<ring_scalar T> constexpr complex<T> operator-(const std::type_identity_t<T>& s, const complex<T>& a) { return {T(s - a.re), T(-a.im)}; }
template<ring_scalar T> constexpr complex<T> operator*(const complex<T>& a, const std::type_identity_t<T>& s) { return {T(a.re * s), T(a.im * s)}; }
template<ring_scalar T> constexpr complex<T> operator*(const std::type_identity_t<T>& s, const complex<T>& a) { return {T(s * a.re), T(s * a.im)}; }
/** a / s. Precondition: s != 0. */
template<field_scalar T> constexpr complex<T> operator/(const complex<T>& a, const std::type_identity_t<T>& s) {
  HAMILTON_EXPECTS(!(s == T(0)), "the divisor is not zero");
  return {T(a.re / s), T(a.im / s)};
}

/** a̅ = re − im i. */
template<ring_scalar T> constexpr complex<T> conjugate(const complex<T>& a) { return {a.re, T(-a.im)}; }
/** |a|² = re² + im² (what std::norm calls norm), exact over an exact ring. */
template<ring_scalar T> constexpr T squared_norm(const complex<T>& a) { return T(a.re * a.re + a.im * a.im); }
/** The real inner product re·re' + im·im'. */
template<ring_scalar T> constexpr T dot(const complex<T>& a, const complex<T>& b) { return T(a.re * b.re + a.im * b.im); }

namespace detail {
template<class T> constexpr bool is_zero(const complex<T>& a) { return bool(a.re == T(0)) && bool(a.im == T(0)); }

// a / b for b != 0. Exact scalars: a b̅ / |b|². Floating point: Smith's algorithm (R. L. Smith,
// "Algorithm 116: Complex division", CACM 5(8), 1962), which divides by the larger of b's parts
// first so that |b|² neither overflows nor underflows.
template<class T> constexpr complex<T> divide(const complex<T>& a, const complex<T>& b) {
  if constexpr (is_exact_scalar<T>) {
    const T n = squared_norm(b);
    return {T((a.re * b.re + a.im * b.im) / n), T((a.im * b.re - a.re * b.im) / n)};
  } else if (!(absolute(b.im) > absolute(b.re))) {
    const T r = b.im / b.re, d = b.re + b.im * r;
    return {T((a.re + a.im * r) / d), T((a.im - a.re * r) / d)};
  } else {
    const T r = b.re / b.im, d = b.re * r + b.im;
    return {T((a.re * r + a.im) / d), T((a.im * r - a.re) / d)};
  }
}
}  // namespace detail

/** a⁻¹ = a̅ / |a|². Precondition: a != 0; `try_inverse` is the checked form. */
template<field_scalar T> constexpr complex<T> inverse(const complex<T>& a) {
  HAMILTON_EXPECTS(!detail::is_zero(a), "the complex number is not zero");
  return detail::divide(complex<T>::one(), a);
}
/** a⁻¹, or nullopt when a == 0. */
template<field_scalar T> constexpr std::optional<complex<T>> try_inverse(const complex<T>& a) {
  if (detail::is_zero(a)) return std::nullopt;
  return detail::divide(complex<T>::one(), a);
}
/** a / b = a b⁻¹. Precondition: b != 0. */
template<field_scalar T> constexpr complex<T> operator/(const complex<T>& a, const complex<T>& b) {
  HAMILTON_EXPECTS(!detail::is_zero(b), "the divisor is not zero");
  return detail::divide(a, b);
}
/** s / b. Precondition: b != 0. */
template<field_scalar T> constexpr complex<T> operator/(const std::type_identity_t<T>& s, const complex<T>& b) {
  return complex<T>{s, T(0)} / b;
}

template<ring_scalar T> constexpr complex<T>& operator+=(complex<T>& a, const complex<T>& b) { return a = a + b; }
template<ring_scalar T> constexpr complex<T>& operator-=(complex<T>& a, const complex<T>& b) { return a = a - b; }
template<ring_scalar T> constexpr complex<T>& operator*=(complex<T>& a, const complex<T>& b) { return a = a * b; }
template<field_scalar T> constexpr complex<T>& operator/=(complex<T>& a, const complex<T>& b) { return a = a / b; }

/** Literals for complex numbers: `3 + 4_i` is `complex<long long>{3, 4}`, `0.5_i` is
 *  `complex<double>{0, 0.5}`. Kept apart from the quaternion literals, which share the name. */
namespace complex_literals {
constexpr complex<long long> operator""_i(unsigned long long n) { return {0, static_cast<long long>(n)}; }
constexpr complex<double> operator""_i(long double v) { return {0.0, static_cast<double>(v)}; }
}  // namespace complex_literals

}  // namespace hamilton
