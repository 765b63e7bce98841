// exact_rotation: rotations in exact rational arithmetic. A rotation keeps lengths, and over
// the rationals that is an equality of fractions, |v'|² == |v|², not a tolerance.
// rotate_exact / to_matrix_exact take any non-zero quaternion; rotate / to_matrix a unit one.

#include <cstdio>
#include <string>

#include <hamilton.hpp>

#include "print.hpp"

using hamilton::mat3;
using hamilton::quaternion;
using hamilton::rational;
using hamilton::vec3;
using example::to_string;

namespace {

using rational_quaternion = quaternion<rational>;
using rational_vector = vec3<rational>;

int failed_checks = 0;

void check(bool ok, const std::string& what) {
  std::printf("  check: %-58s %s\n", what.c_str(), ok ? "yes" : "NO");
  if (!ok) ++failed_checks;
}

/** Prints how q rotates v: the matrix, the result three ways, and the length check. */
void show(const char* title, const rational_quaternion& q, const rational_vector& v) {
  const mat3<rational> m = hamilton::to_matrix_exact(q);
  const rational_vector rotated = hamilton::rotate_exact(q, v);
  const rational_quaternion product = q * hamilton::pure(v) * hamilton::inverse(q);
  const rational_vector by_matrix = m * v;
  const rational before = squared_norm(v), after = squared_norm(rotated);

  std::printf("%s\n", title);
  std::printf("  q           = %s\n", to_string(q).c_str());
  std::printf("  |q|^2       = %s\n", to_string(squared_norm(q)).c_str());
  std::printf("  R = to_matrix_exact(q) =\n%s", to_string(m, "      ").c_str());
  std::printf("  v           = %s\n", to_string(v).c_str());
  std::printf("  q v q^-1    = %s\n", to_string(product).c_str());
  std::printf("  v' = rotate_exact(q, v) = %s\n", to_string(rotated).c_str());
  std::printf("  R v         = %s\n", to_string(by_matrix).c_str());
  std::printf("  |v|^2       = %s\n", to_string(before).c_str());
  std::printf("  |v'|^2      = %s\n", to_string(after).c_str());
  check(after == before, "|v'|^2 == |v|^2, exactly");
  check(by_matrix == rotated, "R v == rotate_exact(q, v)");
  check(product == hamilton::pure(rotated), "q v q^-1 is the pure quaternion 0 + v'");
  check(determinant(m) == 1 && transpose(m) * m == mat3<rational>::identity(), "R is a rotation: det R == 1, R^T R == I");
  if (squared_norm(q) == 1) {
    check(hamilton::rotate(q, v) == rotated && hamilton::to_matrix(q) == m,
          "q is a unit: rotate and to_matrix agree");
  }
  std::printf("\n");
}

// The quaternion 1 + 2i + 2j + 0k, written with the literals, as a rational quaternion.
using namespace hamilton::literals;
constexpr quaternion<long long> integer_q = 1 + 2_i + 2_j;
constexpr rational_quaternion q_non_unit{integer_q.w, integer_q.x, integer_q.y, integer_q.z};
constexpr rational_vector v_non_unit{1, rational(2, 3), rational(-1, 2)};
// The same rotation, computed by the compiler.
constexpr rational_vector rotated_at_compile_time = hamilton::rotate_exact(q_non_unit, v_non_unit);
static_assert(squared_norm(rotated_at_compile_time) == squared_norm(v_non_unit),
              "the rotation keeps the length, exactly, at compile time too");

}  // namespace

int main() {
  const rational half(1, 2);
  show("1. A unit quaternion: q = (1 + i + j + k)/2, a third of a turn about (1, 1, 1)",
       {half, half, half, half}, {1, 2, 3});
  show("2. A unit quaternion with rational parts: q = 3/5 + (4/5)i, about the x axis",
       {rational(3, 5), rational(4, 5), 0, 0}, {1, 1, 1});
  show("3. A quaternion that is not a unit: q = 1 + 2i + 2j + 0k (rotate_exact divides by |q|^2)",
       q_non_unit, v_non_unit);

  std::printf("4. At compile time and composed\n");
  const rational_vector at_run_time = hamilton::rotate_exact(q_non_unit, v_non_unit);
  std::printf("  rotate_exact(q3, v3) computed by the compiler = %s\n", to_string(rotated_at_compile_time).c_str());
  check(at_run_time == rotated_at_compile_time, "the same fractions at compile time and at run time");
  const rational_quaternion p{rational(3, 5), rational(4, 5), 0, 0};
  const rational_vector v{1, rational(2, 3), rational(-1, 2)};
  const rational_vector composed = hamilton::rotate_exact(p * q_non_unit, v);
  std::printf("  rotate_exact(p * q, v) with p = %s, q = %s:\n    %s\n", to_string(p).c_str(),
              to_string(q_non_unit).c_str(), to_string(composed).c_str());
  check(composed == hamilton::rotate_exact(p, hamilton::rotate_exact(q_non_unit, v)),
        "rotate(p * q, v) == rotate(p, rotate(q, v)): q acts first");

  if (failed_checks != 0) {
    std::printf("\n%d check(s) FAILED\n", failed_checks);
    return 1;
  }
  std::printf("\nall checks hold exactly\n");
  return 0;
}
