// rotation_table: the compile-time rotation table. The compiler builds 4096 headings about the z
// axis, q_i = from_axis_angle(z, i 2π/4096) in float, and their rotation matrices to_matrix(q_i);
// static_asserts check them (unit, entry 0 the identity, a quarter turn at 1024, q_i q_j = ±q_(i+j),
// within a few ulp of the double-precision sines and cosines). At run time the program makes the
// same calls on an angle step the optimizer cannot see and checks that they give the same bits,
// then writes the table as a C header of hexadecimal float literals (exact: each one reads back as
// the float the compiler computed) that a firmware build can include, C99 or C++17.
//   rotation_table [output.h]      (default: rotation_table.h in the current directory)

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>

#include <hamilton/axis_angle.hpp>
#include <hamilton/config.hpp>
#include <hamilton/math.hpp>
#include <hamilton/matrix.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rotation.hpp>

using hamilton::mat3;
using hamilton::quaternion;
using hamilton::vec3;

namespace {

// The table: heading i is the turn by i step about z, step = float(2π)/4096 (exactly: the float
// nearest 2π, over a power of two), and its angle is float(i) * step, rounded once.
constexpr std::size_t headings = 4096;
constexpr float step = 0x1.921fb6p-10f;
static_assert(step == 2 * std::numbers::pi_v<float> / 4096, "step is float(2π)/4096");
constexpr vec3<float> z_axis{0, 0, 1};

// The calls, the same at compile time and at run time
constexpr quaternion<float> heading(std::size_t i, float angle_step) {
  return hamilton::from_axis_angle(z_axis, float(i) * angle_step);
}

using quaternion_table = std::array<quaternion<float>, headings>;
using matrix_table = std::array<mat3<float>, headings>;

constexpr quaternion_table make_quaternions(float angle_step) {
  quaternion_table t{};
  for (std::size_t i = 0; i < headings; ++i) t[i] = heading(i, angle_step);
  return t;
}
constexpr matrix_table make_matrices(const quaternion_table& q) {
  matrix_table t{};
  for (std::size_t i = 0; i < headings; ++i) t[i] = hamilton::to_matrix(q[i]);
  return t;
}

// Built by the compiler: one constexpr variable each, so that each has its own constexpr budget.
constexpr quaternion_table quaternions = make_quaternions(step);
constexpr matrix_table matrices = make_matrices(quaternions);

// ---- The checks: each measures the worst error in units of eps = 2⁻²³ (the ulp of 1f), in
// double, which holds the difference of two floats exactly; a static_assert bounds each one.
constexpr double eps = 0x1p-23;
constexpr double magnitude(double x) { return x < 0 ? -x : x; }
constexpr double largest(double a, double b) { return a < b ? b : a; }
constexpr double distance(const quaternion<float>& p, const quaternion<float>& q) {  // largest component difference
  return largest(largest(magnitude(double(p.w) - double(q.w)), magnitude(double(p.x) - double(q.x))),
                 largest(magnitude(double(p.y) - double(q.y)), magnitude(double(p.z) - double(q.z))));
}
constexpr std::uint32_t bits(float v) { return std::bit_cast<std::uint32_t>(v); }

// | |q_i|² − 1 |
constexpr double unit_error(const quaternion_table& t) {
  double worst = 0;
  for (const quaternion<float>& q : t) {
    const double w = q.w, x = q.x, y = q.y, z = q.z;
    worst = largest(worst, magnitude(w * w + x * x + y * y + z * z - 1));
  }
  return worst / eps;
}
// q_i against cos(θ_i/2) + k sin(θ_i/2), θ_i = float(i) step, in double (hamilton::math, ≤ 1 ulp of double)
constexpr double half_angle_error(const quaternion_table& t, float angle_step) {
  double worst = 0;
  for (std::size_t i = 0; i < headings; ++i) {
    const hamilton::math::sincos_result<double> half = hamilton::math::sincos(double(float(i) * angle_step) / 2);
    worst = largest(worst, largest(magnitude(double(t[i].w) - half.cos), magnitude(double(t[i].z) - half.sin)));
  }
  return worst / eps;
}
// Every q_i is w + z k with x and y +0 exactly and z >= 0, and in order from entry to entry: the
// half angle runs over [0, π), where its cosine w never rises and its sine z rises up to π/2
// (entry 2048) and falls after (a sine or cosine off by an ulp could break the order)
constexpr bool about_z_in_order(const quaternion_table& t) {
  for (std::size_t i = 0; i < headings; ++i) {
    if (bits(t[i].x) != 0 || bits(t[i].y) != 0 || !(t[i].z >= 0)) return false;
    if (i > 0 && !(t[i].w <= t[i - 1].w)) return false;
    if (i > 0 && i <= 2048 && !(t[i].z >= t[i - 1].z)) return false;
    if (i > 2048 && !(t[i].z <= t[i - 1].z)) return false;
  }
  return true;
}
// q_i q_j against q_(i+j), which is −q_(i+j−4096) past a whole turn: a rotation by 2π is the
// quaternion −1 (the double cover), not 1. For i and j every `stride`th entry.
constexpr double composition_error(const quaternion_table& t, std::size_t stride) {
  double worst = 0;
  for (std::size_t i = 0; i < headings; i += stride)
    for (std::size_t j = 0; j < headings; j += stride) {
      const std::size_t k = i + j;
      const quaternion<float> expected = k < headings ? t[k] : -t[k - headings];
      worst = largest(worst, distance(t[i] * t[j], expected));
    }
  return worst / eps;
}
// Every matrix is [c −s 0; s c 0; 0 0 1] exactly (to_matrix of w + z k: c = 1 − 2z², s = 2wz)
constexpr bool matrices_about_z(const matrix_table& m) {
  for (const mat3<float>& r : m) {
    const float c = r.m[0][0], s = r.m[1][0];
    if (!(r.m[1][1] == c && r.m[0][1] == -s && r.m[2][2] == 1.0f && bits(r.m[0][2]) == 0 && bits(r.m[1][2]) == 0 &&
          bits(r.m[2][0]) == 0 && bits(r.m[2][1]) == 0))
      return false;
  }
  return true;
}
// Matrix i's (c, s) against cos θ_i and sin θ_i in double
constexpr double matrix_error(const matrix_table& m, float angle_step) {
  double worst = 0;
  for (std::size_t i = 0; i < headings; ++i) {
    const hamilton::math::sincos_result<double> turn = hamilton::math::sincos(double(float(i) * angle_step));
    worst = largest(worst, largest(magnitude(double(m[i].m[0][0]) - turn.cos), magnitude(double(m[i].m[1][0]) - turn.sin)));
  }
  return worst / eps;
}
constexpr bool close(const vec3<float>& a, const vec3<float>& b, double tolerance) {
  return magnitude(double(a.x) - double(b.x)) <= tolerance && magnitude(double(a.y) - double(b.y)) <= tolerance &&
         magnitude(double(a.z) - double(b.z)) <= tolerance;
}

// The measured values (printed by main), and the bounds
constexpr double measured_unit = unit_error(quaternions);
constexpr double measured_half_angle = half_angle_error(quaternions, step);
constexpr double measured_next = [] {
  double worst = 0;  // q_i q_1 against q_(i+1), and q_4095 q_1 against −q_0 = −1
  for (std::size_t i = 0; i < headings; ++i)
    worst = largest(worst, distance(quaternions[i] * quaternions[1], i + 1 < headings ? quaternions[i + 1] : -quaternions[0]));
  return worst / eps;
}();
constexpr double measured_composition = composition_error(quaternions, 64);
constexpr double measured_matrix = matrix_error(matrices, step);

static_assert(quaternions[0] == quaternion<float>::identity(), "entry 0 is the identity, exactly");
static_assert(measured_unit <= 1, "every entry is a unit quaternion, | |q|² − 1 | <= 1 eps (measured: 0.68)");
static_assert(about_z_in_order(quaternions),
              "every entry is w + z k with x, y = +0 exactly, w falling and z rising (to entry 2048) then falling");
static_assert(measured_half_angle <= 1,
              "every entry is cos(θ/2) + k sin(θ/2) of its angle θ = float(i) step, within 1 eps of the double values "
              "(measured: 0.25)");
constexpr double sqrt_half = 0x1.6a09e667f3bcdp-1;  // √½, rounded to double
static_assert(magnitude(double(quaternions[1024].w) - sqrt_half) <= eps &&
                  magnitude(double(quaternions[1024].z) - sqrt_half) <= eps && magnitude(double(quaternions[2048].w)) <= eps &&
                  magnitude(double(quaternions[2048].z) - 1) <= eps,
              "entry 1024 is the quarter turn (1 + k)/√2 and entry 2048 the half turn k, within 1 eps");
static_assert(measured_next <= 3,
              "q_i q_1 is q_(i+1) within 3 eps (measured: 2), and q_4095 q_1 is −1: a whole turn is −1, not 1");
static_assert(measured_composition <= 4,
              "q_i q_j is ±q_(i+j) within 4 eps (measured: 3), the sign − past a whole turn (every 64th i and j)");
static_assert(matrices_about_z(matrices), "every matrix is [c −s 0; s c 0; 0 0 1], exactly");
static_assert(measured_matrix <= 3,
              "every matrix's c and s are cos θ and sin θ within 3 eps of the double values (measured: 1.46)");
static_assert(close(matrices[1024] * vec3<float>{1, 0, 0}, {0, 1, 0}, 2 * eps) &&
                  close(matrices[1024] * vec3<float>{0, 1, 0}, {-1, 0, 0}, 2 * eps),
              "matrix 1024 (a quarter turn) turns x into y and y into −x, within 2 eps: right-handed, active");
static_assert(close(hamilton::rotate(quaternions[512], {1, 0, 0}), matrices[512] * vec3<float>{1, 0, 0}, 2 * eps),
              "rotate(q_512, x) is matrix 512 times x, within 2 eps");

// ---- The C header
int failed_checks = 0;

void check(bool ok, const std::string& what) {
  std::printf("  check: %-84s %s\n", what.c_str(), ok ? "yes" : "NO");
  if (!ok) ++failed_checks;
}

// A float as a C hexadecimal float literal: %a of the (exact) double, and the suffix f. %a is
// exact in binary (C99 7.19.6.1), so the literal is the float itself; checked by reading it back.
int literals_not_read_back = 0;
std::string literal(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%a", double(v));
  if (bits(std::strtof(text, nullptr)) != bits(v)) ++literals_not_read_back;
  return std::string(text).append("f");
}

bool write_header(const std::string& path, const quaternion_table& q, const matrix_table& m) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (!file) return false;
  std::fprintf(file,
               "/* rotation_table.h: %zu headings about the z axis, as unit quaternions and rotation matrices in float.\n"
               " * Written by hamilton %d.%d.%d's examples/rotation_table, which computed the table at compile time\n"
               " * (constexpr) and checked it with static_assert: do not edit.\n"
               " *\n"
               " * Entry i is the rotation by the angle float(i) * step about z, step = 0x1.921fb6p-10f = float(2 pi)/%zu:\n"
               " *   hamilton_headings[i]           = hamilton::from_axis_angle(vec3<float>{0, 0, 1}, float(i) * step),\n"
               " *                                    as {w, x, y, z} (scalar first): cos(angle/2) + k sin(angle/2);\n"
               " *   hamilton_heading_matrices[i]   = hamilton::to_matrix(that quaternion), row-major, acting on column\n"
               " *                                    vectors (v' = M v): {{c, -s, 0}, {s, c, 0}, {0, 0, 1}}.\n"
               " * Rotations are active and right-handed: entry %zu turns x into y. The same calls at run time give\n"
               " * the same bits (with -ffp-contract=off). Each value is a hexadecimal float literal: exactly the\n"
               " * float computed. Valid C99 and C++17.\n"
               " */\n"
               "#ifndef HAMILTON_ROTATION_TABLE_H\n"
               "#define HAMILTON_ROTATION_TABLE_H\n\n"
               "#define HAMILTON_HEADINGS %zu\n\n",
               headings, HAMILTON_VERSION_MAJOR, HAMILTON_VERSION_MINOR, HAMILTON_VERSION_PATCH, headings, headings / 4,
               headings);
  std::fprintf(file, "static const float hamilton_headings[HAMILTON_HEADINGS][4] = {\n");
  for (std::size_t i = 0; i < headings; ++i)
    std::fprintf(file, "  {%s, %s, %s, %s}%s /* %zu */\n", literal(q[i].w).c_str(), literal(q[i].x).c_str(),
                 literal(q[i].y).c_str(), literal(q[i].z).c_str(), i + 1 < headings ? "," : "", i);
  std::fprintf(file, "};\n\nstatic const float hamilton_heading_matrices[HAMILTON_HEADINGS][3][3] = {\n");
  for (std::size_t i = 0; i < headings; ++i) {
    std::string rows;
    for (std::size_t r = 0; r < 3; ++r)
      rows.append(r ? ", {" : "{")
          .append(literal(m[i].m[r][0]))
          .append(", ")
          .append(literal(m[i].m[r][1]))
          .append(", ")
          .append(literal(m[i].m[r][2]))
          .append("}");
    std::fprintf(file, "  {%s}%s /* %zu */\n", rows.c_str(), i + 1 < headings ? "," : "", i);
  }
  std::fprintf(file, "};\n\n#endif /* HAMILTON_ROTATION_TABLE_H */\n");
  const bool written = !std::ferror(file);
  return std::fclose(file) == 0 && written;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "rotation_table.h";

