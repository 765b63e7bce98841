// bench/speed.cpp: hamilton::math against the C library (<cmath>), side by side in one run.
// Each benchmark maps an array of 4096 random inputs to an array of results; the repetitions of
// all benchmarks run in random interleaved order. After the run, a table: the median CPU time
// per call of each function, hamilton's and libm's, and their ratio.
//   hamilton_speed [Google Benchmark flags]   defaults: --benchmark_repetitions=5
//     --benchmark_enable_random_interleaving=true --benchmark_min_time=0.1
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
constexpr std::size_t n = 4096;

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
  unsigned seed = sizeof(F) == 8 ? 1000 : 2000;
  auto uniform = [&](double lo, double hi) { return make_inputs<F>(lo, hi, spread::uniform, false, ++seed); };
  auto uniform_pairs = [&](double lo, double hi) { return make_inputs<F>(lo, hi, spread::uniform, true, ++seed); };
  auto exponents = [&](double lo, double hi) { return make_inputs<F>(lo, hi, spread::log_uniform, false, ++seed); };

  add_unary<F>("sqrt [0, 1e6]", uniform(0, 1e6), [](F x) { return hm::sqrt(x); }, [](F x) { return std::sqrt(x); });
  add_binary<F>("hypot [-100, 100]^2", uniform_pairs(-100, 100), [](F x, F y) { return hm::hypot(x, y); },
                [](F x, F y) { return std::hypot(x, y); });
  const auto trig = uniform(-pi, pi), large = exponents(0, 73);
  add_unary<F>("sin [-pi, pi]", trig, [](F x) { return hm::sin(x); }, [](F x) { return std::sin(x); });
  add_unary<F>("sin |x| in [1, 1e22]", large, [](F x) { return hm::sin(x); }, [](F x) { return std::sin(x); });
  add_unary<F>("cos [-pi, pi]", trig, [](F x) { return hm::cos(x); }, [](F x) { return std::cos(x); });
  add_unary<F>("cos |x| in [1, 1e22]", large, [](F x) { return hm::cos(x); }, [](F x) { return std::cos(x); });
  add_sincos<F>("sincos [-pi, pi]", trig,
                [](F x, F& s, F& c) { const hm::sincos_result<F> r = hm::sincos(x); s = r.sin; c = r.cos; },
                [](F x, F& s, F& c) {
                  if constexpr (sizeof(F) == 8) ::sincos(x, &s, &c);
                  else ::sincosf(x, &s, &c);
                });
  add_unary<F>("tan [-1.5, 1.5]", uniform(-1.5, 1.5), [](F x) { return hm::tan(x); }, [](F x) { return std::tan(x); });
  const auto unit = uniform(-1, 1);
  add_unary<F>("asin [-1, 1]", unit, [](F x) { return hm::asin(x); }, [](F x) { return std::asin(x); });
  add_unary<F>("acos [-1, 1]", unit, [](F x) { return hm::acos(x); }, [](F x) { return std::acos(x); });
  add_unary<F>("atan [-10, 10]", uniform(-10, 10), [](F x) { return hm::atan(x); }, [](F x) { return std::atan(x); });
  add_binary<F>("atan2 [-10, 10]^2", uniform_pairs(-10, 10), [](F y, F x) { return hm::atan2(y, x); },
                [](F y, F x) { return std::atan2(y, x); });
  add_unary<F>("exp [-10, 10]", uniform(-10, 10), [](F x) { return hm::exp(x); }, [](F x) { return std::exp(x); });
  add_unary<F>("log [2^-10, 2^10]", make_inputs<F>(-10, 10, spread::log_uniform_positive, false, ++seed),
               [](F x) { return hm::log(x); }, [](F x) { return std::log(x); });
}

// ---- Collecting the runs (bench/support/collecting_reporter.hpp), and the table
using hamilton_bench::collecting_reporter;
using hamilton_bench::median;

}  // namespace

int main(int argc, char** argv) {
  register_all<double>();
  register_all<float>();

  // Our defaults first; flags given on the command line come later and win.
  std::vector<char*> args{argv[0]};
  std::string defaults[] = {"--benchmark_repetitions=5", "--benchmark_enable_random_interleaving=true",
                            "--benchmark_min_time=0.1"};
  for (std::string& d : defaults) args.push_back(d.data());
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  int count = int(args.size());
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;
  collecting_reporter reporter(n);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  std::printf("\nmedian CPU time per call over the repetitions (4096 inputs a batch)\n");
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
