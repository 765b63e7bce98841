// tests/support/precondition_counter.hpp: a precondition handler that counts and returns,
// installed for the lifetime of a scope (test-only).
#pragma once

#include <string>

#include <hamilton/config.hpp>

namespace hamilton_test {

/** While alive, every failed HAMILTON_EXPECTS increments `count()` and records its message,
 *  then returns to the failing function; the destructor reinstalls the previous handler. */
class precondition_counter {
 public:
  precondition_counter() noexcept : previous_(hamilton::set_precondition_handler(&handle)) {
    count_ = 0;
    last_.clear();
  }
  ~precondition_counter() { hamilton::set_precondition_handler(previous_); }
  precondition_counter(const precondition_counter&) = delete;
  precondition_counter& operator=(const precondition_counter&) = delete;

  static int count() noexcept { return count_; }
  /** The message of the last failure ("precondition violated: ... (condition)"), or "". */
  static const std::string& last() noexcept { return last_; }
  /** Returns the count and starts again from 0. */
  static int take() noexcept {
    const int n = count_;
    count_ = 0;
    return n;
  }
  static void handle(const char* condition, const char*, int) noexcept {
    ++count_;
    try {
      last_ = condition;
    } catch (...) {  // out of memory: keep the count, lose the message
    }
  }

 private:
  static inline int count_ = 0;
  static inline std::string last_;
  hamilton::precondition_handler previous_;
};

}  // namespace hamilton_test
