// hamilton/detail/rotation_angle.hpp: 2 atan2(s, w) for the angle of a rotation, with one
// division. Not public API. Layer 3 detail: includes math/.
#pragma once

#include <type_traits>

#include "../math/detail/fp.hpp"
#include "../math/inverse_trig.hpp"

namespace hamilton::detail {

// 2 atan2(s, w) in [0, 2π] for s = |v| ≥ 0 and r = √(s² + w²) > 0, with one division and no
// argument reduction. With φ = atan2(s, |w|) in [0, π/2], tan(φ/2) = s/(r + |w|) (the half-angle
// identity sin φ/(1 + cos φ)), and for φ ≥ π/4 tan((π/2 − φ)/2) = |w|/(r + s): either quotient t
// is at most tan(π/8) < 7/16, where atan needs no reduction (steep: s ≥ |w|, φ ≥ π/4; at a tie
// the two quotients are the same). Then 2 atan2(s, w) is, with a = 4 atan(t): a or π − a for
// w ≥ 0, 2π − a or π + a for w < 0 (by the sign bit; s = 0 with w < 0 gives 2π, as
// atan2(0, w) = π). Without a branch: t = min(s, |w|)/(r + max(s, |w|)), the base and the sign
// of a from a table (for random inputs each choice is a coin toss, and a mispredicted
// branch costs a quarter of the whole). In double; for T = float with float's shorter polynomial,
// for the caller to round once to float. to_axis_angle's angle, and slerp's
// Ω = 2 atan2(|p − q|, |p + q|).
struct angle_base { double hi, lo, sign; };
inline constexpr angle_base twice_atan2_bases[4] = {  // [2 steep + (w < 0)]: a, 2π − a, π − a, π + a
    {0.0, 0.0, 1.0}, {2.0 * math::detail::pi_hi, 2.0 * math::detail::pi_lo, -1.0},
    {math::detail::pi_hi, math::detail::pi_lo, -1.0}, {math::detail::pi_hi, math::detail::pi_lo, 1.0}};
template<class T> constexpr double twice_atan2(double s, double w, double r) {
  namespace fp = math::detail;
  const double aw = fp::abs(w);
  const double low = s < aw ? s : aw, high = s < aw ? aw : s;  // min and max (minsd, maxsd)
  const double t = low / (r + high);
  const double a = 4.0 * (std::is_same_v<T, float> ? fp::atan_float_kernel(t) : fp::atan_reduced(t));
  const angle_base& base = twice_atan2_bases[2 * int(s >= aw) + int(fp::sign_bit(w))];
  return base.hi + (base.lo + a * base.sign);  // a · ±1: ±a exactly
}

}  // namespace hamilton::detail
