// tests/math/same_bits_harness.cpp: the harness itself can fail. Functions that differ between
// compile time and run time only in the sign of a zero, or of a NaN, are caught.
#include "same_bits.hpp"

#include <limits>
#include <type_traits>

namespace {
using same_bits::make_inputs;
using same_bits::spread;
using same_bits::table_size;

template<class F> struct zero_sign_differs {
  static constexpr std::array<F, table_size> a = make_inputs<F>(spread{-1, 1, -20, 20}, 1), b{};
  static constexpr F f(F x, F) {
    if (std::is_constant_evaluated() || x != F(0)) return x;
    return -x;
  }
};
template<class F> struct nan_sign_differs {
  static constexpr std::array<F, table_size> a = make_inputs<F>(spread{-1, 1, -20, 20}, 2), b{};
  static constexpr F f(F x, F) {
    if (x == x) return x;
    return std::is_constant_evaluated() ? std::numeric_limits<F>::quiet_NaN() : -std::numeric_limits<F>::quiet_NaN();
  }
};
template<class F> struct identical {
  static constexpr std::array<F, table_size> a = make_inputs<F>(spread{-1, 1, -20, 20}, 3), b{};
  static constexpr F f(F x, F) { return x; }
};
}  // namespace

TEST_CASE("harness: a difference in the sign of zero only is caught") {
  CHECK(same_bits::mismatches<zero_sign_differs<double>>() >= 2);
  CHECK(same_bits::mismatches<zero_sign_differs<float>>() >= 2);
}
TEST_CASE("harness: a difference in the sign of NaN only is caught") {
  CHECK(same_bits::mismatches<nan_sign_differs<double>>() >= 2);
  CHECK(same_bits::mismatches<nan_sign_differs<float>>() >= 2);
}
TEST_CASE("harness: the identity passes") {
  CHECK(same_bits::mismatches<identical<double>>() == 0);
  CHECK(same_bits::mismatches<identical<float>>() == 0);
}
