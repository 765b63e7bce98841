// tests/support/worst_case.hpp: the largest error a property observed, kept per name and
// printed at exit when HAMILTON_TEST_WORST is set in the environment (test-only), so that the
// "observed" figures beside a bound can be measured again: HAMILTON_TEST_WORST=1 ./test.
// Without the variable, recording costs a branch.
#pragma once

#include <concepts>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

namespace hamilton_test {

class worst_case_table {
 public:
  /** Keeps `value` if it is the largest seen under `name` for the scalar type F. */
  template<std::floating_point F> void record(const char* name, double value) {
    if (!enabled_) return;
    const std::string key = std::string(name) + (sizeof(F) == sizeof(float) ? " (float)" : " (double)");
    auto [it, inserted] = worst_.try_emplace(key, value);
    if (!inserted && value > it->second) it->second = value;
  }
  ~worst_case_table() {
    for (const auto& [name, value] : worst_) std::fprintf(stderr, "worst %-70s %.4g\n", name.c_str(), value);
  }

 private:
  bool enabled_ = std::getenv("HAMILTON_TEST_WORST") != nullptr;
  std::map<std::string, double> worst_;
};

/** The table of this program. */
inline worst_case_table& worst_cases() {
  static worst_case_table table;
  return table;
}

}  // namespace hamilton_test
