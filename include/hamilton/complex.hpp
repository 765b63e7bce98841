// hamilton/complex.hpp: complex<T>, the algebra of the plane: `i * i == -1`.
// Layer 6: includes concepts.hpp, detail/scalar.hpp and detail/norm.hpp; never <complex>.
#pragma once

#include <concepts>
#include <limits>
#include <optional>
#include <type_traits>

#include "concepts.hpp"
#include "detail/norm.hpp"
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
template<ring_scalar T, detail::scalar_operand<T> U> constexpr bool operator==(const complex<T>& a, const U& s) {
  using C = detail::mixed_scalar_t<T, U>;
  return bool(C(a.re) == C(s)) && bool(a.im == T(0));
}

// Ring operations
template<ring_scalar T> constexpr complex<T> operator+(const complex<T>& a) { return a; }
template<ring_scalar T> constexpr complex<T> operator-(const complex<T>& a) { return {T(-a.re), T(-a.im)}; }
template<ring_scalar T> constexpr complex<T> operator+(const complex<T>& a, const complex<T>& b) { return {T(a.re + b.re), T(a.im + b.im)}; }
template<ring_scalar T> constexpr complex<T> operator-(const complex<T>& a, const complex<T>& b) { return {T(a.re - b.re), T(a.im - b.im)}; }
/** (a + bi)(c + di) = (ac − bd) + (ad + bc)i. */
//  Where g++ targets FMA, in floating point as ac + (−b)d, the same bits, so that no vector lane
//  mixes + and − (which g++ 12 fuses into vfmaddsub even under -ffp-contract=off; see
//  quaternion's operator*).
template<ring_scalar T> constexpr complex<T> operator*(const complex<T>& a, const complex<T>& b) {
  if constexpr (std::is_floating_point_v<T> && detail::gcc_fuses_mixed_lanes) {
    const T nim = -a.im;
    return {a.re * b.re + nim * b.im, a.re * b.im + a.im * b.re};
  } else {
    return {T(a.re * b.re - a.im * b.im), T(a.re * b.im + a.im * b.re)};
  }
}

namespace detail {
template<class C, class T> constexpr complex<C> widen(const complex<T>& a) {
  if constexpr (std::is_same_v<C, T>) return a;
  else return {C(a.re), C(a.im)};
}
}  // namespace detail

// With a real scalar. Mixed types compute in the wider one (`0.5 + 1_i` is complex<double>
// with complex_literals), and do not compile where that would narrow, as for quaternions.
template<ring_scalar T, detail::scalar_operand<T> U>
constexpr complex<detail::mixed_scalar_t<T, U>> operator+(const complex<T>& a, const U& s) {
  using C = detail::mixed_scalar_t<T, U>;
  return {C(C(a.re) + C(s)), C(a.im)};
}
template<ring_scalar T, detail::scalar_operand<T> U>
constexpr complex<detail::mixed_scalar_t<T, U>> operator+(const U& s, const complex<T>& a) {
  using C = detail::mixed_scalar_t<T, U>;
  return {C(C(s) + C(a.re)), C(a.im)};
}
template<ring_scalar T, detail::scalar_operand<T> U>
constexpr complex<detail::mixed_scalar_t<T, U>> operator-(const complex<T>& a, const U& s) {
  using C = detail::mixed_scalar_t<T, U>;
  return {C(C(a.re) - C(s)), C(a.im)};
}
template<ring_scalar T, detail::scalar_operand<T> U>
constexpr complex<detail::mixed_scalar_t<T, U>> operator-(const U& s, const complex<T>& a) {
  using C = detail::mixed_scalar_t<T, U>;
  return {C(C(s) - C(a.re)), C(-C(a.im))};
}
template<ring_scalar T, detail::scalar_operand<T> U>
constexpr complex<detail::mixed_scalar_t<T, U>> operator*(const complex<T>& a, const U& s) {
  using C = detail::mixed_scalar_t<T, U>;
  const C c = C(s);
  return {C(C(a.re) * c), C(C(a.im) * c)};
}
template<ring_scalar T, detail::scalar_operand<T> U>
constexpr complex<detail::mixed_scalar_t<T, U>> operator*(const U& s, const complex<T>& a) {
  using C = detail::mixed_scalar_t<T, U>;
  const C c = C(s);
  return {C(c * C(a.re)), C(c * C(a.im))};
}
/** a / s. Precondition: s != 0 (if a handler returns: the IEEE quotients in floating point,
 *  zero for exact scalars). */
