// Proofs for euler.hpp: the 24 Euler sequences, from_euler and to_euler, evaluated by the compiler
// (Clang proves them constexpr). static_assert only; what must not compile is in compile_fail/.
#include <hamilton/axis_angle.hpp>
#include <hamilton/euler.hpp>
#include <hamilton/rotation.hpp>

#include <numbers>
#include <string_view>

namespace {
using namespace hamilton;
namespace fp = hamilton::math::detail;
using qd = quaternion<double>;
using vd = vec3<double>;
constexpr double eps = 0x1p-52, pi = std::numbers::pi;

constexpr bool close(double a, double b, double tolerance) { return fp::abs(a - b) <= tolerance; }
constexpr bool close(const vd& a, const vd& b, double tolerance) {
  return close(a.x, b.x, tolerance) && close(a.y, b.y, tolerance) && close(a.z, b.z, tolerance);
}
constexpr bool close(const qd& a, const qd& b, double tolerance) { return close(a.w, b.w, tolerance) && close(vec(a), vec(b), tolerance); }
constexpr bool same_rotation(const qd& p, const qd& q, double tolerance) { return close(p, q, tolerance) || close(p, -q, tolerance); }

// The sequences: SciPy's spelling, 24 of them, parse for run-time strings
static_assert(euler_sequence("xyz").extrinsic() && euler_sequence("ZYX").intrinsic() && euler_sequence("zxz").proper() &&
                  !euler_sequence("xyz").proper() && euler_sequence("ZYX").axis(0) == 2 && euler_sequence("ZYX").axis(2) == 0,
              "lowercase is extrinsic, uppercase intrinsic; first = third is a proper Euler sequence");
static_assert(euler_sequence::parse("XZX") == euler_sequence("XZX") && !euler_sequence::parse("xxz") && !euler_sequence::parse("xYz") &&
                  !euler_sequence::parse("abc") && !euler_sequence::parse("xy") && !euler_sequence::parse("xyzx") &&
                  !euler_sequence::parse("xzz") && *euler_sequence::parse("zyz") == euler_sequence("zyz") &&
                  euler_sequence::parse(std::string_view("YXY")) == euler_sequence("YXY") && !euler_sequence::parse(std::string_view("xyz", 2)),
              "parse: nullopt for repeated consecutive axes, mixed case, other letters, other lengths");
static_assert([] {
  const std::array<euler_sequence, 24> all = euler_sequence::all();
  int proper = 0, intrinsic = 0;
  for (std::size_t a = 0; a < 24; ++a) {
    proper += all[a].proper();
    intrinsic += all[a].intrinsic();
    if (!(euler_sequence::parse(all[a].name()) == all[a])) return false;
    for (std::size_t b = 0; b < a; ++b)
      if (all[a] == all[b]) return false;
  }
  return proper == 12 && intrinsic == 12;
}(), "all(): 24 different sequences, 12 proper and 12 intrinsic, each parsed back from its name");

// from_euler: the product of the three elementary rotations in the right order
constexpr vd angles{0.3, -0.7, 1.9};
static_assert(same_rotation(from_euler("xyz", angles), from_axis_angle(vd{0, 0, 1}, 1.9) * from_axis_angle(vd{0, 1, 0}, -0.7) *
                                                           from_axis_angle(vd{1, 0, 0}, 0.3), 2 * eps),
              "extrinsic xyz: about fixed x first, so q = q_z q_y q_x");
static_assert(same_rotation(from_euler("XYZ", angles), from_axis_angle(vd{1, 0, 0}, 0.3) * from_axis_angle(vd{0, 1, 0}, -0.7) *
                                                           from_axis_angle(vd{0, 0, 1}, 1.9), 2 * eps),
              "intrinsic XYZ: about the turning body's axes, q = q_x q_y q_z");
static_assert(from_euler("ZYX", vd{1.9, -0.7, 0.3}) == from_euler("xyz", angles),
              "intrinsic ZYX (yaw, pitch, roll) is extrinsic xyz with the angles reversed, bit for bit");
static_assert(close(rotate(from_euler("zyx", vd{pi / 2, 0, 0}), vd{1, 0, 0}), vd{0, 1, 0}, 2 * eps), "a first angle of π/2 about z turns x into y");

// to_euler: back in the canonical ranges, generic and at gimbal lock, for every sequence
constexpr bool round_trip_all(const vd& tait_bryan, const vd& proper_angles, double tolerance) {
  for (const euler_sequence s : euler_sequence::all()) {
    const vd a = s.proper() ? proper_angles : tait_bryan;
    const euler_angles<double> e = to_euler(s, from_euler(s, a));
    if (e.gimbal_lock || !close(e.angles, a, tolerance)) return false;
  }
  return true;
}
static_assert(round_trip_all(vd{0.3, -0.7, 1.9}, vd{0.3, 2.2, -1.9}, 8 * eps) && round_trip_all(vd{-3.0, 1.5, 3.1}, vd{3.1, 0.01, -3.0}, 64 * eps),
              "to_euler(s, from_euler(s, a)) == a in all 24 sequences, within 8 eps (64 eps 0.01 to 0.07 rad from gimbal lock, where it is ill-conditioned)");
static_assert(close(to_euler("zyx", from_euler("zyx", vd{0, 1e-10, 0})).angles.y, 1e-10, 1e-10 * eps),
              "a small Tait–Bryan middle angle keeps its relative accuracy (1e-10 within 1 eps relative)");
static_assert([] {
  for (const euler_sequence s : euler_sequence::all()) {
    for (const double end : {0.0, 1.0}) {  // the middle angle at either end: 0 or π (proper), −π/2 or π/2 (Tait–Bryan)
      const double middle = s.proper() ? end * pi : (end - 0.5) * pi;
      const qd q = from_euler(s, vd{0.4, middle, -1.1});
      const euler_angles<double> e = to_euler(s, q);
      if (!e.gimbal_lock || e.angles.z != 0 || !same_rotation(from_euler(s, e.angles), q, 4 * eps)) return false;
    }
  }
  return true;
}(), "at gimbal lock: flagged, the third angle 0, and from_euler of the angles is ±q within 4 eps, in all 24 sequences");
static_assert([] {
  for (const euler_sequence s : euler_sequence::all()) {
    const qd q = from_euler(s, s.proper() ? vd{0.3, 2.2, -1.9} : angles);
    if (!(to_euler(s, -q).angles == to_euler(s, q).angles)) return false;
  }
  return true;
}(), "q and −q have the same angles, bit for bit, in every sequence");
static_assert(to_euler("xyz", qd::identity()).gimbal_lock == false && to_euler("xyx", qd::identity()).gimbal_lock &&
                  to_euler("xyx", qd::identity()).angles == vd{0, 0, 0} && to_euler("xyz", qd::identity()).angles == vd{0, 0, 0},
              "the identity: all zero; a gimbal lock for a proper sequence (middle angle 0), not for Tait–Bryan");
}  // namespace
