// bench/speed.cpp: hamilton::math against the C library (<cmath>), side by side in one run.
// Each benchmark maps an array of 4096 random inputs to an array of results; the repetitions of
// all benchmarks run in random interleaved order. After the run, a table: the median CPU time
// per call of each function, hamilton's and libm's, and their ratio.
//   hamilton_speed [--inputs=N] [Google Benchmark flags]   defaults: --inputs=4096
//     --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true --benchmark_min_time=0.1
// The same 4096 inputs come back every batch, and a branch predictor learns the branches that
// they take (glibc's sinf on [-pi, pi] is about 4x faster so than on inputs it has not seen):
// --inputs=65536 is a batch that the predictor cannot learn, the case of unpredictable inputs.
#include <hamilton/math/sqrt.hpp>
#include <hamilton/math/hypot.hpp>
#include <hamilton/math/trig.hpp>
#include <hamilton/math/inverse_trig.hpp>
#include <hamilton/math/exp_log.hpp>

#include <benchmark/benchmark.h>

#include "support/collecting_reporter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

namespace hm = hamilton::math;
std::size_t n = 4096;  // inputs a batch (--inputs=N)

// ---- Inputs: 4096 values (or pairs) of a range, from a fixed seed
template<class F> struct inputs { std::vector<F> a, b; };
// log_uniform: |x| = 2^u for u uniform in [lo, hi], with a random sign (positive: without)
enum class spread { uniform, log_uniform, log_uniform_positive };
template<class F> std::shared_ptr<const inputs<F>> make_inputs(double lo, double hi, spread s, bool pairs, unsigned seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  auto one = [&]() -> F {
    if (s == spread::uniform) return F(u(g));
    const F x = F(std::exp2(u(g)));
    return (s == spread::log_uniform && (g() & 1)) ? -x : x;
  };
  auto in = std::make_shared<inputs<F>>();
  for (std::size_t i = 0; i < n; ++i) {
    in->a.push_back(one());
    if (pairs) in->b.push_back(one());
  }
  return in;
}

// ---- The measured loops: f is a lambda, so hamilton's constexpr functions inline as a user's would
template<class F, class Fn> void map_unary(benchmark::State& state, const inputs<F>& in, Fn f) {
  std::vector<F> out(n);
  benchmark::DoNotOptimize(out.data());
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) out[i] = f(in.a[i]);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(n));
}
template<class F, class Fn> void map_binary(benchmark::State& state, const inputs<F>& in, Fn f) {
  std::vector<F> out(n);
  benchmark::DoNotOptimize(out.data());
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) out[i] = f(in.a[i], in.b[i]);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(n));
}
template<class F, class Fn> void map_sincos(benchmark::State& state, const inputs<F>& in, Fn f) {
  std::vector<F> s(n), c(n);
  benchmark::DoNotOptimize(s.data());
  benchmark::DoNotOptimize(c.data());
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) f(in.a[i], s[i], c[i]);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(n));
}

// ---- The table's rows, in registration order: "sin [-pi, pi]" and "float"
struct row_key { std::string function, type; };
std::vector<row_key> rows;

template<class F> const char* type_name() { return sizeof(F) == 8 ? "double" : "float"; }

