// hamilton/concepts.hpp: the scalar concepts, from weakest to strongest.
// Layer 2: includes config.hpp only. Every operation asks for the weakest one it needs.
#pragma once

#include <concepts>
#include <limits>
#include <type_traits>

#include "config.hpp"

namespace hamilton {

/** Opt-out of `field_scalar` for a type whose `/` is not a field's division. Integers are out:
 *  `7 / 2 == 3` truncates. Specialize to `false` for another such type. */
template<class T>
inline constexpr bool enable_field_scalar =
    !(std::numeric_limits<T>::is_specialized && std::numeric_limits<T>::is_integer);

/** Opt-in to `real_field_scalar`: an ordered field for which hamilton::math has sqrt, sin, atan2
 *  and the rest. `float` and `double` only; `long double` is not supported (hamilton::math has no
 *  long double functions), so `normalize(quaternion<long double>)` does not compile. */
template<class T>
inline constexpr bool enable_real_field_scalar = std::same_as<T, float> || std::same_as<T, double>;

/** A commutative ring with unity: `+ - *`, unary `-`, `T(0)`, `T(1)`, `==`.
 *  `int`, `long long`, `double`, `rational`, `CGAL::Exact_rational`; not `bool` nor pointers. */
template<class T>
concept ring_scalar =
    std::regular<T> && !std::same_as<std::remove_cv_t<T>, bool> && !std::is_pointer_v<T> &&
    std::constructible_from<T, int> && requires(const T a, const T b) {
      { a + b } -> std::convertible_to<T>;
      { a - b } -> std::convertible_to<T>;
      { a * b } -> std::convertible_to<T>;
      { -a } -> std::convertible_to<T>;
    };

/** A field: a ring whose non-zero elements have inverses, `a / b`. `double`, `rational`. */
template<class T>
concept field_scalar = ring_scalar<T> && enable_field_scalar<T> && requires(const T a, const T b) {
  { a / b } -> std::convertible_to<T>;
};

/** An ordered field with the elementary functions: `float`, `double`. */
template<class T>
concept real_field_scalar = field_scalar<T> && std::totally_ordered<T> && enable_real_field_scalar<T>;

/** A scalar whose arithmetic is exact, so that `squared_norm(q) == 1` can be checked as is:
 *  `std::numeric_limits<T>::is_exact` where it is specialized (GMP, Boost.Multiprecision and
 *  CGAL specialize it, so `cpp_bin_float_quad` is not exact), else any non-floating type. */
template<class T>
inline constexpr bool is_exact_scalar =
    std::numeric_limits<T>::is_specialized ? std::numeric_limits<T>::is_exact : !std::floating_point<T>;

}  // namespace hamilton
