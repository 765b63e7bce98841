// bench/accuracy.cpp: the accuracy report of hamilton::math, in ulps against MPFR.
// Double: random inputs over several ranges plus hard inputs, each against MPFR at 128 bits.
// Float: every one of the 2^32 inputs (--full) against glibc's double function rounded to
// float, with MPFR deciding the inputs whose double reference lies near a float rounding
// boundary. Special values (C Annex F) are checked for the exact result.
//   hamilton_accuracy --sampled [--seed N]   a few seconds a function; exits 1 if a bound breaks
//   hamilton_accuracy --full                 10^7 double inputs a function, all 2^32 floats
// Other options: --count N (double inputs a function), --pairs N (float pairs a function),
// --threads N (default 2), --only NAME[,NAME...].
#include <hamilton/math/sqrt.hpp>
#include <hamilton/math/hypot.hpp>
#include <hamilton/math/trig.hpp>
#include <hamilton/math/inverse_trig.hpp>
#include <hamilton/math/exp_log.hpp>

#include <mpfr.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace hm = hamilton::math;
constexpr mpfr_prec_t reference_precision = 128;
#ifdef __OPTIMIZE__
constexpr bool optimized_build = true;
#else
constexpr bool optimized_build = false;
#endif

// ---- The two formats
template<class F> struct format;
template<> struct format<double> {
  static constexpr int digits = 53, min_exponent = -1022, max_exponent = 1023;
  static double get(mpfr_srcptr y, mpfr_rnd_t rnd) { return mpfr_get_d(y, rnd); }
  static int set(mpfr_ptr y, double x) { return mpfr_set_d(y, x, MPFR_RNDN); }
};
template<> struct format<float> {
  static constexpr int digits = 24, min_exponent = -126, max_exponent = 127;
  static float get(mpfr_srcptr y, mpfr_rnd_t rnd) { return mpfr_get_flt(y, rnd); }
  static int set(mpfr_ptr y, float x) { return mpfr_set_flt(y, x, MPFR_RNDN); }
};

template<class F> auto bits_of(F x) {
  if constexpr (sizeof(F) == 8) return std::bit_cast<std::uint64_t>(x);
  else return std::bit_cast<std::uint32_t>(x);
}
template<class F> bool same_bits(F a, F b) { return (std::isnan(a) && std::isnan(b)) || bits_of(a) == bits_of(b); }

// ---- Random numbers: splitmix64 (Steele, Lea, Flood 2014), one stream a chunk of work
struct rng {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
  }
  double unit() { return double(next() >> 11) * 0x1p-53; }                  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  std::int64_t integer(std::int64_t lo, std::int64_t hi) {                  // [lo, hi]
    return lo + std::int64_t(next() % std::uint64_t(hi - lo + 1));
  }
  bool coin() { return (next() >> 63) != 0; }
  // A double with a uniformly chosen exponent field in [lo, hi] (0: subnormal) and random
  // mantissa bits; a random sign when signed_.
  double exponents(int lo, int hi, bool signed_ = true) {
    const std::uint64_t field = std::uint64_t(integer(lo, hi));
    std::uint64_t b = (field << 52) | (next() & ((std::uint64_t(1) << 52) - 1));
    if (signed_ && coin()) b |= std::uint64_t(1) << 63;
    return std::bit_cast<double>(b);
  }
  double log_uniform(double lo_magnitude, double hi_magnitude) {           // 0 < lo < hi
    return std::exp2(uniform(std::log2(lo_magnitude), std::log2(hi_magnitude)));
  }
};
std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
  rng r{a * 0x2545f4914f6cdd1du ^ b};
  r.next();
  return r.next();
}

// ---- Reference values and the error of one result
// An MPFR workspace of one thread.
struct workspace {
  mpfr_t x, y, r, r2, t, t2;
  workspace() {
    for (mpfr_ptr v : {x, y, r, r2, t, t2}) mpfr_init2(v, reference_precision);
  }
  ~workspace() {
    for (mpfr_ptr v : {x, y, r, r2, t, t2}) mpfr_clear(v);
    mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE);
  }
  workspace(const workspace&) = delete;
  workspace& operator=(const workspace&) = delete;
};

// The correctly rounded F of the exact value whose 128-bit rounding is y, with the ternary
// value t of that rounding: only when y is exactly an F rounding midpoint does t decide.
template<class F> F correctly_rounded(mpfr_srcptr y, int ternary, workspace& w) {
  const F nearest = format<F>::get(y, MPFR_RNDN);
  if (ternary == 0 || !mpfr_number_p(y)) return nearest;
  const F lo = format<F>::get(y, MPFR_RNDD), hi = format<F>::get(y, MPFR_RNDU);
  if (lo == hi) return nearest;
  format<F>::set(w.t, lo);
  if (std::isinf(hi)) mpfr_set_si_2exp(w.t2, 1, format<F>::max_exponent + 1, MPFR_RNDN);
  else format<F>::set(w.t2, hi);
  mpfr_add(w.t, w.t, w.t2, MPFR_RNDN);
  mpfr_div_2ui(w.t, w.t, 1, MPFR_RNDN);
  if (mpfr_cmp(y, w.t) != 0) return nearest;
  return ternary > 0 ? lo : hi;
}

// |ours − exact| / ulp(exact), ulp in F at the exact value's binade (subnormal spacing below,
// the top binade's spacing above); an infinite result counts as ±2^(max_exponent + 1). The
// difference is exact at 128 bits, and the error is rounded toward zero to a double.
template<class F> double ulp_error(F ours, mpfr_srcptr exact, F correct, workspace& w) {
  constexpr double infinite = std::numeric_limits<double>::infinity();
  if (mpfr_nan_p(exact)) return std::isnan(ours) ? 0.0 : infinite;
  if (std::isnan(ours)) return infinite;
  if (std::isinf(correct) && ours == correct) return 0.0;
  if (mpfr_inf_p(exact)) return ours == correct ? 0.0 : infinite;
  if (mpfr_zero_p(exact)) return ours == F(0) ? 0.0 : infinite;
  if (std::isinf(ours)) mpfr_set_si_2exp(w.t, ours > 0 ? 1 : -1, format<F>::max_exponent + 1, MPFR_RNDN);
  else format<F>::set(w.t, ours);
  mpfr_sub(w.t, w.t, exact, MPFR_RNDN);
  const long e = std::clamp<long>(mpfr_get_exp(exact) - 1, format<F>::min_exponent, format<F>::max_exponent);
  mpfr_mul_2si(w.t, w.t, -(e - (format<F>::digits - 1)), MPFR_RNDN);
  // Toward zero, so that a comparison with a bound that is a double (0.5, 1) is exact
  return std::fabs(mpfr_get_d(w.t, MPFR_RNDZ));
}

// 2^n for n in the normal range of double
double power_of_two(int n) { return std::bit_cast<double>(std::uint64_t(n + 1023) << 52); }

// The float a double reference r (within a few double ulps of the exact value) rounds to,
// when r is far enough from a float rounding midpoint for that to be certain; else false.
bool float_of_double_reference(double r, float& out) {
  out = float(r);
  const std::uint64_t b = std::bit_cast<std::uint64_t>(r) & ~(std::uint64_t(1) << 63);
  const int e = int(b >> 52) - 1023;
  if (e > 1023 || b == 0) return true;  // inf, NaN, zero
  if (e >= -126) {  // a normal float result: the midpoint has bit 28 set and bits 0-27 clear
    const std::int64_t from_midpoint = std::int64_t(b & 0x1fffffff) - 0x10000000;
    return from_midpoint > 64 || from_midpoint < -64;
  }
  // a subnormal float result, spacing 2^-149
  const double scaled = std::fabs(r) * 0x1p149;  // exact
  const double from_midpoint = std::fabs(scaled - std::floor(scaled) - 0.5);
  return from_midpoint > std::ldexp(64.0, e - 52 + 149);  // 64 double ulps, in float ulps
}
// The float ulp error of ours against a double reference r (accurate to ~2^-23 float ulps).
double float_ulp_error(float ours, double r, float correct) {
  constexpr double infinite = std::numeric_limits<double>::infinity();
  if (std::isnan(r)) return std::isnan(ours) ? 0.0 : infinite;
  if (std::isnan(ours)) return infinite;
  if (std::isinf(correct) && ours == correct) return 0.0;
  if (std::isinf(r)) return ours == correct ? 0.0 : infinite;
  if (r == 0.0) return ours == 0.0f ? 0.0 : infinite;
  const double o = std::isinf(ours) ? std::copysign(0x1p128, double(ours)) : double(ours);
  const int e = std::clamp(int((std::bit_cast<std::uint64_t>(r) >> 52) & 0x7ff) - 1023, -126, 127);
  return std::fabs(o - r) * power_of_two(23 - e);
}

