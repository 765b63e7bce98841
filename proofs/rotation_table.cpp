// proofs/rotation_table.cpp: 4096-entry rotation-matrix tables, to_matrix(from_axis_angle(axis,
// 2πi/4096)) for i in [0, 4096), about a unit axis (z) and a non-unit one ((1, 1, 0)), each
// table one constexpr variable built under each compiler's default constexpr limits (Clang:
// 1,048,576 steps an evaluation; GCC: 33,554,432 operations), and their entries are rotations.
// static_assert only.
// Cost (bisecting -fconstexpr-steps on each table, as scripts/constexpr_cost does on one call):
// the table about z takes about 486,000 Clang steps, 119 an entry: the sincos of the half angle
// (84 on average over [0, π), with the loop) and 35 more (|axis|² is exactly 1: no square
// root); the one about (1, 1, 0) about 728,000, 178 an entry, a square root more. Each fits one
// evaluation; the two together (1.2 million) would not, which is why they are two variables.
// Compile time, -fsyntax-only (user time, best of three, on a shared 2-core machine): Clang 16
// 2.6-3.5 s, GCC 12 1.7-2.4 s, of which building the two tables is 1.4 s and 1.2 s.
#include <hamilton/axis_angle.hpp>
#include <hamilton/matrix.hpp>
#include <hamilton/rotation.hpp>

#include <array>
#include <cstddef>

namespace {

using namespace hamilton;
using vd = vec3<double>;
using md = mat3<double>;
constexpr std::size_t entries = 4096;
constexpr double step = 0x1.921fb54442d18p-10;  // 2π / 4096, exactly (the double 2π over a power of two)
constexpr double eps = 0x1p-52;

using table = std::array<md, entries>;
constexpr table rotations_about(const vd& axis) {
  table t{};
  for (std::size_t i = 0; i < entries; ++i) t[i] = to_matrix(from_axis_angle(axis, double(i) * step));
  return t;
}
constexpr table about_z = rotations_about(vd{0, 0, 1});
constexpr table about_xy = rotations_about(vd{1, 1, 0});

constexpr double magnitude(double x) { return x < 0 ? -x : x; }
constexpr bool close(const vd& a, const vd& b, double tolerance) {
  return magnitude(a.x - b.x) <= tolerance && magnitude(a.y - b.y) <= tolerance && magnitude(a.z - b.z) <= tolerance;
}
constexpr bool close(const md& a, const md& b, double tolerance) {
  for (std::size_t r = 0; r < 3; ++r)
    if (!close(row(a, r), row(b, r), tolerance)) return false;
  return true;
}
// Every entry is a rotation: its rows are orthonormal (MMᵀ = I) and det M = 1 (no reflection),
// within `tolerance`. Over copies of the entries (Clang reads a copy's elements faster than the
// table's), with the products written out: Clang's constant evaluation spends its time in the
// floating-point operations (in software), and MMᵀ through mat3's product takes twice as many.
constexpr bool all_rotations(const table& t, double tolerance) {
  for (std::size_t i = 0; i < entries; ++i) {
    const md e = t[i];
    const double r00 = e.m[0][0] * e.m[0][0] + e.m[0][1] * e.m[0][1] + e.m[0][2] * e.m[0][2] - 1,
                 r11 = e.m[1][0] * e.m[1][0] + e.m[1][1] * e.m[1][1] + e.m[1][2] * e.m[1][2] - 1,
                 r22 = e.m[2][0] * e.m[2][0] + e.m[2][1] * e.m[2][1] + e.m[2][2] * e.m[2][2] - 1,
                 r01 = e.m[0][0] * e.m[1][0] + e.m[0][1] * e.m[1][1] + e.m[0][2] * e.m[1][2],
                 r02 = e.m[0][0] * e.m[2][0] + e.m[0][1] * e.m[2][1] + e.m[0][2] * e.m[2][2],
                 r12 = e.m[1][0] * e.m[2][0] + e.m[1][1] * e.m[2][1] + e.m[1][2] * e.m[2][2],
                 det = e.m[0][0] * (e.m[1][1] * e.m[2][2] - e.m[1][2] * e.m[2][1]) -
                       e.m[0][1] * (e.m[1][0] * e.m[2][2] - e.m[1][2] * e.m[2][0]) +
                       e.m[0][2] * (e.m[1][0] * e.m[2][1] - e.m[1][1] * e.m[2][0]) - 1;
    if (!(magnitude(r00) <= tolerance && magnitude(r11) <= tolerance && magnitude(r22) <= tolerance &&
          magnitude(r01) <= tolerance && magnitude(r02) <= tolerance && magnitude(r12) <= tolerance &&
          magnitude(det) <= tolerance))
      return false;
  }
  return true;
}
// Every `stride`th entry, through mat3's own operators: M axis = axis within `fixed`, entry
// 4096 − i is the inverse (the transpose) within `inverse`, and MMᵀ = I, det M = 1 within
// `tolerance`.
constexpr bool sampled_rotations_about(const table& t, const vd& axis, std::size_t stride, double tolerance, double fixed,
                                       double inverse) {
  for (std::size_t i = 0; i < entries; i += stride) {
    const md m = t[i], back = t[(entries - i) % entries];
    if (!close(m * axis, axis, fixed) || !close(transpose(m), back, inverse) || !close(m * transpose(m), md::identity(), tolerance) ||
        magnitude(determinant(m) - 1) > tolerance)
      return false;
  }
  return true;
}
// Entry i then entry j is entry i + j (mod 4096): rotations about one axis add their angles
constexpr bool composes(const table& t, std::size_t stride, double tolerance) {
  for (std::size_t i = 0; i < entries; i += stride)
    for (std::size_t j = 0; j < entries; j += stride)
      if (!close(t[i] * t[j], t[(i + j) % entries], tolerance)) return false;
  return true;
}

}  // namespace

