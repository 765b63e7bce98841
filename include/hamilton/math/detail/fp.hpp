// hamilton/math/detail/fp.hpp: IEEE-754 bit-level helpers for float and double, all constexpr
// (std::bit_cast), shared by the elementary functions. Not public API.
// Layer 3 detail: standard headers only.
#pragma once

#include "../../config.hpp"  // first: the C++20 check

#include <bit>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace hamilton::math::detail {

// The unsigned integer of the same width, and the layout of the format
template<class F> struct ieee;
template<> struct ieee<double> {
  using bits_type = std::uint64_t;
  static constexpr int mantissa_bits = 52, exponent_bits = 11, bias = 1023;
};
template<> struct ieee<float> {
  using bits_type = std::uint32_t;
  static constexpr int mantissa_bits = 23, exponent_bits = 8, bias = 127;
};
template<class F> using bits_t = typename ieee<F>::bits_type;
template<class F> inline constexpr bits_t<F> sign_mask = bits_t<F>(1) << (sizeof(F) * 8 - 1);
template<class F> inline constexpr bits_t<F> mantissa_mask = (bits_t<F>(1) << ieee<F>::mantissa_bits) - 1;
template<class F> inline constexpr bits_t<F> exponent_mask = ~sign_mask<F> & ~mantissa_mask<F>;

template<class F> constexpr bits_t<F> to_bits(F x) noexcept { return std::bit_cast<bits_t<F>>(x); }
template<class F> constexpr F from_bits(bits_t<F> b) noexcept { return std::bit_cast<F>(b); }

// Classification, without comparisons that a NaN would confuse
template<class F> constexpr bool is_nan(F x) noexcept { return (to_bits(x) & ~sign_mask<F>) > exponent_mask<F>; }
template<class F> constexpr bool is_inf(F x) noexcept { return (to_bits(x) & ~sign_mask<F>) == exponent_mask<F>; }
template<class F> constexpr bool is_finite(F x) noexcept { return (to_bits(x) & exponent_mask<F>) != exponent_mask<F>; }
template<class F> constexpr bool sign_bit(F x) noexcept { return (to_bits(x) & sign_mask<F>) != 0; }

template<class F> constexpr F abs(F x) noexcept { return from_bits<F>(to_bits(x) & ~sign_mask<F>); }
template<class F> constexpr F copy_sign(F magnitude, F sign) noexcept {
  return from_bits<F>((to_bits(magnitude) & ~sign_mask<F>) | (to_bits(sign) & sign_mask<F>));
}

/** The biased exponent field (0 for zero and subnormals, all ones for inf and NaN). */
template<class F> constexpr int exponent_field(F x) noexcept {
  return int((to_bits(x) & exponent_mask<F>) >> ieee<F>::mantissa_bits);
}

/** 2^n exactly, for n in the normal range [1 − bias, bias]. */
template<class F> constexpr F power_of_two(int n) noexcept {
  return from_bits<F>(bits_t<F>(n + ieee<F>::bias) << ieee<F>::mantissa_bits);
}

/** x · 2^n, correctly rounded (also into and out of the subnormals, and to ±inf or ±0), as
 *  C's scalbn: done in steps that each stay exact or round once. */
template<class F> constexpr F scale_by_power_of_two(F x, int n) noexcept {
  constexpr int max_step = ieee<F>::bias;  // 2^bias is the largest power of two
  if (n > max_step) {
    x *= power_of_two<F>(max_step);
    n -= max_step;
    if (n > max_step) {
      x *= power_of_two<F>(max_step);
      n -= max_step;
      if (n > max_step) n = max_step;
    }
  } else if (n < 1 - ieee<F>::bias) {
    // Scale down in steps of 2^(min + digits), which keep an x of magnitude at least 2^-digits
    // normal, so that only the last step rounds (into the subnormals).
    constexpr int step = 1 - ieee<F>::bias + ieee<F>::mantissa_bits + 1;  // 2^step is normal
    x *= power_of_two<F>(step);
    n -= step;
    if (n < 1 - ieee<F>::bias) {
      x *= power_of_two<F>(step);
      n -= step;
      if (n < 1 - ieee<F>::bias) n = 1 - ieee<F>::bias;
    }
  }
  return x * power_of_two<F>(n);
}

/** x rounded to the nearest integer, ties to even (the default rounding mode), as a float.
 *  |x| < 2^mantissa_bits is assumed; larger x are integers already and come back as they are. */
template<class F> constexpr F round_to_nearest_integer(F x) noexcept {
  constexpr F shifter = F(bits_t<F>(3) << (ieee<F>::mantissa_bits - 1));  // 1.5 · 2^mantissa_bits
  if (!(abs(x) < F(bits_t<F>(1) << ieee<F>::mantissa_bits))) return x;
  const F r = (x + shifter) - shifter;
  return copy_sign(r, x);  // keeps −0 for −0.4
}

/** The number of representable values from a to b (0 when equal, 1 for neighbours; +0 and −0
 *  are 0 apart). For measuring errors in ulps; a and b must not be NaN. */
template<class F> constexpr bits_t<F> ulp_distance(F a, F b) noexcept {
  // Map the sign-magnitude bits onto an order-preserving unsigned line.
  const auto ordered = [](F x) {
    const bits_t<F> bits = to_bits(x);
    return (bits & sign_mask<F>) ? sign_mask<F> - (bits & ~sign_mask<F>) : sign_mask<F> + bits;
  };
  const bits_t<F> x = ordered(a), y = ordered(b);
  return x > y ? x - y : y - x;
}

// Exact two-term arithmetic without FMA (Dekker 1971; Knuth, TAOCP vol. 2, 4.2.2):
// a + b = s + e and a · b = p + e exactly, with |e| at most half an ulp of the leading term.
template<class F> struct two_term { F hi, lo; };
template<class F> constexpr two_term<F> two_sum(F a, F b) noexcept {
  const F s = a + b, bb = s - a, e = (a - (s - bb)) + (b - bb);
  return {s, e};
}
template<class F> constexpr two_term<F> fast_two_sum(F a, F b) noexcept {  // needs |a| >= |b|
  const F s = a + b, e = b - (s - a);
  return {s, e};
}
template<class F> constexpr two_term<F> split(F a) noexcept {  // Veltkamp: a = hi + lo, each half the bits
  constexpr F factor = F(bits_t<F>(1) << ((ieee<F>::mantissa_bits + 2) / 2)) + F(1);
  const F c = factor * a, hi = c - (c - a);
  return {hi, a - hi};
}
template<class F> constexpr two_term<F> two_product(F a, F b) noexcept {
  const F p = a * b;
  const two_term<F> x = split(a), y = split(b);
  const F e = ((x.hi * y.hi - p) + x.hi * y.lo + x.lo * y.hi) + x.lo * y.lo;
  return {p, e};
}

}  // namespace hamilton::math::detail
