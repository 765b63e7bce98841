// tests/rotation_table_header.cpp: the C header that examples/rotation_table wrote at build time
// (rotation_table.h: the table the compiler computed, as hexadecimal float literals) holds the
// bits of the same calls made at run time, from_axis_angle(z, float(i) * step) and to_matrix,
// on a step and a count that come through volatiles, so that the optimizer cannot fold them.
// Plain main: prints the first entry that differs (and how many do) and exits non-zero.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstdio>

#include <hamilton/axis_angle.hpp>
#include <hamilton/matrix.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rotation.hpp>

#include "rotation_table.h"

namespace {

std::uint32_t bits(float v) { return std::bit_cast<std::uint32_t>(v); }

std::size_t differ = 0;

// One value of the header against the run time's: reports the first that differs
void compare(const char* table, std::size_t i, const char* component, float in_header, float at_run_time) {
  if (bits(in_header) == bits(at_run_time)) return;
  if (differ++ == 0)
    std::printf("first difference: %s[%zu] %s is %a (0x%08x) in the header, %a (0x%08x) at run time\n", table, i, component,
                double(in_header), unsigned(bits(in_header)), double(at_run_time), unsigned(bits(at_run_time)));
}

}  // namespace

int main() {
  // The step float(2π)/4096 and the number of headings, unknown to the optimizer
  volatile float step_source = 0x1.921fb6p-10f;
  volatile std::size_t count_source = 4096;
  const float step = step_source;
  const std::size_t count = count_source;
  if (count != HAMILTON_HEADINGS || sizeof hamilton_headings / sizeof hamilton_headings[0] != count ||
      sizeof hamilton_heading_matrices / sizeof hamilton_heading_matrices[0] != count) {
    std::printf("the header holds %zu headings and %zu matrices, not %zu\n", sizeof hamilton_headings / sizeof hamilton_headings[0],
                sizeof hamilton_heading_matrices / sizeof hamilton_heading_matrices[0], count);
    return 1;
  }

  static const char* const quaternion_components[4] = {"w", "x", "y", "z"};
  static const char* const matrix_entries[3][3] = {{"m00", "m01", "m02"}, {"m10", "m11", "m12"}, {"m20", "m21", "m22"}};
  for (std::size_t i = 0; i < count; ++i) {
    const hamilton::quaternion<float> q = hamilton::from_axis_angle(hamilton::vec3<float>{0, 0, 1}, float(i) * step);
    const float at_run_time[4] = {q.w, q.x, q.y, q.z};
    for (std::size_t c = 0; c < 4; ++c)
      compare("hamilton_headings", i, quaternion_components[c], hamilton_headings[i][c], at_run_time[c]);
    const hamilton::mat3<float> m = hamilton::to_matrix(q);
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t c = 0; c < 3; ++c)
        compare("hamilton_heading_matrices", i, matrix_entries[r][c], hamilton_heading_matrices[i][r][c], m.m[r][c]);
  }
  if (differ != 0) {
    std::printf("%zu of the %zu values in rotation_table.h differ from the same calls at run time\n", differ, count * 13);
    return 1;
  }
  std::printf("the %zu headings and %zu matrices of rotation_table.h (%zu values) have the bits of the same calls at run time\n",
              count, count, count * 13);
  return 0;
}
