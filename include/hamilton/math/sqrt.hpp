// hamilton/math/sqrt.hpp: sqrt and hypot for float and double, correctly rounded sqrt.
// Layer 3: standard headers and math/detail only. At compile time, and on targets without a
// square-root instruction, sqrt is computed bit by bit in integers; at run time on x86-64,
// AArch64 and ARM with a VFP it is the instruction, which is also correctly rounded: same bits.
#pragma once

#include <bit>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "detail/fp.hpp"

namespace hamilton::math {

namespace detail {
// Correctly rounded √x for finite x > 0, by the restoring shift-and-subtract method (as in
// fdlibm's e_sqrt.c, here on one 64-bit word): one result bit an iteration, 54 iterations.
constexpr double sqrt_bitwise(double x) noexcept {
  std::uint64_t m = to_bits(x) & mantissa_mask<double>;
  int e = exponent_field(x);
  if (e == 0) {  // subnormal: normalize
    const int shift = std::countl_zero(m) - 11;
    m <<= shift;
    e = 1 - shift;
  } else {
    m |= std::uint64_t(1) << 52;
  }
  e -= 1023 + 52;              // x = m 2^e, m in [2^52, 2^53)
  if (e & 1) { m <<= 1; --e; } // even exponent: m in [2^52, 2^54)
  // q = floor(√(m 2^54)) in [2^53, 2^54); the remainder is non-zero when √ is inexact.
  std::uint64_t rem = m << 1, q = 0, s = 0;
  for (std::uint64_t bit = std::uint64_t(1) << 53; bit != 0; bit >>= 1) {
    const std::uint64_t t = s + bit;
    if (t <= rem) { s = t + bit; rem -= t; q += bit; }
    rem <<= 1;
  }
  // Round to nearest even on the 54th bit, with the remainder as the sticky bit.
  std::uint64_t r = q >> 1;
  if ((q & 1) && (rem != 0 || (r & 1))) ++r;
  // √x = r 2^(e/2 − 26), r in [2^52, 2^53]; adding r carries a rounded-up 2^53 into the exponent.
  const int biased = e / 2 - 26 + 52 + 1023;
  return from_bits<double>((std::uint64_t(biased - 1) << 52) + r);
}

// NaN, ±0, +inf and x < 0, without arithmetic (constant evaluation refuses arithmetic on NaN).
template<class F> constexpr F sqrt_special(F x) noexcept {
  if (is_nan(x) || x == F(0) || x > F(0)) return x;  // NaN, ±0, +inf
  return std::numeric_limits<F>::quiet_NaN();
}
}  // namespace detail

/** √x, correctly rounded; `sqrt(-0.0)` is −0, `sqrt(x < 0)` is NaN, as in C, without errno. */
constexpr double sqrt(double x) noexcept {
  if (!(x > 0.0) || detail::is_inf(x)) return detail::sqrt_special(x);
  if (!std::is_constant_evaluated()) {
#if defined(__x86_64__) && defined(__SSE2__)
    double r;
    __asm__("sqrtsd %1, %0" : "=x"(r) : "x"(x));
    return r;
#elif defined(__aarch64__)
    double r;
    __asm__("fsqrt %d0, %d1" : "=w"(r) : "w"(x));
    return r;
#elif defined(__ARM_FP) && (__ARM_FP & 8)
    double r;
    __asm__("vsqrt.f64 %P0, %P1" : "=w"(r) : "w"(x));
    return r;
#endif
  }
  return detail::sqrt_bitwise(x);
}

/** √x, correctly rounded (√ in double is, and rounding it to float is exact-enough: 53 ≥ 2·24 + 2). */
constexpr float sqrt(float x) noexcept {
  if (!(x > 0.0f) || detail::is_inf(x)) return detail::sqrt_special(x);
  if (!std::is_constant_evaluated()) {
#if defined(__x86_64__) && defined(__SSE2__)
    float r;
    __asm__("sqrtss %1, %0" : "=x"(r) : "x"(x));
    return r;
#elif defined(__aarch64__)
    float r;
    __asm__("fsqrt %s0, %s1" : "=w"(r) : "w"(x));
    return r;
#elif defined(__ARM_FP) && (__ARM_FP & 4)
    float r;
    __asm__("vsqrt.f32 %0, %1" : "=t"(r) : "t"(x));
    return r;
#endif
  }
  return float(detail::sqrt_bitwise(double(x)));
}

}  // namespace hamilton::math
