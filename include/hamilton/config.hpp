// hamilton/config.hpp: the language check, the version, and the precondition checks.
// Layer 1: includes nothing of hamilton's (and, in a hosted build, <cstdio> and <cstdlib> for
// the default handler's message).
#pragma once

#if defined(_MSVC_LANG) && !defined(__clang__)
#define HAMILTON_CPLUSPLUS _MSVC_LANG
#else
#define HAMILTON_CPLUSPLUS __cplusplus
#endif
#if HAMILTON_CPLUSPLUS < 202002L
#error "hamilton needs C++20: compile with -std=c++20 (or /std:c++20), or use the CMake target hamilton::hamilton"
// Stop here: the rest of hamilton would only add errors to this one.
#include "hamilton needs C++20: see the error above"
#endif

#define HAMILTON_VERSION_MAJOR 0
#define HAMILTON_VERSION_MINOR 1
#define HAMILTON_VERSION_PATCH 0

/** The calling convention of the small operations (part of HAMILTON_INLINE), as DirectXMath's
 *  XM_CALLCONV: Clang on x86-64 gets __regcall, which returns a vec3<float> or a
 *  quaternion<float> one component a register. Under the System V ABI's convention they come
 *  back packed in pairs into vector registers (12 and 16 bytes), and even inlined those pairs
 *  stay in the caller's code as two-lane vector operations, which stop Clang's loop vectorizer:
 *  a loop `r[i] = rotate(q[i], v[i])` over floats ran 7.5x slower than Eigen's at
 *  -O3 -march=native, a loop of float products 1.5x and of products of 8 1.7x (now 1.03, 0.48
 *  and 0.18). With it they
 *  vectorize as the plain loop of scalars does. GCC, which needs none of it, gets nothing; nor do
 *  other targets. It is part of the functions' types (a pointer to one is a __regcall pointer)
 *  and their mangled names: define it as empty before the first include for the System V
 *  convention. */
#ifndef HAMILTON_CALLCONV
#if defined(__clang__) && defined(__x86_64__)
#define HAMILTON_CALLCONV __attribute__((regcall))
#else
#define HAMILTON_CALLCONV
#endif
#endif
/** Put on the small operations (a product, a rotation, the common path of a division or a
 *  normalization), whose calls would cost more than their bodies: they inline where they are
 *  used, also where g++'s -O2 growth limits for a large translation unit would leave them as
 *  calls. Their rare cases are out of line and cold. Define it as empty before the first
 *  include to let the compiler choose (and for the System V convention, see HAMILTON_CALLCONV). */
#ifndef HAMILTON_INLINE
#if defined(__GNUC__) || defined(__clang__)
#define HAMILTON_INLINE [[gnu::always_inline]] HAMILTON_CALLCONV
#else
#define HAMILTON_INLINE
#endif
#endif

// What a violated precondition does at run time, after C++26's contract semantics. In a
// constant evaluation a violation is always a compile error, in every mode.
//   HAMILTON_CONTRACT_ENFORCE        call the handler; if it returns, abort (hosted) or trap
//   HAMILTON_CONTRACT_OBSERVE        call the handler; if it returns, go on: the function
//                                    returns the value its comment documents
//   HAMILTON_CONTRACT_QUICK_ENFORCE  trap at once: no handler, no message text in the binary
//   HAMILTON_CONTRACT_IGNORE         no check at run time: it costs nothing
// Choose one with -DHAMILTON_CONTRACT_MODE=HAMILTON_CONTRACT_OBSERVE (say); the default follows
// assert: ENFORCE, and IGNORE where NDEBUG is defined. Like assert's, the mode must be the same
// in every translation unit of a program.
#define HAMILTON_CONTRACT_IGNORE 0
#define HAMILTON_CONTRACT_OBSERVE 1
#define HAMILTON_CONTRACT_ENFORCE 2
#define HAMILTON_CONTRACT_QUICK_ENFORCE 3
#ifndef HAMILTON_CONTRACT_MODE
#ifdef NDEBUG
#define HAMILTON_CONTRACT_MODE HAMILTON_CONTRACT_IGNORE
#else
#define HAMILTON_CONTRACT_MODE HAMILTON_CONTRACT_ENFORCE
#endif
#endif
#if HAMILTON_CONTRACT_MODE < 0 || HAMILTON_CONTRACT_MODE > 3
#error "HAMILTON_CONTRACT_MODE must be one of HAMILTON_CONTRACT_{IGNORE,OBSERVE,ENFORCE,QUICK_ENFORCE}"
#endif

#if defined(__STDC_HOSTED__) && __STDC_HOSTED__ && HAMILTON_CONTRACT_MODE != HAMILTON_CONTRACT_QUICK_ENFORCE
#define HAMILTON_HOSTED_HANDLER 1
#include <cstdio>
#include <cstdlib>
#else
#define HAMILTON_HOSTED_HANDLER 0
#endif

