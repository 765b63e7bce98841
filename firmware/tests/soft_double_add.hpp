// firmware/tests/soft_double_add.hpp: double addition in integer arithmetic, constexpr, for the
// firmware tests: the correctly rounded sum (to nearest, ties to even; or toward −∞) computed
// exactly on the significands, and a model of what libgcc's ARMv7-M __aeabi_dadd returns.
//
// libgcc's ieee754-df.S (the Thumb-2 code that M3 and M4F link; M0 links the C soft-fp, the M7
// has a double FPU) shifts the smaller operand right by the exponent difference d. For d > 32 it
// keeps the shifted-out bits in ip: ip = (yh << (64 − d)) | (yl != 0 ? 2 : 0). For d > 33 that is
// at least two real bits; for d == 33 it is one real bit (bit 32 of y) and the sticky bit in
// bit 1, so bit 31 of y (the second bit below the larger operand's last bit) is lost. That bit
// is needed only when the sum falls a binade below the larger operand and is shifted left by one
// (Lad_a): the signs differ and the exact sum lies below the larger operand's binade (the
// larger operand's fraction field, in its own ulps, is below the smaller operand's magnitude:
// e.g. a power of two, or 1 + 2^-52 minus anything of exponent −33). Then the round bit after
// the shift is always 0 (or, for a negative sum, whose magnitude was negated, always 1 with the
// sticky bit set), so the sum is rounded toward −∞ instead of to nearest. Hence the predicate:
//   libgcc_v7m_rounds_down(a, b): a, b finite and nonzero, opposite signs, the exponent
//   difference exactly 33 (a subnormal counting as exponent field 1, as Lad_d does), and
//   |a + b| < 2^e, 2^e the binade of the larger: (L − 2^52)·2^33 < S for the significands L, S
// and the model: libgcc's sum = the sum rounded toward −∞ where the predicate holds, the
// correctly rounded sum elsewhere. It is wrong exactly where the correctly rounded sum lies above
// the exact sum, i.e. where the lost bit would have rounded up; about half of such pairs.
#pragma once

#include <bit>
#include <cstdint>

