// tests/math/same_bits_sqrt_hypot.cpp: sqrt and hypot compute the same bits at compile time and
// at run time (a 4096-entry constexpr table against the same calls on opaque inputs).
#include "same_bits.hpp"

#include <hamilton/math/sqrt.hpp>
#include <hamilton/math/hypot.hpp>

namespace {
namespace hm = hamilton::math;
using same_bits::all_magnitudes;
using same_bits::make_inputs;
using same_bits::table_size;


template<class F> struct sqrt_case {
  static constexpr std::array<F, table_size> a = make_inputs<F>(all_magnitudes<F>(0, 1e6), 11), b{};
  static constexpr F f(F x, F) { return hm::sqrt(x); }
};
template<class F> struct hypot_case {
  static constexpr std::array<F, table_size> a = make_inputs<F>(all_magnitudes<F>(-100, 100), 12),
                                              b = make_inputs<F>(all_magnitudes<F>(-100, 100), 13);
  static constexpr F f(F x, F y) { return hm::hypot(x, y); }
};
}  // namespace

TEST_CASE("sqrt double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<sqrt_case<double>>() == 0);
}
TEST_CASE("sqrt float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<sqrt_case<float>>() == 0);
}
TEST_CASE("hypot double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<hypot_case<double>>() == 0);
}
TEST_CASE("hypot float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<hypot_case<float>>() == 0);
}