// ---- Statistics of a row (one function in one type) and of its ranges
struct input { double a = 0, b = 0; };
struct stats {
  std::uint64_t count = 0, correct = 0;
  double max_ulps = -1;
  input worst{};
  void add(input in, double ulps, bool is_correct) {
    ++count;
    correct += is_correct;
    if (ulps > max_ulps || (std::isnan(ulps) && !std::isnan(max_ulps))) { max_ulps = ulps; worst = in; }
  }
  void merge(const stats& s) {
    count += s.count;
    correct += s.correct;
    if (s.max_ulps > max_ulps) { max_ulps = s.max_ulps; worst = s.worst; }
  }
};

// A range of inputs: a name, a generator, and its share of the row's random inputs.
using unary_generator = std::function<double(rng&, workspace&)>;
using binary_generator = std::function<input(rng&, workspace&)>;
struct unary_range { std::string name; unary_generator generate; };
struct binary_range { std::string name; binary_generator generate; };

// A special value: the arguments and the exact result C's Annex F asks for.
template<class F> struct special { F a, b, expected; };

// ---- Running chunks of work on a few threads
struct run_options {
  bool full = false;
  std::uint64_t fixed_seed = 0x68616d696c746f6e, random_seed = 0;
  std::uint64_t double_count = 0, float_pairs = 0, float_samples = 0;
  unsigned threads = 2;
  std::vector<std::string> only;
};
run_options options;

template<class Work> void run_chunks(std::uint64_t chunks, Work&& work) {
  std::atomic<std::uint64_t> next{0};
  auto loop = [&] {
    workspace w;
    for (std::uint64_t c; (c = next.fetch_add(1)) < chunks;) work(c, w);
  };
  std::vector<std::thread> pool;
  for (unsigned i = 1; i < options.threads; ++i) pool.emplace_back(loop);
  loop();
  for (std::thread& t : pool) t.join();
}

// Per-thread statistics, merged under a lock when a chunk is done.
struct row_stats {
  std::vector<stats> by_range;
  std::mutex lock;
  explicit row_stats(std::size_t ranges) : by_range(ranges) {}
  void merge(const std::vector<stats>& local) {
    const std::lock_guard<std::mutex> guard(lock);
    for (std::size_t i = 0; i < local.size(); ++i) by_range[i].merge(local[i]);
  }
};

// ---- Results: one line a row, and the failures
struct row_result {
  std::string function, type;
  std::vector<std::string> range_names;
  std::vector<stats> by_range;
  stats total;
  double worst_ulps_exact = -1;  // the worst input's error recomputed with MPFR (float rows)
  int arity = 1;
  std::size_t specials = 0;
  std::vector<std::string> special_failures;
  double bound = 1.0;
  bool must_round_correctly = false;
  double seconds = 0;
};
std::vector<row_result> results;

bool selected(const std::string& name) {
  if (options.only.empty()) return true;
  return std::find(options.only.begin(), options.only.end(), name) != options.only.end();
}

// An error in ulps, truncated (not rounded) to 4 decimals: 0.49999 shows as 0.4999
double truncated(double ulps) { return std::isfinite(ulps) ? std::floor(ulps * 1e4) / 1e4 : ulps; }

template<class F> std::string show(F x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, sizeof(F) == 8 ? "%.17g" : "%.9g", double(x));
  return buffer;
}
template<class F> std::string show_input(input in, int arity) {
  return arity == 1 ? show(F(in.a)) : "(" + show(F(in.a)) + ", " + show(F(in.b)) + ")";
}

template<class F> void check_specials(row_result& row, const std::vector<special<F>>& cases,
                                      const std::function<F(F, F)>& ours, const std::string& label = "") {
  row.specials += cases.size();
  for (const special<F>& c : cases) {
    const F got = ours(c.a, c.b);
    if (!same_bits(got, c.expected))
      row.special_failures.push_back(row.function + show_input<F>({double(c.a), double(c.b)}, row.arity) + label +
                                     " = " + show(got) + ", expected " + show(c.expected));
  }
}

using mpfr_unary = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);
using mpfr_binary = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_srcptr, mpfr_rnd_t);

// ---- Double rows: random inputs over the ranges, then the hard inputs, all against MPFR
constexpr std::uint64_t chunk_size = 4096;

// The reference of a row: MPFR computes r (and r2 for sincos) from w.x (and w.y).
struct double_row {
  std::string function;
  int arity = 1;
  std::vector<unary_range> unary_ranges;
  std::vector<binary_range> binary_ranges;
  std::vector<input> hard;
  std::vector<special<double>> specials, cos_specials;  // cos_specials: sincos(x).cos
  // evaluates ours on the input and measures it; returns the error and whether it is correct
  std::function<void(input, workspace&, double&, bool&)> measure;
  std::function<double(double, double)> ours_for_specials;
  double bound = 1.0;
  bool must_round_correctly = false;
};

void run_double_row(const double_row& d) {
  if (!selected(d.function)) return;
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n_ranges = d.arity == 1 ? d.unary_ranges.size() : d.binary_ranges.size();
  row_stats all(n_ranges + 1);
  const std::uint64_t per_range = (options.double_count + n_ranges - 1) / n_ranges;
  const std::uint64_t chunks_per_range = (per_range + chunk_size - 1) / chunk_size;
  const std::uint64_t row_seed = mix(std::hash<std::string>{}(d.function), 0);
  run_chunks(n_ranges * chunks_per_range, [&](std::uint64_t c, workspace& w) {
    std::vector<stats> local(n_ranges + 1);
    const std::size_t range = c / chunks_per_range;
    const std::uint64_t within = c % chunks_per_range;
    // Sampled mode: the first half of the chunks from the fixed seed, the rest from the random one.
    const std::uint64_t seed = (!options.full && within >= chunks_per_range / 2) ? options.random_seed : options.fixed_seed;
    rng r{mix(mix(seed, row_seed), c)};
    for (std::uint64_t i = 0; i < chunk_size; ++i) {
      const input in = d.arity == 1 ? input{d.unary_ranges[range].generate(r, w), 0.0}
                                    : d.binary_ranges[range].generate(r, w);
      double ulps;
      bool ok;
      d.measure(in, w, ulps, ok);
      local[range].add(in, ulps, ok);
    }
    all.merge(local);
  });
  // The hard inputs, as one more range
  {
    workspace w;
    for (const input& in : d.hard) {
      double ulps;
      bool ok;
      d.measure(in, w, ulps, ok);
      all.by_range[n_ranges].add(in, ulps, ok);
    }
  }
  row_result row;
  row.function = d.function;
  row.type = "double";
  row.arity = d.arity;
  for (std::size_t i = 0; i < n_ranges; ++i)
    row.range_names.push_back(d.arity == 1 ? d.unary_ranges[i].name : d.binary_ranges[i].name);
  row.range_names.push_back("hard inputs");
  row.by_range = all.by_range;
  for (const stats& s : row.by_range) row.total.merge(s);
  row.worst_ulps_exact = row.total.max_ulps;
  row.bound = d.bound;
  row.must_round_correctly = d.must_round_correctly;
  check_specials<double>(row, d.specials, d.ours_for_specials, d.cos_specials.empty() ? "" : ".sin");
  if (!d.cos_specials.empty())
    check_specials<double>(row, d.cos_specials, [](double a, double) { return hm::sincos(a).cos; }, ".cos");
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  results.push_back(std::move(row));
}

