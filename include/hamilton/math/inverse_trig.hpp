// hamilton/math/inverse_trig.hpp: atan, atan2, asin and acos for float and double, constexpr,
// within 1 ulp, the same bits at compile time and at run time.
// Layer 3: standard headers and math/ only.
#pragma once

#include <limits>

#include "detail/fp.hpp"
#include "sqrt.hpp"

namespace hamilton::math {

namespace detail {

// π, π/2 and π/4 rounded to double and the rest (the values of fdlibm's pi, pi_lo, pio2_hi, pio2_lo).
inline constexpr double pi_hi = 0x1.921fb54442d18p+1, pi_lo = 0x1.1a62633145c07p-53;
inline constexpr double half_pi_hi = 0x1.921fb54442d18p+0, half_pi_lo = 0x1.1a62633145c07p-54;
inline constexpr double quarter_pi_hi = 0x1.921fb54442d18p-1;

// atan(u) ≈ u − u·P(u²) for |u| ≤ 7/16: fdlibm's odd degree-23 polynomial (see atan_parts),
// P(z) by Estrin's scheme.
constexpr double atan_polynomial(double z) noexcept {
  const double z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const double c01 = 0x1.555555555550dp-2 + z * -0x1.999999998ebc4p-3;
  const double c23 = 0x1.24924920083ffp-3 + z * -0x1.c71c6fe231671p-4;
  const double c45 = 0x1.745cdc54c206ep-4 + z * -0x1.3b0f2af749a6dp-4;
  const double c67 = 0x1.10d66a0d03d51p-4 + z * -0x1.dde2d52defd9ap-5;
  const double c89 = 0x1.97b4b24760debp-5 + z * -0x1.2b4442c6a6c2fp-5;
  const double c10 = 0x1.0ad3ae322da11p-6;
  return z * (((c01 + z2 * c23) + z4 * (c45 + z2 * c67)) + z8 * (c89 + z2 * c10));
}
// atan(u) for |u| ≤ 7/16, u − u·P(u²), within an ulp (to_axis_angle's reduced argument).
constexpr double atan_reduced(double u) noexcept { return u - u * atan_polynomial(u * u); }

// atan(t) for finite t ≥ 0 as hi + lo, |lo| ≤ ulp(hi), plus `correction` (an error of t times
// atan'(t), which atan2 uses for the rounding of y/x). Method and coefficients from fdlibm's
// s_atan.c (Sun Microsystems, 1993): t is reduced by atan(t) = atan(c) + atan((t − c)/(1 + ct))
// for c = 0, 1/2, 1, 3/2, inf (breakpoints 7/16, 11/16, 19/16, 39/16), atan(c) stored as hi + lo,
// where t − c is exact; then atan(u) = u − u·P(u²) with an odd minimax polynomial of degree 23
// (relative error < 2^-57.6 on |u| ≤ 7/16, as we measured), evaluated by Estrin's scheme.
constexpr two_term<double> atan_parts(double t, double correction) noexcept {
  double u, hi, lo;
  if (t < 0.4375) u = t, hi = 0.0, lo = 0.0;
  else if (t < 0.6875) u = (2.0 * t - 1.0) / (2.0 + t), hi = 0x1.dac670561bb4fp-2, lo = 0x1.a2b7f222f65e2p-56;
  else if (t < 1.1875) u = (t - 1.0) / (t + 1.0), hi = quarter_pi_hi, lo = 0x1.1a62633145c07p-55;
  else if (t < 2.4375) u = (t - 1.5) / (1.0 + 1.5 * t), hi = 0x1.f730bd281f69bp-1, lo = 0x1.007887af0cbbdp-56;
  else u = -1.0 / t, hi = half_pi_hi, lo = half_pi_lo;
  const double p = atan_polynomial(u * u);
  const double tail = (u * p - lo) - correction;
  const two_term<double> h = fast_two_sum(hi, u);  // |u| < 0.45 hi, or hi = 0
  return {h.hi, h.lo - tail};
}

// asin(√z)/√z − 1 ≈ z·R(z) on 0 ≤ z ≤ 1/4: fdlibm's e_asin.c rational pS/qS (Sun Microsystems,
// 1993; its stated bound 2^-58.75, we measured 2^-59.9).
constexpr double asin_rational(double z) noexcept {
  const double p = z * (0x1.5555555555555p-3 + z * (-0x1.4d61203eb6f7dp-2 + z * (0x1.9c1550e884455p-3 +
                   z * (-0x1.48228b5688f3bp-5 + z * (0x1.9efe07501b288p-11 + z * 0x1.23de10dfdf709p-15)))));
  const double q = 1.0 + z * (-0x1.33a271c8a2d4bp+1 + z * (0x1.02ae59c598ac8p+1 +
                   z * (-0x1.6066c1b8d0159p-1 + z * 0x1.3b8c5b12e9282p-4)));
  return p / q;
}

// s with its low 32 bits cleared, so that s_hi² is exact
constexpr double high_half(double s) noexcept {
  return from_bits<double>(to_bits(s) & 0xffffffff00000000u);
}

// 1.0 if the sign bit of x is set, else 0.0: arithmetic, so that compilers do not branch on it
constexpr double sign_as_one(double x) noexcept { return double(to_bits(x) >> 63); }

// atan2 of finite |y|, |x| > 0 with 2^-60 ≤ |y/x| ≤ 2^60, both scaled into [2^-960, 2^960], as
// atan(t) for t = y/x rounded, corrected by the exact rounding error of t; x < 0 gives π − atan(t).
constexpr double atan2_main(double ay, double ax, double x) noexcept {
  const double t = ay / ax;
  const two_term<double> tx = two_product(t, ax);              // t·ax exactly
  const double correction = ((ay - tx.hi) - tx.lo) / (ax + t * ay);  // (ay/ax − t)/(1 + t²)
  const two_term<double> a = atan_parts(t, correction);
  // x > 0: a.hi + a.lo; x < 0: (π − a.hi) + (π_lo − a.lo), with π − a.hi exact as a pair (no branch)
  const double k = sign_as_one(x), sign = 1.0 - 2.0 * k;
  const two_term<double> d = fast_two_sum(k * pi_hi, sign * a.hi);
  return d.hi + ((d.lo + k * pi_lo) + sign * a.lo);
}

// The float functions compute in double with shorter polynomials, then round once.
// tan(π/8) and tan(3π/8), rounded, bound the reduction |u| ≤ tan(π/8) of atan for float.
inline constexpr double tan_pi_8 = 0x1.a827999fcef32p-2, tan_3pi_8 = 0x1.3504f333f9de6p+1;

// atan(u) ≈ u + u·z·P(z), z = u², |u| ≤ tan(π/8): a degree-5 minimax P for the relative
// error of atan, |error| < 2^-35.3 (coefficients computed for hamilton with the Remez algorithm).
constexpr double atan_float_kernel(double u) noexcept {
  const double z = u * u;
  const double p = -0x1.555554c604107p-2 + z * (0x1.999918a05d305p-3 + z * (-0x1.247eda4dcaf08p-3 +
                   z * (0x1.c463fc0b3bf59p-4 + z * (-0x1.5b30200cc0673p-4 + z * 0x1.84a1eeffaab74p-5))));
  return u + u * z * p;
}

// asin(s) ≈ s + s·z·P(z), z = s², 0 ≤ z ≤ 1/4: a degree-6 minimax P for the relative error,
// |error| < 2^-35.8 (coefficients computed for hamilton with the Remez algorithm).
constexpr double asin_float_kernel(double s, double z) noexcept {
  // Estrin's scheme: a dependency chain of four multiplications and additions instead of Horner's
  // seven; every float result of asin and acos is the same as with Horner's (checked over all floats)
  const double z2 = z * z, z4 = z2 * z2;
  const double p01 = 0x1.55555605cd59fp-3 + z * 0x1.3332aa05fb3f0p-4, p23 = 0x1.6ddabff6b303fp-5 + z * 0x1.ed5d167bbee43p-6,
               p45 = 0x1.931fa0e036550p-6 + z * 0x1.ec24397e0c6acp-8;
  const double p = (p01 + z2 * p23) + z4 * (p45 + z2 * 0x1.1bd297912180ap-5);
  return s + s * z * p;
}

}  // namespace detail

/** The arc tangent of x, in [−π/2, π/2], within 1 ulp.
 *  Method: fdlibm's reduction to |u| ≤ 7/16 by atan(c) + atan((t − c)/(1 + ct)),
 *  c ∈ {1/2, 1, 3/2, inf}, and an odd degree-23 minimax polynomial.
 *  atan(±0) is ±0, atan(±inf) is ±π/2 (rounded), NaN stays. */
constexpr double atan(double x) noexcept {
  if (detail::is_nan(x)) return x;  // no arithmetic on a NaN: Clang refuses it in constant evaluation
  const double t = detail::abs(x);
  if (t < 0x1p-27) return x;  // atan(x) = x(1 − x²/3 ...) rounds to x
  if (t > 0x1p53) return detail::copy_sign(detail::half_pi_hi, x);  // π/2 − 1/t rounds to π/2; inf
  const detail::two_term<double> a = detail::atan_parts(t, 0.0);
  return detail::copy_sign(a.hi + a.lo, x);
}

/** The arc tangent of x for float, within 1 ulp. Method: in double, u = x, (x − 1)/(x + 1) or
 *  −1/x (|u| ≤ tan(π/8)) and atan(x) = 0, π/4 or π/2 plus u + u·z·P(z), rounded once to float. */
constexpr float atan(float x) noexcept {
  using namespace detail;
  if (is_nan(x)) return x;
  const double t = abs(double(x));
  // Above 2^26, π/2 − 1/t is within 2^-26 of π/2, which is 2^-25.9 above the midpoint below π/2
  // rounded to float: the result is π/2 rounded (as the polynomial makes it), without the division
  if (t > 0x1p26) return float(copy_sign(half_pi_hi, double(x)));  // also inf
  double u, base;
  if (t <= tan_pi_8) u = t, base = 0.0;
  else if (t <= tan_3pi_8) u = (t - 1.0) / (t + 1.0), base = quarter_pi_hi;
  else u = -1.0 / t, base = half_pi_hi;
  return float(copy_sign(base + atan_float_kernel(u), double(x)));
}

/** The angle of the point (x, y) from the positive x axis, in [−π, π], within 1 ulp.
 *  Method: atan(|y/x|) with the rounding error of |y/x| fed back as a correction, π − atan for x < 0,
 *  |y/x| beyond 2^±60 answered directly; large or tiny operands are scaled by 2^∓600 first.
 *  Special cases as C Annex F: atan2(±0, +0) = ±0, atan2(±0, −0) = ±π, atan2(±y, 0) = ±π/2,
 *  atan2(±y, −inf) = ±π, atan2(±y, +inf) = ±0, atan2(±inf, x) = ±π/2, atan2(±inf, +inf) = ±π/4,
 *  atan2(±inf, −inf) = ±3π/4; a NaN operand gives NaN. */
constexpr double atan2(double y, double x) noexcept {
  using namespace detail;
  if (is_nan(x) || is_nan(y)) return is_nan(x) ? x : y;
  double ay = abs(y), ax = abs(x);
  const bool x_negative = sign_bit(x);
  double r;
  if (is_inf(ay) || is_inf(ax)) {
    if (!is_inf(ax)) r = half_pi_hi;
    else if (!is_inf(ay)) r = x_negative ? pi_hi : 0.0;
    else r = x_negative ? 3.0 * quarter_pi_hi : quarter_pi_hi;  // 3·(π/4 rounded) rounds to 3π/4
  } else if (ay == 0.0) {
    r = x_negative ? pi_hi : 0.0;
  } else if (ax == 0.0 || ay * 0x1p-60 > ax) {  // atan2 = π/2 ∓ |x/y| rounds to π/2
    r = half_pi_hi;
  } else if (ay < ax * 0x1p-60) {  // atan(t) = t(1 − t²/3) rounds to t; π − t rounds to π
    r = x_negative ? pi_hi : ay / ax;
  } else {
    if (ax > 0x1p960 || ay > 0x1p960) ax *= 0x1p-600, ay *= 0x1p-600;  // exact: both > 2^900
    else if (ax < 0x1p-960 || ay < 0x1p-960) ax *= 0x1p600, ay *= 0x1p600;  // exact: both < 2^-900
    r = atan2_main(ay, ax, x);
  }
  return copy_sign(r, y);
}

/** atan2 for float, within 1 ulp. Method: in double (no scaling: |y/x| is within 2^±277),
 *  u = y/x, (y − x)/(y + x) or −x/y, each exact but for the one division, then as atan;
 *  π − that for x < 0. Special cases (zeros, infinities, NaN) as the double atan2. */
[[gnu::always_inline]] constexpr float atan2(float y, float x) noexcept {
  using namespace detail;
  if (is_nan(x) || is_nan(y)) return is_nan(x) ? x : y;
  if (is_inf(x) || is_inf(y) || y == 0.0f || x == 0.0f) return float(atan2(double(y), double(x)));
  const double ay = abs(double(y)), ax = abs(double(x));
  double u, base;
  if (ay <= ax * tan_pi_8) u = ay / ax, base = 0.0;
  else if (ay <= ax * tan_3pi_8) u = (ay - ax) / (ay + ax), base = quarter_pi_hi;
  else u = -ax / ay, base = half_pi_hi;
  const double k = sign_as_one(double(x));  // x < 0: π − atan
  const double r = k * pi_hi + (1.0 - 2.0 * k) * (base + atan_float_kernel(u));
  return float(copy_sign(r, double(y)));
}

/** The arc sine of x, in [−π/2, π/2], within 1 ulp.
 *  Method (fdlibm's e_asin.c): x + x·z·R(z), z = x², for |x| < 1/2; otherwise
 *  π/2 − 2 asin(s), s = √z, z = (1 − |x|)/2, with s = head + c, a 21-bit head and the correction
 *  c = (z − head²)/(s + head), so that π/2 − 2·head is exact. asin(±0) = ±0,
 *  asin(±1) = ±π/2 rounded, |x| > 1 gives NaN, NaN stays. */
constexpr double asin(double x) noexcept {
  using namespace detail;
  const double ax = abs(x);
  if (!(ax < 1.0)) {
    if (ax == 1.0) return copy_sign(half_pi_hi, x);
    return is_nan(x) ? x : std::numeric_limits<double>::quiet_NaN();
  }
  if (ax < 0.5) {
    if (ax < 0x1p-27) return x;  // asin(x) = x(1 + x²/6 ...) rounds to x
    return x + x * asin_rational(x * x);
  }
  // π/2 − 2(head + c + s·z·R(z)), where π/2 − 2·head is exact (head has 21 bits, the difference
  // is in [0.57, π/2] and a multiple of 2^-52) and the rest is small
  const double z = (1.0 - ax) * 0.5;  // exact
  const double s = sqrt_of_positive(z), head = high_half(s), c = (z - head * head) / (s + head);
  const double result = (half_pi_hi - 2.0 * head) + (half_pi_lo - 2.0 * (c + s * asin_rational(z)));
  return copy_sign(result, x);
}

/** The arc sine of x for float, within 1 ulp. Method: in double, s + s·z·P(z) with s = |x|,
 *  z = x² for |x| < 1/2, else π/2 − 2 asin(√z), z = (1 − |x|)/2; rounded once to float. */
constexpr float asin(float x) noexcept {
  using namespace detail;
  const double ax = abs(double(x));
  if (!(ax <= 1.0)) return is_nan(x) ? x : std::numeric_limits<float>::quiet_NaN();
  double r;
  if (ax < 0.5) {
    r = asin_float_kernel(ax, ax * ax);
  } else {
    const double z = (1.0 - ax) * 0.5;
    r = half_pi_hi - 2.0 * asin_float_kernel(sqrt_of_positive(z), z);
  }
  return float(copy_sign(r, double(x)));
}

/** The arc cosine of x, in [0, π], within 1 ulp.
 *  Method (fdlibm's e_acos.c): π/2 − (x + x·z·R(z)) for |x| < 1/2; for |x| ≥ 1/2,
 *  2 asin(√z), z = (1 − |x|)/2, as 2(head + c + s·z·R(z)) with s = √z = head + c as in asin
 *  (so acos near 1 keeps its relative accuracy), and π minus that for x < 0 (near −1, close to π).
 *  acos(1) = +0, acos(−1) = π rounded, |x| > 1 gives NaN, NaN stays. */
constexpr double acos(double x) noexcept {
  using namespace detail;
  const double ax = abs(x);
  if (!(ax < 1.0)) {
    if (x == 1.0) return 0.0;
    if (x == -1.0) return pi_hi;
    return is_nan(x) ? x : std::numeric_limits<double>::quiet_NaN();
  }
  if (ax < 0.5) {  // π/2 − x exactly as a pair, then the small rest
    if (ax < 0x1p-57) return half_pi_hi;
    const two_term<double> d = fast_two_sum(half_pi_hi, -x);
    return d.hi + ((d.lo + half_pi_lo) - x * asin_rational(x * x));
  }
  const double z = (1.0 - ax) * 0.5;  // exact
  const double s = sqrt_of_positive(z), head = high_half(s), c = (z - head * head) / (s + head);
  const double rest = c + s * asin_rational(z);  // 2 asin(√z) = 2(head + rest)
  // x > 0: 2·head + 2·rest; x < 0: (π − 2·head) + (π_lo − 2·rest), π − 2·head exact (no branch)
  const double k = sign_as_one(x), two = 2.0 - 4.0 * k;
  return (k * pi_hi + two * head) + (k * pi_lo + two * rest);
}

/** The arc cosine of x for float, within 1 ulp. Method: in double, π/2 − asin(x) for |x| < 1/2,
 *  else 2 asin(√z), z = (1 − |x|)/2, or π minus that for x < 0, with the kernel of asin. */
constexpr float acos(float x) noexcept {
  using namespace detail;
  const double ax = abs(double(x));
  if (!(ax <= 1.0)) return is_nan(x) ? x : std::numeric_limits<float>::quiet_NaN();
  if (ax < 0.5) return float(half_pi_hi - copy_sign(asin_float_kernel(ax, ax * ax), double(x)));
  const double z = (1.0 - ax) * 0.5;
  const double a = 2.0 * asin_float_kernel(sqrt_of_positive(z), z);
  return float(sign_as_one(double(x)) * pi_hi + copy_sign(a, double(x)));  // π − a for x < 0
}

}  // namespace hamilton::math
