// bench/contracts/main.cpp: what a precondition check costs, side by side in one run: each
// operation over 1024 random unit (rotate, to_matrix, divide's divisor) or non-unit (normalize,
// inverse) quaternions, in IGNORE mode, in ENFORCE mode, and with no check (the unchecked
// forms). Google Benchmark, repetitions interleaved at random; prints the medians and ratios.
//   hamilton_contract_speed [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "loops.hpp"

namespace {
using namespace bench_contracts;
constexpr std::size_t n = 1024;
struct buffers {
  std::vector<q_t> unit, any, r;
  std::vector<v_t> v;
  std::vector<m_t> m;
  buffers() : unit(n), any(n), r(n), v(n), m(n) {
    std::mt19937_64 g(42);
    std::normal_distribution<double> d;
    for (std::size_t i = 0; i < n; ++i) {
      any[i] = {d(g), d(g), d(g), d(g)};
      unit[i] = hamilton::normalize(any[i]);
      v[i] = {d(g), d(g), d(g)};
    }
  }
  data get() { return {unit.data(), any.data(), v.data(), m.data(), r.data(), n}; }
};
buffers& shared() {
  static buffers b;
  return b;
}
void run(benchmark::State& state, void (*loop)(const data&)) {
  const data d = shared().get();
  for (auto _ : state) {
    loop(d);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(n));
}
struct medians : benchmark::ConsoleReporter {
  std::map<std::string, double> ns;
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median")
        ns[r.run_name.function_name] = r.GetAdjustedCPUTime() / double(n);
  }
};
}  // namespace

int main(int argc, char** argv) {
  const char* ops[] = {"rotate", "to_matrix", "normalize", "inverse", "divide"};
  void (*loops[][3])(const data&) = {{rotate_ignore, rotate_enforce, rotate_unchecked},
                                     {to_matrix_ignore, to_matrix_enforce, to_matrix_unchecked},
                                     {normalize_ignore, normalize_enforce, normalize_unchecked},
                                     {inverse_ignore, inverse_enforce, inverse_unchecked},
                                     {divide_ignore, divide_enforce, divide_unchecked}};
  const char* modes[] = {"ignore", "enforce", "unchecked"};
  for (int o = 0; o < 5; ++o)
    for (int m = 0; m < 3; ++m)
      benchmark::RegisterBenchmark((std::string(ops[o]) + "/" + modes[m]).c_str(), run, loops[o][m]);
  std::vector<char*> args(argv, argv + argc);
  std::string reps = "--benchmark_repetitions=5", order = "--benchmark_enable_random_interleaving=true",
              time = "--benchmark_min_time=0.1";
  args.insert(args.begin() + 1, {reps.data(), order.data(), time.data()});
  int count = int(args.size());
  benchmark::Initialize(&count, args.data());
  medians reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\n| operation | ignore ns | enforce ns | no check ns | ignore / no check | enforce / no check |\n|---|---|---|---|---|---|\n");
  for (const char* op : ops) {
    const double i = reporter.ns[std::string(op) + "/ignore"], e = reporter.ns[std::string(op) + "/enforce"],
                 u = reporter.ns[std::string(op) + "/unchecked"];
    std::printf("| %s | %.2f | %.2f | %.2f | %.2f | %.2f |\n", op, i, e, u, i / u, e / u);
  }
}
