// tests/support/precondition_counter.hpp: a precondition handler that counts and returns,
// installed for the lifetime of a scope (test-only). Returning handlers need the OBSERVE mode:
// the targets that use this header are built with HAMILTON_CONTRACT_MODE=HAMILTON_CONTRACT_OBSERVE.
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
  /** The message of the last failure ("rotate: q is not a unit quaternion"), or "". */
  static const std::string& last() noexcept { return last_; }
  /** Returns the count and starts again from 0. */
  static int take() noexcept {
    const int n = count_;
    count_ = 0;
    return n;
  }
  static void handle(const hamilton::precondition_violation& v) noexcept {
    ++count_;
    try {
      last_ = v.message;
      last_value_name_ = v.value_name ? v.value_name : "";
      last_value_ = v.value;
    } catch (...) {  // out of memory: keep the count, lose the message
    }
  }
  /** The name and value the last failure showed ("|q|^2", 1.5), or "" and whatever. */
  static const std::string& last_value_name() noexcept { return last_value_name_; }
  static double last_value() noexcept { return last_value_; }

 private:
  static inline int count_ = 0;
  static inline std::string last_;
  static inline std::string last_value_name_;
  static inline double last_value_ = 0;
  hamilton::precondition_handler previous_;
};

}  // namespace hamilton_test
