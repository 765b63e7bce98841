// hamilton/math/sqrt.hpp: sqrt for float and double, correctly rounded.
// Layer 3: standard headers and math/detail only. At compile time, and on targets without a
// square-root instruction, sqrt is Newton's iteration with an exact rounding test; at run time on x86-64,
// AArch64 and ARM with a VFP it is the instruction, which is also correctly rounded: same bits.
#pragma once

#include <bit>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "detail/fp.hpp"

namespace hamilton::math {

namespace detail {
// The exact sign of m − a·b, for a·b within a factor of 2 of m and no overflow or underflow:
// a·b = p + e exactly (Dekker's product), and m − p is exact (Sterbenz), so compare it with e.
constexpr bool exceeds_product(double m, double a, double b) noexcept {
  const two_term<double> ab = two_product(a, b);
  return m - ab.hi > ab.lo;
}

// Correctly rounded √x for finite x > 0, in straight-line double arithmetic (a few dozen
// constant-evaluation steps): x = m 4^k with m in [1, 4) (exactly, in the bits), a linear start
// within 3% (2⁻⁵), four Newton steps y ← (y + m/y)/2 to within an ulp, then Tuckerman's test
// (y is √m correctly rounded iff prev(y)·y < m ≤ y·next(y), the products exact) moves y to the
// correctly rounded value (in 128-bit integers where the compiler has them); the result is
// y 2^k, exactly.
constexpr double sqrt_newton(double x) noexcept {
  std::uint64_t mantissa = to_bits(x) & mantissa_mask<double>;
  int e = exponent_field(x) - 1023;
  if (e == -1023) {  // subnormal: normalize the mantissa
    const int shift = std::countl_zero(mantissa) - 11;
    mantissa = (mantissa << shift) & mantissa_mask<double>;
    e = -1022 - shift;
  }
  const int odd = e & 1;  // x = 1.f 2^e = m 4^k with m = 1.f 2^odd
  const int k = (e - odd) / 2;
  const double m = from_bits<double>(mantissa | (std::uint64_t(1023 + odd) << 52));
  double y = 0.684 + 0.344 * m;
  y = 0.5 * (y + m / y);
  y = 0.5 * (y + m / y);
  y = 0.5 * (y + m / y);
  y = 0.5 * (y + m / y);
  y = y < 1.0 ? 1.0 : y < 2.0 ? y : 0x1.fffffffffffffp0;  // √m is in [1, 2)
#if defined(__SIZEOF_INT128__)
  // In integers, y = Y 2⁻⁵² and m = M 2⁻⁵²: Y is √m correctly rounded iff
  // (Y − ½)² < M 2⁵² < (Y + ½)², that is −Y < D ≤ Y with D = M 2⁵² − Y² (no ties exist).
  __extension__ typedef __int128 wide;
  const wide big_m = wide((mantissa | (std::uint64_t(1) << 52)) << odd) << 52;
  std::int64_t big_y = std::int64_t((to_bits(y) & mantissa_mask<double>) | (std::uint64_t(1) << 52));
  for (int round = 0; round < 2; ++round) {
    const wide d = big_m - wide(big_y) * wide(big_y);
    big_y += d > wide(big_y) ? 1 : d <= -wide(big_y) ? -1 : 0;
  }
  return from_bits<double>(std::uint64_t(big_y) + (std::uint64_t(std::int64_t(k) + 1022) << 52));
#else
  // Without 128-bit integers, the same test in Dekker's exact products.
  for (int round = 0; round < 2; ++round) {
    const double below = from_bits<double>(to_bits(y) - 1), above = from_bits<double>(to_bits(y) + 1);
    if (!exceeds_product(m, below, y)) y = below;
    else if (exceeds_product(m, y, above)) y = above;
  }
  return from_bits<double>(to_bits(y) + (std::uint64_t(std::int64_t(k)) << 52));
#endif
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
  return detail::sqrt_newton(x);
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
  return float(detail::sqrt_newton(double(x)));
}

}  // namespace hamilton::math
