// tests/math/same_bits.hpp: the harness of the same-bits tests. A table of results of a hamilton
// function (4096 of a hamilton::math one, 1024 of a rotation) is computed by the compiler
// (constexpr, split into parts so that each evaluation stays under Clang's 1,048,576 steps), and
// the same calls are made at run time on inputs the optimizer cannot see, one at a time and in a
// loop; the results must agree bit for bit (NaN and −0 included).
#pragma once

#include <catch2/catch.hpp>

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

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

// ---- The compile-time table, in parts of size / Parts results (one evaluation each)
// Case: static constexpr std::array<A, size> a; std::array<B, size> b; static constexpr R f(A, B)
// (size is table_size for the math functions).
// A, B and R are scalars, or structs of scalars (a quaternion, a vec3, a mat3, sincos_result): a
// case whose inputs are not scalars says which scalar they are made of with `using scalar = F;`.
template<class Case> using a_t = std::remove_cvref_t<decltype(Case::a[0])>;
template<class Case> using b_t = std::remove_cvref_t<decltype(Case::b[0])>;
template<class Case> using result_t = decltype(Case::f(Case::a[0], Case::b[0]));
template<class Case, class = void> struct scalar_of { using type = a_t<Case>; };
template<class Case> struct scalar_of<Case, std::void_t<typename Case::scalar>> { using type = typename Case::scalar; };
template<class Case> using scalar_t = typename scalar_of<Case>::type;
template<class Case> constexpr std::size_t size_of = std::tuple_size_v<std::remove_cvref_t<decltype(Case::a)>>;

template<class Case, std::size_t Part, std::size_t Parts>
constexpr std::array<result_t<Case>, size_of<Case> / Parts> compute_part() {
  std::array<result_t<Case>, size_of<Case> / Parts> r{};
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = Case::f(Case::a[Part * r.size() + i], Case::b[Part * r.size() + i]);
  return r;
}
template<class Case, std::size_t Part, std::size_t Parts>
inline constexpr std::array<result_t<Case>, size_of<Case> / Parts> compile_time_part = compute_part<Case, Part, Parts>();

// ---- At run time: inputs through a volatile, results compared as integers
template<class F> [[gnu::noinline]] F opaque(F x) {
  volatile F v = x;
  return v;
}
template<class F> constexpr auto bits_of(F x) {
  if constexpr (sizeof(F) == 8) return std::bit_cast<std::uint64_t>(x);
  else return std::bit_cast<std::uint32_t>(x);
}
// A value as its scalar components (a scalar is one component)
template<class S, class X> std::array<S, sizeof(X) / sizeof(S)> components(const X& x) {
  static_assert(std::is_floating_point_v<S> && sizeof(X) % sizeof(S) == 0 && std::is_trivially_copyable_v<X>);
  return std::bit_cast<std::array<S, sizeof(X) / sizeof(S)>>(x);
}
// x, each component through a volatile: the optimizer knows nothing of it
template<class S, class X> X opaque_value(const X& x) {
  std::array<S, sizeof(X) / sizeof(S)> c = components<S>(x);
  for (S& s : c) s = opaque(s);
  return std::bit_cast<X>(c);
}
// Every component, NaN and the sign of zero included
template<class S, class R> bool same(const R& x, const R& y) {
  const auto cx = components<S>(x), cy = components<S>(y);
  for (std::size_t i = 0; i < cx.size(); ++i)
    if (bits_of(cx[i]) != bits_of(cy[i])) return false;
  return true;
}
template<class S, class R> std::string show(const R& x) {
  const auto c = components<S>(x);
  char buffer[48];
  if (c.size() == 1) {
    std::snprintf(buffer, sizeof buffer, "%a (0x%llx)", double(c[0]), (unsigned long long)bits_of(c[0]));
    return buffer;
  }
  std::string s = "{";
  for (std::size_t i = 0; i < c.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, "%s%a", i ? ", " : "", double(c[i]));
    s += buffer;
  }
  return s + "}";
}

// The run time computes the table twice: one call at a time on opaque inputs (the code of one
// call, as SLP vectorization makes it), and in a plain loop over arrays of opaque inputs (the
// code that the loop vectorizer makes of a user's loop; __restrict, so that -O2 vectorizes it
// with no run-time alias check).
template<class Case>
[[gnu::noinline]] void run_loop(const a_t<Case>* __restrict a, const b_t<Case>* __restrict b, result_t<Case>* __restrict r,
                                std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) r[i] = Case::f(a[i], b[i]);
}

template<class Case, std::size_t Parts, std::size_t... P> std::size_t mismatches(std::index_sequence<P...>) {
  using S = scalar_t<Case>;
  constexpr std::size_t n = size_of<Case>;
  std::vector<a_t<Case>> a(n);
  std::vector<b_t<Case>> b(n);
  std::vector<result_t<Case>> in_loop(n);
  for (std::size_t k = 0; k < n; ++k) {
    a[k] = opaque_value<S>(Case::a[k]);
    b[k] = opaque_value<S>(Case::b[k]);
  }
  run_loop<Case>(a.data(), b.data(), in_loop.data(), opaque(n));

  std::size_t wrong = 0;
  auto report = [&](const char* how, std::size_t k, const result_t<Case>& compile_time, const result_t<Case>& run_time) {
    if (++wrong <= 8)
      UNSCOPED_INFO("input " << k << " (" << how << "): " << show<S>(Case::a[k]) << ", " << show<S>(Case::b[k])
                             << ": compile time " << show<S>(compile_time) << ", run time " << show<S>(run_time));
  };
  auto check_part = [&](const auto& table, std::size_t part) {
    for (std::size_t i = 0; i < table.size(); ++i) {
      const std::size_t k = part * table.size() + i;
      const result_t<Case> one_call = Case::f(opaque_value<S>(Case::a[k]), opaque_value<S>(Case::b[k]));
      if (!same<S>(one_call, table[i])) report("one call", k, table[i], one_call);
      if (!same<S>(in_loop[k], table[i])) report("in a loop", k, table[i], in_loop[k]);
    }
  };
  (check_part(compile_time_part<Case, P, Parts>, P), ...);
  return wrong;
}

/** The number of run-time results of Case, over its inputs computed one call at a time and in a
 *  loop, that differ from the compile-time ones (0 to twice the number of inputs). */
template<class Case, std::size_t Parts = 8> std::size_t mismatches() {
  static_assert(size_of<Case> % Parts == 0 && std::tuple_size_v<std::remove_cvref_t<decltype(Case::b)>> == size_of<Case>);
  return mismatches<Case, Parts>(std::make_index_sequence<Parts>{});
}

}  // namespace same_bits
