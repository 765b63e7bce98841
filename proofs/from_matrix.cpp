// Proofs for from_matrix.hpp: the quaternion of a rotation matrix, also of a drifted one, evaluated
// by the compiler (Clang proves them constexpr). static_assert only.
#include <hamilton/axis_angle.hpp>
#include <hamilton/from_matrix.hpp>
#include <hamilton/matrix.hpp>
#include <hamilton/rotation.hpp>

#include <limits>
#include <numbers>

namespace {
using namespace hamilton;
namespace fp = hamilton::math::detail;
using qd = quaternion<double>;
using vd = vec3<double>;
using md = mat3<double>;
constexpr double eps = 0x1p-52;

constexpr bool close(double a, double b, double tolerance) { return fp::abs(a - b) <= tolerance; }
constexpr bool close(const qd& a, const qd& b, double tolerance) {
  return close(a.w, b.w, tolerance) && close(a.x, b.x, tolerance) && close(a.y, b.y, tolerance) && close(a.z, b.z, tolerance);
}
/** p == ±q within the tolerance. */
constexpr bool same_rotation(const qd& p, const qd& q, double tolerance) { return close(p, q, tolerance) || close(p, -q, tolerance); }
constexpr md diagonal(double a, double b, double c) { return {{{a, 0, 0}, {0, b, 0}, {0, 0, c}}}; }

// Exact cases: the identity and the half turns, where the trace is −1 and Shepperd pivots on the diagonal
static_assert(from_matrix(md::identity()) == qd::identity(), "the identity matrix is the identity");
static_assert(from_matrix(diagonal(1, -1, -1)) == qd{0, 1, 0, 0} && from_matrix(diagonal(-1, 1, -1)) == qd{0, 0, 1, 0} &&
                  from_matrix(diagonal(-1, -1, 1)) == qd{0, 0, 0, 1},
              "the half turns about x, y and z are i, j and k exactly");
static_assert(close(from_matrix(md{{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}}), qd{std::numbers::sqrt2 / 2, 0, 0, std::numbers::sqrt2 / 2}, eps),
              "the quarter turn about z (x to y) is (√2/2, 0, 0, √2/2)");

// Round trips: from_matrix(to_matrix(q)) == ±q within a few eps, near the identity, at a generic
// angle, near and at a half turn (w of 1e-9 and 0), about a generic axis
constexpr bool round_trip(const vd& axis, double angle, double tolerance) {
  const qd q = from_axis_angle(axis, angle);
  const qd back = from_matrix(to_matrix(q));
  return same_rotation(back, q, tolerance) && back.w >= 0;
}
static_assert(round_trip(vd{1, 2, 3}, 1e-9, 2 * eps) && round_trip(vd{1, 2, 3}, 1.0, 2 * eps) && round_trip(vd{-3, 1, 2}, 2.5, 2 * eps) &&
                  round_trip(vd{1, 2, 3}, std::numbers::pi - 2e-9, 2 * eps) && round_trip(vd{0.3, -0.2, 0.9}, std::numbers::pi, 2 * eps) &&
                  round_trip(vd{1, 1, 0}, std::numbers::pi, 2 * eps),
              "from_matrix(to_matrix(q)) == ±q within 2 eps, w >= 0, from near the identity to the half turn");

// A drifted matrix gives its nearest rotation: m = R S with S symmetric positive definite has the
// orthogonal polar factor R exactly
constexpr qd q0 = from_axis_angle(vd{1, -2, 0.5}, 0.8);
constexpr md stretched = to_matrix(q0) * md{{{1.02, 0.01, -0.005}, {0.01, 0.97, 0.003}, {-0.005, 0.003, 1.01}}};
static_assert(same_rotation(from_matrix(stretched), q0, 4 * eps), "R S (S symmetric positive definite) gives R's quaternion within 4 eps");
static_assert(close(from_matrix(diagonal(1.1, 0.9, 1.2)), qd::identity(), 2 * eps),
              "a positive diagonal matrix (a pure stretch) is no rotation: the identity");
static_assert([] {
  const md r = nearest_rotation(stretched), exact = to_matrix(q0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!close(r.m[i][j], exact.m[i][j], 4 * eps)) return false;
  return true;
}(), "nearest_rotation(R S) is R within 4 eps");

// What is not near a rotation: try_from_matrix's nullopt
static_assert(!try_from_matrix(diagonal(1, 1, -1)).has_value() && !try_from_matrix(md{}).has_value() &&
                  !try_from_matrix(md::identity() * 2.0).has_value() && !try_from_matrix(diagonal(1, 1, 0.6)).has_value() &&
                  try_from_matrix(diagonal(1, 1, 0.8)).has_value() && *try_from_matrix(md::identity()) == qd::identity(),
              "try_from_matrix: nullopt for a reflection, zero, 2I, a column shortened to 0.6 (0.36 − 1 < −1/2); not for 0.8");
static_assert(!try_from_matrix(md{{{1e200, 0, 0}, {0, 1, 0}, {0, 0, 1}}}) &&
                  !try_from_matrix(md{{{std::numeric_limits<double>::infinity(), 0, 0}, {0, 1, 0}, {0, 0, 1}}}) &&
                  !try_from_matrix(md{{{1, 0, 0}, {0, std::numeric_limits<double>::quiet_NaN(), 0}, {0, 0, 1}}}) &&
                  !try_from_matrix(md{{{0.71, -0.704, 0}, {0, 0.07, 0}, {0, 0, 1}}}),
              "nullopt, in constant evaluation too, for huge, infinite and NaN entries, and for a nearly singular matrix whose "
              "mᵀm − I is within 1/2 entrywise (its rows are not)");
static_assert([] {
  const auto q = from_matrix(to_matrix(from_axis_angle(vec3<float>{1, 2, 3}, 2.0f)));
  const auto p = from_axis_angle(vec3<float>{1, 2, 3}, 2.0f);
  constexpr float e = 0x1p-23f;
  return fp::abs(q.w - p.w) <= 2 * e && fp::abs(q.x - p.x) <= 2 * e && fp::abs(q.y - p.y) <= 2 * e && fp::abs(q.z - p.z) <= 2 * e;
}(), "float: the round trip within 2 eps");
}  // namespace
