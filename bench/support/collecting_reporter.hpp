// bench/support/collecting_reporter.hpp: the console output of Google Benchmark as usual, and each
// repetition's CPU time per element kept by benchmark name, for the tables that bench/speed.cpp
// and bench/peers/main.cpp print after a run; and the median of those repetitions.
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace hamilton_bench {

class collecting_reporter : public benchmark::ConsoleReporter {
 public:
  /** Each iteration of a benchmark maps `elements` inputs (a call a element). */
  explicit collecting_reporter(std::size_t elements) : elements_(elements) {}
  /** The CPU time per element of each repetition, in ns, by benchmark name. */
  std::map<std::string, std::vector<double>> ns_per_element;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Iteration && r.iterations > 0)
        ns_per_element[r.benchmark_name()].push_back(r.cpu_accumulated_time * 1e9 / double(r.iterations) / double(elements_));
    ConsoleReporter::ReportRuns(runs);
  }

 private:
  std::size_t elements_;
};

/** The median of v, 0 for none. */
inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
}

}  // namespace hamilton_bench