static_assert(about_z[0] == md::identity() && about_xy[0] == md::identity(), "entry 0 is the identity, exactly");
static_assert(all_rotations(about_z, 4 * eps), "every entry about z is orthogonal with determinant 1, within 4 eps (measured: 3)");
static_assert(all_rotations(about_xy, 10 * eps),
              "every entry about (1, 1, 0) is orthogonal with determinant 1, within 10 eps (measured: 8; u = axis/|axis| is "
              "unit only to rounding)");
static_assert(sampled_rotations_about(about_z, vd{0, 0, 1}, 16, 4 * eps, 0, 6 * eps) &&
                  sampled_rotations_about(about_xy, vd{1, 1, 0}, 16, 10 * eps, 4 * eps, 10 * eps),
              "every 16th entry keeps its axis (exactly about z; within 4 eps about (1, 1, 0), measured: exactly), has the "
              "transpose as inverse (entry 4096 − i; within 6 and 10 eps, measured: 4.5 about z), and is a rotation by "
              "mat3's own product and determinant");
static_assert(close(about_z[1024] * vd{1, 0, 0}, vd{0, 1, 0}, 2 * eps) && close(about_z[1024] * vd{0, 1, 0}, vd{-1, 0, 0}, 2 * eps),
              "entry 1024 about z (a quarter turn) turns x into y and y into −x, within 2 eps: right-handed, active");
static_assert(close(about_z[2048] * vd{1, 0, 0}, vd{-1, 0, 0}, 2 * eps), "entry 2048 about z (a half turn) turns x into −x");
static_assert(close(about_xy[2048] * vd{1, 0, 0}, vd{0, 1, 0}, 2 * eps) && close(about_xy[2048] * vd{0, 0, 1}, vd{0, 0, -1}, 2 * eps),
              "entry 2048 about (1, 1, 0) (a half turn) swaps x and y and turns z into −z");
static_assert(composes(about_z, 256, 16 * eps) && composes(about_xy, 256, 16 * eps),
              "entry i times entry j is entry i + j, within 16 eps (measured: 5.5; every 256th entry)");
