// hamilton/config.hpp: version and the precondition check.
// Layer 1: includes nothing of hamilton's.
#pragma once

#define HAMILTON_VERSION_MAJOR 0
#define HAMILTON_VERSION_MINOR 1
#define HAMILTON_VERSION_PATCH 0

namespace hamilton {

/** A function called at run time when a precondition fails: the condition's text, file, line.
 *  It may return (the failing function then returns a defined but meaningless value), log and
 *  halt, or reset the device. `set_precondition_handler(h)` installs one and returns the old. */
using precondition_handler = void (*)(const char* condition, const char* file, int line) noexcept;

namespace detail {
[[noreturn]] inline void trap_handler(const char*, const char*, int) noexcept { __builtin_trap(); }
inline constinit precondition_handler current_handler = &trap_handler;

// Not constexpr on purpose: reaching it in a constant evaluation is a compile error.
[[gnu::cold, gnu::noinline]] inline void precondition_failed(const char* condition,
                                                             const char* file, int line) noexcept {
  current_handler(condition, file, line);
}
}  // namespace detail

/** Installs `h` (nullptr restores the default, which traps) and returns the previous handler. */
inline precondition_handler set_precondition_handler(precondition_handler h) noexcept {
  precondition_handler old = detail::current_handler;
  detail::current_handler = h ? h : &detail::trap_handler;
  return old;
}

}  // namespace hamilton

/** Checks a precondition: a violation fails constant evaluation, and at run time calls the
 *  installed handler. `HAMILTON_EXPECTS(squared_norm(q) != 0, "q is not zero");` */
#define HAMILTON_EXPECTS(condition, what)                                                     \
  (static_cast<bool>(condition)                                                               \
       ? void(0)                                                                              \
       : ::hamilton::detail::precondition_failed("precondition violated: " what " (" #condition \
                                                 ")",                                         \
                                                 __FILE__, __LINE__))
