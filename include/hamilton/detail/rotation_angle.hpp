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
// is at most tan(π/8) < 7/16, where atan needs no reduction (steep: s² ≥ w², φ ≥ π/4 but for
// rounding, where both quotients are within an ulp of tan(π/8)). Then 2 atan2(s, w) is, with
// a = 4 atan(t): a or π − a for w ≥ 0, 2π − a or π + a for w < 0 (by the sign bit; s = 0 with
// w < 0 gives 2π, as atan2(0, w) = π). In double; for T = float with float's shorter polynomial, for the
// caller to round once to float. to_axis_angle's angle, and slerp's Ω = 2 atan2(|p − q|, |p + q|).
template<class T> constexpr double twice_atan2(double s, double w, double r, bool steep) {
  namespace fp = math::detail;
  const double aw = fp::abs(w);
  const double t = (steep ? aw : s) / (r + (steep ? s : aw));
  const double a = 4.0 * (std::is_same_v<T, float> ? fp::atan_float_kernel(t) : fp::atan_reduced(t));
  const bool negative = fp::sign_bit(w);
  const double base_hi = steep ? fp::pi_hi : negative ? 2.0 * fp::pi_hi : 0.0;
  const double base_lo = steep ? fp::pi_lo : negative ? 2.0 * fp::pi_lo : 0.0;
  return base_hi + (base_lo + (steep != negative ? -a : a));
}

}  // namespace hamilton::detail