namespace soft_double {

struct u128 {
  std::uint64_t hi = 0, lo = 0;
};
constexpr u128 shl(std::uint64_t x, int s) {  // x · 2^s, 0 <= s < 128
  if (s == 0) return {0, x};
  if (s < 64) return {x >> (64 - s), x << s};
  return {x << (s - 64), 0};
}
constexpr u128 add(u128 x, u128 y) {
  const std::uint64_t lo = x.lo + y.lo;
  return {x.hi + y.hi + (lo < x.lo ? 1u : 0u), lo};
}
constexpr u128 sub(u128 x, u128 y) {  // x >= y
  return {x.hi - y.hi - (x.lo < y.lo ? 1u : 0u), x.lo - y.lo};
}
constexpr bool is_zero(u128 x) { return x.hi == 0 && x.lo == 0; }
constexpr int bit_length(u128 x) {
  return x.hi ? 128 - std::countl_zero(x.hi) : 64 - std::countl_zero(x.lo);
}
constexpr u128 shr(u128 x, int s) {  // 0 <= s < 128
  if (s == 0) return x;
  if (s < 64) return {x.hi >> s, (x.lo >> s) | (x.hi << (64 - s))};
  return {0, x.hi >> (s - 64)};
}
constexpr u128 low_bits(u128 x, int s) {  // x mod 2^s, 0 <= s < 128
  if (s < 64) return {0, s == 0 ? 0 : x.lo & ((std::uint64_t(1) << s) - 1)};
  return {s == 64 ? 0 : x.hi & ((std::uint64_t(1) << (s - 64)) - 1), x.lo};
}
constexpr int compare(u128 x, u128 y) {
  if (x.hi != y.hi) return x.hi < y.hi ? -1 : 1;
  if (x.lo != y.lo) return x.lo < y.lo ? -1 : 1;
  return 0;
}

constexpr std::uint64_t sign_bit = std::uint64_t(1) << 63, hidden = std::uint64_t(1) << 52;
constexpr int field(std::uint64_t x) { return int((x >> 52) & 0x7ff); }
constexpr std::uint64_t fraction(std::uint64_t x) { return x & (hidden - 1); }
constexpr bool finite(std::uint64_t x) { return field(x) != 0x7ff; }
constexpr bool zero(std::uint64_t x) { return (x & ~sign_bit) == 0; }
// x = significand · 2^unit_exponent
constexpr std::uint64_t significand(std::uint64_t x) { return field(x) ? fraction(x) | hidden : fraction(x); }
constexpr int unit_exponent(std::uint64_t x) { return (field(x) ? field(x) : 1) - 1075; }

enum class rounding { nearest, downward };

/** The rounded sum of two finite doubles (as bits) and, for the reproducer's output, the part of
 *  the exact sum below the result's last bit, as a 32-bit binary fraction of its ulp (truncated;
 *  the sum's magnitude minus the truncated magnitude). */
struct sum_result {
  std::uint64_t bits;
  std::uint32_t below_ulp;
};
constexpr sum_result add(std::uint64_t a, std::uint64_t b, rounding mode) {
  const bool down = mode == rounding::downward;
  if (zero(a) && zero(b)) return {(a & b & sign_bit) | (down ? (a | b) & sign_bit : 0), 0};
  if (zero(a)) return {b, 0};
  if (zero(b)) return {a, 0};
  // A: the operand of larger magnitude
  if ((a & ~sign_bit) < (b & ~sign_bit)) {
    const std::uint64_t t = a;
    a = b;
    b = t;
  }
  const bool negative = a & sign_bit, subtract = (a ^ b) & sign_bit;
  const std::uint64_t sa = significand(a);
  std::uint64_t sb = significand(b);
  int eb = unit_exponent(b);
  int d = unit_exponent(a) - eb;
  if (d > 64) {  // b is below a quarter of the result's last bit: only that it is nonzero counts
    sb = 1;
    d = 66;
    eb = unit_exponent(a) - 66;
  }
  const u128 x = shl(sa, d), y{0, sb};
  const u128 s = subtract ? sub(x, y) : add(x, y);
  if (is_zero(s)) return {down ? sign_bit : 0, 0};  // x − x: +0, or −0 toward −∞
  // The result's last bit: 53 significant bits, not below 2^-1074
  int shift = bit_length(s) - 53;
  if (eb + shift < -1074) shift = -1074 - eb;
  std::uint64_t q;
  std::uint32_t below = 0;
  bool up = false;
  if (shift <= 0) {
    q = shl(s.lo, -shift).lo;  // exact
  } else {
    q = shr(s, shift).lo;
    const u128 r = low_bits(s, shift), half = shl(1, shift - 1);
    below = std::uint32_t((shift >= 32 ? shr(r, shift - 32) : shl(r.lo, 32 - shift)).lo);
    if (!is_zero(r)) {
      const int c = compare(r, half);
      up = down ? negative : (c > 0 || (c == 0 && (q & 1)));
    }
  }
  int e = eb + shift;  // q's unit exponent
  if (up && ++q == (hidden << 1)) {
    q >>= 1;
    ++e;
  }
  const std::uint64_t s_bit = negative ? sign_bit : 0;
  if (q < hidden) return {s_bit | q, below};  // subnormal (e == -1074)
  const int f = e + 1075;
  if (f >= 0x7ff) {  // overflow: inf, or the largest finite toward −∞ of a positive sum
    return {s_bit | ((down && !negative) ? 0x7fefffffffffffffu : 0x7ff0000000000000u), below};
  }
  return {s_bit | (std::uint64_t(f) << 52) | (q - hidden), below};
}
constexpr std::uint64_t correct_sum(std::uint64_t a, std::uint64_t b) { return add(a, b, rounding::nearest).bits; }

/** Where libgcc's ARMv7-M __aeabi_dadd rounds toward −∞ (see the top of this file) */
constexpr bool libgcc_v7m_rounds_down(std::uint64_t a, std::uint64_t b) {
  if (!finite(a) || !finite(b) || zero(a) || zero(b) || !((a ^ b) & sign_bit)) return false;
  const bool a_larger = (a & ~sign_bit) >= (b & ~sign_bit);
  const std::uint64_t larger = a_larger ? a : b, smaller = a_larger ? b : a;
  if (unit_exponent(larger) - unit_exponent(smaller) != 33 || field(larger) == 0) return false;
  // the exact sum below the larger operand's binade: (L − 2^52)·2^33 < S, L and S the significands
  const std::uint64_t s = significand(smaller);
  return fraction(larger) < (s >> 33) + ((s & ((std::uint64_t(1) << 33) - 1)) ? 1u : 0u);
}
/** libgcc's ARMv7-M __aeabi_dadd(a, b), as the model says, for finite a and b */
constexpr std::uint64_t libgcc_v7m_sum(std::uint64_t a, std::uint64_t b) {
  return add(a, b, libgcc_v7m_rounds_down(a, b) ? rounding::downward : rounding::nearest).bits;
}

// Whether this target's double addition is libgcc's ARMv7-M ieee754-df.S: Thumb-2 without a
// double-precision FPU (M3, M4F); the M0 (Thumb-1) links libgcc's C soft-fp, the M7 adds in hardware
#if defined(__ARM_ARCH_ISA_THUMB) && __ARM_ARCH_ISA_THUMB == 2 && !(defined(__ARM_FP) && (__ARM_FP & 8))
inline constexpr bool target_has_v7m_libgcc_dadd = true;
#else
inline constexpr bool target_has_v7m_libgcc_dadd = false;
#endif

}  // namespace soft_double
