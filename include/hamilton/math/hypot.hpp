// hamilton/math/hypot.hpp: hypot(x, y) = √(x² + y²) for float and double, constexpr, without
// overflow or underflow, within 1 ulp, the same bits at compile time and at run time.
// Layer 3: standard headers and math/ only.
#pragma once

#include <cstdint>
#include <limits>

#include "detail/fp.hpp"
#include "sqrt.hpp"

namespace hamilton::math {

namespace detail {

// √(a² + b²) as h + correction for a ≥ b > 0 with a ≤ 2^450, b ≥ 2^-450, b/a ≥ 2^-27: h rounded,
// then one Newton step h − (h² − a² − b²)/(2h), where the residual is written (Borges) from
// δ = h − b (exact when h ≤ 2b) or δ = h − a (exact: a ≤ h ≤ √2 a) as a(2δ − a) + δ(δ − 2(a − b))
// or 2δ(a − 2b) + (4δ − b)b + δ², so that no term cancels badly. The two forms behind a branch:
// computing both and selecting one without a branch was 1.5× slower where the branch is predicted
// (and 2× faster on inputs that mispredict it, where the branch is still faster than the C library).
[[gnu::always_inline]] constexpr two_term<double> hypot_parts(double a, double b) noexcept {
  const double h = sqrt_of_positive(a * a + b * b);
  double residual;
  if (h <= 2.0 * b) {
    const double d1 = h - b;
    residual = a * (2.0 * d1 - a) + (d1 - 2.0 * (a - b)) * d1;
  } else {
    const double d2 = h - a;
    residual = 2.0 * d2 * (a - 2.0 * b) + ((4.0 * d2 - b) * b + d2 * d2);
  }
  return {h, -residual / (2.0 * h)};
}

// hypot off the common case: inf, NaN, 0, b/a < 2^-27, or operands to scale by 2^∓600 (out of
// line, so that compilers inline the common case into loops)
[[gnu::cold, gnu::noinline]] constexpr double hypot_uncommon(double x, double y, double a, double b) noexcept {
  if (is_inf(x) || is_inf(y)) return std::numeric_limits<double>::infinity();
  if (is_nan(x) || is_nan(y)) return is_nan(x) ? x : y;  // no arithmetic on a NaN (Clang refuses it)
  if (b == 0.0 || b < a * 0x1p-27) return a;  // b/a < 2^-27: √(a² + b²) rounds to a
  if (a > 0x1p450) {  // exact scaling: b > 2^423
    const two_term<double> h = hypot_parts(a * 0x1p-600, b * 0x1p-600);
    const double r = h.hi + h.lo;
    // An overflow to inf is written out: GCC refuses one in constant evaluation
    return r >= 0x1p424 ? std::numeric_limits<double>::infinity() : r * 0x1p600;
  }
  const two_term<double> h = hypot_parts(a * 0x1p600, b * 0x1p600);  // exact: a < 2^-423
  if (h.hi >= 0x1p-422) return (h.hi + h.lo) * 0x1p-600;
  // A subnormal result: h + correction rounded once, to the multiples of 2^-1074 · 2^600
  const double grid = 0x1p-474, h_rounded = (h.hi + 0x1p-422) - 0x1p-422;
  const double rest = (h.hi - h_rounded) + h.lo;
  const double q = rest > 0.5 * grid ? h_rounded + grid : rest < -0.5 * grid ? h_rounded - grid : h_rounded;
  return q * 0x1p-600;
}

}  // namespace detail

/** √(x² + y²) without intermediate overflow or underflow, within 1 ulp (nearly always correctly
 *  rounded). Method: Borges, "An Improved Algorithm for hypot(a, b)" (arXiv:1904.09481, 2019):
 *  operands scaled by 2^∓600 when large or tiny, h = √(x² + y²) rounded, then one Newton step
 *  h − (h² − x² − y²)/(2h) with the residual computed without cancellation and without FMA;
 *  a subnormal result is rounded once. hypot(±inf, y) = +inf even for a NaN y; otherwise a NaN
 *  gives NaN; hypot(x, ±0) = |x|. */
[[gnu::always_inline]] constexpr double hypot(double x, double y) noexcept {
  using namespace detail;
  // a = max(|x|, |y|), b = min: ordered as integers (NaN above inf), which compilers do not
  // turn into a slow vector shuffle
  const bits_t<double> bx = to_bits(x) & ~sign_mask<double>, by = to_bits(y) & ~sign_mask<double>;
  const bits_t<double> ba = bx < by ? by : bx, bb = bx < by ? bx : by;
  const double a = from_bits<double>(ba), b = from_bits<double>(bb);
  // One test for the common case (false for inf, NaN and 0; b/a < 2^-27 goes out too, as its
  // answer a is quicker than the square root)
  if (!(ba <= to_bits(0x1p450) && bb >= to_bits(0x1p-450) && b >= a * 0x1p-27)) return hypot_uncommon(x, y, a, b);
  const two_term<double> h = hypot_parts(a, b);
  return h.hi + h.lo;
}

/** √(x² + y²) for float, within 1 ulp: in double, where x² and y² are exact and cannot overflow,
 *  the sum and the square root each round once, then rounded to float. Special cases as above. */
constexpr float hypot(float x, float y) noexcept {
  if (detail::is_inf(x) || detail::is_inf(y)) return std::numeric_limits<float>::infinity();
  if (detail::is_nan(x) || detail::is_nan(y)) return detail::is_nan(x) ? x : y;
  const double a = double(x), b = double(y);
  return float(math::sqrt(a * a + b * b));
}

}  // namespace hamilton::math