// The measure of a one-argument double function against an MPFR function.
std::function<void(input, workspace&, double&, bool&)> unary_measure(double (*ours)(double), mpfr_unary reference) {
  return [=](input in, workspace& w, double& ulps, bool& ok) {
    mpfr_set_d(w.x, in.a, MPFR_RNDN);
    const int ternary = reference(w.r, w.x, MPFR_RNDN);
    const double correct = correctly_rounded<double>(w.r, ternary, w);
    const double got = ours(in.a);
    ulps = ulp_error(got, w.r, correct, w);
    ok = same_bits(got, correct);
  };
}
std::function<void(input, workspace&, double&, bool&)> binary_measure(double (*ours)(double, double), mpfr_binary reference) {
  return [=](input in, workspace& w, double& ulps, bool& ok) {
    mpfr_set_d(w.x, in.a, MPFR_RNDN);
    mpfr_set_d(w.y, in.b, MPFR_RNDN);
    const int ternary = reference(w.r, w.x, w.y, MPFR_RNDN);
    const double correct = correctly_rounded<double>(w.r, ternary, w);
    const double got = ours(in.a, in.b);
    ulps = ulp_error(got, w.r, correct, w);
    ok = same_bits(got, correct);
  };
}
// sincos: the worse of its two results; correct when both are.
std::function<void(input, workspace&, double&, bool&)> sincos_measure() {
  return [](input in, workspace& w, double& ulps, bool& ok) {
    mpfr_set_d(w.x, in.a, MPFR_RNDN);
    const int both = mpfr_sin_cos(w.r, w.r2, w.x, MPFR_RNDN);
    const int t_sin = both & 3, t_cos = (both >> 2) & 3;  // MPFR: 0 exact, 1 above, 2 below
    auto ternary = [](int t) { return t == 0 ? 0 : t == 1 ? 1 : -1; };
    const double cs = correctly_rounded<double>(w.r, ternary(t_sin), w);
    const double cc = correctly_rounded<double>(w.r2, ternary(t_cos), w);
    const auto got = hm::sincos(in.a);
    ulps = std::max(ulp_error(got.sin, w.r, cs, w), ulp_error(got.cos, w.r2, cc, w));
    ok = same_bits(got.sin, cs) && same_bits(got.cos, cc);
  };
}

// ---- Float rows: every input (or a sample), against glibc's double function
struct float_row {
  std::string function;
  int arity = 1;
  // ours, and a double reference accurate to a few double ulps
  std::function<float(float, float)> ours;
  std::function<double(double, double)> double_reference;
  // the MPFR reference into w.r from w.x (w.y)
  std::function<int(workspace&)> mpfr_reference;
  bool is_sincos = false;
  std::vector<unary_range> sample_ranges;    // sampled mode (one argument)
  std::vector<binary_range> binary_ranges;   // pairs
  std::vector<input> hard;
  std::vector<special<float>> specials, cos_specials;  // cos_specials: sincos(x).cos
  double bound = 1.0;
  bool must_round_correctly = false;
};

// One float result against its double reference, with MPFR (exact computes w.r and returns
// its ternary value) where the double cannot decide.
template<class Exact> void measure_float(float got, double reference, Exact&& exact, workspace& w,
                                         double& ulps, bool& ok) {
  float correct;
  if (float_of_double_reference(reference, correct)) {
    ulps = float_ulp_error(got, reference, correct);
  } else {
    const int ternary = exact(w);
    correct = correctly_rounded<float>(w.r, ternary, w);
    ulps = ulp_error(got, w.r, correct, w);
  }
  ok = same_bits(got, correct);
}

void run_float_row(const float_row& d) {
  if (!selected(d.function)) return;
  const auto start = std::chrono::steady_clock::now();
  const bool exhaustive = options.full && d.arity == 1;
  std::vector<std::string> names;
  if (d.arity == 2) for (const binary_range& r : d.binary_ranges) names.push_back(r.name);
  else if (exhaustive) names.push_back("all 2^32 inputs");
  else for (const unary_range& r : d.sample_ranges) names.push_back(r.name);
  names.push_back("hard inputs");
  const std::size_t n_ranges = names.size() - 1;
  row_stats all(n_ranges + 1);

  // ours and the reference on one input, into the stats of a range
  auto one = [&](input in, workspace& w, stats& s) {
    const float a = float(in.a), b = float(in.b);
    if (d.is_sincos) {
      const auto got = hm::sincos(a);
      const double rs = std::sin(double(a)), rc = std::cos(double(a));
      double u1, u2;
      bool ok1, ok2;
      measure_float(got.sin, rs, [&](workspace& ws) { mpfr_set_flt(ws.x, a, MPFR_RNDN); return mpfr_sin(ws.r, ws.x, MPFR_RNDN); }, w, u1, ok1);
      measure_float(got.cos, rc, [&](workspace& ws) { mpfr_set_flt(ws.x, a, MPFR_RNDN); return mpfr_cos(ws.r, ws.x, MPFR_RNDN); }, w, u2, ok2);
      s.add(in, std::max(u1, u2), ok1 && ok2);
      return;
    }
    const float got = d.ours(a, b);
    const double reference = d.double_reference(double(a), double(b));
    double ulps;
    bool ok;
    measure_float(got, reference, [&](workspace& ws) {
      mpfr_set_flt(ws.x, a, MPFR_RNDN);
      mpfr_set_flt(ws.y, b, MPFR_RNDN);
      return d.mpfr_reference(ws);
    }, w, ulps, ok);
    s.add(in, ulps, ok);
  };

  if (exhaustive) {
    constexpr std::uint64_t float_chunk = std::uint64_t(1) << 16;
    run_chunks((std::uint64_t(1) << 32) / float_chunk, [&](std::uint64_t c, workspace& w) {
      std::vector<stats> local(n_ranges + 1);
      for (std::uint64_t i = c * float_chunk; i < (c + 1) * float_chunk; ++i)
        one({double(std::bit_cast<float>(std::uint32_t(i))), 0.0}, w, local[0]);
      all.merge(local);
    });
  } else {
    const std::uint64_t per_range = d.arity == 2 ? options.float_pairs / n_ranges : options.float_samples / n_ranges;
    const std::uint64_t chunks_per_range = std::max<std::uint64_t>(1, per_range / chunk_size);
    const std::uint64_t row_seed = mix(std::hash<std::string>{}(d.function), 1);
    run_chunks(n_ranges * chunks_per_range, [&](std::uint64_t c, workspace& w) {
      std::vector<stats> local(n_ranges + 1);
      const std::size_t range = c / chunks_per_range;
      const std::uint64_t within = c % chunks_per_range;
      const std::uint64_t seed = (!options.full && within >= chunks_per_range / 2) ? options.random_seed : options.fixed_seed;
      rng r{mix(mix(seed, row_seed), c)};
      for (std::uint64_t i = 0; i < chunk_size; ++i) {
        input in = d.arity == 1 ? input{d.sample_ranges[range].generate(r, w), 0.0} : d.binary_ranges[range].generate(r, w);
        in.a = double(float(in.a));
        in.b = double(float(in.b));
        one(in, w, local[range]);
      }
      all.merge(local);
    });
  }
  {
    workspace w;
    for (const input& in : d.hard) one(in, w, all.by_range[n_ranges]);
  }

  row_result row;
  row.function = d.function;
  row.type = "float";
  row.arity = d.arity;
  row.range_names = names;
  row.by_range = all.by_range;
  for (const stats& s : row.by_range) row.total.merge(s);
  // The worst input's error once more, exactly, with MPFR
  {
    workspace w;
    const float a = float(row.total.worst.a), b = float(row.total.worst.b);
    mpfr_set_flt(w.x, a, MPFR_RNDN);
    mpfr_set_flt(w.y, b, MPFR_RNDN);
    if (d.is_sincos) {
      const auto got = hm::sincos(a);
      int t = mpfr_sin(w.r, w.x, MPFR_RNDN);
      const double e1 = ulp_error(got.sin, w.r, correctly_rounded<float>(w.r, t, w), w);
      t = mpfr_cos(w.r, w.x, MPFR_RNDN);
      row.worst_ulps_exact = std::max(e1, ulp_error(got.cos, w.r, correctly_rounded<float>(w.r, t, w), w));
    } else {
      const int t = d.mpfr_reference(w);
      row.worst_ulps_exact = ulp_error(d.ours(a, b), w.r, correctly_rounded<float>(w.r, t, w), w);
    }
  }
  row.bound = d.bound;
  row.must_round_correctly = d.must_round_correctly;
  if (d.is_sincos) {
    check_specials<float>(row, d.specials, [](float a, float) { return hm::sincos(a).sin; }, ".sin");
    check_specials<float>(row, d.cos_specials, [](float a, float) { return hm::sincos(a).cos; }, ".cos");
  } else {
    check_specials<float>(row, d.specials, d.ours);
  }
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  results.push_back(std::move(row));
}

}  // namespace

