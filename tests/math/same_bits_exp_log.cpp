// tests/math/same_bits_exp_log.cpp: exp and log compute the same bits at compile time and at run
// time (4096-entry constexpr tables against the same calls on opaque inputs), exp past its
// overflow and underflow edges, log over every exponent.
#include "same_bits.hpp"

#include <hamilton/math/exp_log.hpp>

namespace {
namespace hm = hamilton::math;
using same_bits::make_inputs;
using same_bits::spread;
using same_bits::table_size;

// |x| up to 2^11: beyond both edges of exp in double and float
constexpr spread exp_spread{-20, 20, -60, 10};
template<class F> constexpr spread log_spread() {
  return sizeof(F) == 8 ? spread{0, 100, -1074, 1023} : spread{0, 100, -149, 127};
}

template<class F> struct exp_case {
  static constexpr std::array<F, table_size> a = make_inputs<F>(exp_spread, 41), b{};
  static constexpr F f(F x, F) { return hm::exp(x); }
};
template<class F> struct log_case {
  static constexpr std::array<F, table_size> a = make_inputs<F>(log_spread<F>(), 42), b{};
  static constexpr F f(F x, F) { return hm::log(x); }
};
}  // namespace

TEST_CASE("exp double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<exp_case<double>>() == 0);
}
TEST_CASE("exp float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<exp_case<float>>() == 0);
}
TEST_CASE("log double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<log_case<double>>() == 0);
}
TEST_CASE("log float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<log_case<float>>() == 0);
}