template<ring_scalar T, detail::scalar_operand<T> U>
  requires field_scalar<detail::mixed_scalar_t<T, U>>
constexpr complex<detail::mixed_scalar_t<T, U>> operator/(const complex<T>& a, const U& s) {
  using C = detail::mixed_scalar_t<T, U>;
  const C c = C(s);
  if (!HAMILTON_CHECK(!(c == C(0)), "operator/: the complex number's divisor is zero")) {
    if constexpr (is_exact_scalar<C>) return complex<C>::zero();
  }
  return {C(C(a.re) / c), C(C(a.im) / c)};
}

/** a̅ = re − im i. */
template<ring_scalar T> constexpr complex<T> conjugate(const complex<T>& a) { return {a.re, T(-a.im)}; }
/** |a|² = re² + im² (what std::norm calls norm), exact over an exact ring. */
template<ring_scalar T> constexpr T squared_norm(const complex<T>& a) { return T(a.re * a.re + a.im * a.im); }
/** The real inner product re·re' + im·im'. */
template<ring_scalar T> constexpr T dot(const complex<T>& a, const complex<T>& b) { return T(a.re * b.re + a.im * b.im); }

namespace detail {
template<class T> constexpr bool is_zero(const complex<T>& a) { return bool(a.re == T(0)) && bool(a.im == T(0)); }

// For float and double: the k that puts the larger part of a in [1, 2) (0 for zero, inf, NaN).
template<class T> constexpr int unit_exponent(const complex<T>& a) {
  const T m = largest_magnitude(a.re, a.im);
  return math::detail::is_finite(m) && m != T(0) ? unit_scale_shift(m) : 0;
}
template<class T> constexpr complex<T> scaled(const complex<T>& a, int k) { return {scaled_by(a.re, k), scaled_by(a.im, k)}; }

// a / b = a b̅ / |b|² for b != 0: the product with the conjugate first, one division a part.
// float and double: a and b first scaled by the powers of two that put their larger parts in
// [1, 2), exactly, so that neither a b̅ nor |b|² overflows or underflows; the quotient scaled
// back (rounded only if subnormal or overflowing). An infinite b (no NaN) divides as its
// inverse 0 multiplies (C's Annex G: a finite number over an infinite one is 0); NaN gives NaN.
template<class T> constexpr complex<T> divide(const complex<T>& a, const complex<T>& b) {
  if constexpr (!is_ieee_scalar<T>) {
    const T n = squared_norm(b);
    return {T((a.re * b.re + a.im * b.im) / n), T((a.im * b.re - a.re * b.im) / n)};
  } else {
    namespace fp = math::detail;
    if (!fp::is_finite(largest_magnitude(b.re, b.im))) [[unlikely]] {
      if (fp::is_nan(b.re) || fp::is_nan(b.im)) return {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::quiet_NaN()};
      return a * complex<T>{fp::copy_sign(T(0), b.re), fp::copy_sign(T(0), T(-b.im))};
    }
    const int k = unit_exponent(b), j = unit_exponent(a);
    const complex<T> s = scaled(b, k), r = scaled(a, j) * conjugate(s);
    const T n = squared_norm(s);
    return scaled(complex<T>{r.re / n, r.im / n}, k - j);
  }
}
// a⁻¹ = a̅ / |a|² for a != 0, scaled as in divide (and without its products by 1 and 0).
template<class T> constexpr complex<T> unchecked_inverse(const complex<T>& a) {
  if constexpr (!is_ieee_scalar<T>) {
    const T n = squared_norm(a);
    return {T(a.re / n), T(-a.im / n)};
  } else {
    namespace fp = math::detail;
    if (!fp::is_finite(largest_magnitude(a.re, a.im))) [[unlikely]] return divide(complex<T>::one(), a);
    const int k = unit_exponent(a);
    const complex<T> s = scaled(a, k);
    const T n = squared_norm(s);
    return scaled(complex<T>{s.re / n, -s.im / n}, k);
  }
}
}  // namespace detail

/** a⁻¹ = a̅ / |a|². Precondition: a != 0; `try_inverse` is the checked form (if a handler
 *  returns: NaN parts in floating point, zero for exact scalars). An infinite a (no NaN)
 *  inverts to 0, a NaN part gives NaN parts. */