// Registers hamilton's and libm's benchmark of one function on one range, one after the other.
template<class F, class Ours, class Libm>
void add_unary(const std::string& label, std::shared_ptr<const inputs<F>> in, Ours ours, Libm libm) {
  const std::string base = label + "/" + type_name<F>();
  rows.push_back({label, type_name<F>()});
  benchmark::RegisterBenchmark(("hamilton/" + base).c_str(), [in, ours](benchmark::State& s) { map_unary(s, *in, ours); });
  benchmark::RegisterBenchmark(("libm/" + base).c_str(), [in, libm](benchmark::State& s) { map_unary(s, *in, libm); });
}
template<class F, class Ours, class Libm>
void add_binary(const std::string& label, std::shared_ptr<const inputs<F>> in, Ours ours, Libm libm) {
  const std::string base = label + "/" + type_name<F>();
  rows.push_back({label, type_name<F>()});
  benchmark::RegisterBenchmark(("hamilton/" + base).c_str(), [in, ours](benchmark::State& s) { map_binary(s, *in, ours); });
  benchmark::RegisterBenchmark(("libm/" + base).c_str(), [in, libm](benchmark::State& s) { map_binary(s, *in, libm); });
}
template<class F, class Ours, class Libm>
void add_sincos(const std::string& label, std::shared_ptr<const inputs<F>> in, Ours ours, Libm libm) {
  const std::string base = label + "/" + type_name<F>();
  rows.push_back({label, type_name<F>()});
  benchmark::RegisterBenchmark(("hamilton/" + base).c_str(), [in, ours](benchmark::State& s) { map_sincos(s, *in, ours); });
  benchmark::RegisterBenchmark(("libm/" + base).c_str(), [in, libm](benchmark::State& s) { map_sincos(s, *in, libm); });
}

template<class F> void register_all() {
  constexpr double pi = 3.141592653589793;
  constexpr bool is_double = sizeof(F) == 8;
  unsigned seed = is_double ? 1000 : 2000;
  auto uniform = [&](double lo, double hi) { return make_inputs<F>(lo, hi, spread::uniform, false, ++seed); };
  auto uniform_pairs = [&](double lo, double hi) { return make_inputs<F>(lo, hi, spread::uniform, true, ++seed); };
  auto exponents = [&](double lo, double hi) { return make_inputs<F>(lo, hi, spread::log_uniform, false, ++seed); };
  auto exponent_pairs = [&](double lo, double hi) { return make_inputs<F>(lo, hi, spread::log_uniform, true, ++seed); };
  auto positive = [&](double lo, double hi) { return make_inputs<F>(lo, hi, spread::log_uniform_positive, false, ++seed); };
  // "large" is the rest of the useful range: magnitudes spread over the exponents
  const double e_max = is_double ? 1000 : 125;

  add_unary<F>("sqrt [0, pi]", uniform(0, pi), [](F x) { return hm::sqrt(x); }, [](F x) { return std::sqrt(x); });
  add_unary<F>(is_double ? "sqrt 2^[-1000, 1000]" : "sqrt 2^[-125, 125]", positive(-e_max, e_max),
               [](F x) { return hm::sqrt(x); }, [](F x) { return std::sqrt(x); });
  auto hypot_ours = [](F x, F y) { return hm::hypot(x, y); };
  auto hypot_libm = [](F x, F y) { return std::hypot(x, y); };
  add_binary<F>("hypot [-pi, pi]^2", uniform_pairs(-pi, pi), hypot_ours, hypot_libm);
  add_binary<F>(is_double ? "hypot 2^[-500, 500]^2" : "hypot 2^[-60, 60]^2", exponent_pairs(is_double ? -500 : -60, is_double ? 500 : 60),
                hypot_ours, hypot_libm);
  const auto trig = uniform(-pi, pi), large = exponents(0, 73);
  auto sin_ours = [](F x) { return hm::sin(x); };
  auto sin_libm = [](F x) { return std::sin(x); };
  auto cos_ours = [](F x) { return hm::cos(x); };
  auto cos_libm = [](F x) { return std::cos(x); };
  auto tan_ours = [](F x) { return hm::tan(x); };
  auto tan_libm = [](F x) { return std::tan(x); };
  auto sincos_ours = [](F x, F& s, F& c) {
    const hm::sincos_result<F> r = hm::sincos(x);
    s = r.sin;
    c = r.cos;
  };
  auto sincos_libm = [](F x, F& s, F& c) {
    if constexpr (is_double) ::sincos(x, &s, &c);
    else ::sincosf(x, &s, &c);
  };
  add_unary<F>("sin [-pi, pi]", trig, sin_ours, sin_libm);
  add_unary<F>("sin |x| in [1, 1e22]", large, sin_ours, sin_libm);
  add_unary<F>("cos [-pi, pi]", trig, cos_ours, cos_libm);
  add_unary<F>("cos |x| in [1, 1e22]", large, cos_ours, cos_libm);
  add_sincos<F>("sincos [-pi, pi]", trig, sincos_ours, sincos_libm);
  add_sincos<F>("sincos |x| in [1, 1e22]", large, sincos_ours, sincos_libm);
  add_unary<F>("tan [-pi, pi]", trig, tan_ours, tan_libm);
  add_unary<F>("tan |x| in [1, 1e22]", large, tan_ours, tan_libm);
  const auto unit = uniform(-1, 1);
  add_unary<F>("asin [-1, 1]", unit, [](F x) { return hm::asin(x); }, [](F x) { return std::asin(x); });
  add_unary<F>("acos [-1, 1]", unit, [](F x) { return hm::acos(x); }, [](F x) { return std::acos(x); });
  auto atan_ours = [](F x) { return hm::atan(x); };
  auto atan_libm = [](F x) { return std::atan(x); };
  add_unary<F>("atan [-pi, pi]", trig, atan_ours, atan_libm);
  add_unary<F>("atan |x| in [1, 1e22]", large, atan_ours, atan_libm);
  auto atan2_ours = [](F y, F x) { return hm::atan2(y, x); };
  auto atan2_libm = [](F y, F x) { return std::atan2(y, x); };
  add_binary<F>("atan2 [-pi, pi]^2", uniform_pairs(-pi, pi), atan2_ours, atan2_libm);
  add_binary<F>("atan2 2^[-30, 30]^2", exponent_pairs(-30, 30), atan2_ours, atan2_libm);
  auto exp_ours = [](F x) { return hm::exp(x); };
  auto exp_libm = [](F x) { return std::exp(x); };
  add_unary<F>("exp [-pi, pi]", trig, exp_ours, exp_libm);
  add_unary<F>(is_double ? "exp [-700, 700]" : "exp [-87, 88]", is_double ? uniform(-700, 700) : uniform(-87, 88), exp_ours, exp_libm);
  auto log_ours = [](F x) { return hm::log(x); };
  auto log_libm = [](F x) { return std::log(x); };
  add_unary<F>("log (0, pi]", uniform(0, pi), log_ours, log_libm);
  add_unary<F>(is_double ? "log 2^[-1000, 1000]" : "log 2^[-125, 125]", positive(-e_max, e_max), log_ours, log_libm);
}

