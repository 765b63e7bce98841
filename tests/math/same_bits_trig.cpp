// tests/math/same_bits_trig.cpp: sin, cos, tan and sincos compute the same bits at compile time
// and at run time (4096-entry constexpr tables against the same calls on opaque inputs), over
// [−2π, 2π], magnitudes up to 2^90 and random bit patterns (up to DBL_MAX, NaN, inf).
#include "same_bits.hpp"

#include <hamilton/math/trig.hpp>

namespace {
namespace hm = hamilton::math;
using same_bits::make_inputs;
using same_bits::spread;
using same_bits::table_size;

constexpr spread trig_spread{-6.283185307179586, 6.283185307179586, -40, 90};

template<class F> struct sin_case {
  static constexpr std::array<F, table_size> a = make_inputs<F>(trig_spread, 21), b{};
  static constexpr F f(F x, F) { return hm::sin(x); }
};
template<class F> struct cos_case {
  static constexpr std::array<F, table_size> a = make_inputs<F>(trig_spread, 22), b{};
  static constexpr F f(F x, F) { return hm::cos(x); }
};
template<class F> struct tan_case {
  static constexpr std::array<F, table_size> a = make_inputs<F>(trig_spread, 23), b{};
  static constexpr F f(F x, F) { return hm::tan(x); }
};
template<class F> struct sincos_case {
  static constexpr std::array<F, table_size> a = make_inputs<F>(trig_spread, 24), b{};
  static constexpr hm::sincos_result<F> f(F x, F) { return hm::sincos(x); }
};
}  // namespace

TEST_CASE("sin double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<sin_case<double>>() == 0);
}
TEST_CASE("sin float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<sin_case<float>>() == 0);
}
TEST_CASE("cos double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<cos_case<double>>() == 0);
}
TEST_CASE("cos float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<cos_case<float>>() == 0);
}
TEST_CASE("tan double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<tan_case<double>>() == 0);
}
TEST_CASE("tan float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<tan_case<float>>() == 0);
}
TEST_CASE("sincos double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<sincos_case<double>>() == 0);
}
TEST_CASE("sincos float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<sincos_case<float>>() == 0);
}

TEST_CASE("the float Payne-Hanek windows are the bits of 2/pi from the table of double reduction") {
  namespace d = hamilton::math::detail;
  for (std::size_t k = 0; k < d::float_windows.size(); ++k) {
    const int g = int(k) + 143 - 150 - 1 + 63, i = g >> 6, s = g & 63;  // bit g of two_over_pi_bits
    const std::uint64_t t0 = d::two_over_pi_bits[std::size_t(i)], t1 = d::two_over_pi_bits[std::size_t(i + 1)],
                        t2 = d::two_over_pi_bits[std::size_t(i + 2)];
    const std::uint64_t high = s == 0 ? t0 : (t0 << s) | (t1 >> (64 - s)), low = s == 0 ? t1 : (t1 << s) | (t2 >> (64 - s));
    INFO("window " << k);
    CHECK(d::float_windows[k].high == high);
    CHECK(d::float_windows[k].low == low);
  }
}
