// hamilton/math/trig.hpp: sin, cos, tan and sincos for float and double, within 1 ulp, constexpr,
// the same algorithm (and bits) at compile time and at run time. Layer 3: standard headers and
// math/detail only.
#pragma once

#include <cstdint>
#include <limits>

#include "detail/fp.hpp"
#include "detail/trig_reduce.hpp"

namespace hamilton::math {

/** sin x and cos x of one argument, as returned by sincos. */
template<class F> struct sincos_result {
  F sin;
  F cos;
};

namespace detail {

// Double kernels on [−π/4, π/4] for x + y, |y| <= ulp(x) ------------------------------------

// Minimax coefficients from fdlibm's k_sin.c, k_cos.c and k_tan.c (Sun Microsystems, 1993):
// |sin x/x − (1 + s1·x² + … + s6·x^12)| < 2^-58, |cos x − (1 − x²/2 + c1·x^4 + … + c6·x^14)| < 2^-58,
// |tan x/x − (1 + t0·x² + … + t12·x^26)| < 2^-59.2 on [0, 0.6744].
inline constexpr double s1 = -0x1.5555555555549p-3, s2 = 0x1.111111110f8a6p-7, s3 = -0x1.a01a019c161d5p-13,
                        s4 = 0x1.71de357b1fe7dp-19, s5 = -0x1.ae5e68a2b9cebp-26, s6 = 0x1.5d93a5acfd57cp-33;
inline constexpr double c1 = 0x1.555555555554cp-5, c2 = -0x1.6c16c16c15177p-10, c3 = 0x1.a01a019cb1590p-16,
                        c4 = -0x1.27e4f809c52adp-22, c5 = 0x1.1ee9ebdb4b1c4p-29, c6 = -0x1.8fae9be8838d4p-37;
inline constexpr double t0 = 0x1.5555555555563p-2, t1 = 0x1.111111110fe7ap-3, t2 = 0x1.ba1ba1bb341fep-5,
                        t3 = 0x1.664f48406d637p-6, t4 = 0x1.226e3e96e8493p-7, t5 = 0x1.d6d22c9560328p-9,
                        t6 = 0x1.7dbc8fee08315p-10, t7 = 0x1.344d8f2f26501p-11, t8 = 0x1.026f71a8d1068p-12,
                        t9 = 0x1.47e88a03792a6p-14, t10 = 0x1.2b80f32f0a7e9p-14, t11 = -0x1.375cbdb605373p-16,
                        t12 = 0x1.b2a7074bf7ad4p-16;

// s1 = s1_hi + s1_lo with 17 bits in s1_hi, so that s1_hi·h³ is exact for h of 12 bits
inline constexpr double s1_hi = -0x1.5555p-3, s1_lo = -0x1.555555524p-21;

/** The top 12 bits of x (Veltkamp's split), so that h² and h³ are exact. */
constexpr double top_12_bits(double x) noexcept {
  const double c = 0x1p41 * x + x;
  return c - (c - x);
}

/** sin(x + y) ≈ x + s1·x³ + x^5·p(x²) + y·(1 − x²/2) for |x| <= π/4 + ε, x ≠ −0. The large term
 *  s1·x³ = s1_hi·h³ + (s1_hi·(x³ − h³) + s1_lo·x³) with h = top_12_bits(x): its first part is
 *  exact and added to x with its rounding error kept (fast_two_sum); the rest is small. */
constexpr double sin_kernel(double x, double y) noexcept {
  const double z = x * x, w = z * z, v = z * x, h = top_12_bits(x), l = x - h;
  const double p = (s2 + z * s3) + w * ((s4 + z * s5) + w * s6);
  const two_term<double> lead = fast_two_sum(x, s1_hi * (h * h * h));
  return lead.hi + (lead.lo + ((s1_hi * (l * (z + h * (x + h))) + s1_lo * v) + (z * (v * p - 0.5 * y) + y)));
}

/** cos(x + y) ≈ 1 − x²/2 + x^4·q(x²) − x·y: x²/2 = h²/2 + (x − h)(x + h)/2 with h = top_12_bits(x),
 *  h²/2 exact; the rounding error of u = 1 − h²/2 is recovered exactly as (1 − u) − h²/2. */
constexpr double cos_kernel(double x, double y) noexcept {
  const double z = x * x, w = z * z, h = top_12_bits(x), hh = 0.5 * (h * h), u = 1.0 - hh;
  const double q = (c1 + z * c2) + w * ((c3 + z * c4) + w * (c5 + z * c6));
  return u + (((1.0 - u) - hh) + ((w * q - x * y) - 0.5 * ((x - h) * (x + h))));
}

/** tan(x + y), or −1/tan(x + y) when `cotangent`: x + t0·x³ + x^5·t(x²) (odd and even powers of
 *  x^4 summed apart, as fdlibm, each by Estrin's scheme), with x³ = h³ + (x³ − h³) for h the top
 *  17 bits of x, so that the large term t0·h³ is rounded once and added to x exactly
 *  (fast_two_sum). For |x| > 0.6744, tan(π/4 − d) = 1 − 2·(tan d − tan²d/(1 + tan d)) with
 *  d = π/4 − |x| (fdlibm's method); the cotangent −1/w is refined by the exact residual 1 + a·w
 *  (Dekker product). */
constexpr double tan_kernel(double x, double y, bool cotangent) noexcept {
  constexpr double pio4_hi = 0x1.921fb54442d18p-1, pio4_lo = 0x1.1a62633145c07p-55;
  const bool near_pio4 = abs(x) >= 0x1.59428p-1, negative = sign_bit(x);
  if (near_pio4) {
    const two_term<double> d = fast_two_sum(pio4_hi - abs(x), pio4_lo - (negative ? -y : y));
    x = d.hi;
    y = d.lo;
  }
  const double z = x * x, w = z * z, v = z * x;
  // Estrin's scheme for the odd and the even powers of x^4: a short dependency chain
  const double w2 = w * w;
  const double odd = (t1 + w * t3) + w2 * ((t5 + w * t7) + w2 * (t9 + w * t11));
  const double even = z * ((t2 + w * t4) + w2 * ((t6 + w * t8) + w2 * (t10 + w * t12)));
  const double c = 0x1p36 * x + x, h = c - (c - x), h3 = h * h * h;  // h: 17 bits, so h³ is exact
  const two_term<double> lead = fast_two_sum(x, t0 * h3);
  const double rest = lead.lo + ((y + z * (v * (odd + even) + y)) + t0 * ((x - h) * (z + h * (x + h))));
  const double t = lead.hi + rest;  // tan(x + y) = lead.hi + rest
  if (near_pio4) {  // s − 2·(lead.hi − q), the rounding errors of both subtractions carried
    const double s = cotangent ? -1.0 : 1.0;
    const two_term<double> d = two_sum(lead.hi, -(t * t / (t + s) - rest)), e = fast_two_sum(s, -2.0 * d.hi);
    const double result = e.hi + (e.lo - 2.0 * d.lo);
    return negative ? -result : result;
  }
  if (!cotangent) return t;
  // −1/(t + e), e = rest − (t − lead.hi) the part that t lost: a = −1/t, then a·(1 + ε)
  const double a = -1.0 / t;
  const two_term<double> at = two_product(a, t);
  return a + a * (((1.0 + at.hi) + at.lo) + a * (rest - (t - lead.hi)));
}

// Float kernels, evaluated in double on [−π/4, π/4] ---------------------------------------

// Minimax for the relative error on [0, π/4] (Remez exchange, computed with mpmath for hamilton):
// |sin x/x − (1 + x²·fs(x²))| < 2^-37.5, |cos x − (1 + x²·fc(x²))| < 2^-43.6.
inline constexpr double fs0 = -0x1.5555554c70e6fp-3, fs1 = 0x1.11110869b6af5p-7, fs2 = -0x1.a00f7e9ec8bc2p-13,
                        fs3 = 0x1.6cd1d1a4ec2c4p-19;
inline constexpr double fc0 = -0x1.ffffffffe9880p-2, fc1 = 0x1.55555545c374ep-5, fc2 = -0x1.6c16b347a1b7cp-10,
                        fc3 = 0x1.a00eb91978f45p-16, fc4 = -0x1.23c963394660fp-22;

// Quadrants ------------------------------------------------------------------------------------

/** The sign bit of sin(r + q·π/2) relative to the kernel's ±sin r or ±cos r (q odd: cos r). */
template<class B> constexpr B quadrant_sign(std::uint32_t q) noexcept { return B(q & 2u) << (sizeof(B) * 8 - 2); }

/** sin and cos at once without branches: the same bits as sin and cos with their one kernel; the sign
 *  bit `sign` flipped into the sine. */
constexpr sincos_result<double> place_in_quadrant(double sin_r, double cos_r, std::uint32_t q, std::uint64_t sign) noexcept {
  const std::uint64_t s = to_bits(sin_r), c = to_bits(cos_r), odd = std::uint64_t(0) - (q & 1u);
  const std::uint64_t sin_sign = std::uint64_t(q & 2u) << 62, cos_sign = std::uint64_t((q + 1u) & 2u) << 62;
  return {from_bits<double>(((s & ~odd) | (c & odd)) ^ sin_sign ^ sign), from_bits<double>(((c & ~odd) | (s & odd)) ^ cos_sign)};
}

/** The result for ±inf (a quiet NaN, as in C's Annex F) and for a NaN (itself, quieted), in bits:
 *  constant evaluation refuses arithmetic that makes a NaN. */
template<class F> constexpr F not_finite(F x) noexcept {
  constexpr bits_t<F> quiet = bits_t<F>(1) << (ieee<F>::mantissa_bits - 1);
  return is_nan(x) ? from_bits<F>(to_bits(x) | quiet) : std::numeric_limits<F>::quiet_NaN();
}

constexpr double flip_sign(double v, std::uint64_t sign) noexcept { return from_bits<double>(to_bits(v) ^ sign); }
constexpr float flip_sign(float v, std::uint32_t sign) noexcept { return from_bits<float>(to_bits(v) ^ sign); }

// Below this |x| < π/4 needs no reduction (n would be 0): the kernels take x as it is.
inline constexpr double pio4_below = 0x1.921fb54442d18p-1;

constexpr reduced_angle reduce(double ax) noexcept {  // finite ax >= 0
  return ax < medium_limit ? reduce_medium(ax) : reduce_huge(ax);
}

// sin(r + q·π/2) for q = 0, 1, 2, 3 is sin r, cos r, −sin r, −cos r: with b = k1·r + k2 (r, 1, −r
// or −1, exactly), b + (b·z)·P(z), z = r², with P the sine's or the cosine's polynomial: one
// polynomial, no branch, the same bits as each kernel alone, except for r = −0, where the sum is
// +0 (the callers give sin(−0) = −0 themselves).
struct float_quadrant_kernel { double k1, k2, p0, p1, p2, p3, p4, padding; };  // 64 bytes: a shift indexes
inline constexpr float_quadrant_kernel float_quadrant_kernels[4] = {
    {1.0, 0.0, fs0, fs1, fs2, fs3, 0.0, 0.0}, {0.0, 1.0, fc0, fc1, fc2, fc3, fc4, 0.0},
    {-1.0, 0.0, fs0, fs1, fs2, fs3, 0.0, 0.0}, {0.0, -1.0, fc0, fc1, fc2, fc3, fc4, 0.0}};

/** sin(r + q·π/2) of the reduced float argument (cos x is q + 1). */
constexpr double sin_float_placed(double r, std::uint32_t q) noexcept {
  const float_quadrant_kernel& k = float_quadrant_kernels[q & 3u];
  const double z = r * r, w = z * z, b = r * k.k1 + k.k2;
  return b + b * z * ((k.p0 + z * k.p1) + w * ((k.p2 + z * k.p3) + w * k.p4));
}

/** sin r and cos r of the reduced float argument at once, for sincos and tan, which need both:
 *  the sine's and the cosine's rows of float_quadrant_kernels with their constants folded (b = r
 *  and b = 1, p4 = 0 for the sine), so the same bits as sin_float_placed for q = 0 and 1; the
 *  other quadrants only negate (exactly), which float_placed_both does in the bits, without the
 *  table loads. */
struct float_sin_cos { double sin, cos; };
constexpr float_sin_cos float_kernels_both(double r) noexcept {
  const double z = r * r, w = z * z;
  return {r + r * z * ((fs0 + z * fs1) + w * (fs2 + z * fs3)), 1.0 + z * ((fc0 + z * fc1) + w * ((fc2 + z * fc3) + w * fc4))};
}
/** {sin, cos}(r + q·π/2) of the reduced float argument: place_in_quadrant of the two kernels. */
constexpr sincos_result<double> float_placed_both(double r, std::uint32_t q) noexcept {
  const float_sin_cos k = float_kernels_both(r);
  return place_in_quadrant(k.sin, k.cos, q, 0);
}
/** tan(r + q·π/2) = sin r / cos r for q even, −(cos r / sin r) for q odd: the same bits as the
 *  quotient of the placed kernels ((−s)/(−c) = s/c and c/(−s) = (−c)/s = −(c/s) exactly). */
constexpr double float_tan_placed(double r, std::uint32_t q) noexcept {
  const float_sin_cos k = float_kernels_both(r);
  const std::uint64_t odd = std::uint64_t(0) - (q & 1u), s = to_bits(k.sin), c = to_bits(k.cos);
  const double t = from_bits<double>((s & ~odd) | (c & odd)) / from_bits<double>((c & ~odd) | (s & odd));
  return from_bits<double>(to_bits(t) ^ (odd & sign_mask<double>));
}

// The float functions off their common case |x| < 1.5·2^16, out of line so that the common case
// inlines small: ±inf and NaN, and Payne–Hanek in integers for every finite |x| >= 1.5·2^16 (one
// path without a branch on the magnitude, which random inputs mispredict; its float results equal
// those of the Cody–Waite reduction with three constants that served below 2^28 before, checked
// over all floats).
constexpr reduced_float reduce_float_long(float x) noexcept {  // finite |x| >= short_limit_float
  return reduce_float_huge(x);
}
[[gnu::noinline]] constexpr float sin_float_long(float x) noexcept {
  if (!is_finite(x)) return not_finite(x);
  const reduced_float r = reduce_float_long(x);
  return float(sin_float_placed(r.r, r.quadrant));
}
[[gnu::noinline]] constexpr float cos_float_long(float x) noexcept {
  if (!is_finite(x)) return not_finite(x);
  const reduced_float r = reduce_float_long(x);
  return float(sin_float_placed(r.r, r.quadrant + 1u));
}
[[gnu::noinline]] constexpr sincos_result<float> sincos_float_long(float x) noexcept {
  if (!is_finite(x)) return {not_finite(x), not_finite(x)};
  const reduced_float r = reduce_float_long(x);
  const sincos_result<double> v = float_placed_both(r.r, r.quadrant);
  return {float(v.sin), float(v.cos)};
}
[[gnu::noinline]] constexpr float tan_float_long(float x) noexcept {
  if (!is_finite(x)) return not_finite(x);
  const reduced_float r = reduce_float_long(x);
  return float(float_tan_placed(r.r, r.quadrant));
}

}  // namespace detail

// double ---------------------------------------------------------------------------------------

/** sin x and cos x from one argument reduction, the same bits as sin(x) and cos(x).
 *  x = n·π/2 + r (Cody–Waite, or Payne–Hanek for |x| >= 2^20·π/2), r as a double-double; minimax
 *  kernels for sin r and cos r (fdlibm's coefficients, the large term added exactly), placed by
 *  n mod 4. sincos(±0) = {±0, 1}; ±inf and NaN give NaN. Example: `auto [s, c] = sincos(0.5);` */
[[gnu::always_inline]] constexpr sincos_result<double> sincos(double x) noexcept {
  const std::uint64_t sign = detail::to_bits(x) & detail::sign_mask<double>;
  const double ax = detail::abs(x);
  if (ax < detail::pio4_below) return {detail::flip_sign(detail::sin_kernel(ax, 0.0), sign), detail::cos_kernel(ax, 0.0)};
  if (!detail::is_finite(x)) return {detail::not_finite(x), detail::not_finite(x)};
  const detail::reduced_angle r = detail::reduce(ax);
  return detail::place_in_quadrant(detail::sin_kernel(r.hi, r.lo), detail::cos_kernel(r.hi, r.lo), r.quadrant, sign);
}

/** sin x, within 1 ulp, the same bits as sincos(x).sin but with one kernel. sin(±0) = ±0,
 *  sin(±inf) = NaN. Example: `sin(1.0)`. */
[[gnu::always_inline]] constexpr double sin(double x) noexcept {
  const std::uint64_t sign = detail::to_bits(x) & detail::sign_mask<double>;
  const double ax = detail::abs(x);
  if (ax < detail::pio4_below) return detail::flip_sign(detail::sin_kernel(ax, 0.0), sign);
  if (!detail::is_finite(x)) return detail::not_finite(x);
  const detail::reduced_angle r = detail::reduce(ax);
  const double v = (r.quadrant & 1u) != 0 ? detail::cos_kernel(r.hi, r.lo) : detail::sin_kernel(r.hi, r.lo);
  return detail::flip_sign(v, detail::quadrant_sign<std::uint64_t>(r.quadrant) ^ sign);
}

/** cos x, within 1 ulp, the same bits as sincos(x).cos: sin(r + (n + 1)·π/2). cos(±0) = 1,
 *  cos(±inf) = NaN. Example: `cos(1.0)`. */
[[gnu::always_inline]] constexpr double cos(double x) noexcept {
  const double ax = detail::abs(x);
  if (ax < detail::pio4_below) return detail::cos_kernel(ax, 0.0);
  if (!detail::is_finite(x)) return detail::not_finite(x);
  const detail::reduced_angle r = detail::reduce(ax);
  const double v = (r.quadrant & 1u) != 0 ? detail::sin_kernel(r.hi, r.lo) : detail::cos_kernel(r.hi, r.lo);
  return detail::flip_sign(v, detail::quadrant_sign<std::uint64_t>(r.quadrant + 1u));
}

/** tan x, within 1 ulp: x = n·π/2 + r as for sincos, then tan r (n even) or −1/tan r (n odd) by
 *  a kernel with fdlibm's coefficients, finite near odd multiples of π/2. tan(±0) = ±0,
 *  tan(±inf) = NaN. Example: `tan(1.0)`. */
[[gnu::always_inline]] constexpr double tan(double x) noexcept {
  const std::uint64_t sign = detail::to_bits(x) & detail::sign_mask<double>;
  if (detail::abs(x) < detail::pio4_below) return detail::flip_sign(detail::tan_kernel(detail::abs(x), 0.0, false), sign);
  if (!detail::is_finite(x)) return detail::not_finite(x);
  const detail::reduced_angle r = detail::reduce(detail::abs(x));
  return detail::flip_sign(detail::tan_kernel(r.hi, r.lo, (r.quadrant & 1u) != 0), sign);
}

// float ----------------------------------------------------------------------------------------
// The common case |x| < 1.5·2^16, in comparisons (false for NaN; constant evaluation refuses
// arithmetic on a NaN), inline; the rest out of line.

/** sin x and cos x of a float, the same bits as sin(x) and cos(x): reduced in double (Cody–Waite
 *  below 1.5·2^16, else Payne–Hanek), minimax polynomials of degree 9 and 10 in double, rounded once.
 *  sincos(±0) = {±0, 1}; ±inf and NaN give NaN. */
[[gnu::always_inline]] constexpr sincos_result<float> sincos(float x) noexcept {
  const double d = double(x);
  if (!(d < detail::short_limit_float && d > -detail::short_limit_float)) return detail::sincos_float_long(x);
  const detail::reduced_float r = detail::reduce_float_short(d);
  const sincos_result<double> v = detail::float_placed_both(r.r, r.quadrant);
  const float s = float(v.sin);
  return {x == 0.0f ? x : s, float(v.cos)};
}

/** sin x of a float, within 1 ulp, the same bits as sincos(x).sin. sin(±0) = ±0, sin(±inf) = NaN. */
[[gnu::always_inline]] constexpr float sin(float x) noexcept {
  const double d = double(x);
  if (!(d < detail::short_limit_float && d > -detail::short_limit_float)) return detail::sin_float_long(x);
  const detail::reduced_float r = detail::reduce_float_short(d);
  const float s = float(detail::sin_float_placed(r.r, r.quadrant));
  return x == 0.0f ? x : s;  // sin(−0) = −0, which the kernel makes +0
}

/** cos x of a float, within 1 ulp, the same bits as sincos(x).cos. cos(±0) = 1, cos(±inf) = NaN. */
[[gnu::always_inline]] constexpr float cos(float x) noexcept {
  const double d = double(x);
  if (!(d < detail::short_limit_float && d > -detail::short_limit_float)) return detail::cos_float_long(x);
  const detail::reduced_float r = detail::reduce_float_short(d);
  return float(detail::sin_float_placed(r.r, r.quadrant + 1u));
}

/** tan x of a float, within 1 ulp: sin x / cos x in double with the float kernels (sin r / cos r,
 *  or −cos r / sin r for n odd), one division, rounded once. tan(±0) = ±0, tan(±inf) = NaN. */
[[gnu::always_inline]] constexpr float tan(float x) noexcept {
  const double d = double(x);
  if (!(d < detail::short_limit_float && d > -detail::short_limit_float)) return detail::tan_float_long(x);
  const detail::reduced_float r = detail::reduce_float_short(d);
  const float t = float(detail::float_tan_placed(r.r, r.quadrant));
  return x == 0.0f ? x : t;
}

}  // namespace hamilton::math
