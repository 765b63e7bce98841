// hamilton/detail/scalar.hpp: small scalar helpers the algebras share (not public API), and the
// rule for mixed scalar types. Layer 2 detail: includes concepts.hpp.
#pragma once

#include <limits>
#include <type_traits>

#include "../concepts.hpp"

namespace hamilton {
template<class T> struct quaternion;
template<class T> struct complex;
template<class T> struct vec3;
template<class T> struct mat3;

namespace detail {

template<class T> constexpr T absolute(const T& a) { return a < T(0) ? T(-a) : a; }
template<class T> constexpr T larger(const T& a, const T& b) { return a < b ? b : a; }

// g++ (not Clang) generating code for FMA hardware on x86, where its vectorizer fuses lanes
// that mix + and − into vfmaddsub even under -ffp-contract=off (a GCC 12 bug).
#if defined(__GNUC__) && !defined(__clang__) && defined(__FMA__)
inline constexpr bool gcc_fuses_mixed_lanes = true;
#else
inline constexpr bool gcc_fuses_mixed_lanes = false;
#endif

/** float and double: the types whose bits the IEEE helpers of math/detail/fp.hpp know. */
template<class T> inline constexpr bool is_ieee_scalar = std::is_same_v<T, float> || std::is_same_v<T, double>;

// The largest magnitude of the components, for scaling floating-point values away from
// overflow and underflow before they are squared. A NaN component yields a NaN or is skipped;
// either way the NaN reaches the result through the component itself.
template<class T, class... U>
constexpr T largest_magnitude(const T& a, const U&... rest) {
  T m = absolute(a);
  ((m = larger(m, absolute(T(rest)))), ...);
  return m;
}

// |n - 1| is within the tolerance a floating-point "unit" quaternion may carry (2^-26 for
// double, 2^-12 for float: far past the rounding of any chain of a few thousand products, far
// below a forgotten normalize). NaN passes, so that NaN propagates instead of trapping.
template<class T>
constexpr bool is_unit_squared_norm(const T& n) {
  if constexpr (is_exact_scalar<T>) {
    return bool(n == T(1));
  } else {
    const T tolerance = T(1) / T(std::numeric_limits<T>::digits >= 48 ? 67108864.0 : 4096.0);
    return !(absolute(T(n - T(1))) > tolerance);
  }
}

// Mixed scalar types. An operation of an algebra over T with a scalar (or an algebra) over U
// computes in mixed_scalar_t<T, U>, and there is no such operation (it does not compile) where
// that would narrow: T when T and U are the same; for two arithmetic types, the type of t + u
// after the usual arithmetic conversions (int with double is double, float with double is
// double), except that bool and a mix of signed and unsigned integers are refused; else T where
// U converts to T implicitly (an int to a rational), or U where T converts to U; else none (a
// rational with a double).
struct no_mixed_scalar {};
template<class T> struct is_algebra : std::false_type {};
template<class T> struct is_algebra<quaternion<T>> : std::true_type {};
template<class T> struct is_algebra<complex<T>> : std::true_type {};
template<class T> struct is_algebra<vec3<T>> : std::true_type {};
template<class T> struct is_algebra<mat3<T>> : std::true_type {};

template<class T, class U> consteval auto mixed_scalar_of() {
  if constexpr (std::is_same_v<T, U>) return std::type_identity<T>{};
  else if constexpr (is_algebra<T>::value || is_algebra<U>::value) return no_mixed_scalar{};
  else if constexpr (std::is_same_v<T, bool> || std::is_same_v<U, bool>) return no_mixed_scalar{};
  else if constexpr (std::is_arithmetic_v<T> && std::is_arithmetic_v<U>) {
    if constexpr (std::is_integral_v<T> && std::is_integral_v<U> && std::is_signed_v<T> != std::is_signed_v<U>)
      return no_mixed_scalar{};
    else return std::type_identity<std::common_type_t<T, U>>{};
  } else if constexpr (std::is_convertible_v<const U&, T>) return std::type_identity<T>{};
  else if constexpr (std::is_convertible_v<const T&, U>) {
    if constexpr (ring_scalar<U>) return std::type_identity<U>{};
    else return no_mixed_scalar{};
  } else return no_mixed_scalar{};
}
template<class T, class U>
using mixed_scalar_t = typename decltype(mixed_scalar_of<T, std::remove_cvref_t<U>>())::type;

/** U can be mixed with an algebra over T: a scalar, not an algebra, with a mixed type. */
template<class U, class T>
concept scalar_operand = !is_algebra<std::remove_cvref_t<U>>::value && requires { typename mixed_scalar_t<T, U>; };
/** Two algebras over T and U can be mixed: they differ, and have a mixed type. */
template<class T, class U>
concept mixable = !std::is_same_v<T, U> && requires { typename mixed_scalar_t<T, U>; };

}  // namespace detail
}  // namespace hamilton
