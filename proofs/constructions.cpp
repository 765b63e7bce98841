// Proofs for constructions.hpp: the shortest arc between two directions and the swing–twist
// decomposition, evaluated by the compiler (Clang proves them constexpr). static_assert only.
#include <hamilton/axis_angle.hpp>
#include <hamilton/constructions.hpp>
#include <hamilton/rotation.hpp>

#include <limits>
#include <numbers>

namespace {
using namespace hamilton;
namespace fp = hamilton::math::detail;
using qd = quaternion<double>;
using vd = vec3<double>;
using qf = quaternion<float>;
using vf = vec3<float>;
constexpr double eps = 0x1p-52;
constexpr double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();

constexpr bool close(double a, double b, double tolerance) { return fp::abs(a - b) <= tolerance; }
constexpr bool close(const vd& a, const vd& b, double tolerance) {
  return close(a.x, b.x, tolerance) && close(a.y, b.y, tolerance) && close(a.z, b.z, tolerance);
}
constexpr bool close(const qd& a, const qd& b, double tolerance) {
  return close(a.w, b.w, tolerance) && close(vec(a), vec(b), tolerance);
}
constexpr vd x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};

// from_two_vectors: the shortest arc from one direction to another
static_assert(close(from_two_vectors(x, y), qd{std::numbers::sqrt2 / 2, 0, 0, std::numbers::sqrt2 / 2}, eps),
              "x to y is the quarter turn about z");
static_assert(from_two_vectors(x, vd{2, 0, 0}) == qd::identity() && !fp::sign_bit(from_two_vectors(x, vd{2, 0, 0}).x),
              "a direction to itself is the identity (with +0 components), whatever the lengths");
static_assert(from_two_vectors(x, -x) == qd{0, 0, 0, 1} && from_two_vectors(z, -z) == qd{0, 0, 1, 0} &&
                  from_two_vectors(vd{0, -3, 0}, vd{0, 5, 0}) == qd{0, 0, 0, 1},
              "opposite directions: the half turn about û × e, e the axis of û's smallest component (first of equals)");
static_assert(from_two_vectors(vd{0x1p1000, 0, 0}, vd{0, 0x1p-1070, 0}) == from_two_vectors(x, y) &&
                  from_two_vectors(vd{0x3p1000, 0x4p1000, 0}, vd{0, 0, 1e-310}) == from_two_vectors(vd{3, 4, 0}, z),
              "huge and subnormal vectors: the rotation of their directions");
// Nearly opposite and nearly parallel: rotate(q, û) == v̂ within a few eps, and the axis is
// perpendicular to both
constexpr bool takes(const vd& u, const vd& v, double tolerance) {
  const qd q = from_two_vectors(u, v);
  const vd a = normalize(u), b = normalize(v);
  return close(rotate(q, a), b, tolerance) && close(squared_norm(q), 1.0, 4 * eps) && close(dot(vec(q), a), 0.0, tolerance) &&
         close(dot(vec(q), b), 0.0, tolerance);
}
static_assert(takes(vd{1, 2, 3}, vd{-3, 1, 0.5}, 4 * eps) && takes(vd{1, 2, 3}, vd{1, 2, 3.000001}, 4 * eps) &&
                  takes(vd{1, 2, 3}, vd{1, 2, 3 + 4 * eps}, 4 * eps) && takes(vd{1, 2, 3}, vd{-1, -2, -3.000001}, 4 * eps) &&
                  takes(vd{1, 2, 3}, vd{-3, -6, -9 - 16 * eps}, 4 * eps) && takes(vd{1, 2, 3}, vd{-1e-9, -2e-9, -3e-9}, 4 * eps) &&
                  takes(vd{0.1, 0.7, -0.3}, vd{-0.1 + 1e-17, -0.7, 0.3 + 1e-17}, 4 * eps),
              "nearly parallel and nearly opposite vectors: û taken to v̂ within 4 eps, the axis perpendicular to both");
static_assert(!try_from_two_vectors(vd{0, 0, 0}, x).has_value() && !try_from_two_vectors(x, vd{inf, 0, 0}).has_value() &&
                  !try_from_two_vectors(vd{nan, 1, 0}, x).has_value() && try_from_two_vectors(x, y).has_value() &&
                  *try_from_two_vectors(x, y) == from_two_vectors(x, y),
              "try_from_two_vectors: nullopt for a zero, infinite or NaN vector, else from_two_vectors");
