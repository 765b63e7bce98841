// hamilton/math/detail/trig_reduce.hpp: argument reduction for sin, cos and tan, x = n·π/2 + r
// with |r| <= π/4: Cody–Waite for moderate |x|, Payne–Hanek for any larger finite |x|.
// Layer 3 detail: standard headers and fp.hpp only. Not public API.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <type_traits>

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
// significant bits, so that n·g1 is exact for n < 2^16 (larger arguments: reduce_float_huge).
inline constexpr double pio2_short_1 = 0x1.921fb5444p+0, pio2_short_2 = 0x1.68c234c4c6629p-39;
inline constexpr double short_limit_float = 0x1.8p16;

/** r = x − n·π/2 in double and n mod 4, for a float x. */
struct reduced_float {
  double r;
  std::uint32_t quadrant;
};

/** x − n·π/2 for a float |x| < short_limit_float (|n| < 2^16), in double, with relative error
 *  below 2^-44: the absolute error is below |n|·2^-88, and no float is closer than 2^-29.2 to a
 *  multiple of π/2 (a sweep over all floats). For |x| < π/4, n = 0 and r = x exactly; −x gives −r
 *  and −n. n mod 4: in constant evaluation from n as an integer (no bit cast: fewer steps), at
 *  run time from the low bits of t = x·2/π + 1.5·2^52, which hold n in two's complement (the
 *  same value, with a shorter latency than the conversion of n). */
