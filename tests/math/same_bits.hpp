// tests/math/same_bits.hpp: the harness of the same-bits tests. A table of 4096 results of a
// hamilton::math function is computed by the compiler (constexpr, split into parts so that each
// evaluation stays under Clang's 1,048,576 steps), and the same calls are made at run time on
// inputs the optimizer cannot see; the two must agree bit for bit (NaN and −0 included).
#pragma once

#include <catch2/catch.hpp>

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

namespace same_bits {

constexpr std::size_t table_size = 4096;

// ---- Inputs, made at compile time
// splitmix64 (Steele, Lea, Flood 2014)
struct rng {
  std::uint64_t state;
  constexpr std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
  }
  constexpr double unit() { return double(next() >> 11) * 0x1p-53; }  // [0, 1)
};

// A value with a uniformly chosen exponent in [lo, hi] (unbiased; below the normal range it is a
// subnormal), random mantissa bits and a random sign: a spread over the magnitudes.
template<class F> constexpr F random_exponent(rng& r, int lo, int hi) {
  constexpr int mantissa_bits = std::numeric_limits<F>::digits - 1, bias = std::numeric_limits<F>::max_exponent - 1;
  using bits = std::conditional_t<sizeof(F) == 8, std::uint64_t, std::uint32_t>;
  const int e = lo + int(r.next() % std::uint64_t(hi - lo + 1));
  const int field = e + bias < 0 ? 0 : e + bias;
  bits b = (bits(field) << mantissa_bits) | (bits(r.next()) & ((bits(1) << mantissa_bits) - 1));
  if (r.next() & 1) b |= bits(1) << (sizeof(F) * 8 - 1);
  return std::bit_cast<F>(b);
}
template<class F> constexpr F random_bits(rng& r) {
  if constexpr (sizeof(F) == 8) return std::bit_cast<F>(r.next());
  else return std::bit_cast<F>(std::uint32_t(r.next() >> 32));
}

// The values every table starts with: zeros, infinities, NaNs, the ends of the subnormals and of
// the normals, and a few that are hard for argument reduction.
template<class F> constexpr std::array<F, 26> special_values() {
  using L = std::numeric_limits<F>;
  return {F(0), -F(0), L::infinity(), -L::infinity(), L::quiet_NaN(), -L::quiet_NaN(), L::denorm_min(),
          -L::denorm_min(), L::min() - L::denorm_min(), L::min(), -L::min(), L::max(), -L::max(), F(1), F(-1),
          F(0.5), F(-0.5), F(2), F(0x1.921fb54442d18p+0), F(-0x1.921fb54442d18p+0), F(0x1.921fb54442d18p+1),
          F(1e22), F(-1e30), sizeof(F) == 8 ? F(0x1.6ac5b262ca1ffp+849) : F(0x1.2d97c8p+1), F(709.5), F(-745)};
}

// How a table's inputs spread: the specials, then uniform values in [lo, hi], then random
// exponents in [e_lo, e_hi], then random bit patterns (all classes of values).
struct spread {
  double lo, hi;
  int e_lo, e_hi;
};
// lo..hi together with magnitudes over F's whole exponent range, subnormals included.
template<class F> constexpr spread all_magnitudes(double lo, double hi) {
  return sizeof(F) == 8 ? spread{lo, hi, -1074, 1023} : spread{lo, hi, -149, 127};
}
template<class F> constexpr std::array<F, table_size> make_inputs(spread s, std::uint64_t seed) {
  std::array<F, table_size> v{};
  rng r{seed};
  const std::array<F, 26> specials = special_values<F>();
  std::size_t i = 0;
  for (; i < specials.size(); ++i) v[i] = specials[i];
  for (; i < table_size * 3 / 8; ++i) v[i] = F(s.lo + (s.hi - s.lo) * r.unit());
  for (; i < table_size * 7 / 8; ++i) v[i] = random_exponent<F>(r, s.e_lo, s.e_hi);
  for (; i < table_size; ++i) v[i] = random_bits<F>(r);
  return v;
}

// ---- The compile-time table, in parts of table_size / Parts results (one evaluation each)
// Case: using type = F; static constexpr std::array<F, 4096> a, b; static constexpr R f(F, F).
template<class Case> using result_t = decltype(Case::f(Case::a[0], Case::b[0]));
template<class Case, std::size_t Part, std::size_t Parts>
constexpr std::array<result_t<Case>, table_size / Parts> compute_part() {
  std::array<result_t<Case>, table_size / Parts> r{};
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = Case::f(Case::a[Part * r.size() + i], Case::b[Part * r.size() + i]);
  return r;
}
template<class Case, std::size_t Part, std::size_t Parts>
inline constexpr std::array<result_t<Case>, table_size / Parts> compile_time_part = compute_part<Case, Part, Parts>();

// ---- At run time: inputs through a volatile, results compared as integers
template<class F> [[gnu::noinline]] F opaque(F x) {
  volatile F v = x;
  return v;
}
template<class F> constexpr auto bits_of(F x) {
  if constexpr (sizeof(F) == 8) return std::bit_cast<std::uint64_t>(x);
  else return std::bit_cast<std::uint32_t>(x);
}
// A scalar result, or a struct of two (sincos_result): both members compared.
template<class R> bool same(const R& x, const R& y) {
  if constexpr (std::is_floating_point_v<R>) return bits_of(x) == bits_of(y);
  else return bits_of(x.sin) == bits_of(y.sin) && bits_of(x.cos) == bits_of(y.cos);
}
template<class R> std::string show(const R& x) {
  char buffer[96];
  if constexpr (std::is_floating_point_v<R>)
    std::snprintf(buffer, sizeof buffer, "%a (0x%llx)", double(x), (unsigned long long)bits_of(x));
  else
    std::snprintf(buffer, sizeof buffer, "{%a, %a}", double(x.sin), double(x.cos));
  return buffer;
}

template<class Case, std::size_t Parts, std::size_t... P> std::size_t mismatches(std::index_sequence<P...>) {
  std::size_t wrong = 0;
  auto check_part = [&](const auto& table, std::size_t part) {
    for (std::size_t i = 0; i < table.size(); ++i) {
      const std::size_t k = part * table.size() + i;
      const auto a = opaque(Case::a[k]), b = opaque(Case::b[k]);
      const result_t<Case> run_time = Case::f(a, b);
      if (same(run_time, table[i])) continue;
      if (++wrong <= 8)
        UNSCOPED_INFO("input " << k << ": " << show(Case::a[k]) << ", " << show(Case::b[k]) << ": compile time "
                               << show(table[i]) << ", run time " << show(run_time));
    }
  };
  (check_part(compile_time_part<Case, P, Parts>, P), ...);
  return wrong;
}

/** The number of the 4096 inputs of Case whose run-time result differs from the compile-time one. */
template<class Case, std::size_t Parts = 8> std::size_t mismatches() {
  static_assert(table_size % Parts == 0);
  return mismatches<Case, Parts>(std::make_index_sequence<Parts>{});
}

}  // namespace same_bits