namespace hamilton {

/** What a handler learns of a violated precondition. `message` names the function and says what
 *  is wrong ("rotate: q is not a unit quaternion"); where it is cheap, `value_name` and `value`
 *  give the offending value ("|q|^2", 1.00037), else `value_name` is null. */
struct precondition_violation {
  const char* message;
  const char* condition;  // the source text of the condition that failed
  const char* file;       // the file name, without its directory where the compiler allows
  int line;
  const char* value_name;
  double value;
};

/** A function called at run time when a precondition fails (ENFORCE and OBSERVE modes). It may
 *  return, log, reset the device, or throw (where the program has exceptions: tests catch
 *  violations that way). `set_precondition_handler(h)` installs one and returns the old. */
using precondition_handler = void (*)(const precondition_violation&);

/** The default handler: in a hosted build it writes the violation to stderr,
 *  `hamilton: rotate: q is not a unit quaternion: |q|^2 = 1.00037 (file.hpp:52)`; in a
 *  freestanding build it does nothing. ENFORCE then aborts (hosted) or traps. */
inline void default_precondition_handler(const precondition_violation& v) {
#if HAMILTON_HOSTED_HANDLER
  if (v.value_name)
    std::fprintf(stderr, "hamilton: %s: %s = %.17g (%s:%d: %s)\n", v.message, v.value_name, v.value, v.file, v.line,
                 v.condition);
  else
    std::fprintf(stderr, "hamilton: %s (%s:%d: %s)\n", v.message, v.file, v.line, v.condition);
  std::fflush(stderr);
#else
  (void)v;
#endif
}

namespace detail {
inline constinit precondition_handler current_handler = &default_precondition_handler;

// The value a handler is shown: the scalar as a double where it converts to one, else NaN.
template<class T> constexpr double reported_value(const T& v) {
  if constexpr (requires { static_cast<double>(v); }) return static_cast<double>(v);
  else return __builtin_nan("");
}

// None of these is constexpr, on purpose: reaching one in a constant evaluation is a compile
// error, which is how a violated precondition fails constant evaluation in every mode.
[[noreturn]] inline void trap() noexcept { __builtin_trap(); }
[[gnu::cold, gnu::noinline]] inline void precondition_failed_observe(const char* message, const char* condition,
                                                                     const char* file, int line,
                                                                     const char* value_name = nullptr,
                                                                     double value = 0) {
  current_handler(precondition_violation{message, condition, file, line, value_name, value});
}
[[noreturn, gnu::cold, gnu::noinline]] inline void precondition_failed(const char* message, const char* condition,
                                                                       const char* file, int line,
                                                                       const char* value_name = nullptr,
                                                                       double value = 0) {
  current_handler(precondition_violation{message, condition, file, line, value_name, value});
#if HAMILTON_HOSTED_HANDLER
  std::abort();
#else
  __builtin_trap();
#endif
}
[[noreturn, gnu::cold, gnu::noinline]] inline void precondition_failed_quick() noexcept { __builtin_trap(); }
[[gnu::cold, gnu::noinline]] inline void precondition_failed_in_constant_evaluation() noexcept {}
}  // namespace detail

/** Installs `h` (nullptr restores `default_precondition_handler`) and returns the previous one. */
inline precondition_handler set_precondition_handler(precondition_handler h) noexcept {
  precondition_handler old = detail::current_handler;
  detail::current_handler = h ? h : &default_precondition_handler;
  return old;
}

}  // namespace hamilton

#ifdef __FILE_NAME__
#define HAMILTON_FILE __FILE_NAME__
#else
#define HAMILTON_FILE __FILE__
#endif

/** HAMILTON_CHECK(condition, "function: what is wrong") is true when the condition holds, or
 *  when the mode does not check at run time; otherwise the violation is reported as the mode
 *  says, and it is false if the handler returned (OBSERVE). The form for a documented fallback:
 *  `if (!HAMILTON_CHECK(!is_zero(q), "inverse: q is zero")) return zero();`.
 *  HAMILTON_CHECK_VALUE(condition, message, "name", value) also shows the handler the value,
 *  which is evaluated only when the check fails. */
#if HAMILTON_CONTRACT_MODE == HAMILTON_CONTRACT_IGNORE
#define HAMILTON_CHECK_VALUE(condition, message, value_name, value)                                  \
  (!__builtin_is_constant_evaluated() || static_cast<bool>(condition) ||                            \
   (::hamilton::detail::precondition_failed_in_constant_evaluation(), false))
#elif HAMILTON_CONTRACT_MODE == HAMILTON_CONTRACT_QUICK_ENFORCE
#define HAMILTON_CHECK_VALUE(condition, message, value_name, value) \
  (static_cast<bool>(condition) || (::hamilton::detail::precondition_failed_quick(), false))
#elif HAMILTON_CONTRACT_MODE == HAMILTON_CONTRACT_OBSERVE
#define HAMILTON_CHECK_VALUE(condition, message, value_name, value)                                       \
  (static_cast<bool>(condition) ||                                                                       \
   (::hamilton::detail::precondition_failed_observe(message, #condition, HAMILTON_FILE, __LINE__, value_name, \
                                                    ::hamilton::detail::reported_value(value)),          \
    false))
#else
#define HAMILTON_CHECK_VALUE(condition, message, value_name, value)                               \
  (static_cast<bool>(condition) ||                                                               \
   (::hamilton::detail::precondition_failed(message, #condition, HAMILTON_FILE, __LINE__, value_name, \
                                            ::hamilton::detail::reported_value(value)),          \
    false))
#endif
#define HAMILTON_CHECK(condition, message) HAMILTON_CHECK_VALUE(condition, message, nullptr, 0)

/** Checks a precondition, as HAMILTON_CHECK, where the function goes on the same way whether
 *  it held or not: `HAMILTON_EXPECTS(n >= 0, "pow: the exponent is negative");` */
#define HAMILTON_EXPECTS(condition, message) static_cast<void>(HAMILTON_CHECK(condition, message))
/** HAMILTON_EXPECTS with the offending value shown to the handler (evaluated only on failure). */
#define HAMILTON_EXPECTS_VALUE(condition, message, value_name, value) \
  static_cast<void>(HAMILTON_CHECK_VALUE(condition, message, value_name, value))