  std::printf("%zu headings about z, q_i = from_axis_angle(z, float(i) * step), step = float(2 pi)/%zu, in float,\n"
              "and their matrices to_matrix(q_i): built by the compiler and checked by static_assert\n",
              headings, headings);
  std::printf("  (errors in eps = 2^-23, the ulp of 1f; measured at compile time, bounds in the static_asserts)\n");
  std::printf("  | |q|^2 - 1 |                                        %.3g (bound 1)\n", measured_unit);
  std::printf("  q_i against cos(t/2) + k sin(t/2) in double          %.3g (bound 1)\n", measured_half_angle);
  std::printf("  q_i q_1 against q_(i+1) (q_4095 q_1 against -1)      %.3g (bound 3)\n", measured_next);
  std::printf("  q_i q_j against +-q_(i+j), every 64th i and j        %.3g (bound 4)\n", measured_composition);
  std::printf("  matrix (c, s) against cos t, sin t in double         %.3g (bound 3)\n", measured_matrix);

  std::printf("\n  entry  degrees     w            z            (w, z) as C literals\n");
  for (const std::size_t i : {std::size_t(0), std::size_t(1), std::size_t(512), std::size_t(1024), std::size_t(2048),
                              std::size_t(3072), std::size_t(4095)}) {
    const quaternion<float> q = quaternions[i];
    std::printf("  %-5zu  %-10.6f  %-11.9f  %-11.9f  %s, %s\n", i, double(i) * 360.0 / double(headings), double(q.w),
                double(q.z), literal(q.w).c_str(), literal(q.z).c_str());
  }