template<field_scalar T> constexpr complex<T> inverse(const complex<T>& a) {
  if (!HAMILTON_CHECK(!detail::is_zero(a), "inverse: the complex number is zero")) {
    if constexpr (is_exact_scalar<T>) return complex<T>::zero();
  }
  return detail::unchecked_inverse(a);
}
/** a⁻¹, or nullopt when a == 0. */
template<field_scalar T> constexpr std::optional<complex<T>> try_inverse(const complex<T>& a) {
  if (detail::is_zero(a)) return std::nullopt;
  return detail::unchecked_inverse(a);
}
/** a / b = a b̅ / |b|², scaled in floating point so that huge and tiny b work; within 3 eps |a/b|
 *  a part (tests/rotations.cpp). Precondition: b != 0 (if a handler returns: NaN parts in
 *  floating point, zero for exact scalars). */
template<field_scalar T> constexpr complex<T> operator/(const complex<T>& a, const complex<T>& b) {
  if (!HAMILTON_CHECK(!detail::is_zero(b), "operator/: the complex divisor is zero")) {
    if constexpr (is_exact_scalar<T>) return complex<T>::zero();
  }
  return detail::divide(a, b);
}
/** s / b. Precondition: b != 0. */
template<ring_scalar T, detail::scalar_operand<T> U>
  requires field_scalar<detail::mixed_scalar_t<T, U>>
constexpr complex<detail::mixed_scalar_t<T, U>> operator/(const U& s, const complex<T>& b) {
  using C = detail::mixed_scalar_t<T, U>;
  return complex<C>{C(s), C(0)} / detail::widen<C>(b);
}

// Mixed algebras compute in the wider type, as for quaternions.
template<ring_scalar T, ring_scalar U> requires detail::mixable<T, U>
constexpr bool operator==(const complex<T>& a, const complex<U>& b) {
  using C = detail::mixed_scalar_t<T, U>;
  return detail::widen<C>(a) == detail::widen<C>(b);
}
template<ring_scalar T, ring_scalar U> requires detail::mixable<T, U>
constexpr complex<detail::mixed_scalar_t<T, U>> operator+(const complex<T>& a, const complex<U>& b) {
  using C = detail::mixed_scalar_t<T, U>;
  return detail::widen<C>(a) + detail::widen<C>(b);
}
template<ring_scalar T, ring_scalar U> requires detail::mixable<T, U>
constexpr complex<detail::mixed_scalar_t<T, U>> operator-(const complex<T>& a, const complex<U>& b) {
  using C = detail::mixed_scalar_t<T, U>;
  return detail::widen<C>(a) - detail::widen<C>(b);
}
template<ring_scalar T, ring_scalar U> requires detail::mixable<T, U>
constexpr complex<detail::mixed_scalar_t<T, U>> operator*(const complex<T>& a, const complex<U>& b) {
  using C = detail::mixed_scalar_t<T, U>;
  return detail::widen<C>(a) * detail::widen<C>(b);
}
template<ring_scalar T, ring_scalar U> requires detail::mixable<T, U> && field_scalar<detail::mixed_scalar_t<T, U>>
constexpr complex<detail::mixed_scalar_t<T, U>> operator/(const complex<T>& a, const complex<U>& b) {
  using C = detail::mixed_scalar_t<T, U>;
  return detail::widen<C>(a) / detail::widen<C>(b);
}

template<ring_scalar T> constexpr complex<T>& operator+=(complex<T>& a, const complex<T>& b) { return a = a + b; }
template<ring_scalar T> constexpr complex<T>& operator-=(complex<T>& a, const complex<T>& b) { return a = a - b; }
template<ring_scalar T> constexpr complex<T>& operator*=(complex<T>& a, const complex<T>& b) { return a = a * b; }
template<field_scalar T> constexpr complex<T>& operator/=(complex<T>& a, const complex<T>& b) { return a = a / b; }
template<ring_scalar T, detail::scalar_operand<T> U> requires std::same_as<detail::mixed_scalar_t<T, U>, T>
constexpr complex<T>& operator*=(complex<T>& a, const U& s) { return a = a * s; }
template<field_scalar T, detail::scalar_operand<T> U> requires std::same_as<detail::mixed_scalar_t<T, U>, T>
constexpr complex<T>& operator/=(complex<T>& a, const U& s) { return a = a / s; }

/** Literals for complex numbers: `3 + 4_i` is `complex<long long>{3, 4}`, `0.5_i` is
 *  `complex<double>{0, 0.5}`. Kept apart from the quaternion literals, which share the name. */
namespace complex_literals {
constexpr complex<long long> operator""_i(unsigned long long n) { return {0, static_cast<long long>(n)}; }
constexpr complex<double> operator""_i(long double v) { return {0.0, static_cast<double>(v)}; }
}  // namespace complex_literals

}  // namespace hamilton
