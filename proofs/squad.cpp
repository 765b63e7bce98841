// Proofs for squad and squad_tangent (interpolation.hpp): the endpoints, and a key sequence's
// segments meeting with one angular velocity, evaluated by the compiler (Clang proves them
// constexpr). static_assert only.
#include <hamilton/axis_angle.hpp>
#include <hamilton/interpolation.hpp>
#include <hamilton/rotation_vector.hpp>

namespace {
using namespace hamilton;
namespace fp = hamilton::math::detail;
using qd = quaternion<double>;
using vd = vec3<double>;

constexpr qd keys[4] = {from_axis_angle(vd{1, 0, 0}, 0.2), from_axis_angle(vd{0, 1, 1}, 0.9), from_axis_angle(vd{1, -1, 2}, 1.7),
                        from_axis_angle(vd{0, 0, 1}, 2.4)};
constexpr qd s1 = squad_tangent(keys[0], keys[1], keys[2]), s2 = squad_tangent(keys[1], keys[2], keys[3]);
constexpr qd s0 = squad_tangent(keys[0], keys[0], keys[1]);
static_assert(squad(keys[1], s1, s2, keys[2], 0.0) == keys[1] && squad(keys[1], s1, s2, keys[2], 1.0) == keys[2],
              "squad passes through its keys at t = 0 and t = 1, bit for bit");
static_assert(squad_tangent(keys[0], keys[1], keys[2]) == squad_tangent(-keys[0], keys[1], -keys[2]),
              "the control points do not depend on the keys' signs");
// The angular velocity at key 1, from segment 0's end and from segment 1's start, by differences
// of h = 2^-20: equal within 1e-4 (the differences' own error, h/2 times the second derivative)
constexpr vd rate(const qd& a, const qd& b, double h) { return to_rotation_vector(conjugate(a) * b) * (1 / h); }
static_assert([] {
  constexpr double h = 0x1p-20;
  const vd left = rate(squad(keys[0], s0, s1, keys[1], 1 - h), keys[1], h);
  const vd right = rate(keys[1], squad(keys[1], s1, s2, keys[2], h), h);
  const vd plain_left = rate(slerp(keys[0], keys[1], 1 - h), keys[1], h), plain_right = rate(keys[1], slerp(keys[1], keys[2], h), h);
  const double jump = fp::abs(left.x - right.x) + fp::abs(left.y - right.y) + fp::abs(left.z - right.z);
  const double plain_jump = fp::abs(plain_left.x - plain_right.x) + fp::abs(plain_left.y - plain_right.y) + fp::abs(plain_left.z - plain_right.z);
  return jump <= 1e-4 && plain_jump > 0.1;
}(), "squad is C¹ at a key (the angular velocities from both sides agree within 1e-4), where piecewise slerp jumps");
}  // namespace
