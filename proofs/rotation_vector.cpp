// Proofs for rotation_vector.hpp: rotation vectors to and from unit quaternions, evaluated by the
// compiler (Clang, which folds no math builtin, proves them constexpr). static_assert only.
#include <hamilton/axis_angle.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/rotation_vector.hpp>

#include <limits>
#include <numbers>

namespace {
using namespace hamilton;
namespace fp = hamilton::math::detail;
using qd = quaternion<double>;
using vd = vec3<double>;
using vf = vec3<float>;
constexpr double pi = std::numbers::pi;

constexpr bool within_ulps(double a, double b, unsigned n) { return fp::ulp_distance(a, b) <= n; }
constexpr bool within_ulps(const vd& a, const vd& b, unsigned n) {
  return within_ulps(a.x, b.x, n) && within_ulps(a.y, b.y, n) && within_ulps(a.z, b.z, n);
}
constexpr bool close(double a, double b, double tolerance) { return fp::abs(a - b) <= tolerance; }
constexpr bool close(const vd& a, const vd& b, double tolerance) {
  return close(a.x, b.x, tolerance) && close(a.y, b.y, tolerance) && close(a.z, b.z, tolerance);
}

// from_rotation_vector: cos(θ/2) + r sin(θ/2)/θ
constexpr qd quarter_z = from_rotation_vector(vd{0, 0, pi / 2});
static_assert(within_ulps(quarter_z.w, std::numbers::sqrt2 / 2, 1) && within_ulps(quarter_z.z, std::numbers::sqrt2 / 2, 1) &&
                  quarter_z.x == 0 && quarter_z.y == 0,
              "(0, 0, π/2) is the quarter turn about z, (√2/2, 0, 0, √2/2) within an ulp");
static_assert(close(rotate(quarter_z, vd{1, 0, 0}), vd{0, 1, 0}, 0x1p-52), "it turns x into y");
static_assert(from_rotation_vector(vd{0, 0, 0}) == qd::identity() && fp::sign_bit(from_rotation_vector(vd{-0.0, 0, 0}).x),
              "the zero vector is the identity, with its signed zeros");
static_assert(from_rotation_vector(vd{1e-10, 0, 0}) == qd{1, 0.5e-10, 0, 0} &&
                  from_rotation_vector(vd{0, 0x1p-1070, 0}) == qd{1, 0, 0x1p-1071, 0} &&
                  fp::sign_bit(from_rotation_vector(vd{0, -0x1p-1074, 0}).y),
              "near 0 no 0/0: (1, r/2) to the last bit at 1e-10 rad and for a subnormal r (r/2 = −2^-1075 rounds to −0)");
static_assert(close(from_rotation_vector(vd{3e200, 4e200, 0}).x / from_rotation_vector(vd{3e200, 4e200, 0}).y, 0.75, 2 * 0x1p-52) &&
                  from_rotation_vector(vd{3e200, 4e200, 0}).z == 0 &&
                  close(squared_norm(from_rotation_vector(vd{3e200, 4e200, 0})), 1.0, 0x1p-50),
              "a huge r (whose plain sum of squares would overflow): a unit quaternion about r's direction");
static_assert(from_rotation_vector(vd{0, 2 * pi, 0}).w == -1 && close(from_rotation_vector(vd{0, 2 * pi, 0}).y, 0, 0x1p-51),
              "a full turn is −1 (the other cover of the identity)");
static_assert([] {
  const qd a = from_rotation_vector(vd{0.3, -0.4, 1.2}), b = from_axis_angle(vd{0.3, -0.4, 1.2}, 1.3);
  return close(a.w, b.w, 0x1p-52) && close(a.x, b.x, 0x1p-52) && close(a.y, b.y, 0x1p-52) && close(a.z, b.z, 0x1p-52);
}(), "r is the rotation by |r| (here 1.3) about r: from_axis_angle(r, |r|) within an eps");

// to_rotation_vector: θ u with θ in [0, π], the same for q and −q
constexpr vd r3{0.6, -1.2, 2.4};  // |r| ≈ 2.75 < π
static_assert(within_ulps(to_rotation_vector(from_rotation_vector(r3)), r3, 4),
              "to_rotation_vector(from_rotation_vector(r)) == r within 4 ulps for |r| ≤ π");
static_assert(to_rotation_vector(-from_rotation_vector(r3)) == to_rotation_vector(from_rotation_vector(r3)),
              "q and −q give the same vector (the one with w ≥ 0 is taken)");
static_assert(to_rotation_vector(qd::identity()) == vd{0, 0, 0} && to_rotation_vector(-qd::identity()) == vd{0, 0, 0},
              "the identity (either sign) is the zero vector");
static_assert(to_rotation_vector(qd{0, 0, 1, 0}) == vd{0, pi, 0} && to_rotation_vector(qd{-0.0, 0, 0, -1}) == vd{0, 0, -pi},
              "a half turn is π times its axis, w = ±0 keeping v's sign");
constexpr vd tiny{1e-10, -2e-10, 3e-10};
static_assert(within_ulps(to_rotation_vector(from_rotation_vector(tiny)), tiny, 2),
              "near the identity no 0/0: 1e-10 rad come back within 2 ulps");
constexpr vd long_way{0, 0, 4};  // 4 > π: the same rotation is 2π − 4 about −z
static_assert(close(to_rotation_vector(from_rotation_vector(long_way)), vd{0, 0, 4 - 2 * pi}, 0x1p-49),
              "a rotation vector longer than π comes back as the short way round");
static_assert([] {
  // float's round trip, in float ulps, and its tiny angles
  const vf back = to_rotation_vector(from_rotation_vector(vf{0.5f, 0.25f, -1}));
  const vf small = to_rotation_vector(from_rotation_vector(vf{1e-10f, 0, -1e-10f}));
  return fp::ulp_distance(back.x, 0.5f) <= 4 && fp::ulp_distance(back.y, 0.25f) <= 4 && fp::ulp_distance(back.z, -1.0f) <= 4 &&
         fp::ulp_distance(small.x, 1e-10f) <= 2 && fp::ulp_distance(small.z, -1e-10f) <= 2 && small.y == 0;
}(), "float: the round trip within 4 ulps, and at 1e-10 rad within 2");
}  // namespace