namespace {

// ---- Constants and input generators
constexpr double dbl_max = std::numeric_limits<double>::max();
constexpr double dbl_min = std::numeric_limits<double>::min();
constexpr double dbl_true_min = std::numeric_limits<double>::denorm_min();
constexpr float flt_max = std::numeric_limits<float>::max();
constexpr float flt_min = std::numeric_limits<float>::min();
constexpr float flt_true_min = std::numeric_limits<float>::denorm_min();
// The double closest to a multiple of π/2 (Kahan, McDonald; Muller, Elementary Functions, 11.1)
const double hardest_reduction = std::ldexp(6381956970095103.0, 797);

// π · num / den rounded to F, from MPFR
template<class F> F pi_times(long num, long den) {
  mpfr_t p;
  mpfr_init2(p, 256);
  mpfr_const_pi(p, MPFR_RNDN);
  mpfr_mul_si(p, p, num, MPFR_RNDN);
  mpfr_div_si(p, p, den, MPFR_RNDN);
  const F result = format<F>::get(p, MPFR_RNDN);
  mpfr_clear(p);
  return result;
}
template<class F> F step_ulps(F x, long k) {  // k representable steps up (down when negative)
  for (; k > 0; --k) x = std::nextafter(x, std::numeric_limits<F>::infinity());
  for (; k < 0; ++k) x = std::nextafter(x, -std::numeric_limits<F>::infinity());
  return x;
}
template<class F> void add_neighbours(std::vector<input>& v, F x, long k) {
  for (long i = -k; i <= k; ++i) v.push_back({double(step_ulps(x, i)), 0.0});
}

unary_range uniform_range(std::string name, double lo, double hi) {
  return {std::move(name), [=](rng& r, workspace&) { return r.uniform(lo, hi); }};
}
unary_range exponent_range(std::string name, int lo, int hi, bool signed_ = true) {
  return {std::move(name), [=](rng& r, workspace&) { return r.exponents(lo, hi, signed_); }};
}
// 1 ± t (or c ± t) for a log-uniform t in [2^lo, 2^hi], the sign of the result random when signed_
unary_range near_range(std::string name, double c, int lo, int hi, bool signed_) {
  return {std::move(name), [=](rng& r, workspace&) {
    const double t = r.log_uniform(std::ldexp(1.0, lo), std::ldexp(1.0, hi));
    const double x = r.coin() ? c + t : c - t;
    return signed_ && r.coin() ? -x : x;
  }};
}
// Within 4 ulps of the double nearest k π/2, for a k of random size up to 2^max_bits
unary_range near_half_pi_multiples(int max_bits) {
  return {"near multiples of pi/2", [=](rng& r, workspace& w) {
    const std::int64_t k = r.integer(1, (std::int64_t(1) << r.integer(1, max_bits)) - 1);
    mpfr_const_pi(w.t2, MPFR_RNDN);
    mpfr_mul_si(w.t2, w.t2, long(k), MPFR_RNDN);
    mpfr_div_2ui(w.t2, w.t2, 1, MPFR_RNDN);
    const double x = step_ulps(mpfr_get_d(w.t2, MPFR_RNDN), long(r.integer(-4, 4)));
    return r.coin() ? -x : x;
  }};
}
// Close to the square of a double midpoint: √ lands within a tiny fraction of an ulp of it
unary_range near_midpoint_squares() {
  return {"near squares of midpoints", [](rng& r, workspace&) {
    const double m = double((std::int64_t(1) << 26) + r.integer(0, std::int64_t(1) << 24));
    const double x = m * m + double(r.coin() ? r.integer(1, 4) : -r.integer(1, 4));  // exact: < 2^53
    return std::ldexp(x, 2 * int(r.integer(-520, 480)));
  }};
}

binary_range pair_range(std::string name, std::function<input(rng&)> g) {
  return {std::move(name), [g = std::move(g)](rng& r, workspace&) { return g(r); }};
}
double random_sign(rng& r, double x) { return r.coin() ? -x : x; }

// Powers of two over the whole range (subnormals too) and their neighbours, both signs
template<class F> std::vector<input> powers_of_two(bool negative_too) {
  std::vector<input> v;
  const int lowest = format<F>::min_exponent - format<F>::digits + 1;
  for (int n = lowest; n <= format<F>::max_exponent; ++n) {
    const F x = std::ldexp(F(1), n);
    for (F y : {x, std::nextafter(x, F(0)), std::nextafter(x, std::numeric_limits<F>::infinity())}) {
      v.push_back({double(y), 0.0});
      if (negative_too) v.push_back({-double(y), 0.0});
    }
  }
  return v;
}
// Every pair of a set of awkward magnitudes, with both signs
template<class F> std::vector<input> awkward_pairs() {
  using L = std::numeric_limits<F>;
  const std::vector<F> m = {L::denorm_min(), L::min() - L::denorm_min(), L::min(), F(std::ldexp(F(1), format<F>::min_exponent / 2)),
                            F(1e-7), F(0.5), F(1), F(3), F(4), F(1e7), F(std::ldexp(F(1), format<F>::max_exponent / 2)),
                            L::max() / F(2), L::max()};
  std::vector<input> v;
  for (F a : m)
    for (F b : m)
      for (int s = 0; s < 4; ++s) v.push_back({double(s & 1 ? -a : a), double(s & 2 ? -b : b)});
  return v;
}

// ---- Special values: C Annex F (F.10), the exact result
template<class F> std::vector<special<F>> sqrt_specials() {
  using L = std::numeric_limits<F>;
  return {{F(0), 0, F(0)}, {-F(0), 0, -F(0)}, {L::infinity(), 0, L::infinity()}, {-L::infinity(), 0, L::quiet_NaN()},
          {F(-1), 0, L::quiet_NaN()}, {-L::denorm_min(), 0, L::quiet_NaN()}, {L::quiet_NaN(), 0, L::quiet_NaN()},
          {F(4), 0, F(2)}, {F(0.25), 0, F(0.5)}, {F(1), 0, F(1)}};
}
template<class F> std::vector<special<F>> hypot_specials() {
  using L = std::numeric_limits<F>;
  const F i = L::infinity(), n = L::quiet_NaN();
  return {{i, n, i}, {-i, n, i}, {n, i, i}, {n, -i, i}, {i, F(1), i}, {F(1), -i, i}, {n, F(1), n}, {F(1), n, n},
          {F(-3), F(0), F(3)}, {F(0), F(-3), F(3)}, {F(3), -F(0), F(3)}, {F(0), F(0), F(0)}, {-F(0), -F(0), F(0)},
          {F(3), F(4), F(5)}, {F(-5), F(12), F(13)}, {L::max(), L::max(), i}, {L::max(), F(1), L::max()},
          {L::denorm_min(), L::denorm_min(), L::denorm_min()}};
}
template<class F> std::vector<special<F>> sin_specials() {  // also tan's
  using L = std::numeric_limits<F>;
  return {{F(0), 0, F(0)}, {-F(0), 0, -F(0)}, {L::infinity(), 0, L::quiet_NaN()}, {-L::infinity(), 0, L::quiet_NaN()},
          {L::quiet_NaN(), 0, L::quiet_NaN()}};
}
template<class F> std::vector<special<F>> cos_specials() {
  using L = std::numeric_limits<F>;
  return {{F(0), 0, F(1)}, {-F(0), 0, F(1)}, {L::infinity(), 0, L::quiet_NaN()}, {-L::infinity(), 0, L::quiet_NaN()},
          {L::quiet_NaN(), 0, L::quiet_NaN()}};
}
template<class F> std::vector<special<F>> asin_specials() {
  using L = std::numeric_limits<F>;
  const F n = L::quiet_NaN(), h = pi_times<F>(1, 2), above_one = std::nextafter(F(1), F(2));
  return {{F(0), 0, F(0)}, {-F(0), 0, -F(0)}, {F(1), 0, h}, {F(-1), 0, -h}, {F(2), 0, n}, {F(-2), 0, n},
          {above_one, 0, n}, {-above_one, 0, n}, {L::infinity(), 0, n}, {-L::infinity(), 0, n}, {n, 0, n}};
}
template<class F> std::vector<special<F>> acos_specials() {
  using L = std::numeric_limits<F>;
  const F n = L::quiet_NaN(), h = pi_times<F>(1, 2), above_one = std::nextafter(F(1), F(2));
  return {{F(1), 0, F(0)}, {F(-1), 0, pi_times<F>(1, 1)}, {F(0), 0, h}, {-F(0), 0, h}, {F(2), 0, n}, {F(-2), 0, n},
          {above_one, 0, n}, {-above_one, 0, n}, {L::infinity(), 0, n}, {-L::infinity(), 0, n}, {n, 0, n}};
}
template<class F> std::vector<special<F>> atan_specials() {
  using L = std::numeric_limits<F>;
  const F h = pi_times<F>(1, 2);
  return {{F(0), 0, F(0)}, {-F(0), 0, -F(0)}, {L::infinity(), 0, h}, {-L::infinity(), 0, -h},
          {L::quiet_NaN(), 0, L::quiet_NaN()}};
}
template<class F> std::vector<special<F>> atan2_specials() {  // (y, x)
  using L = std::numeric_limits<F>;
  const F z = F(0), i = L::infinity(), n = L::quiet_NaN(), p = pi_times<F>(1, 1), h = pi_times<F>(1, 2),
          q = pi_times<F>(1, 4), t = pi_times<F>(3, 4), tiny = L::denorm_min();
  return {{z, -z, p}, {-z, -z, -p}, {z, z, z}, {-z, z, -z}, {z, F(-1), p}, {-z, F(-1), -p}, {z, -tiny, p},
          {-z, -tiny, -p}, {z, F(1), z}, {-z, F(1), -z}, {z, i, z}, {-z, i, -z}, {z, -i, p}, {-z, -i, -p},
          {F(-1), z, -h}, {F(-1), -z, -h}, {F(1), z, h}, {F(1), -z, h}, {F(1), -i, p}, {F(-1), -i, -p},
          {F(1), i, z}, {F(-1), i, -z}, {i, F(1), h}, {-i, F(1), -h}, {i, F(-1), h}, {-i, -z, -h},
          {i, -i, t}, {-i, -i, -t}, {i, i, q}, {-i, i, -q}, {n, F(1), n}, {F(1), n, n}, {n, n, n}, {i, n, n}};
}
template<class F> std::vector<special<F>> exp_specials() {
  using L = std::numeric_limits<F>;
  const F i = L::infinity(), big = sizeof(F) == 8 ? F(710) : F(89), small = sizeof(F) == 8 ? F(-746) : F(-104);
  return {{F(0), 0, F(1)}, {-F(0), 0, F(1)}, {i, 0, i}, {-i, 0, F(0)}, {L::quiet_NaN(), 0, L::quiet_NaN()},
          {F(1000), 0, i}, {F(-1000), 0, F(0)}, {big, 0, i}, {small, 0, F(0)}, {L::max(), 0, i},
          {-L::max(), 0, F(0)}, {L::denorm_min(), 0, F(1)}, {-L::denorm_min(), 0, F(1)}};
}
template<class F> std::vector<special<F>> log_specials() {
  using L = std::numeric_limits<F>;
  const F i = L::infinity(), n = L::quiet_NaN();
  return {{F(0), 0, -i}, {-F(0), 0, -i}, {F(1), 0, F(0)}, {F(-1), 0, n}, {-L::denorm_min(), 0, n}, {-i, 0, n},
          {i, 0, i}, {n, 0, n}};
}

// ---- The hard inputs of each function (measured against MPFR like the random ones)
std::vector<input> trig_hard() {
  std::vector<input> v = powers_of_two<double>(true);
  for (long k = 1; k <= 64; ++k) add_neighbours(v, pi_times<double>(k, 4), 3);
  for (double x : {1e22, -1e22, 1e300, dbl_max, -dbl_max, hardest_reduction, -hardest_reduction,
                   std::ldexp(1.0, 1023) * 1.5, 1e-300, 1e-8, 1.0, 2.0, 3.0, 1e6, 1e9, 1e15, 1e16, 1e17})
    add_neighbours(v, x, 2);
  return v;
}
std::vector<input> exp_hard() {
  std::vector<input> v = powers_of_two<double>(true);
  for (double t : {std::log(dbl_max), std::log(std::ldexp(1.0, -1022)), std::log(std::ldexp(1.0, -1074)), std::log(std::ldexp(1.0, -1075))})
    add_neighbours(v, t, 16);
  for (long k = -1075; k <= 1024; ++k) add_neighbours(v, double(k) * 0.6931471805599453, 1);  // exp near 2^k
  for (double x : {709.782712893384, 709.7827128933841, -745.1332191019411, -745.1332191019412, -708.3964185322641,
                   -708.39641853226419, 1.0, -1.0, 0.5, 0x1p-54, -0x1p-54})
    add_neighbours(v, x, 2);
  return v;
}
std::vector<input> log_hard() {
  std::vector<input> v = powers_of_two<double>(false);
  add_neighbours(v, 1.0, 64);
  for (double x : {std::sqrt(2.0), std::sqrt(0.5), 2.718281828459045, 0.5, 2.0, 10.0, dbl_max, dbl_min, dbl_true_min})
    add_neighbours(v, x, 4);
  return v;
}
std::vector<input> asin_hard() {
  std::vector<input> v = powers_of_two<double>(true);
  for (double c : {1.0, -1.0, 0.5, -0.5, std::sqrt(0.5), -std::sqrt(0.5), 0.0}) add_neighbours(v, c, 64);
  return v;
}
std::vector<input> atan_hard() {
  std::vector<input> v = powers_of_two<double>(true);
  for (double c : {1.0, -1.0, 0.4375, 0.6875, 1.1875, 2.4375, 7.0 / 16, std::sqrt(3.0), 1 / std::sqrt(3.0), 1e16, 1e300, dbl_max})
    add_neighbours(v, c, 16);
  return v;
}
std::vector<input> sqrt_hard() {
  std::vector<input> v = powers_of_two<double>(false);
  for (double c : {2.0, 3.0, dbl_max, dbl_min, 0.5, 1e300, 1e-300}) add_neighbours(v, c, 8);
  return v;
}
template<class F> std::vector<input> pairs_hard(bool atan2_) {
  std::vector<input> v = awkward_pairs<F>();
  using L = std::numeric_limits<F>;
  for (F x : {F(1), F(3), L::max(), L::min(), L::denorm_min(), F(1e-20), F(1e20)}) {
    for (long k = -3; k <= 3; ++k) {
      const F y = step_ulps(x, k);
      v.push_back({double(y), double(x)});
      v.push_back({double(-y), double(x)});
      v.push_back({double(y), double(-x)});
      v.push_back({double(-y), double(-x)});
    }
  }
  if (atan2_)
    for (F x : {F(1), F(1e10), F(1e-10)}) v.push_back({double(L::denorm_min()), double(-x)});
  return v;
}
template<class F> std::vector<input> float_hard(std::initializer_list<F> centres, long k, bool negative_too, bool positive_too = true) {
  std::vector<input> v = powers_of_two<F>(negative_too);
  if (!positive_too) v.clear();
  for (F c : centres) add_neighbours(v, c, k);
  return v;
}

// ---- The rows
std::vector<double_row> double_rows() {
  std::vector<double_row> rows;
  auto unary = [&](std::string name, double (*ours)(double), mpfr_unary reference, std::vector<unary_range> ranges,
                   std::vector<input> hard, std::vector<special<double>> specials) {
    double_row d;
    d.function = std::move(name);
    d.unary_ranges = std::move(ranges);
    d.hard = std::move(hard);
    d.specials = std::move(specials);
    d.measure = unary_measure(ours, reference);
    d.ours_for_specials = [ours](double a, double) { return ours(a); };
    rows.push_back(std::move(d));
    return &rows.back();
  };
  auto binary = [&](std::string name, double (*ours)(double, double), mpfr_binary reference, std::vector<binary_range> ranges,
                    std::vector<input> hard, std::vector<special<double>> specials) {
    double_row d;
    d.function = std::move(name);
    d.arity = 2;
    d.binary_ranges = std::move(ranges);
    d.hard = std::move(hard);
    d.specials = std::move(specials);
    d.measure = binary_measure(ours, reference);
    d.ours_for_specials = ours;
    rows.push_back(std::move(d));
  };
  const double pi = 3.141592653589793;

  double_row* s = unary("sqrt", [](double x) { return hm::sqrt(x); }, mpfr_sqrt,
        {exponent_range("all exponents (subnormal too)", 0, 2046, false), uniform_range("[0, 1]", 0.0, 1.0),
         uniform_range("[1, 4]", 1.0, 4.0), near_midpoint_squares()},
        sqrt_hard(), sqrt_specials<double>());
  s->bound = 0.5;
  s->must_round_correctly = true;

  binary("hypot", [](double x, double y) { return hm::hypot(x, y); }, mpfr_hypot,
         {pair_range("random exponents", [](rng& r) { return input{r.exponents(0, 2046), r.exponents(0, 2046)}; }),
          pair_range("exponents within 30", [](rng& r) {
            const int e = int(r.integer(31, 2015));
            return input{r.exponents(e - 30, e + 30), r.exponents(e - 30, e + 30)}; }),
          pair_range("[-1, 1]^2", [](rng& r) { return input{r.uniform(-1, 1), r.uniform(-1, 1)}; }),
          pair_range("near overflow", [](rng& r) { return input{r.exponents(2040, 2046), r.exponents(2040, 2046)}; }),
          pair_range("near underflow, subnormal", [](rng& r) { return input{r.exponents(0, 30), r.exponents(0, 30)}; }),
          pair_range("|y| << |x|", [](rng& r) {
            const double x = r.exponents(200, 1900);
            return input{x, random_sign(r, x * r.log_uniform(0x1p-60, 0x1p-20))}; })},
         pairs_hard<double>(false), hypot_specials<double>());

  const std::vector<unary_range> trig_ranges = {
      exponent_range("tiny, |x| < 2^-26 (subnormal too)", 0, 996), uniform_range("[-pi/4, pi/4]", -pi / 4, pi / 4),
      uniform_range("[-pi, pi]", -pi, pi), uniform_range("[-1e6, 1e6]", -1e6, 1e6),
      exponent_range("|x| in [1, 1e22], random exponents", 1023, 1096), exponent_range("up to DBL_MAX, random exponents", 1023, 2046),
      near_half_pi_multiples(50)};
  unary("sin", [](double x) { return hm::sin(x); }, mpfr_sin, trig_ranges, trig_hard(), sin_specials<double>());
  unary("cos", [](double x) { return hm::cos(x); }, mpfr_cos, trig_ranges, trig_hard(), cos_specials<double>());
  unary("tan", [](double x) { return hm::tan(x); }, mpfr_tan, trig_ranges, trig_hard(), sin_specials<double>());
  {
    double_row d;
    d.function = "sincos";
    d.unary_ranges = trig_ranges;
    d.hard = trig_hard();
    d.specials = sin_specials<double>();
    d.cos_specials = cos_specials<double>();
    d.measure = sincos_measure();
    d.ours_for_specials = [](double a, double) { return hm::sincos(a).sin; };
    rows.push_back(std::move(d));
  }

  const std::vector<unary_range> asin_ranges = {
      uniform_range("[-1, 1]", -1, 1), near_range("near +-1", 1.0, -60, -1, true), near_range("near +-0.5", 0.5, -60, -4, true),
      exponent_range("tiny, |x| < 2^-26 (subnormal too)", 0, 996), exponent_range("|x| in [2^-26, 1), random exponents", 997, 1022)};
  unary("asin", [](double x) { return hm::asin(x); }, mpfr_asin, asin_ranges, asin_hard(), asin_specials<double>());
  unary("acos", [](double x) { return hm::acos(x); }, mpfr_acos, asin_ranges, asin_hard(), acos_specials<double>());
  unary("atan", [](double x) { return hm::atan(x); }, mpfr_atan,
        {exponent_range("tiny, |x| < 2^-26 (subnormal too)", 0, 996), uniform_range("[-1, 1]", -1, 1), uniform_range("[-4, 4]", -4, 4),
         near_range("near +-1", 1.0, -60, -2, true), exponent_range("all exponents", 0, 2046),
         exponent_range("|x| in [1, 2^60], random exponents", 1023, 1083)},
        atan_hard(), atan_specials<double>());
  binary("atan2", [](double y, double x) { return hm::atan2(y, x); }, mpfr_atan2,
         {pair_range("random exponents", [](rng& r) { return input{r.exponents(0, 2046), r.exponents(0, 2046)}; }),
          pair_range("[-1, 1]^2", [](rng& r) { return input{r.uniform(-1, 1), r.uniform(-1, 1)}; }),
          pair_range("exponents within 60", [](rng& r) {
            const int e = int(r.integer(61, 1985));
            return input{r.exponents(e - 60, e + 60), r.exponents(e - 60, e + 60)}; }),
          pair_range("y/x near +-1", [](rng& r) {
            const double x = r.exponents(700, 1300);
            return input{random_sign(r, x * (1 + r.uniform(-0x1p-20, 0x1p-20))), x}; }),
          pair_range("x < 0, |y| << |x| (near +-pi)", [](rng& r) {
            const double x = -std::fabs(r.exponents(300, 1700));
            return input{random_sign(r, x * r.log_uniform(0x1p-60, 0x1p-1)), x}; }),
          pair_range("subnormal operands", [](rng& r) { return input{r.exponents(0, 2), r.exponents(0, 2)}; })},
         pairs_hard<double>(true), atan2_specials<double>());

  unary("exp", [](double x) { return hm::exp(x); }, mpfr_exp,
        {uniform_range("[-745.2, 709.8]", -745.2, 709.8), uniform_range("[-1, 1]", -1, 1),
         exponent_range("tiny, |x| < 2^-20 (subnormal too)", 0, 1002), exponent_range("|x| in [2^-20, 2^10], random exponents", 1003, 1032),
         uniform_range("overflow edge [708, 709.8]", 708, 709.8), uniform_range("underflow edge [-745.2, -708]", -745.2, -708)},
        exp_hard(), exp_specials<double>());
  unary("log", [](double x) { return hm::log(x); }, mpfr_log,
        {near_range("near 1", 1.0, -60, -2, false), exponent_range("all exponents (subnormal too)", 0, 2046, false),
         uniform_range("[0.5, 2]", 0.5, 2), exponent_range("subnormal", 0, 0, false), uniform_range("[1, 1e6]", 1, 1e6)},
        log_hard(), log_specials<double>());
  return rows;
}

// Float inputs: a random bit pattern, or an exponent field in [lo, hi] with random mantissa
double float_bits(rng& r) { return double(std::bit_cast<float>(std::uint32_t(r.next() >> 32))); }
double float_exponents(rng& r, int lo, int hi, bool signed_ = true) {
  std::uint32_t b = (std::uint32_t(r.integer(lo, hi)) << 23) | std::uint32_t(r.next() & 0x7fffff);
  if (signed_ && r.coin()) b |= 0x80000000u;
  return double(std::bit_cast<float>(b));
}

std::vector<float_row> float_rows() {
  std::vector<float_row> rows;
  auto unary = [&](std::string name, float (*ours)(float), double (*reference)(double), mpfr_unary exact,
                   unary_range typical, std::vector<input> hard, std::vector<special<float>> specials) {
    float_row d;
    d.function = std::move(name);
    d.ours = [ours](float a, float) { return ours(a); };
    d.double_reference = [reference](double a, double) { return reference(a); };
    d.mpfr_reference = [exact](workspace& w) { return exact(w.r, w.x, MPFR_RNDN); };
    d.sample_ranges = {{"random bit patterns", [](rng& r, workspace&) { return float_bits(r); }}, std::move(typical)};
    d.hard = std::move(hard);
    d.specials = std::move(specials);
    rows.push_back(std::move(d));
    return &rows.back();
  };
  auto binary = [&](std::string name, float (*ours)(float, float), double (*reference)(double, double), mpfr_binary exact,
                    std::vector<binary_range> ranges, std::vector<input> hard, std::vector<special<float>> specials) {
    float_row d;
    d.function = std::move(name);
    d.arity = 2;
    d.ours = ours;
    d.double_reference = reference;
    d.mpfr_reference = [exact](workspace& w) { return exact(w.r, w.x, w.y, MPFR_RNDN); };
    d.binary_ranges = std::move(ranges);
    d.hard = std::move(hard);
    d.specials = std::move(specials);
    rows.push_back(std::move(d));
  };
  const float half_pi = pi_times<float>(1, 2), pi = pi_times<float>(1, 1);

  float_row* s = unary("sqrt", [](float x) { return hm::sqrt(x); }, [](double x) { return std::sqrt(x); }, mpfr_sqrt,
        uniform_range("[0, 1e6]", 0, 1e6), float_hard<float>({2.0f, 3.0f, flt_max, flt_min}, 8, false), sqrt_specials<float>());
  s->bound = 0.5;
  s->must_round_correctly = true;

  const std::vector<binary_range> hypot_ranges = {
      pair_range("random bit patterns", [](rng& r) { return input{float_bits(r), float_bits(r)}; }),
      pair_range("random exponents", [](rng& r) { return input{float_exponents(r, 0, 254), float_exponents(r, 0, 254)}; }),
      pair_range("exponents within 12", [](rng& r) {
        const int e = int(r.integer(12, 242));
        return input{float_exponents(r, e - 12, e + 12), float_exponents(r, e - 12, e + 12)}; }),
      pair_range("[-1, 1]^2", [](rng& r) { return input{r.uniform(-1, 1), r.uniform(-1, 1)}; }),
      pair_range("near overflow", [](rng& r) { return input{float_exponents(r, 250, 254), float_exponents(r, 250, 254)}; }),
      pair_range("near underflow, subnormal", [](rng& r) { return input{float_exponents(r, 0, 12), float_exponents(r, 0, 12)}; })};
  binary("hypot", [](float x, float y) { return hm::hypot(x, y); }, [](double x, double y) { return std::hypot(x, y); }, mpfr_hypot,
         hypot_ranges, pairs_hard<float>(false), hypot_specials<float>());

  const std::vector<input> trig_hard_f = float_hard<float>({half_pi, pi, 2 * pi, 3 * half_pi, 1e10f, 1e20f, flt_max, -flt_max, 0.7853982f}, 4, true);
  unary("sin", [](float x) { return hm::sin(x); }, [](double x) { return std::sin(x); }, mpfr_sin,
        uniform_range("[-pi, pi]", -3.14159265, 3.14159265), trig_hard_f, sin_specials<float>());
  unary("cos", [](float x) { return hm::cos(x); }, [](double x) { return std::cos(x); }, mpfr_cos,
        uniform_range("[-pi, pi]", -3.14159265, 3.14159265), trig_hard_f, cos_specials<float>());
  unary("tan", [](float x) { return hm::tan(x); }, [](double x) { return std::tan(x); }, mpfr_tan,
        uniform_range("[-pi/2, pi/2]", -1.5707963, 1.5707963), trig_hard_f, sin_specials<float>());
  float_row* sc = unary("sincos", [](float x) { return hm::sincos(x).sin; }, [](double x) { return std::sin(x); }, mpfr_sin,
        uniform_range("[-pi, pi]", -3.14159265, 3.14159265), trig_hard_f, sin_specials<float>());
  sc->is_sincos = true;
  sc->cos_specials = cos_specials<float>();

  const std::vector<input> asin_hard_f = float_hard<float>({1.0f, -1.0f, 0.5f, -0.5f, 0.70710677f, -0.70710677f, 0.0f}, 64, true);
  unary("asin", [](float x) { return hm::asin(x); }, [](double x) { return std::asin(x); }, mpfr_asin,
        uniform_range("[-1, 1]", -1, 1), asin_hard_f, asin_specials<float>());
  unary("acos", [](float x) { return hm::acos(x); }, [](double x) { return std::acos(x); }, mpfr_acos,
        uniform_range("[-1, 1]", -1, 1), asin_hard_f, acos_specials<float>());
  unary("atan", [](float x) { return hm::atan(x); }, [](double x) { return std::atan(x); }, mpfr_atan,
        uniform_range("[-10, 10]", -10, 10), float_hard<float>({1.0f, -1.0f, 0.4375f, 0.6875f, 1.1875f, 2.4375f, 1.7320508f}, 16, true),
        atan_specials<float>());
  binary("atan2", [](float y, float x) { return hm::atan2(y, x); }, [](double y, double x) { return std::atan2(y, x); }, mpfr_atan2,
         {pair_range("random bit patterns", [](rng& r) { return input{float_bits(r), float_bits(r)}; }),
          pair_range("random exponents", [](rng& r) { return input{float_exponents(r, 0, 254), float_exponents(r, 0, 254)}; }),
          pair_range("[-1, 1]^2", [](rng& r) { return input{r.uniform(-1, 1), r.uniform(-1, 1)}; }),
          pair_range("y/x near +-1", [](rng& r) {
            const double x = float_exponents(r, 60, 190);
            return input{random_sign(r, x * (1 + r.uniform(-0x1p-10, 0x1p-10))), x}; }),
          pair_range("x < 0, |y| << |x| (near +-pi)", [](rng& r) {
            const double x = -std::fabs(float_exponents(r, 40, 200));
            return input{random_sign(r, x * r.log_uniform(0x1p-30, 0x1p-1)), x}; }),
          pair_range("subnormal operands", [](rng& r) { return input{float_exponents(r, 0, 2), float_exponents(r, 0, 2)}; })},
         pairs_hard<float>(true), atan2_specials<float>());

  unary("exp", [](float x) { return hm::exp(x); }, [](double x) { return std::exp(x); }, mpfr_exp,
        uniform_range("[-104, 89]", -104, 89),
        float_hard<float>({88.72284f, 88.7228394f, -87.33655f, -103.27893f, -103.972084f, 1.0f, -1.0f}, 16, true), exp_specials<float>());
  unary("log", [](float x) { return hm::log(x); }, [](double x) { return std::log(x); }, mpfr_log,
        uniform_range("(0, 100]", 0x1p-20, 100),
        float_hard<float>({1.0f, 1.4142135f, 0.70710677f, 2.7182817f, flt_max, flt_min, flt_true_min}, 64, false), log_specials<float>());
  return rows;
}

// ---- The report
void print_report() {
  std::printf("\n%-7s %-6s %13s  %-10s %-44s %13s  %-9s %7s\n", "func", "type", "inputs", "max ulp", "at input",
              "correctly", "specials", "time");
  std::printf("%-7s %-6s %13s  %-10s %-44s %13s  %-9s %7s\n", "", "", "", "", "", "rounded", "exact", "");
  for (const row_result& r : results) {
    const std::string at = r.type == "double" ? show_input<double>(r.total.worst, r.arity) : show_input<float>(r.total.worst, r.arity);
    char specials[32];
    std::snprintf(specials, sizeof specials, "%zu/%zu", r.specials - r.special_failures.size(), r.specials);
    std::printf("%-7s %-6s %13" PRIu64 "  %-10.4f %-44s %12.5f%%  %-9s %6.1fs\n", r.function.c_str(), r.type.c_str(), r.total.count,
                truncated(r.worst_ulps_exact), at.c_str(), 100.0 * double(r.total.correct) / double(r.total.count), specials, r.seconds);
  }
  std::printf("\nby range:\n");
  for (const row_result& r : results) {
    for (std::size_t i = 0; i < r.by_range.size(); ++i) {
      const stats& s = r.by_range[i];
      if (s.count == 0) continue;
      const std::string at = r.type == "double" ? show_input<double>(s.worst, r.arity) : show_input<float>(s.worst, r.arity);
      std::printf("  %-7s %-6s %-40s %12" PRIu64 "  max %-8.4f at %-44s %10.5f%%\n", r.function.c_str(), r.type.c_str(),
                  r.range_names[i].c_str(), s.count, truncated(s.max_ulps), at.c_str(), 100.0 * double(s.correct) / double(s.count));
    }
  }
}

// A row as soon as it is done (a long run shows its progress, and what it has if stopped)
void print_done(const row_result& r) {
  const std::string at = r.type == "double" ? show_input<double>(r.total.worst, r.arity) : show_input<float>(r.total.worst, r.arity);
  std::printf("  done %-7s %-6s %12" PRIu64 " inputs, max %.4f ulp at %s, %.5f%% correctly rounded, specials %zu/%zu, %.1f s\n",
              r.function.c_str(), r.type.c_str(), r.total.count, truncated(r.worst_ulps_exact), at.c_str(),
              100.0 * double(r.total.correct) / double(r.total.count), r.specials - r.special_failures.size(), r.specials,
              r.seconds);
  std::fflush(stdout);
}

// The bounds: sqrt correctly rounded, everything else below 1 ulp, specials exact.
int check_bounds() {
  int broken = 0;
  for (const row_result& r : results) {
    const std::string at = r.type == "double" ? show_input<double>(r.total.worst, r.arity) : show_input<float>(r.total.worst, r.arity);
    if (!(r.worst_ulps_exact < r.bound)) {
      std::printf("BOUND BROKEN: %s (%s) max %.4f ulp >= %.1f at %s\n", r.function.c_str(), r.type.c_str(), r.worst_ulps_exact,
                  r.bound, at.c_str());
      ++broken;
    }
    if (r.must_round_correctly && r.total.correct != r.total.count) {
      std::printf("BOUND BROKEN: %s (%s) not correctly rounded on %" PRIu64 " inputs\n", r.function.c_str(), r.type.c_str(),
                  r.total.count - r.total.correct);
      ++broken;
    }
    for (const std::string& f : r.special_failures) {
      std::printf("SPECIAL VALUE WRONG (%s): %s\n", r.type.c_str(), f.c_str());
      ++broken;
    }
  }
  return broken;
}

void usage() {
  std::fprintf(stderr, "usage: hamilton_accuracy --sampled|--full [--seed N] [--count N] [--pairs N] [--threads N] [--only f,g]\n");
}

}  // namespace

