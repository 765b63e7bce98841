// tests/support/generators.hpp: RapidCheck generators for hamilton's types (test-only).
// RapidCheck scales integer ranges with its size parameter, which starts at 0 and grows; the
// generators here pin the size at its nominal 100, so that every case draws from the whole
// range, and shrink towards 0, so that a counterexample shrinks to small, readable values.
#pragma once

#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>

#include <rapidcheck.h>

#include <hamilton/quaternion.hpp>
#include <hamilton/rational.hpp>
#include <hamilton/vector.hpp>

#include "print.hpp"

namespace hamilton_test {

/** Any value of the integer type T, uniformly over its bits. */
template<std::integral T>
rc::Gen<T> uniform() {
  return rc::gen::resize(100, rc::gen::arbitrary<T>());
}

/** An integer uniform in [-half, half] (half < 2^62), shrinking towards 0. */
inline rc::Gen<std::int64_t> centered(std::int64_t half) {
  return rc::gen::map(rc::gen::resize(100, rc::gen::inRange<std::uint64_t>(0, 2 * std::uint64_t(half) + 1)),
                      [](std::uint64_t k) -> std::int64_t {
                        return k % 2 ? -std::int64_t((k + 1) / 2) : std::int64_t(k / 2);
                      });
}

// Floating point ---------------------------------------------------------------------------

/** A scalar in [-1, 1]: 0, ±1, a uniform value on the grid 2^-digits, or such a value scaled
 *  down by 2^-1..2^-24, so that the components of one quaternion differ in magnitude. */
template<std::floating_point F>
rc::Gen<F> unit_interval() {
  constexpr std::int64_t one = std::int64_t(1) << std::numeric_limits<F>::digits;
  return rc::gen::weightedOneOf<F>({
      {2, rc::gen::just(F(0))},
      {1, rc::gen::element(F(1), F(-1))},
      {4, rc::gen::map(centered(one), [](std::int64_t k) -> F { return F(k) / F(one); })},
      {2, rc::gen::apply([](std::int64_t k, int d) -> F { return std::ldexp(F(k) / F(one), -d); },
                         centered(one), rc::gen::resize(100, rc::gen::inRange(1, 25)))},
  });
}

/** A scalar of magnitude in [1/2, 1], either sign: the largest component of a generated value. */
template<std::floating_point F>
rc::Gen<F> leading() {
  constexpr std::int64_t one = std::int64_t(1) << std::numeric_limits<F>::digits;
  return rc::gen::map(centered(one / 2), [](std::int64_t k) -> F {
    return k < 0 ? F(k - one / 2) / F(one) : F(k + one / 2) / F(one);
  });
}

/** A quaternion 2^e (c0, c1, c2, c3) with e uniform in [-max_exponent, max_exponent], one
 *  component (at a random place) leading() and the others unit_interval(): so
 *  2^(e-1) <= |q| <= 2^(e+1), and tiny and huge quaternions are as likely as unit-sized ones. */
template<std::floating_point F>
rc::Gen<hamilton::quaternion<F>> scaled_quaternion(int max_exponent) {
  return rc::gen::apply(
      [](F lead, int place, F a, F b, F c, std::int64_t e) -> hamilton::quaternion<F> {
        // The lead goes to `place`; the three others fill the remaining places in order.
        F v[4];
        const F others[3] = {a, b, c};
        for (int i = 0, o = 0; i < 4; ++i) v[i] = i == place ? lead : others[o++];
        const int k = int(e);
        return {std::ldexp(v[0], k), std::ldexp(v[1], k), std::ldexp(v[2], k), std::ldexp(v[3], k)};
      },
      leading<F>(), rc::gen::resize(100, rc::gen::inRange(0, 4)), unit_interval<F>(), unit_interval<F>(),
      unit_interval<F>(), centered(max_exponent));
}

/** A vector 2^e (c0, c1, c2), built like scaled_quaternion: 2^(e-1) <= |v| <= 2^e sqrt(3). */
template<std::floating_point F>
rc::Gen<hamilton::vec3<F>> scaled_vec3(int max_exponent) {
  return rc::gen::apply(
      [](F lead, int place, F a, F b, std::int64_t e) -> hamilton::vec3<F> {
        F v[3];
        const F others[2] = {a, b};
        for (int i = 0, o = 0; i < 3; ++i) v[i] = i == place ? lead : others[o++];
        const int k = int(e);
        return {std::ldexp(v[0], k), std::ldexp(v[1], k), std::ldexp(v[2], k)};
      },
      leading<F>(), rc::gen::resize(100, rc::gen::inRange(0, 3)), unit_interval<F>(), unit_interval<F>(),
      centered(max_exponent));
}

// Small rationals ----------------------------------------------------------------------------

inline constexpr std::int64_t small_numerator = 1 << 10;   // |a| <= 2^10
inline constexpr std::int64_t small_denominator = 1 << 7;  // 1 <= D <= 2^7

/** A numerator in [-2^10, 2^10], zero often (sparse quaternions and axis vectors). */
inline rc::Gen<std::int64_t> small_numerator_gen() {
  return rc::gen::weightedOneOf<std::int64_t>({{1, rc::gen::just(std::int64_t(0))}, {4, centered(small_numerator)}});
}
/** A denominator in [1, 2^7], one often. */
inline rc::Gen<std::int64_t> small_denominator_gen() {
  return rc::gen::weightedOneOf<std::int64_t>(
      {{1, rc::gen::just(std::int64_t(1))},
       {3, rc::gen::resize(100, rc::gen::inRange<std::int64_t>(1, small_denominator + 1))}});
}

/** (a, b, c, d) / D with |a|, |b|, |c|, |d| <= 2^10 and 1 <= D <= 2^7, each component then in
 *  lowest terms (so with its own denominator, a divisor of D). Why these bounds keep every
 *  64-bit intermediate of hamilton::rational in range is worked out in cgal.cpp. */
inline rc::Gen<hamilton::quaternion<hamilton::rational>> small_rational_quaternion() {
  using hamilton::rational;
  return rc::gen::apply(
      [](std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d, std::int64_t D)
          -> hamilton::quaternion<rational> { return {rational(a, D), rational(b, D), rational(c, D), rational(d, D)}; },
      small_numerator_gen(), small_numerator_gen(), small_numerator_gen(), small_numerator_gen(),
      small_denominator_gen());
}
/** As small_rational_quaternion, never zero. */
inline rc::Gen<hamilton::quaternion<hamilton::rational>> small_nonzero_rational_quaternion() {
  return rc::gen::suchThat(small_rational_quaternion(), [](const hamilton::quaternion<hamilton::rational>& q) {
    return !(q == hamilton::quaternion<hamilton::rational>::zero());
  });
}
/** (a, b, c) / E with |a|, |b|, |c| <= 2^10 and 1 <= E <= 2^7. */
inline rc::Gen<hamilton::vec3<hamilton::rational>> small_rational_vec3() {
  using hamilton::rational;
  return rc::gen::apply(
      [](std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t E) -> hamilton::vec3<rational> {
        return {rational(a, E), rational(b, E), rational(c, E)};
      },
      small_numerator_gen(), small_numerator_gen(), small_numerator_gen(), small_denominator_gen());
}

}  // namespace hamilton_test