static_assert([] {
  const qf q = from_two_vectors(vf{1, 2, 3}, vf{-1, -2, -3.0001f});
  const vf r = rotate(q, normalize(vf{1, 2, 3})), b = normalize(vf{-1, -2, -3.0001f});
  constexpr float e = 0x1p-23f;
  return fp::abs(r.x - b.x) <= 4 * e && fp::abs(r.y - b.y) <= 4 * e && fp::abs(r.z - b.z) <= 4 * e &&
         from_two_vectors(vf{0, 0, 2}, vf{0, 0, -1}) == qf{0, 0, 1, 0};
}(), "float: nearly opposite within 4 eps, exactly opposite the deterministic half turn");

// look_at: −z to forward, +y to up's part perpendicular to it (OpenGL's camera)
static_assert(look_at(vd{0, 0, -1}, y) == qd::identity() && look_at(vd{0, 0, -3}, vd{0, 2, 5}) == qd::identity(),
              "looking down −z with y up (any lengths, up need not be perpendicular) is the identity");
static_assert(close(look_at(x, vd{0, 1, 0}), qd{std::numbers::sqrt2 / 2, 0, -std::numbers::sqrt2 / 2, 0}, eps),
              "looking along +x with y up is the quarter turn about −y");
static_assert([] {
  const vd f{1, -2, 0.5}, up{0.3, 1, 2};
  const qd q = look_at(f, up);
  const vd fh = normalize(f), uh = normalize(up - fh * dot(up, fh));
  return close(rotate(q, vd{0, 0, -1}), fh, 2 * eps) && close(rotate(q, y), uh, 4 * eps) &&
         close(rotate(q, x), normalize(cross(f, up)), 4 * eps);
}(), "a generic camera: −z to f̂, +y to up's perpendicular part, +x to f × up, within 4 eps");
static_assert(!try_look_at(x, vd{3, 0, 0}).has_value() && !try_look_at(x, vd{-1, 0, 0}).has_value() &&
                  !try_look_at(vd{0, 0, 0}, y).has_value() && !try_look_at(x, vd{nan, 0, 1}).has_value() &&
                  try_look_at(x, vd{1, 1e-10, 0}).has_value() && *try_look_at(x, y) == look_at(x, y),
              "try_look_at: nullopt for parallel, zero or NaN vectors; up 1e-10 rad off forward still works");

// swing_twist: q = swing · twist, twist about the axis, swing about a perpendicular one
constexpr qd q = from_axis_angle(vd{1, 2, 3}, 2.0);
constexpr swing_twist_decomposition<double> st = swing_twist(q, vd{0, 0, 2});
static_assert(close(st.swing * st.twist, q, 2 * eps), "swing · twist is q within 2 eps");
static_assert(st.twist.x == 0 && st.twist.y == 0 && close(squared_norm(st.twist), 1.0, 2 * eps),
              "the twist is a unit rotation about the axis (z here: no x or y part)");
static_assert(close(st.swing.z, 0.0, 2 * eps) && close(squared_norm(st.swing), 1.0, 4 * eps),
              "the swing is a unit rotation about an axis perpendicular to it (z part 0 within 2 eps)");
static_assert([] {
  const swing_twist_decomposition<double> s = swing_twist(q, vd{1, -1, 0.5});
  const vd a = normalize(vd{1, -1, 0.5});
  return close(s.swing * s.twist, q, 2 * eps) && close(cross(vec(s.twist), a), vd{0, 0, 0}, 2 * eps) &&
         close(dot(vec(s.swing), a), 0.0, 2 * eps);
}(), "about any axis: the twist's vector parallel to it, the swing's perpendicular, within 2 eps");
constexpr qd pure_twist = from_axis_angle(z, 0.7);
static_assert(swing_twist(pure_twist, z).twist == pure_twist && close(swing_twist(pure_twist, z).swing, qd::identity(), eps),
              "a rotation about the axis is all twist");
static_assert(swing_twist(qd{0, 1, 0, 0}, z).twist == qd::identity() && swing_twist(qd{0, 1, 0, 0}, z).swing == qd{0, 1, 0, 0},
              "a half turn about a perpendicular axis has no twist angle: twist is the identity, swing is q");
}  // namespace