constexpr reduced_float reduce_float_short(double x) noexcept {
  const double t = x * two_over_pi + rounding_shifter, n = t - rounding_shifter;
  const double r = (x - n * pio2_short_1) - n * pio2_short_2;
  if (std::is_constant_evaluated()) return {r, std::uint32_t(std::int64_t(n)) & 3u};
  return {r, std::uint32_t(to_bits(t)) & 3u};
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

/** The 128-bit product a·b as {high, low} words (from 32-bit halves where there is no __int128). */
constexpr std::array<std::uint64_t, 2> multiply_wide(std::uint64_t a, std::uint64_t b) noexcept {
#if defined(__SIZEOF_INT128__)
  __extension__ typedef unsigned __int128 wide;
  const wide p = wide(a) * wide(b);
  return {std::uint64_t(p >> 64), std::uint64_t(p)};
#else
  constexpr std::uint64_t half = 0xffffffffu;
  const std::uint64_t a0 = a & half, a1 = a >> 32, b0 = b & half, b1 = b >> 32;
  const std::uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  const std::uint64_t mid = (p00 >> 32) + (p01 & half) + (p10 & half);
  return {p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32), (mid << 32) | (p00 & half)};
#endif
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

// The 128 bits of 2/π that reduce_float_huge multiplies a float of biased exponent 143 + k by
// (|x| = m·2^e, m of 24 bits, e = 143 + k − 150): the bits of weight 2^-(e−1) to 2^-(e+126), as
// two words, i.e. bits g = e + 62 to g + 127 of two_over_pi_bits (tests/math checks them against
// it). Written out rather than computed: a constexpr table computed in every translation unit
// costs a thousand constant-evaluation steps, and fails under a small -fconstexpr-steps.
struct two_over_pi_window { std::uint64_t high, low; };
inline constexpr std::array<two_over_pi_window, 112> float_windows = {{
    {0x00517cc1b727220a, 0x94fe13abe8fa9a6e}, {0x00a2f9836e4e4415, 0x29fc2757d1f534dd},
    {0x0145f306dc9c882a, 0x53f84eafa3ea69bb}, {0x028be60db9391054, 0xa7f09d5f47d4d377},
    {0x0517cc1b727220a9, 0x4fe13abe8fa9a6ee}, {0x0a2f9836e4e44152, 0x9fc2757d1f534ddc},
    {0x145f306dc9c882a5, 0x3f84eafa3ea69bb8}, {0x28be60db9391054a, 0x7f09d5f47d4d3770},
    {0x517cc1b727220a94, 0xfe13abe8fa9a6ee0}, {0xa2f9836e4e441529, 0xfc2757d1f534ddc0},
    {0x45f306dc9c882a53, 0xf84eafa3ea69bb81}, {0x8be60db9391054a7, 0xf09d5f47d4d37703},
    {0x17cc1b727220a94f, 0xe13abe8fa9a6ee06}, {0x2f9836e4e441529f, 0xc2757d1f534ddc0d},
    {0x5f306dc9c882a53f, 0x84eafa3ea69bb81b}, {0xbe60db9391054a7f, 0x09d5f47d4d377036},
    {0x7cc1b727220a94fe, 0x13abe8fa9a6ee06d}, {0xf9836e4e441529fc, 0x2757d1f534ddc0db},
    {0xf306dc9c882a53f8, 0x4eafa3ea69bb81b6}, {0xe60db9391054a7f0, 0x9d5f47d4d377036d},
    {0xcc1b727220a94fe1, 0x3abe8fa9a6ee06db}, {0x9836e4e441529fc2, 0x757d1f534ddc0db6},
    {0x306dc9c882a53f84, 0xeafa3ea69bb81b6c}, {0x60db9391054a7f09, 0xd5f47d4d377036d8},
    {0xc1b727220a94fe13, 0xabe8fa9a6ee06db1}, {0x836e4e441529fc27, 0x57d1f534ddc0db62},
    {0x06dc9c882a53f84e, 0xafa3ea69bb81b6c5}, {0x0db9391054a7f09d, 0x5f47d4d377036d8a},
    {0x1b727220a94fe13a, 0xbe8fa9a6ee06db14}, {0x36e4e441529fc275, 0x7d1f534ddc0db629},
    {0x6dc9c882a53f84ea, 0xfa3ea69bb81b6c52}, {0xdb9391054a7f09d5, 0xf47d4d377036d8a5},
    {0xb727220a94fe13ab, 0xe8fa9a6ee06db14a}, {0x6e4e441529fc2757, 0xd1f534ddc0db6295},
    {0xdc9c882a53f84eaf, 0xa3ea69bb81b6c52b}, {0xb9391054a7f09d5f, 0x47d4d377036d8a56},
    {0x727220a94fe13abe, 0x8fa9a6ee06db14ac}, {0xe4e441529fc2757d, 0x1f534ddc0db62959},
    {0xc9c882a53f84eafa, 0x3ea69bb81b6c52b3}, {0x9391054a7f09d5f4, 0x7d4d377036d8a566},
    {0x27220a94fe13abe8, 0xfa9a6ee06db14acc}, {0x4e441529fc2757d1, 0xf534ddc0db629599},
    {0x9c882a53f84eafa3, 0xea69bb81b6c52b32}, {0x391054a7f09d5f47, 0xd4d377036d8a5664},
    {0x7220a94fe13abe8f, 0xa9a6ee06db14acc9}, {0xe441529fc2757d1f, 0x534ddc0db6295993},
    {0xc882a53f84eafa3e, 0xa69bb81b6c52b327}, {0x91054a7f09d5f47d, 0x4d377036d8a5664f},
    {0x220a94fe13abe8fa, 0x9a6ee06db14acc9e}, {0x441529fc2757d1f5, 0x34ddc0db6295993c},
    {0x882a53f84eafa3ea, 0x69bb81b6c52b3278}, {0x1054a7f09d5f47d4, 0xd377036d8a5664f1},
    {0x20a94fe13abe8fa9, 0xa6ee06db14acc9e2}, {0x41529fc2757d1f53, 0x4ddc0db6295993c4},
    {0x82a53f84eafa3ea6, 0x9bb81b6c52b32788}, {0x054a7f09d5f47d4d, 0x377036d8a5664f10},
    {0x0a94fe13abe8fa9a, 0x6ee06db14acc9e21}, {0x1529fc2757d1f534, 0xddc0db6295993c43},
    {0x2a53f84eafa3ea69, 0xbb81b6c52b327887}, {0x54a7f09d5f47d4d3, 0x77036d8a5664f10e},
    {0xa94fe13abe8fa9a6, 0xee06db14acc9e21c}, {0x529fc2757d1f534d, 0xdc0db6295993c439},
    {0xa53f84eafa3ea69b, 0xb81b6c52b3278872}, {0x4a7f09d5f47d4d37, 0x7036d8a5664f10e4},
    {0x94fe13abe8fa9a6e, 0xe06db14acc9e21c8}, {0x29fc2757d1f534dd, 0xc0db6295993c4390},
    {0x53f84eafa3ea69bb, 0x81b6c52b32788720}, {0xa7f09d5f47d4d377, 0x036d8a5664f10e41},
    {0x4fe13abe8fa9a6ee, 0x06db14acc9e21c82}, {0x9fc2757d1f534ddc, 0x0db6295993c43904},
    {0x3f84eafa3ea69bb8, 0x1b6c52b327887208}, {0x7f09d5f47d4d3770, 0x36d8a5664f10e410},
    {0xfe13abe8fa9a6ee0, 0x6db14acc9e21c820}, {0xfc2757d1f534ddc0, 0xdb6295993c439041},
    {0xf84eafa3ea69bb81, 0xb6c52b3278872083}, {0xf09d5f47d4d37703, 0x6d8a5664f10e4107},
    {0xe13abe8fa9a6ee06, 0xdb14acc9e21c820f}, {0xc2757d1f534ddc0d, 0xb6295993c439041f},
    {0x84eafa3ea69bb81b, 0x6c52b3278872083f}, {0x09d5f47d4d377036, 0xd8a5664f10e4107f},
    {0x13abe8fa9a6ee06d, 0xb14acc9e21c820ff}, {0x2757d1f534ddc0db, 0x6295993c439041fe},
    {0x4eafa3ea69bb81b6, 0xc52b3278872083fc}, {0x9d5f47d4d377036d, 0x8a5664f10e4107f9},
    {0x3abe8fa9a6ee06db, 0x14acc9e21c820ff2}, {0x757d1f534ddc0db6, 0x295993c439041fe5},
    {0xeafa3ea69bb81b6c, 0x52b3278872083fca}, {0xd5f47d4d377036d8, 0xa5664f10e4107f94},
    {0xabe8fa9a6ee06db1, 0x4acc9e21c820ff28}, {0x57d1f534ddc0db62, 0x95993c439041fe51},
    {0xafa3ea69bb81b6c5, 0x2b3278872083fca2}, {0x5f47d4d377036d8a, 0x5664f10e4107f945},
    {0xbe8fa9a6ee06db14, 0xacc9e21c820ff28b}, {0x7d1f534ddc0db629, 0x5993c439041fe516},
    {0xfa3ea69bb81b6c52, 0xb3278872083fca2c}, {0xf47d4d377036d8a5, 0x664f10e4107f9458},
    {0xe8fa9a6ee06db14a, 0xcc9e21c820ff28b1}, {0xd1f534ddc0db6295, 0x993c439041fe5163},
    {0xa3ea69bb81b6c52b, 0x3278872083fca2c7}, {0x47d4d377036d8a56, 0x64f10e4107f9458e},
    {0x8fa9a6ee06db14ac, 0xc9e21c820ff28b1d}, {0x1f534ddc0db62959, 0x93c439041fe5163a},
    {0x3ea69bb81b6c52b3, 0x278872083fca2c75}, {0x7d4d377036d8a566, 0x4f10e4107f9458ea},
    {0xfa9a6ee06db14acc, 0x9e21c820ff28b1d5}, {0xf534ddc0db629599, 0x3c439041fe5163ab},
    {0xea69bb81b6c52b32, 0x78872083fca2c757}, {0xd4d377036d8a5664, 0xf10e4107f9458eaf},
    {0xa9a6ee06db14acc9, 0xe21c820ff28b1d5e}, {0x534ddc0db6295993, 0xc439041fe5163abd},
    {0xa69bb81b6c52b327, 0x8872083fca2c757b}, {0x4d377036d8a5664f, 0x10e4107f9458eaf7},
}};

/** x − n·π/2 for a finite float |x| >= short_limit_float (1.5·2^16), in double (Payne & Hanek
 *  1983, in integers): with |x| = m·2^e (m of 24 bits), the 128 bits I of 2/π from weight
 *  2^-(e−1) on give |x|·2/π ≡ m·I·2^-126 (mod 4) to within 2^-102; the product mod 2^128 holds
 *  n mod 4 in its top two bits and the fraction below, which is rounded to the nearest quadrant,
 *  normalized (|fraction| >= 2^-30 for every float), multiplied by π/2 in 64-bit fixed point and
 *  rounded once to double: relative error below 2^-61, so r is nearly always the double nearest
 *  to x − n·π/2 (every float result equals that of a double-double reduction: checked over all
 *  floats). */
constexpr reduced_float reduce_float_huge(float x) noexcept {
  const std::uint32_t bits = to_bits(x);
  const std::uint64_t m = (bits & mantissa_mask<float>) | (std::uint32_t(1) << 23);
  const two_over_pi_window& w = float_windows[std::size_t(((bits >> 23) & 0xff) - 143)];
  // P = m·(high·2^64 + low) mod 2^128
  const std::array<std::uint64_t, 2> ml = multiply_wide(m, w.low);
  const std::uint64_t p_hi = m * w.high + ml[0], p_lo = ml[1];
  // Round to the nearest quadrant: F = P − n·2^126, signed, |F| <= 2^125
  const std::uint64_t n = (p_hi + (std::uint64_t(1) << 61)) >> 62;
  const std::uint64_t f_hi = p_hi - (n << 62), negative = std::uint64_t(0) - (f_hi >> 63);
  // |F|, within one unit (the ones' complement), normalized to 64 bits
  const std::uint64_t m_hi = f_hi ^ negative, m_lo = p_lo ^ negative;
  const int z = std::countl_zero(m_hi | 1);  // 3 <= z <= 33
  const std::uint64_t top = (m_hi << z) | (m_lo >> (64 - z));
  // |r| = |F|·2^-126·π/2 = top·2^(-62-z)·C·2^-62 with C = π/4·2^63 rounded, so that the high
  // word of top·C, in [2^61, 2^63), converts as a signed integer; with the sign of the fraction
  // and of x (sin(−x) has −r and −n) in the power of two that scales it
  constexpr std::uint64_t pio4_fixed = 0x6487ed5110b4611a;
  const std::uint64_t h = multiply_wide(top, pio4_fixed)[0], x_negative = std::uint64_t(0) - (bits >> 31);
  const double scale = from_bits<double>((std::uint64_t(1023 - 60 - z) << 52) | ((negative ^ x_negative) & sign_mask<double>));
  return {double(std::int64_t(h)) * scale, std::uint32_t((n ^ x_negative) - x_negative) & 3u};
}

}  // namespace hamilton::math::detail
