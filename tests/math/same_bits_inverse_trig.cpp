// tests/math/same_bits_inverse_trig.cpp: asin, acos, atan and atan2 compute the same bits at
// compile time and at run time (4096-entry constexpr tables against the same calls on opaque
// inputs).
#include "same_bits.hpp"

#include <hamilton/math/inverse_trig.hpp>

namespace {
namespace hm = hamilton::math;
using same_bits::all_magnitudes;
using same_bits::make_inputs;
using same_bits::spread;
using same_bits::table_size;

// |x| up to 2 (half of them outside the domain of asin and acos: NaN)
constexpr spread unit_spread{-1, 1, -60, 0};

template<class F> struct asin_case {
  static constexpr std::array<F, table_size> a = make_inputs<F>(unit_spread, 31), b{};
  static constexpr F f(F x, F) { return hm::asin(x); }
};
template<class F> struct acos_case {
  static constexpr std::array<F, table_size> a = make_inputs<F>(unit_spread, 32), b{};
  static constexpr F f(F x, F) { return hm::acos(x); }
};
template<class F> struct atan_case {
  static constexpr std::array<F, table_size> a = make_inputs<F>(all_magnitudes<F>(-10, 10), 33), b{};
  static constexpr F f(F x, F) { return hm::atan(x); }
};
template<class F> struct atan2_case {
  static constexpr std::array<F, table_size> a = make_inputs<F>(all_magnitudes<F>(-10, 10), 34),
                                              b = make_inputs<F>(all_magnitudes<F>(-10, 10), 35);
  static constexpr F f(F y, F x) { return hm::atan2(y, x); }
};
}  // namespace

TEST_CASE("asin double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<asin_case<double>>() == 0);
}
TEST_CASE("asin float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<asin_case<float>>() == 0);
}
TEST_CASE("acos double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<acos_case<double>>() == 0);
}
TEST_CASE("acos float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<acos_case<float>>() == 0);
}
TEST_CASE("atan double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<atan_case<double>>() == 0);
}
TEST_CASE("atan float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<atan_case<float>>() == 0);
}
TEST_CASE("atan2 double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<atan2_case<double>>() == 0);
}
TEST_CASE("atan2 float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<atan2_case<float>>() == 0);
}
