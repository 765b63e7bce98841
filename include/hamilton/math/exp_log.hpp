// hamilton/math/exp_log.hpp: exp and log for float and double, constexpr, within 1 ulp.
// Layer 3: standard headers and math/detail only. Straight-line table-driven code (P. T. P. Tang,
// ACM TOMS 15(2) 1989 for exp, 16(4) 1990 for log), the same at compile time and at run time.
#pragma once

#include <cstdint>
#include <limits>

#include "detail/exp_log_tables.hpp"
#include "detail/fp.hpp"

namespace hamilton::math {

namespace detail {

// ---- exp: e^x = 2^(k/64) e^r, k = round(64 x / ln 2), |r| <= ln2/128 (Tang 1989) ----

inline constexpr double exp_shifter = 0x1.8p52;  // adding it rounds to an integer, in the low bits
inline constexpr double exp_64_over_ln2 = 0x1.71547652b82fep+6;
// ln2/64 in two parts (Cody & Waite, Software Manual for the Elementary Functions, 1980): hi has
// 36 bits, so k·hi is exact for |k| < 2^17
inline constexpr double exp_ln2_over_64_hi = 0x1.62e42fefa0000p-7;
inline constexpr double exp_ln2_over_64_lo = 0x1.cf79abc9e3b3ap-46;
// e^r − 1 − r, minimax on [−0.00543, 0.00543] (Remez, with Sollya: remez(expm1(x) − x,
// [|2,...,6|], [-0.00543;0.00543]), coefficients rounded to double), error < 2^-70
inline constexpr double exp_c2 = 0x1p-1, exp_c3 = 0x1.55555555548d6p-3,
                        exp_c4 = 0x1.55555555545cp-5, exp_c5 = 0x1.111123c4fe753p-7,
                        exp_c6 = 0x1.6c16db5827fefp-10;
// 2^(r/64) for float, |r| <= 1/2, degree 3, relative error < 2^-37.8, from Sollya:
// fpminimax(2^(x/64), [|1,2,3|], [|D...|], [-0.50001;0.50001], floating, relative, 1)
inline constexpr double expf_c1 = 0x1.62e42fefb5b69p-7, expf_c2 = 0x1.ebfc213ec458bp-15,
                        expf_c3 = 0x1.c6b04b487098cp-23;

// x = (64 e + j) ln2/64 + r: e^x = 2^e scale (1 + t), scale = 2^(j/64) rounded; the bits of
// 2^e scale, wrapped modulo 2^64 (adjust e before from_bits where it leaves the normal range)
struct exp_reduced { std::uint64_t scale_bits; double t; };
constexpr exp_reduced exp_reduce(double x) noexcept {
  const double shifted = x * exp_64_over_ln2 + exp_shifter, kd = shifted - exp_shifter;
  const std::uint64_t k = to_bits(shifted);  // k = 64 e + j in the low bits, two's complement
  const double r = (x - kd * exp_ln2_over_64_hi) - kd * exp_ln2_over_64_lo;
  const exp_entry& c = exp_table[k & 63];
  const double r2 = r * r, r4 = r2 * r2;
  // r last: the terms below it are < 2^-15 and round far below its ulp
  return {to_bits(c.scale) + ((k >> 6) << 52),
          r + (c.tail + (r2 * (exp_c2 + r * exp_c3) + r4 * ((exp_c4 + r * exp_c5) + r2 * exp_c6)))};
}

// |x| > 700 and NaN: ±inf, NaN, overflow, and results near or below 2^-1022 (where s·t would
// lose bits in the subnormals)
constexpr double exp_edge(double x) noexcept {
  if (is_nan(x)) return x;
  if (x > 0x1.62e42fefa39efp+9) return std::numeric_limits<double>::infinity();  // > ln DBL_MAX
  if (x < -746.0) return 0.0;  // e^x < 2^-1076
  const exp_reduced q = exp_reduce(x);
  constexpr std::uint64_t one_exponent = std::uint64_t(1) << 52;
  if (x > 0.0) {  // 2^e would overflow for e = 1024: scale by 2^(e−1), then by 2
    const double s = from_bits<double>(q.scale_bits - one_exponent);
    return (s + s * q.t) * 2.0;
  }
  // y = e^x 2^1022; below 1 it rounds once on the grid 2^-52 of 1 + y, which is the subnormal grid
  const double s = from_bits<double>(q.scale_bits + 1022 * one_exponent), y = s + s * q.t;
  if (y >= 1.0) return y * 0x1p-1022;
  const two_term<double> a = fast_two_sum(1.0, s);
  return ((a.hi + (a.lo + s * q.t)) - 1.0) * 0x1p-1022;
}

// ---- log: x = 2^k z, z in [0x1.62p-1, 0x1.62p0), log x = k ln2 − log(inverse) + log1p(r),
// r = z·inverse − 1, |r| <= 2^-7, inverse from a 64-entry table (Tang 1990) ----

// ln 2 in two parts: hi on the grid of 2^-42, so k·hi + log_hi is exact for |k| < 2^11
inline constexpr double log_ln2_hi = 0x1.62e42fefa3800p-1, log_ln2_lo = 0x1.ef35793c76730p-45;
inline constexpr std::uint64_t log_offset = 0x3fe6200000000000;  // bits of 0x1.62p-1
// log1p(r) − r, minimax relative to log1p on [−2^-7, 2^-7], relative error < 2^-57.9, from
// Sollya: fpminimax(log1p(x), [|2,...,7|], [|D...|], [-2^-7;2^-7], floating, relative, x)
inline constexpr double log_c2 = -0x1.000000000001cp-1, log_c3 = 0x1.55555555555bp-2,
                        log_c4 = -0x1.fffffff1ffc8ap-3, log_c5 = 0x1.999999892e21p-3,
                        log_c6 = -0x1.555c556f9dd1ap-3, log_c7 = 0x1.249934efee2a7p-3;
// the same for float, degree 4, relative error < 2^-32.8:
// fpminimax(log1p(x), [|2,3,4|], [|D...|], [-2^-7;2^-7], floating, relative, x)
inline constexpr double logf_c2 = -0x1.fffffffe3bd24p-2, logf_c3 = 0x1.5557fc01b7874p-2,
                        logf_c4 = -0x1.0002d575f087cp-2;
inline constexpr double log_ln2 = 0x1.62e42fefa39efp-1;

// log of the positive normal double with bits ix (or of a subnormal's normalized bits, modulo 2^64)
constexpr double log_bits(std::uint64_t ix) noexcept {
  const std::uint64_t u = ix - log_offset, j = (u >> 46) & 63;
  const log_entry& c = log_table[j];
  const std::int64_t k = std::int64_t(u) >> 52;
  const std::uint64_t iz = ix - (std::uint64_t(k) << 52);  // z = x 2^-k
  // r = z·inverse − 1 = a + b exactly, z = z_hi + z_lo with 27 and 26 bits; in interval 39,
  // around 1 (inverse 1), z_hi = z, so that a = z − 1 is all of r (no cancellation against b)
  const std::uint64_t keep = j == 39 ? ~std::uint64_t(0) : ~((std::uint64_t(1) << 26) - 1);
  const double z_hi = from_bits<double>(iz & keep), z_lo = from_bits<double>(iz) - z_hi;
  const double a = z_hi * c.inverse - 1.0, b = z_lo * c.inverse, r = a + b;
  const double t = double(k) * log_ln2_hi + c.log_hi;  // exact
  const double s = t + a, s_lo = (t - s) + a;          // fast two-sum: a's exponent <= t's, or t = 0
  const double r2 = r * r;
  const double p =
      r2 * ((log_c2 + r * log_c3) + r2 * ((log_c4 + r * log_c5) + r2 * (log_c6 + r * log_c7)));
  return s + (((double(k) * log_ln2_lo + c.log_lo) + (s_lo + b)) + p);
}

// ±0, x < 0, +inf, NaN and the subnormals (normalized, their exponent field taken below zero)
constexpr double log_edge(double x) noexcept {
  if (is_nan(x)) return x;
  if (x == 0.0) return -std::numeric_limits<double>::infinity();
  if (x < 0.0) return std::numeric_limits<double>::quiet_NaN();
  if (is_inf(x)) return x;
  return log_bits(to_bits(x * 0x1p52) - (std::uint64_t(52) << 52));
}

}  // namespace detail

/** e^x within 1 ulp (about 0.51), rounding once into the subnormals.
 *  x = k ln2/64 + r (Cody–Waite), e^x = 2^(k/64) (1 + p(r)) with a 64-entry table of 2^(j/64) and
 *  a degree-6 minimax p (Tang 1989). exp(±0) = 1, exp(+inf) = +inf, exp(−inf) = +0,
 *  exp(x > 709.78) = +inf, exp(x < −745.14) = +0, NaN gives NaN. */
[[gnu::always_inline]] constexpr double exp(double x) noexcept {
  if (!(detail::abs(x) <= 700.0)) return detail::exp_edge(x);
  const detail::exp_reduced q = detail::exp_reduce(x);
  const double s = detail::from_bits<double>(q.scale_bits);
  return s + s * q.t;
}

/** e^x within 1 ulp (about 0.5001), computed in double and rounded once: z = 64 x/ln2 = k + r,
 *  e^x = 2^(k/64) p(r) with the table of exp(double) and a degree-3 p. exp(±0) = 1,
 *  exp(+inf) = +inf, exp(−inf) = +0, exp(x > 88.7228) = +inf, exp(x < −103.98) = +0,
 *  NaN gives NaN. */
[[gnu::always_inline]] constexpr float exp(float x) noexcept {
  if ((detail::to_bits(x) & ~detail::sign_mask<float>) >= detail::to_bits(88.0f)) {
    if (!(x <= 0x1.62e42ep+6f)) {  // above: e^x > FLT_MAX + ulp/2
      return detail::is_nan(x) ? x : std::numeric_limits<float>::infinity();
    }
    if (x < -104.0f) return 0.0f;  // e^x < 2^-150
  }
  const double z = double(x) * detail::exp_64_over_ln2, shifted = z + detail::exp_shifter;
  const double r = z - (shifted - detail::exp_shifter);  // exact, |r| <= 1/2
  const std::uint64_t k = detail::to_bits(shifted);
  const double s = detail::from_bits<double>(detail::to_bits(detail::exp_table[k & 63].scale) +
                                             ((k >> 6) << 52));
  return float(s * (1.0 + r * (detail::expf_c1 + r * (detail::expf_c2 + r * detail::expf_c3))));
}

/** The natural logarithm within 1 ulp (about 0.53). x = 2^k z, z in [0.69, 1.38),
 *  log x = k ln2 + log c + log1p(z/c − 1) with a 64-entry table of 1/c and log c and a degree-7
 *  minimax log1p (Tang 1990); z/c − 1 exact, so x near 1 needs no other path.
 *  log(±0) = −inf, log(x < 0) = NaN, log(1) = +0, log(+inf) = +inf, NaN gives NaN. */
[[gnu::always_inline]] constexpr double log(double x) noexcept {
  const std::uint64_t ix = detail::to_bits(x);
  if ((ix >> 52) - 1 >= 0x7fe) return detail::log_edge(x);  // not a positive normal number
  return detail::log_bits(ix);
}

/** The natural logarithm within 1 ulp (about 0.5004), computed in double (the table of
 *  log(double), r = z/c − 1 exact, a degree-4 log1p) and rounded once. log(±0) = −inf,
 *  log(x < 0) = NaN, log(1) = +0, log(+inf) = +inf, NaN gives NaN. */
[[gnu::always_inline]] constexpr float log(float x) noexcept {
  std::uint32_t ix = detail::to_bits(x);
  if ((ix >> 23) - 1 >= 0xfe) {
    if (detail::is_nan(x)) return x;
    if (x == 0.0f) return -std::numeric_limits<float>::infinity();
    if (x < 0.0f) return std::numeric_limits<float>::quiet_NaN();
    if (detail::is_inf(x)) return x;
    ix = detail::to_bits(x * 0x1p23f) - (std::uint32_t(23) << 23);
  }
  const std::uint32_t u = ix - 0x3f310000u;  // bits of 0x1.62p-1f: the intervals of log_table
  const detail::log_entry& c = detail::log_table[(u >> 17) & 63];
  const std::int32_t k = std::int32_t(u) >> 23;
  const double z = double(detail::from_bits<float>(ix - (std::uint32_t(k) << 23)));
  const double r = z * c.inverse - 1.0, r2 = r * r;  // r exact: 24 + 26 bits
  const double y0 = double(k) * detail::log_ln2 + c.log_hi;
  return float((y0 + r) + r2 * ((detail::logf_c2 + r * detail::logf_c3) + r2 * detail::logf_c4));
}

}  // namespace hamilton::math
