// hamilton/math/detail/trig_reduce.hpp: argument reduction for sin, cos and tan, x = n·π/2 + r
// with |r| <= π/4: Cody–Waite for moderate |x|, Payne–Hanek for any larger finite |x|.
// Layer 3 detail: standard headers and fp.hpp only. Not public API.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

#include "fp.hpp"

namespace hamilton::math::detail {

/** r = hi + lo = x − n·π/2 (a double-double, |r| <= π/4 plus a few ulps), and n mod 4. */
struct reduced_angle {
  double hi, lo;
  std::uint32_t quadrant;
};

// Constants: 2/π rounded; π/2 rounded and its remainder
inline constexpr double two_over_pi = 0x1.45f306dc9c883p-1;
inline constexpr double pio2_hi = 0x1.921fb54442d18p+0, pio2_lo = 0x1.1a62633145c07p-54;
inline constexpr double rounding_shifter = 0x1.8p52;  // x + 1.5·2^52 − 1.5·2^52 rounds x to an integer

// π/2 = p1 + p2 + p3 + p4 + O(2^-157) (Cody & Waite 1980), p1..p3 with 33 significant bits so
// that n·p1, n·p2, n·p3 are exact for n <= 2^20; the same split as fdlibm's e_rem_pio2.c
// (Sun Microsystems, 1993), digits of π checked with mpmath.
inline constexpr double pio2_1 = 0x1.921fb544p+0, pio2_2 = 0x1.0b4611a6p-34, pio2_3 = 0x1.3198a2ep-69,
                        pio2_4 = 0x1.b839a252049c1p-104;
inline constexpr double medium_limit = 0x1.921fbp+20;  // < 2^20·π/2, so that n <= 2^20

/** x − n·π/2 for 0 <= x < medium_limit, n = round(x·2/π), to about 2^-140 absolutely: each n·p_k
 *  is exact, x − n·p1 is exact (Sterbenz), and two_sum catches the subtractions that round. */
constexpr reduced_angle reduce_medium_precise(double x, double n, std::uint32_t quadrant) noexcept {
  const two_term<double> a = two_sum(x - n * pio2_1, -(n * pio2_2));
  const two_term<double> b = two_sum(a.hi, -(n * pio2_3));
  const two_term<double> r = fast_two_sum(b.hi, (a.lo + b.lo) - n * pio2_4);
  return {r.hi, r.lo, quadrant};
}

/** x − n·π/2 for 0 <= x < medium_limit: first with π/2 ≈ p1 + fl(π/2 − p1), absolute error
 *  below n·2^-86, so relative error below 2^-60 unless |r| < n·2^-26, when r is near a multiple
 *  of π/2 and reduce_medium_precise redoes it (rarely: about |r|/(π/4) of random inputs). */
constexpr reduced_angle reduce_medium(double x) noexcept {
  constexpr double pio2_1_tail = 0x1.0b4611a626331p-34;  // π/2 − p1, rounded
  const double t = x * two_over_pi + rounding_shifter, n = t - rounding_shifter;
  const std::uint32_t quadrant = std::uint32_t(to_bits(t)) & 3u;
  const double a = x - n * pio2_1, w = n * pio2_1_tail, hi = a - w;
  if (abs(hi) < n * 0x1p-26) return reduce_medium_precise(x, n, quadrant);
  return {hi, (a - hi) - w, quadrant};
}

// For float arguments, reduced in double: π/2 = g1 + fl(π/2 − g1) + O(2^-90), g1 with 37
// significant bits, so that n·g1 is exact for n < 2^16; and π/2 = f1 + f2 + fl(π/2 − f1 − f2)
// + O(2^-107), f1 and f2 with 25 significant bits, so that n·f1 and n·f2 are exact for n < 2^28.
inline constexpr double pio2_short_1 = 0x1.921fb5444p+0, pio2_short_2 = 0x1.68c234c4c6629p-39;
inline constexpr double pio2_float_1 = 0x1.921fb5p+0, pio2_float_2 = 0x1.110b46p-26,
                        pio2_float_3 = 0x1.1a62633145c07p-54;
inline constexpr double short_limit_float = 0x1.8p16, medium_limit_float = 0x1p28;

/** x − n·π/2 for a float 0 <= x < 2^28, in double, with relative error below 2^-44: the absolute
 *  error is below n·2^-88 (n < 2^16) or n·2^-104, and no float below 2^28 is closer than 2^-27.8
 *  to a multiple of π/2 (none at all closer than 2^-29.2: a sweep over all floats). */
constexpr double reduce_float(double x, std::uint32_t& quadrant) noexcept {
  const double t = x * two_over_pi + rounding_shifter, n = t - rounding_shifter;
  quadrant = std::uint32_t(to_bits(t)) & 3u;
  if (x < short_limit_float) return (x - n * pio2_short_1) - n * pio2_short_2;
  return ((x - n * pio2_float_1) - n * pio2_float_2) - n * pio2_float_3;
}

// Payne–Hanek ----------------------------------------------------------------------------------

// The binary expansion of 2/π, 64 bits a word, most significant first (Payne & Hanek 1983; the
// digits, computed with mpmath, agree with fdlibm's ipio2 table). Word 0 is zero padding, so
// that word i, bit 63 − j holds the bit of weight 2^-(64·(i − 1) + j + 1).
inline constexpr std::array<std::uint64_t, 20> two_over_pi_bits = {
    0x0000000000000000, 0xa2f9836e4e441529, 0xfc2757d1f534ddc0, 0xdb6295993c439041,
    0xfe5163abdebbc561, 0xb7246e3a424dd2e0, 0x06492eea09d1921c, 0xfe1deb1cb129a73e,
    0xe88235f52ebb4484, 0xe99c7026b45f7e41, 0x3991d639835339f4, 0x9c845f8bbdf9283b,
    0x1ff897ffde05980f, 0xef2f118b5a0a6d1f, 0x6d367ecf27cb09b7, 0x4f463f669e5fea2d,
    0x7527bac7ebe5f17b, 0x3d0739f78a5292ea, 0x6bfb5fb11f8d5d08, 0x56033046fc7b6bab};

/** The 128-bit product a·b as {high, low} words, from 32-bit halves (no __int128). */
constexpr std::array<std::uint64_t, 2> multiply_wide(std::uint64_t a, std::uint64_t b) noexcept {
  constexpr std::uint64_t half = 0xffffffffu;
  const std::uint64_t a0 = a & half, a1 = a >> 32, b0 = b & half, b1 = b >> 32;
  const std::uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  const std::uint64_t mid = (p00 >> 32) + (p01 & half) + (p10 & half);
  return {p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32), (mid << 32) | (p00 & half)};
}