int main(int argc, char** argv) {
  bool mode_given = false;
  std::uint64_t count = 0, pairs = 0;
  bool seed_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) { usage(); std::exit(2); }
      return argv[++i];
    };
    if (a == "--full") options.full = true, mode_given = true;
    else if (a == "--sampled") options.full = false, mode_given = true;
    else if (a == "--seed") options.random_seed = std::stoull(value(), nullptr, 0), seed_given = true;
    else if (a == "--count") count = std::stoull(value(), nullptr, 0);
    else if (a == "--pairs") pairs = std::stoull(value(), nullptr, 0);
    else if (a == "--threads") options.threads = unsigned(std::max(1, std::stoi(value())));
    else if (a == "--only") {
      const std::string list = value();
      for (std::size_t p = 0, q; p <= list.size(); p = q + 1) {
        q = list.find(',', p);
        if (q == std::string::npos) q = list.size();
        options.only.push_back(list.substr(p, q - p));
      }
    } else { usage(); return 2; }
  }
  if (!mode_given) { usage(); return 2; }
  if (!seed_given) options.random_seed = (std::uint64_t(std::random_device{}()) << 32) | std::random_device{}();
  // Sampled mode in an unoptimized (Debug, sanitizer) build: a sixteenth of the inputs
  const int shrink = optimized_build ? 0 : 4;
  options.double_count = count ? count : options.full ? 10'000'000 : (200'000 >> shrink);
  options.float_pairs = pairs ? pairs : options.full ? (std::uint64_t(1) << 28) : (std::uint64_t(1) << (22 - shrink));
  options.float_samples = std::uint64_t(1) << (24 - shrink);

  std::printf("hamilton::math accuracy, %s mode: MPFR %s at %d bits; double: %" PRIu64 " random inputs a function + hard inputs;\n"
              "float: %s; pairs: %" PRIu64 " a function. Threads: %u. Seeds: fixed 0x%016" PRIx64 "%s",
              options.full ? "full" : "sampled", mpfr_get_version(), int(reference_precision), options.double_count,
              options.full ? "all 2^32 inputs (one-argument functions)" : optimized_build ? "2^24 sampled inputs a function" : "2^20 sampled inputs a function (unoptimized build)",
              options.float_pairs, options.threads, options.fixed_seed, options.full ? "" : ", random ");
  if (!options.full) std::printf("0x%016" PRIx64 " (rerun with --seed 0x%016" PRIx64 ")", options.random_seed, options.random_seed);
  std::printf("\n");
  std::fflush(stdout);

  const auto start = std::chrono::steady_clock::now();
  for (const double_row& d : double_rows()) {
    run_double_row(d);
    if (!results.empty() && results.back().function == d.function) print_done(results.back());
  }
  for (const float_row& d : float_rows()) {
    run_float_row(d);
    if (!results.empty() && results.back().function == d.function && results.back().type == "float") print_done(results.back());
  }
  print_report();
  const int broken = check_bounds();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("\n%s in %.1f s\n", broken ? "BOUNDS BROKEN" : "all bounds hold", seconds);
  mpfr_free_cache();
  return broken ? 1 : 0;
}
