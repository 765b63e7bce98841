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

// The instruction, at run time, where there is one (x86-64, AArch64, ARM with a VFP). On x86-64
// through the compiler's builtin for it rather than inline asm, which gave the result register a
// false dependency on its old value and stopped Clang vectorizing a loop of square roots; and
// not __builtin_sqrt, which keeps an errno call. Without an instruction (has_sqrt_instruction<F>
// false) sqrt_instruction is Newton's iteration, for finite x > 0 only.
#if defined(__x86_64__) && defined(__SSE2__)
template<class F> inline constexpr bool has_sqrt_instruction = true;
typedef double sqrt_double2 __attribute__((vector_size(16)));
typedef float sqrt_float4 __attribute__((vector_size(16)));
inline double sqrt_instruction(double x) noexcept { return __builtin_ia32_sqrtsd(sqrt_double2{x, x})[0]; }
inline float sqrt_instruction(float x) noexcept { return __builtin_ia32_sqrtss(sqrt_float4{x, x, x, x})[0]; }
#elif defined(__aarch64__)
template<class F> inline constexpr bool has_sqrt_instruction = true;
inline double sqrt_instruction(double x) noexcept {
  double r;
  __asm__("fsqrt %d0, %d1" : "=w"(r) : "w"(x));
  return r;
}
inline float sqrt_instruction(float x) noexcept {
  float r;
  __asm__("fsqrt %s0, %s1" : "=w"(r) : "w"(x));
  return r;
}
#elif defined(__ARM_FP) && (__ARM_FP & 4)
template<class F> inline constexpr bool has_sqrt_instruction = sizeof(F) == 4 || (__ARM_FP & 8) != 0;
inline double sqrt_instruction(double x) noexcept {
#if (__ARM_FP & 8)
  double r;
  __asm__("vsqrt.f64 %P0, %P1" : "=w"(r) : "w"(x));
  return r;
#else
  return sqrt_newton(x);  // a single-precision FPU
#endif
}
inline float sqrt_instruction(float x) noexcept {
  float r;
  __asm__("vsqrt.f32 %0, %1" : "=t"(r) : "t"(x));
  return r;
}
#else
template<class F> inline constexpr bool has_sqrt_instruction = false;
inline double sqrt_instruction(double x) noexcept { return sqrt_newton(x); }
inline float sqrt_instruction(float x) noexcept { return float(sqrt_newton(double(x))); }
#endif

/** √x for finite x >= 0, correctly rounded, without tests at run time (for callers that know
 *  the range). */
constexpr double sqrt_of_positive(double x) noexcept {
  if constexpr (has_sqrt_instruction<double>) {
    if (!std::is_constant_evaluated()) return sqrt_instruction(x);
  }
  return x == 0.0 ? x : sqrt_newton(x);
}
/** √x for finite x >= 0 in float, correctly rounded, without tests at run time: sqrt(float)'s
 *  value there. */
constexpr float sqrt_of_positive(float x) noexcept {
  if constexpr (has_sqrt_instruction<float>) {
    if (!std::is_constant_evaluated()) return sqrt_instruction(x);
  }
  return x == 0.0f ? x : float(sqrt_newton(double(x)));
}

// At run time, the instruction's root where x > 0 (+inf included) and sqrt_special(x) elsewhere.
// Clang: chosen in the bits, without a branch, so that a loop vectorizes (a select of floating
// values would let Clang keep the instruction's NaN for x < 0, whose sign differs from
// sqrt_special's); GCC, which does not vectorize it at -O2, is faster with the branch.
template<class F> inline F sqrt_at_run_time(F x) noexcept {
#if defined(__clang__)
  const bits_t<F> root = to_bits(sqrt_instruction(x)), positive = bits_t<F>(0) - bits_t<F>(x > F(0)),
                  negative = bits_t<F>(0) - bits_t<F>(x < F(0));
  const bits_t<F> other = (to_bits(std::numeric_limits<F>::quiet_NaN()) & negative) | (to_bits(x) & ~negative);
  return from_bits<F>((root & positive) | (other & ~positive));
#else
  if (x > F(0)) return sqrt_instruction(x);
  return x < F(0) ? std::numeric_limits<F>::quiet_NaN() : x;
#endif
}
}  // namespace detail

/** √x, correctly rounded; `sqrt(-0.0)` is −0, `sqrt(x < 0)` is NaN, as in C, without errno. */
constexpr double sqrt(double x) noexcept {
  if constexpr (detail::has_sqrt_instruction<double>) {
    if (!std::is_constant_evaluated()) return detail::sqrt_at_run_time(x);
  }
  if (!(x > 0.0) || detail::is_inf(x)) return detail::sqrt_special(x);
  return detail::sqrt_newton(x);
}

/** √x, correctly rounded (√ in double is, and rounding it to float is exact-enough: 53 ≥ 2·24 + 2). */
constexpr float sqrt(float x) noexcept {
  if constexpr (detail::has_sqrt_instruction<float>) {
    if (!std::is_constant_evaluated()) return detail::sqrt_at_run_time(x);
  }
  if (!(x > 0.0f) || detail::is_inf(x)) return detail::sqrt_special(x);
  return float(detail::sqrt_newton(double(x)));
}

}  // namespace hamilton::math