/** x − n·π/2 for finite x >= medium_limit (Payne & Hanek 1983): with x = m·2^e, only the 192
 *  bits of 2/π from weight 2^-(e−1) on matter for m·2^e·2/π mod 4 and its fraction to 2^-137;
 *  the fraction, rounded to the nearest quadrant and normalized, times π/2 in double-double. */
constexpr reduced_angle reduce_huge(double x) noexcept {
  const std::uint64_t m = (to_bits(x) & mantissa_mask<double>) | (std::uint64_t(1) << 52);
  const int e = exponent_field(x) - 1075;  // x = m·2^e, e >= -32 here
  // 192 bits of 2/π, the first of weight 2^-(e − 1), at bit position g of the padded table
  const int g = e - 1 + 63;
  std::array<std::uint64_t, 3> w{};
  for (int j = 0; j < 3; ++j) {
    const int p = g + 64 * j, i = p >> 6, s = p & 63;  // p >= 30, as e >= -32
    w[std::size_t(j)] = s == 0 ? two_over_pi_bits[std::size_t(i)]
                               : (two_over_pi_bits[std::size_t(i)] << s) | (two_over_pi_bits[std::size_t(i + 1)] >> (64 - s));
  }
  // P = m·(w0 w1 w2) mod 2^192 = quadrants·2^190: bits 191..190 are n mod 4, the rest the fraction
  const auto p0 = multiply_wide(m, w[0]), p1 = multiply_wide(m, w[1]), p2 = multiply_wide(m, w[2]);
  const std::uint64_t low = p2[1], mid = p2[0] + p1[1], carry = mid < p2[0] ? 1 : 0;
  const std::uint64_t high = p1[0] + p0[1] + carry;
  std::uint32_t quadrant = std::uint32_t(high >> 62);
  constexpr std::uint64_t fraction_mask = (std::uint64_t(1) << 62) - 1;
  std::array<std::uint64_t, 3> f = {high & fraction_mask, mid, low};
  const bool negative = ((high >> 61) & 1) != 0;  // fraction >= 1/2: round n up, r = −(1 − fraction)
  if (negative) {
    ++quadrant;
    f[2] = ~f[2] + 1;
    f[1] = ~f[1] + (f[2] == 0 ? 1 : 0);
    f[0] = (~f[0] + (f[1] == 0 && f[2] == 0 ? 1 : 0)) & fraction_mask;
  }
  // Normalize the 192-bit fraction F (value F·2^-190) so that its leading one is bit 191
  int shift = 0;
  for (int k = 0; k < 2 && f[0] == 0; ++k) {
    f = {f[1], f[2], 0};
    shift += 64;
  }
  const int z = std::countl_zero(f[0]) & 63;  // f[0] != 0: π/2 is irrational
  const std::uint64_t top = z == 0 ? f[0] : (f[0] << z) | (f[1] >> (64 - z));
  const std::uint64_t next = z == 0 ? f[1] : (f[1] << z) | (f[2] >> (64 - z));
  shift += z;
  // The fraction as a double-double of 106 bits, times π/2
  const double hi = double(top >> 11) * power_of_two<double>(-51 - shift);
  const double lo = double(((top & 0x7ff) << 42) | (next >> 22)) * power_of_two<double>(-104 - shift);
  const two_term<double> p = two_product(hi, pio2_hi);
  const two_term<double> r = fast_two_sum(p.hi, p.lo + (hi * pio2_lo + lo * pio2_hi));
  return negative ? reduced_angle{-r.hi, -r.lo, quadrant & 3u} : reduced_angle{r.hi, r.lo, quadrant & 3u};
}

}  // namespace hamilton::math::detail
