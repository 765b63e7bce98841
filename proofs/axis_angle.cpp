// Proofs for axis_angle.hpp, interpolation.hpp and normalize: rotations in floating point,
// evaluated by the compiler (Clang, which folds no math builtin, proves them constexpr).
// static_assert only.
#include <hamilton/axis_angle.hpp>
#include <hamilton/interpolation.hpp>
#include <hamilton/rotation.hpp>

#include <array>
#include <cstddef>
#include <limits>
#include <numbers>

namespace {
using namespace hamilton;
namespace fp = hamilton::math::detail;
using qd = quaternion<double>;
using vd = vec3<double>;
constexpr double pi = std::numbers::pi;

constexpr bool within_ulps(double a, double b, unsigned n) { return fp::ulp_distance(a, b) <= n; }
constexpr bool close(double a, double b, double tolerance) { return fp::abs(a - b) <= tolerance; }
constexpr bool close(const vd& a, const vd& b, double tolerance) {
  return close(a.x, b.x, tolerance) && close(a.y, b.y, tolerance) && close(a.z, b.z, tolerance);
}

// The article's setFromAxisAngle, cos(θ/2) + u sin(θ/2), in constant expressions
constexpr qd quarter_z = from_axis_angle(vd{0, 0, 5}, pi / 2);  // the axis need not be unit
static_assert(within_ulps(quarter_z.w, std::numbers::sqrt2 / 2, 1) && within_ulps(quarter_z.z, std::numbers::sqrt2 / 2, 1) &&
                  quarter_z.x == 0 && quarter_z.y == 0,
              "a quarter turn about z is (√2/2, 0, 0, √2/2) within an ulp (the double π/4 is a little short)");
static_assert(close(rotate(quarter_z, vd{1, 0, 0}), vd{0, 1, 0}, 0x1p-52), "it turns x into y: active, right-handed");
static_assert(from_axis_angle(vd{1, 0, 0}, 0.0) == qd::identity(), "no angle is the identity");
static_assert(close(from_axis_angle(vd{0, 1, 0}, pi).w, 0.0, 0x1p-52) && from_axis_angle(vd{0, 1, 0}, pi).y == 1,
              "a half turn about y is j (within an ulp of π)");
static_assert(!try_from_axis_angle(vd{0, 0, 0}, 1.0).has_value() && try_from_axis_angle(vd{1, 0, 0}, 1.0).has_value(),
              "try_from_axis_angle: nullopt for a zero axis");

// The axis: a unit one comes through exactly, any other is divided by its norm, also where that
// norm would overflow or be subnormal; an infinite or NaN one is refused (try_from_axis_angle's
// nullopt here; from_axis_angle's precondition in compile_fail/from_axis_angle_*_axis.cpp)
constexpr double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
constexpr hamilton::math::sincos_result<double> half_of_1 = hamilton::math::sincos(0.5);
static_assert(squared_norm(vd{0, 0.6, 0.8}) == 1 && from_axis_angle(vd{0, 0.6, 0.8}, 1.0) == qd{half_of_1.cos, 0, 0.6 * half_of_1.sin, 0.8 * half_of_1.sin},
              "an axis whose |axis|² rounds to 1 is taken as it is: u = axis, exactly (axis/1 is axis)");
static_assert(from_axis_angle(vd{0x3p1000, 0x4p1000, 0}, 1.0) == from_axis_angle(vd{3, 4, 0}, 1.0) &&
                  from_axis_angle(vd{0x3p-1070, 0x4p-1070, 0}, 1.0) == from_axis_angle(vd{3, 4, 0}, 1.0) &&
                  from_axis_angle(vd{0x1p1023, 0x1p1023, 0x1p1023}, 1.0) == from_axis_angle(vd{1, 1, 1}, 1.0),
              "a huge or subnormal axis gives the bits of the same direction at ordinary size (scaled by a power of two)");
static_assert(from_axis_angle(vec3<float>{0x3p100f, 0x4p100f, 0}, 1.0f) == from_axis_angle(vec3<float>{3, 4, 0}, 1.0f) &&
                  from_axis_angle(vec3<float>{0x3p-140f, 0x4p-140f, 0}, 1.0f) == from_axis_angle(vec3<float>{3, 4, 0}, 1.0f),
              "the same in float");
static_assert(fp::sign_bit(from_axis_angle(vd{-0.0, 0, 1}, 1.0).x) && !fp::sign_bit(from_axis_angle(vd{0, 0, 1}, 1.0).x) &&
                  fp::sign_bit(from_axis_angle(vd{0, 0, 1}, -1.0).x),
              "a ±0 axis component gives ±0 · sin(θ/2)");
static_assert(!try_from_axis_angle(vd{inf, 1, 0}, 1.0).has_value() && !try_from_axis_angle(vd{0, -inf, 0}, 1.0).has_value() &&
                  !try_from_axis_angle(vd{1, 0, nan}, 1.0).has_value() && !try_from_axis_angle(vd{-0.0, 0, -0.0}, 1.0).has_value() &&
                  !try_from_axis_angle(vec3<float>{std::numeric_limits<float>::infinity(), 0, 0}, 1.0f).has_value(),
              "try_from_axis_angle: nullopt for an infinite, NaN or (±)zero axis");
static_assert([] {
  for (const qd q : {from_axis_angle(vd{0, 0, 1}, nan), from_axis_angle(vd{1, 2, 3}, -inf), from_axis_angle(vd{0x1p-1070, 0, 0}, inf)})
    if (!(fp::is_nan(q.w) && fp::is_nan(q.x) && fp::is_nan(q.y) && fp::is_nan(q.z))) return false;
  return true;
}(), "a NaN or infinite angle gives four NaNs, also in constant evaluation (no arithmetic on the NaN)");
static_assert(*try_from_axis_angle(vd{1, 2, 3}, 0.7) == from_axis_angle(vd{1, 2, 3}, 0.7) &&
                  *try_from_axis_angle(vd{0x1p-1074, 0, 0}, 0.7) == from_axis_angle(vd{1, 0, 0}, 0.7),
              "try_from_axis_angle is from_axis_angle elsewhere, bit for bit");
static_assert(normalize(qd{0, 3, 0, 4}) == qd{0, 3 * 0.2, 0, 4 * 0.2} && within_ulps(normalize(qd{0, 3, 0, 4}).x, 0.6, 1) &&
                  normalize(qd{0, 0, -2, 0}) == qd{0, 0, -1, 0} && !try_normalize(qd{}).has_value(),
              "normalize is q (1/|q|), within an ulp of (0, 0.6, 0, 0.8) here; try_normalize");
static_assert(within_ulps(normalize(qd{0x1p1000, 0, 0x1p1000, 0}).y, std::numbers::sqrt2 / 2, 1), "normalize a huge quaternion");

// Samples: rotations about assorted axes by assorted angles
constexpr std::array<vd, 5> axes{{{1, 0, 0}, {0, 1, 1}, {1, 2, 3}, {-3, 0.5, 2}, {0.1, -1, 0.2}}};
constexpr std::array<double, 5> angles{{0.25, 1.0, 2.5, 3.0, 6.0}};
constexpr std::array<qd, 5> samples = [] {
  std::array<qd, 5> s{};
  for (std::size_t n = 0; n < 5; ++n) s[n] = from_axis_angle(axes[n], angles[n]);
  return s;
}();

template<class F> constexpr bool for_all_pairs(F property) {
  for (const qd& p : samples)
    for (const qd& q : samples)
      if (!property(p, q)) return false;
  return true;
}

// Round trip: to_axis_angle(from_axis_angle(u, θ)) gives back u/|u| and θ
static_assert([] {
  for (std::size_t n = 0; n < 5; ++n) {
    const axis_angle<double> back = to_axis_angle(samples[n]);
    if (!within_ulps(back.angle, angles[n], 4) || !close(back.axis, normalize(axes[n]), 4 * 0x1p-53)) return false;
  }
  return true;
}(), "to_axis_angle(from_axis_angle(u, θ)) is u/|u| and θ, within 4 ulps");
static_assert(to_axis_angle(qd::identity()).angle == 0 && to_axis_angle(qd::identity()).axis == vd{1, 0, 0},
              "the identity has angle 0 (and axis x by convention)");

// Unit norm is kept: from_axis_angle and normalize within 4 ulps of 1, a product or a slerp of
// two unit quaternions within 8 (measured over 10⁶ random cases: 3, 3, 5 and 5)
static_assert([] {
  for (const qd& p : samples)
    if (!within_ulps(norm(p), 1.0, 4)) return false;
  return true;
}(), "from_axis_angle gives |q| within 4 ulps of 1");
static_assert(for_all_pairs([](qd p, qd q) { return within_ulps(norm(p * q), 1.0, 8); }),
              "the product of unit quaternions is unit within 8 ulps");
static_assert(for_all_pairs([](qd p, qd q) { return within_ulps(norm(slerp(p, q, 0.3)), 1.0, 8); }),
              "slerp of unit quaternions is unit within 8 ulps");
static_assert(for_all_pairs([](qd p, qd q) { return within_ulps(norm(normalize(p * 3.0 + q)), 1.0, 4); }),
              "normalize gives |q| within 4 ulps of 1");

// slerp's endpoints, bit for bit, and the shorter arc
static_assert(for_all_pairs([](qd p, qd q) {
                const qd r = dot(p, q) < 0 ? -q : q;
                return slerp(p, q, 0.0) == p && slerp(p, q, 1.0) == r;
              }),
              "slerp(p, q, 0) == p and slerp(p, q, 1) == q (or −q, the shorter arc) bit for bit");
static_assert(for_all_pairs([](qd p, qd q) { return dot(slerp(p, q, 0.5), p) >= dot(p, q) * (dot(p, q) < 0 ? -1 : 1); }),
              "slerp's midpoint is nearer p than the far end: the shorter arc");
static_assert(for_all_pairs([](qd p, qd q) {
                return close(angular_distance(p, slerp(p, q, 0.25)) * 4, angular_distance(p, q), 0x1p-48);
              }),
              "slerp moves at constant angular speed: a quarter of the way is a quarter of the angle");

// Nearly equal and nearly opposite quaternions: no 0/0, no NaN
constexpr qd a = samples[2], a_near = normalize(a + qd{0, 0x1p-40, 0, 0});
static_assert(!fp::is_nan(slerp(a, a, 0.5).w) && slerp(a, a, 0.5) == a, "slerp of equal quaternions is that quaternion");
static_assert(!fp::is_nan(slerp(a, a_near, 0.5).w) && within_ulps(norm(slerp(a, a_near, 0.5)), 1.0, 8),
              "slerp of quaternions 2⁻⁴⁰ apart is finite and unit");
static_assert(!fp::is_nan(slerp(a, -a_near, 0.5).w) && dot(slerp(a, -a_near, 0.5), a) > 0.999,
              "slerp of nearly opposite quaternions takes the short way round");

// The angle between two rotations
static_assert(close(angular_distance(samples[3], samples[3]), 0, 0x1p-52) &&
                  close(angular_distance(samples[3], -samples[3]), 0, 0x1p-52),
              "q and −q are the same rotation (p̄p rounds to within an ulp of 1)");
static_assert(within_ulps(angular_distance(from_axis_angle(vd{0, 0, 1}, 0.5), from_axis_angle(vd{0, 0, 1}, 2.0)), 1.5, 4),
              "rotations about one axis are their angles' difference apart");

// angular_distance does not need unit quaternions: 2 atan2(|vec(p̄q)|, |Re(p̄q)|) does not depend
// on |p| and |q|. Non-unit, huge, tiny and subnormal inputs give the angle of their directions.
static_assert(for_all_pairs([](qd p, qd q) {
                return close(angular_distance(p * 3.0, q * 0.25), angular_distance(p, q), 4 * 0x1p-52) &&
                       close(angular_distance(p + q, q * 7.0), angular_distance(normalize(p + q), q), 4 * 0x1p-52);
              }),
              "angular_distance of non-unit quaternions is that of their normalized forms, within 4 eps");
static_assert(for_all_pairs([](qd p, qd q) { return angular_distance(p, q * 2.0) == angular_distance(p, q); }),
              "a power-of-two scale changes no bit: angular_distance(p, 2q) == angular_distance(p, q)");
static_assert(for_all_pairs([](qd p, qd q) {
                return angular_distance(p * 0x1p1000, q * 0x1p-1000) == angular_distance(p, q) &&
                       angular_distance(p * 0x1p-1060, q * 0x1p1020) == angular_distance(p * 0x1p-1060 * 0x1p1000 * 0x1p60, q);
              }),
              "huge, tiny and subnormal p and q (p̄q would overflow or underflow) give the angle of their directions");
static_assert(angular_distance(qd{1, -0.0, 0, -0.0}, qd{-1, 0, -0.0, 0}) == 0 && angular_distance(qd{2, 0, 0, 0}, qd{0, 0, 0, 5}) == pi,
              "signs of zero do not matter; orthogonal quaternions are π apart");
static_assert(angular_distance(qd{inf, 1, 0, 0}, qd{1, 0, 0, 0}) == 0 &&
                  within_ulps(angular_distance(qd{inf, -inf, 0, 0}, qd{1, 0, 0, 0}), pi / 2, 1) &&
                  angular_distance(qd{0, 0, -inf, 0}, qd{0, 0, 3, 0}) == 0,
              "an infinite quaternion stands for the direction of its infinite components (C's Annex G)");
static_assert(fp::is_nan(angular_distance(qd{nan, 0, 0, 1}, qd{1, 0, 0, 0})) && fp::is_nan(angular_distance(qd{1, 0, 0, 0}, qd{1, 0, nan, inf})),
              "a NaN component gives NaN, with no arithmetic on it (constant evaluation allows that)");
}  // namespace
