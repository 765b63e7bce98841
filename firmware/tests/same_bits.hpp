// firmware/tests/same_bits.hpp: the same-bits check on a Cortex-M target, without Catch2, heap
// or printf. A case's compile-time table (static constexpr, computed by the compiler, in flash)
// is compared bit for bit, NaN and −0 included, with the same calls made at run time on the
// target on inputs read through a volatile. One line a function: "sin float: 0 of 256 differ";
// the first mismatches in hex. The program's status is the number of functions that differ,
// except where the target's libgcc double addition (ARMv7-M: M3, M4F) rounds wrongly: an input
// whose run-time call makes such an addition (dadd_hook counts them) is called again with the
// modelled libgcc sums and with correct sums, and its difference counts as "known" only when
// the run-time result is the modelled one and the correct sums give the compile-time bits; a
// predicted difference that does not occur fails too (so a fixed libgcc shows).
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "dadd_hook.hpp"
#include "semihosting.hpp"
#include "soft_double_add.hpp"

namespace same_bits {

// ---- Inputs, made at compile time: splitmix64 (Steele, Lea, Flood 2014)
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
template<class F> using bits_t = std::conditional_t<sizeof(F) == 8, std::uint64_t, std::uint32_t>;

template<class F> constexpr F uniform(rng& r, double lo, double hi) { return F(lo + (hi - lo) * r.unit()); }
// A uniformly chosen exponent in [lo, hi] (a subnormal below the normal range), random mantissa
// bits, random sign
template<class F> constexpr F random_exponent(rng& r, int lo, int hi) {
  constexpr int mantissa_bits = std::numeric_limits<F>::digits - 1, bias = std::numeric_limits<F>::max_exponent - 1;
  const int e = lo + int(r.next() % std::uint64_t(hi - lo + 1));
  const int field = e + bias < 0 ? 0 : e + bias;
  bits_t<F> b = (bits_t<F>(field) << mantissa_bits) | (bits_t<F>(r.next()) & ((bits_t<F>(1) << mantissa_bits) - 1));
  if (r.next() & 1) b |= bits_t<F>(1) << (sizeof(F) * 8 - 1);
  return std::bit_cast<F>(b);
}
template<class F> constexpr F random_bits(rng& r) {
  if constexpr (sizeof(F) == 8) return std::bit_cast<F>(r.next());
  else return std::bit_cast<F>(std::uint32_t(r.next() >> 32));
}

// Zeros, infinities, NaNs, the ends of the subnormals and the normals, and some ordinary values
template<class F> constexpr std::array<F, 20> special_values() {
  using L = std::numeric_limits<F>;
  return {F(0),        -F(0),      L::infinity(), -L::infinity(), L::quiet_NaN(), -L::quiet_NaN(), L::denorm_min(),
          -L::min(),   L::min() - L::denorm_min(), L::max(),      -L::max(),      F(1),            F(-1),
          F(0.5),      F(2),       F(0x1.921fb54442d18p+0),  F(-0x1.921fb54442d18p+1), F(1e22), F(-1e30), F(-745)};
}

// The inputs of a math function: the specials, then 3/8 uniform in [lo, hi], 1/2 random
// exponents in [e_lo, e_hi], the rest random bit patterns
struct spread {
  double lo, hi;
  int e_lo, e_hi;
};
template<class F> constexpr spread all_magnitudes(double lo, double hi) {
  return sizeof(F) == 8 ? spread{lo, hi, -1074, 1023} : spread{lo, hi, -149, 127};
}
template<class F, std::size_t N> constexpr std::array<F, N> make_inputs(spread s, std::uint64_t seed) {
  std::array<F, N> v{};
  rng r{seed};
  const auto specials = special_values<F>();
  std::size_t i = 0;
  for (; i < specials.size() && i < N; ++i) v[i] = specials[i];
  for (; i < N * 3 / 8; ++i) v[i] = uniform<F>(r, s.lo, s.hi);
  for (; i < N * 7 / 8; ++i) v[i] = random_exponent<F>(r, s.e_lo, s.e_hi);
  for (; i < N; ++i) v[i] = random_bits<F>(r);
  return v;
}

template<class F> constexpr const char* scalar_name = sizeof(F) == 8 ? "double" : "float";

// ---- A case: using scalar = F; static constexpr std::array<A, N> a; std::array<B, N> b;
// static constexpr R f(A, B). Its table is computed in Parts parts, one constant evaluation
// each, to stay under the compiler's constexpr limits.
template<class Case> using a_t = std::remove_cvref_t<decltype(Case::a[0])>;
template<class Case> using b_t = std::remove_cvref_t<decltype(Case::b[0])>;
template<class Case> using result_t = decltype(Case::f(Case::a[0], Case::b[0]));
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
template<class S, class X> constexpr std::size_t count_of = sizeof(X) / sizeof(S);
template<class S, class X> std::array<S, count_of<S, X>> components(const X& x) {
  static_assert(std::is_floating_point_v<S> && sizeof(X) % sizeof(S) == 0 && std::is_trivially_copyable_v<X>);
  return std::bit_cast<std::array<S, count_of<S, X>>>(x);
}
template<class S, class X> X opaque_value(const X& x) {
  std::array<S, count_of<S, X>> c = components<S>(x);
  for (S& s : c) s = opaque(s);
  return std::bit_cast<X>(c);
}
template<class S, class R> bool same(const R& x, const R& y) {
  const auto cx = components<S>(x), cy = components<S>(y);
  for (std::size_t i = 0; i < cx.size(); ++i)
    if (std::bit_cast<bits_t<S>>(cx[i]) != std::bit_cast<bits_t<S>>(cy[i])) return false;
  return true;
}
template<class S, class X> void show(firmware::line& l, const X& x) {
  const auto c = components<S>(x);
  if (c.size() > 1) l << '{';
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (i) l << ", ";
    l.hex(std::bit_cast<bits_t<S>>(c[i]), int(2 * sizeof(S)));
    l.flush();
  }
  if (c.size() > 1) l << '}';
}

