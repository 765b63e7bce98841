// Proofs for random.hpp: SplitMix64's published outputs, Shoemake's map, and a table of random
// rotations made at compile time from a seed (Clang proves them constexpr). static_assert only.
#include <hamilton/random.hpp>

#include <array>
#include <cstddef>
#include <cstdint>

namespace {
using namespace hamilton;
namespace fp = hamilton::math::detail;
using qd = quaternion<double>;
constexpr double eps = 0x1p-52;

static_assert([] {
  splitmix64 g{0}, h{1234567};
  return g() == 0xe220a8397b1dcdafu && g() == 0x6e789e6aa1b965f4u && g() == 0x06c45d188009454fu &&
         h() == 6457827717110365317u && h() == 3203168211198807973u && h() == 9817491932198370423u;
}(), "splitmix64: the reference implementation's outputs for seeds 0 and 1234567");
static_assert(splitmix64::min() == 0 && splitmix64::max() == ~std::uint64_t(0), "splitmix64 covers all 64 bits");

static_assert(uniform_rotation(0.0, 0.0, 0.0) == qd{0, 0, 1, 0} && uniform_rotation(1.0, 0.0, 0.0) == qd{1, 0, 0, 0} &&
                  fp::abs(uniform_rotation(1.0, 0.0, 0.25).z - 1) <= eps,
              "Shoemake's map: u1 = 0 puts the rotation in the (x, y) circle, u1 = 1 in the (w, z) one");

// A compile-time table of 64 random rotations from a seed: unit, and different from one another
constexpr std::array<qd, 64> table = [] {
  std::array<qd, 64> t{};
  splitmix64 g{2026};
  for (qd& q : t) q = random_rotation<double>(g);
  return t;
}();
static_assert([] {
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (fp::abs(squared_norm(table[i]) - 1) > 4 * eps) return false;
    for (std::size_t j = 0; j < i; ++j)
      if (table[i] == table[j]) return false;
  }
  return true;
}(), "a constexpr table of random rotations from a seed: each unit within 4 eps, no two equal");
static_assert([] {
  splitmix64 g{2026};
  const qd first = random_rotation<double>(g);
  const quaternion<float> f = [] {
    splitmix64 h{2026};
    return random_rotation<float>(h);
  }();
  return first == table[0] && fp::abs(double(f.w) - first.w) <= 0x1p-22 && fp::abs(double(f.x) - first.x) <= 0x1p-22;
}(), "the same seed, the same rotations; float draws the top 24 bits of the same numbers (within 2 float ulps)");
}  // namespace