// ---- Collecting the runs (bench/support/collecting_reporter.hpp), and the table
using hamilton_bench::collecting_reporter;
using hamilton_bench::median;

}  // namespace

int main(int argc, char** argv) {
  // Our defaults first; flags given on the command line come later and win.
  std::vector<char*> args{argv[0]};
  std::string defaults[] = {"--benchmark_repetitions=5", "--benchmark_enable_random_interleaving=true",
                            "--benchmark_min_time=0.1"};
  for (std::string& d : defaults) args.push_back(d.data());
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--inputs=", 0) == 0) n = std::size_t(std::stoul(a.substr(9)));
    else args.push_back(argv[i]);
  }
  register_all<double>();
  register_all<float>();
  int count = int(args.size());
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;
  collecting_reporter reporter(n);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  std::printf("\nmedian CPU time per call over the repetitions (%zu inputs a batch)\n", n);
  std::printf("%-28s %-7s %13s %13s %8s\n", "function, inputs", "type", "hamilton ns", "libm ns", "ratio");
  for (const row_key& k : rows) {
    const std::string base = k.function + "/" + k.type;
    const auto ours = reporter.ns_per_element.find("hamilton/" + base), libm = reporter.ns_per_element.find("libm/" + base);
    if (ours == reporter.ns_per_element.end() || libm == reporter.ns_per_element.end()) continue;  // filtered out
    const double o = median(ours->second), l = median(libm->second);
    std::printf("%-28s %-7s %13.2f %13.2f %8.2f\n", k.function.c_str(), k.type.c_str(), o, l, o / l);
  }
  return 0;
}
