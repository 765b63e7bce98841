// hamilton/detail/scalar.hpp: small scalar helpers the algebras share (not public API).
// Layer 2 detail: includes concepts.hpp.
#pragma once

#include <limits>

#include "../concepts.hpp"

namespace hamilton::detail {

template<class T> constexpr T absolute(const T& a) { return a < T(0) ? T(-a) : a; }
template<class T> constexpr T larger(const T& a, const T& b) { return a < b ? b : a; }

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

}  // namespace hamilton::detail