inline unsigned failed_functions = 0;  // the program's exit status
inline constexpr std::size_t shown_mismatches = 4;

// A function's mismatches: `known` are the inputs where the run-time result differs from the
// compile-time one exactly as libgcc's ARMv7-M double addition explains; `other` the rest,
// including a difference that libgcc's rounding predicts and that does not occur
struct tally {
  std::size_t differ = 0, known = 0, other = 0;
};

template<class S, class A, class B, class R>
void show_input(const char* label, std::size_t k, const A& a, const B& b, const R& compile_time, const R& run_time) {
  firmware::line l;
  l << "  " << label << "input " << unsigned(k) << ": ";
  show<S>(l, a);
  l << ", ";
  show<S>(l, b);
  l << ": compile time ";
  show<S>(l, compile_time);
  l << ", run time ";
  show<S>(l, run_time);
  l.end();
}

// The run-time call of input k, its additions in mode m: not inlined, so that all of its
// arithmetic happens between the store of the mode and the return
template<class Case> [[gnu::noinline]] result_t<Case> run_time_call(dadd_hook::mode m, std::size_t k) {
  using S = typename Case::scalar;
  dadd_hook::current = m;
  return Case::f(opaque_value<S>(Case::a[k]), opaque_value<S>(Case::b[k]));
}

template<class Case, std::size_t Parts, std::size_t... P> tally count_mismatches(std::index_sequence<P...>) {
  using S = typename Case::scalar;
  tally t;
  std::size_t shown = 0;
  auto check_part = [&](const auto& table, std::size_t part) {
    for (std::size_t i = 0; i < table.size(); ++i) {
      const std::size_t k = part * table.size() + i;
      const auto call = [k](dadd_hook::mode m) {
        const result_t<Case> r = run_time_call<Case>(m, k);
        dadd_hook::current = dadd_hook::mode::platform;
        return r;
      };
      dadd_hook::hits = 0;
      const result_t<Case> run_time = call(dadd_hook::mode::platform);
      const bool differs = !same<S>(run_time, table[i]);
      if (dadd_hook::hits == 0 || !soft_double::target_has_v7m_libgcc_dadd) {
        // no addition where this target's libgcc rounds wrongly: the bits must be the same
        if (!differs) continue;
        ++t.differ;
        ++t.other;
        if (shown++ < shown_mismatches) show_input<S>("", k, Case::a[k], Case::b[k], table[i], run_time);
        continue;
      }
      // Some addition of this call is one where libgcc's ARMv7-M __aeabi_dadd rounds toward −∞:
      // the call again, with the model of that rounding, and with correctly rounded sums
      const result_t<Case> replay = call(dadd_hook::mode::model), reference = call(dadd_hook::mode::correct);
      const bool predicted = !same<S>(replay, table[i]);
      if (!differs && !predicted) continue;  // the wrong sum did not reach the result
      t.differ += differs;
      if (differs && same<S>(run_time, replay) && same<S>(reference, table[i])) {
        ++t.known;
        continue;
      }
      ++t.other;
      if (shown++ >= shown_mismatches) continue;
      show_input<S>(differs ? "NOT as libgcc's rounding explains: " : "libgcc's rounding predicts a difference, none: ", k,
                    Case::a[k], Case::b[k], table[i], run_time);
      firmware::line l;
      l << "    with the modelled libgcc sums ";
      show<S>(l, replay);
      l << ", with correct sums ";
      show<S>(l, reference);
      l.end();
    }
  };
  (check_part(compile_time_part<Case, P, Parts>, P), ...);
  return t;
}

/** Compares Case's compile-time table with the run-time calls and prints
 *  "<name> <scalar>: <n> of <size> differ", and, where libgcc's ARMv7-M double addition rounds
 *  wrongly, how many of them it explains and how many not. A function fails on any other. */
template<class Case, std::size_t Parts = 1> void check(const char* name) {
  static_assert(size_of<Case> % Parts == 0 && std::tuple_size_v<std::remove_cvref_t<decltype(Case::b)>> == size_of<Case>);
  const tally t = count_mismatches<Case, Parts>(std::make_index_sequence<Parts>{});
  firmware::line l;
  l << name << ' ' << scalar_name<typename Case::scalar> << ": " << unsigned(t.differ) << " of " << unsigned(size_of<Case>)
    << " differ";
  if (t.known) {
    l << ", " << (t.known == t.differ ? "all " : "") << unsigned(t.known)
      << " the known libgcc __aeabi_dadd rounding (exponent difference 33), " << unsigned(t.other) << " other";
  }
  l.end();
  if (t.other) ++failed_functions;
}
template<template<class> class Case, std::size_t Parts = 1> void check_both(const char* name) {
  check<Case<float>, Parts>(name);
  check<Case<double>, Parts>(name);
}

/** The last line, and main's status: the number of functions that differ. */
inline int summary(const char* program) {
  firmware::line l;
  l << program << ", " << HAMILTON_FIRMWARE_TARGET_NAME << ": " << failed_functions
    << (failed_functions == 1 ? " function differs" : " functions differ") << " between compile time and run time";
  l.end();
  return int(failed_functions);
}

}  // namespace same_bits
