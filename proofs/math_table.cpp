// proofs/math_table.cpp: a 4096-entry sine and cosine table over [0, 2π) is one constexpr
// variable under each compiler's default constexpr limits (GCC: 33,554,432 operations; Clang:
// 1,048,576 steps an evaluation), and its entries are right. static_assert only.
#include <hamilton/math/trig.hpp>

#include <array>
#include <cstddef>

namespace {

namespace hm = hamilton::math;
constexpr std::size_t entries = 4096;
constexpr double step = 0x1.921fb54442d18p-10;  // 2π / 4096, exactly (the double 2π over a power of two)
constexpr double ulp_of_one = 0x1p-52;

// sincos(i · 2π/4096) for i in [0, 4096), computed by the compiler in one evaluation
constexpr std::array<hm::sincos_result<double>, entries> table = [] {
  std::array<hm::sincos_result<double>, entries> t{};
  for (std::size_t i = 0; i < entries; ++i) t[i] = hm::sincos(double(i) * step);
  return t;
}();

constexpr double magnitude(double x) { return x < 0 ? -x : x; }

// Entries i and n − i (angles x and 2π − x): sin opposite, cos equal, within `tolerance`.
// The angles are x_i = i·step rounded, so the pair differs from an exact symmetry by a few
// units of 2^-53; with each entry within 1 ulp, 2^-50 (4 ulps of 1) is generous and still tight.
constexpr bool symmetric(std::size_t n, double sin_sign, double cos_sign, double tolerance) {
  for (std::size_t i = 1; i < n; ++i) {
    if (magnitude(table[n - i].sin - sin_sign * table[i].sin) > tolerance) return false;
    if (magnitude(table[n - i].cos - cos_sign * table[i].cos) > tolerance) return false;
  }
  return true;
}
constexpr bool pythagorean(double tolerance) {
  for (const hm::sincos_result<double>& e : table)
    if (magnitude(e.sin * e.sin + e.cos * e.cos - 1.0) > tolerance) return false;
  return true;
}
constexpr bool within_unit_interval() {
  for (const hm::sincos_result<double>& e : table)
    if (!(e.sin >= -1.0 && e.sin <= 1.0 && e.cos >= -1.0 && e.cos <= 1.0)) return false;
  return true;
}

}  // namespace

static_assert(table.size() == 4096, "the table has 4096 entries");
static_assert(table[0].sin == 0.0 && table[0].cos == 1.0, "sin 0 == 0 and cos 0 == 1, exactly");
static_assert(table[1024].sin <= 1.0 && table[1024].sin >= 1.0 - ulp_of_one / 2,
              "sin of the double nearest π/2 (entry 1024) is within an ulp of 1");
static_assert(magnitude(table[1024].cos) < 1e-16, "cos of the double nearest π/2 is tiny (6.1e-17)");
static_assert(table[2048].cos >= -1.0 && table[2048].cos <= -1.0 + ulp_of_one / 2,
              "cos of the double nearest π (entry 2048) is within an ulp of −1");
static_assert(magnitude(table[2048].sin) < 2e-16, "sin of the double nearest π is tiny (1.2e-16)");
static_assert(table[512].sin == table[512].cos || magnitude(table[512].sin - table[512].cos) <= ulp_of_one / 2,
              "sin and cos of the double nearest π/4 agree to an ulp");
static_assert(symmetric(entries, -1.0, 1.0, 0x1p-50), "sin(2π − x) == −sin x and cos(2π − x) == cos x, to 4 ulps of 1");
static_assert(symmetric(entries / 2, 1.0, -1.0, 0x1p-50), "sin(π − x) == sin x and cos(π − x) == −cos x, to 4 ulps of 1");
static_assert(pythagorean(0x1p-50), "sin² + cos² is within 4 ulps of 1 for every entry");
static_assert(within_unit_interval(), "every sine and cosine lies in [−1, 1]");