  // At run time: the same calls, with the step through a volatile, so that the compiler cannot fold them
  volatile float runtime_step = step;
  const quaternion_table at_run_time = make_quaternions(runtime_step);
  const matrix_table matrices_at_run_time = make_matrices(at_run_time);
  std::size_t differ = 0, first = headings;
  for (std::size_t i = 0; i < headings; ++i) {
    const quaternion<float> a = at_run_time[i], b = quaternions[i];
    bool same = bits(a.w) == bits(b.w) && bits(a.x) == bits(b.x) && bits(a.y) == bits(b.y) && bits(a.z) == bits(b.z);
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t c = 0; c < 3; ++c) same = same && bits(matrices_at_run_time[i].m[r][c]) == bits(matrices[i].m[r][c]);
    if (!same && differ++ == 0) first = i;
  }
  std::printf("\n");
  char what[160];
  const std::string where = differ ? std::string(", the first at ").append(std::to_string(first)) : std::string();
  std::snprintf(what, sizeof what, "the %zu quaternions and matrices computed at run time have the compiler's bits (%zu differ%s)",
                headings, differ, where.c_str());
  check(differ == 0, what);

  literals_not_read_back = 0;
  const bool written = write_header(path, quaternions, matrices);
  if (!written) std::fprintf(stderr, "rotation_table: cannot write %s\n", path.c_str());
  check(written, "the C header is written");
  std::snprintf(what, sizeof what, "each of its %zu hexadecimal literals reads back (strtof) as the same float (%d do not)",
                headings * 13, literals_not_read_back);
  check(literals_not_read_back == 0, what);
  if (written) std::printf("wrote %s\n", path.c_str());

  if (failed_checks != 0) {
    std::printf("\n%d check(s) FAILED\n", failed_checks);
    return 1;
  }
  std::printf("\nall checks hold\n");
  return 0;
}
