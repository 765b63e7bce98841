// firmware/tests/same_bits_math.cpp: hamilton::math's float and double functions compute the same
// bits at run time on the target as at compile time (HAMILTON_FIRMWARE_MATH_N inputs a table:
// specials, uniform values, random magnitudes, random bit patterns). Also exp on
// [−2^-32, −2^-33), where the issue says exp(double) differs on M3 and M4F.
#include <hamilton/math.hpp>

#include "same_bits.hpp"

#ifndef HAMILTON_FIRMWARE_MATH_N
#define HAMILTON_FIRMWARE_MATH_N 256
#endif

namespace {
namespace hm = hamilton::math;
using same_bits::all_magnitudes;
using same_bits::spread;
constexpr std::size_t n = HAMILTON_FIRMWARE_MATH_N;
template<class F> constexpr std::array<F, n> inputs(spread s, std::uint64_t seed) { return same_bits::make_inputs<F, n>(s, seed); }

constexpr spread trig_spread{-6.283185307179586, 6.283185307179586, -40, 90};
constexpr spread unit_spread{-1, 1, -60, 0};
constexpr spread exp_spread{-20, 20, -60, 10};

template<class F> struct sqrt_case {
  using scalar = F;
  static constexpr std::array<F, n> a = inputs<F>(all_magnitudes<F>(0, 1e6), 11), b{};
  static constexpr F f(F x, F) { return hm::sqrt(x); }
};
template<class F> struct hypot_case {
  using scalar = F;
  static constexpr std::array<F, n> a = inputs<F>(all_magnitudes<F>(-100, 100), 12),
                                    b = inputs<F>(all_magnitudes<F>(-100, 100), 13);
  static constexpr F f(F x, F y) { return hm::hypot(x, y); }
};
template<class F> struct sin_case {
  using scalar = F;
  static constexpr std::array<F, n> a = inputs<F>(trig_spread, 21), b{};
  static constexpr F f(F x, F) { return hm::sin(x); }
};
template<class F> struct cos_case {
  using scalar = F;
  static constexpr std::array<F, n> a = inputs<F>(trig_spread, 22), b{};
  static constexpr F f(F x, F) { return hm::cos(x); }
};
template<class F> struct tan_case {
  using scalar = F;
  static constexpr std::array<F, n> a = inputs<F>(trig_spread, 23), b{};
  static constexpr F f(F x, F) { return hm::tan(x); }
};
template<class F> struct sincos_case {
  using scalar = F;
  static constexpr std::array<F, n> a = inputs<F>(trig_spread, 24), b{};
  static constexpr hm::sincos_result<F> f(F x, F) { return hm::sincos(x); }
};
template<class F> struct asin_case {
  using scalar = F;
  static constexpr std::array<F, n> a = inputs<F>(unit_spread, 31), b{};
  static constexpr F f(F x, F) { return hm::asin(x); }
};
template<class F> struct acos_case {
  using scalar = F;
  static constexpr std::array<F, n> a = inputs<F>(unit_spread, 32), b{};
  static constexpr F f(F x, F) { return hm::acos(x); }
};
template<class F> struct atan_case {
  using scalar = F;
  static constexpr std::array<F, n> a = inputs<F>(all_magnitudes<F>(-10, 10), 33), b{};
  static constexpr F f(F x, F) { return hm::atan(x); }
};
template<class F> struct atan2_case {
  using scalar = F;
  static constexpr std::array<F, n> a = inputs<F>(all_magnitudes<F>(-10, 10), 34),
                                    b = inputs<F>(all_magnitudes<F>(-10, 10), 35);
  static constexpr F f(F y, F x) { return hm::atan2(y, x); }
};
template<class F> struct exp_case {
  using scalar = F;
  static constexpr std::array<F, n> a = inputs<F>(exp_spread, 41), b{};
  static constexpr F f(F x, F) { return hm::exp(x); }
};
// x in [−2^-32, −2^-33): e^x = 1 + x + ..., the sum 1 + t rounded on the grid of 2^-53
template<class F> struct exp_near_zero_case {
  using scalar = F;
  static constexpr std::array<F, n> a = [] {
    std::array<F, n> v{};
    same_bits::rng r{43};
    for (F& x : v) {
      x = same_bits::random_exponent<F>(r, -33, -33);
      if (x > F(0)) x = -x;
    }
    return v;
  }();
  static constexpr std::array<F, n> b{};
  static constexpr F f(F x, F) { return hm::exp(x); }
};
template<class F> struct log_case {
  using scalar = F;
  static constexpr std::array<F, n> a = inputs<F>(sizeof(F) == 8 ? spread{0, 100, -1074, 1023} : spread{0, 100, -149, 127}, 42),
                                    b{};
  static constexpr F f(F x, F) { return hm::log(x); }
};
}  // namespace

int main() {
  using same_bits::check_both;
  check_both<sqrt_case>("sqrt");
  check_both<hypot_case>("hypot");
  check_both<sin_case>("sin");
  check_both<cos_case>("cos");
  check_both<tan_case>("tan");
  check_both<sincos_case>("sincos");
  check_both<asin_case>("asin");
  check_both<acos_case>("acos");
  check_both<atan_case>("atan");
  check_both<atan2_case>("atan2");
  check_both<exp_case>("exp");
  check_both<exp_near_zero_case>("exp on [-2^-32, -2^-33)");
  check_both<log_case>("log");
  return same_bits::summary("same bits, hamilton::math");
}
