// hamilton/detail/sinc.hpp: sin(x)/x, accurate at and near 0. Not public API.
// Layer 3 detail: includes math/trig.hpp.
#pragma once

#include "../math/trig.hpp"

namespace hamilton::detail {

// sin(x)/x; below 2⁻⁸ the series 1 − x²/6 + x⁴/120, whose first omitted term x⁶/5040 is under
// 2⁻⁶⁰ there, so there is no 0/0 and no underflow for tiny x. (|x| < 2⁻⁸ as two comparisons:
// the same test, with no function call, which saves constant evaluation a dozen steps.)
template<class T> constexpr T sinc(T x) {
  if (-T(1) / T(256) < x && x < T(1) / T(256)) {
    const T x2 = x * x;
    return T(1) - x2 / T(6) + x2 * x2 / T(120);
  }
  return math::sin(x) / x;
}

}  // namespace hamilton::detail
