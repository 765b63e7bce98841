// hamilton/math/hypot.hpp: hypot(x, y) = √(x² + y²) for float and double, constexpr, without
// overflow or underflow, within 1 ulp, the same bits at compile time and at run time.
// Layer 3: standard headers and math/ only.
#pragma once

#include "detail/fp.hpp"
#include "sqrt.hpp"

namespace hamilton::math {

/** √(x² + y²) without intermediate overflow or underflow, within 1 ulp (nearly always correctly
 *  rounded). Method: Borges, "An Improved Algorithm for hypot(a, b)" (arXiv:1904.09481, 2019):
 *  operands scaled by 2^∓600 when large or tiny, h = √(x² + y²) rounded, then one Newton step
 *  h − (h² − x² − y²)/(2h) with the residual computed without cancellation and without FMA.
 *  hypot(±inf, y) = +inf even for a NaN y; otherwise a NaN gives NaN; hypot(x, ±0) = |x|. */
constexpr double hypot(double x, double y) noexcept {
  using namespace detail;
  if (is_inf(x) || is_inf(y)) return std::numeric_limits<double>::infinity();
  if (is_nan(x) || is_nan(y)) return is_nan(x) ? x : y;  // no arithmetic on a NaN (Clang refuses it)
  double a = abs(x), b = abs(y);
  if (a < b) { const double t = a; a = b; b = t; }
  if (b == 0.0 || b < a * 0x1p-27) return a;  // b/a < 2^-27: √(a² + b²) rounds to a
  double scale = 1.0;
  if (a > 0x1p450) a *= 0x1p-600, b *= 0x1p-600, scale = 0x1p600;        // exact: b > 2^423
  else if (b < 0x1p-450) a *= 0x1p600, b *= 0x1p600, scale = 0x1p-600;   // exact: a < 2^-423
  // h = √(a² + b²) rounded, then one Newton step h − (h² − a² − b²)/(2h), where the residual is
  // written (Borges) from δ = h − b (exact when h ≤ 2b) or δ = h − a (exact: a ≤ h ≤ √2 a) as
  // a(2δ − a) + δ(δ − 2(a − b)) or 2δ(a − 2b) + (4δ − b)b + δ², so that no term cancels badly
  const double h = math::sqrt(a * a + b * b);
  const double d1 = h - b, r1 = a * (2.0 * d1 - a) + (d1 - 2.0 * (a - b)) * d1;  // for h ≤ 2b
  const double d2 = h - a, r2 = 2.0 * d2 * (a - 2.0 * b) + ((4.0 * d2 - b) * b + d2 * d2);
  const double residual = h <= 2.0 * b ? r1 : r2;  // both computed: a select, not a branch
  const double r = h - residual / (2.0 * h);
  // An overflow to inf is written out: GCC refuses one in constant evaluation
  if (scale > 1.0 && r >= 0x1p424) return std::numeric_limits<double>::infinity();
  return r * scale;
}

/** √(x² + y²) for float, within 1 ulp: in double, where x² and y² are exact and cannot overflow,
 *  the sum and the square root each round once, then rounded to float. Special cases as above. */
constexpr float hypot(float x, float y) noexcept {
  if (detail::is_inf(x) || detail::is_inf(y)) return std::numeric_limits<float>::infinity();
  if (detail::is_nan(x) || detail::is_nan(y)) return detail::is_nan(x) ? x : y;
  const double a = x, b = y;
  return float(math::sqrt(a * a + b * b));
}

}  // namespace hamilton::math
