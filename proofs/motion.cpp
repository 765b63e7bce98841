// Proofs for motion.hpp: integrate with the exact exponential and its inverse, angular_velocity,
// evaluated by the compiler (Clang proves them constexpr). static_assert only.
#include <hamilton/axis_angle.hpp>
#include <hamilton/motion.hpp>

#include <numbers>

namespace {
using namespace hamilton;
namespace fp = hamilton::math::detail;
using qd = quaternion<double>;
using vd = vec3<double>;
constexpr double eps = 0x1p-52, pi = std::numbers::pi;

constexpr bool close(double a, double b, double tolerance) { return fp::abs(a - b) <= tolerance; }
constexpr bool close(const qd& a, const qd& b, double tolerance) {
  return close(a.w, b.w, tolerance) && close(a.x, b.x, tolerance) && close(a.y, b.y, tolerance) && close(a.z, b.z, tolerance);
}
constexpr bool close(const vd& a, const vd& b, double tolerance) {
  return close(a.x, b.x, tolerance) && close(a.y, b.y, tolerance) && close(a.z, b.z, tolerance);
}

static_assert(close(integrate(qd::identity(), vd{0, 0, pi / 2}, 1.0), from_axis_angle(vd{0, 0, 1}, pi / 2), eps),
              "a second at π/2 rad/s about z is the quarter turn about z");
constexpr qd start = from_axis_angle(vd{1, 2, 3}, 0.7);
constexpr vd omega{0.3, -1.1, 0.45};
static_assert(close(integrate(start, omega, 0.01), start * from_rotation_vector(omega * 0.01), 0.0) &&
                  close(integrate(start, omega, 0.0), start, 0.0),
              "the step is q · exp(ω dt/2) (body frame: ω multiplies on the right); dt = 0 changes nothing");
static_assert([] {
  qd q = start;
  for (int n = 0; n < 200; ++n) q = integrate(q, omega, 0.005);
  return close(q, start * from_rotation_vector(omega * (200 * 0.005)), 200 * 2 * eps) && close(squared_norm(q), 1.0, 200 * 2 * eps);
}(), "200 steps of a constant ω are the closed form within 200 · 2 eps (31 eps here), and |q|² stays 1 as closely (77 eps)");
static_assert(close(angular_velocity(start, integrate(start, omega, 0.02), 0.02), omega, 64 * eps) &&
                  close(angular_velocity(start, -integrate(start, omega, 0.02), 0.02), omega, 64 * eps),
              "angular_velocity inverts integrate (also given −q1: the same rotation)");
}  // namespace
