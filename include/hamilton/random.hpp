// hamilton/random.hpp: uniformly distributed rotations (Shoemake's map of three uniforms) and a
// constexpr pseudo-random generator, so that a table of random rotations can be made at compile
// time from a seed. Layer 7: includes quaternion.hpp and math/.
#pragma once

#include <concepts>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "concepts.hpp"
#include "math/sqrt.hpp"
#include "math/trig.hpp"
#include "quaternion.hpp"

namespace hamilton {

/** SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number generators", OOPSLA
 *  2014; the constants of Vigna's public-domain splitmix64.c): a 64-bit state advanced by the
 *  golden-ratio increment and mixed by two multiply–xorshift rounds. Passes BigCrush; a uniform
 *  random bit generator (min(), max(), operator()), constexpr, so `splitmix64{seed}` gives the same
 *  sequence at compile time and at run time. Not for cryptography. */
class splitmix64 {
 public:
  using result_type = std::uint64_t;
  constexpr explicit splitmix64(std::uint64_t seed = 0) noexcept : state_(seed) {}
  static constexpr result_type min() noexcept { return 0; }
  static constexpr result_type max() noexcept { return std::numeric_limits<std::uint64_t>::max(); }
  constexpr result_type operator()() noexcept {
    std::uint64_t z = state_ += 0x9e3779b97f4a7c15u;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
};

namespace detail {
// A uniform random bit generator whose range is all 32 or all 64 bits (std::mt19937,
// std::mt19937_64, splitmix64, PCG32...): what random_rotation draws its uniforms from.
template<class G> concept full_range_generator = requires(G& g) {
  { g() } -> std::unsigned_integral;
  { G::min() } -> std::same_as<typename G::result_type>;
  { G::max() } -> std::same_as<typename G::result_type>;
} && (G::min() == 0) && (std::uint64_t(G::max()) == 0xffffffffu || std::uint64_t(G::max()) == ~std::uint64_t(0));

// A uniform value in [0, 1) of T's precision: the top digits bits of one or two draws, times 2^-digits
template<class T, class G> constexpr T unit_uniform(G& g) {
  constexpr int digits = std::numeric_limits<T>::digits;
  std::uint64_t bits = std::uint64_t(g());
  if constexpr (std::uint64_t(G::max()) == 0xffffffffu) {
    if constexpr (digits > 32) bits = (bits << 32) | std::uint64_t(g());
    else bits <<= 32;
  }
  return T(bits >> (64 - digits)) * (T(1) / T(std::uint64_t(1) << digits));
}
}  // namespace detail

/** The rotation of three uniforms u1, u2, u3 in [0, 1) by Shoemake's map ("Uniform random
 *  rotations", Graphics Gems III, 1992): with r1 = √(1 − u1), r2 = √u1, θ1 = 2πu2, θ2 = 2πu3,
 *  q = (r2 cos θ2, r1 sin θ1, r1 cos θ1, r2 sin θ2), a unit quaternion uniformly distributed on
 *  the 3-sphere (so its rotation is uniform in SO(3), Haar measure) when u1, u2, u3 are
 *  independent and uniform. Precondition: each in [0, 1] (if a handler returns: the formula). */
template<real_field_scalar T> constexpr quaternion<T> uniform_rotation(const T& u1, const T& u2, const T& u3) {
  HAMILTON_EXPECTS(T(0) <= u1 && u1 <= T(1) && T(0) <= u2 && u2 <= T(1) && T(0) <= u3 && u3 <= T(1),
                   "uniform_rotation: a uniform is outside [0, 1]");
  constexpr T two_pi = T(2 * 3.14159265358979323846);
  const T r1 = math::sqrt(T(T(1) - u1)), r2 = math::sqrt(u1);
  const math::sincos_result<T> a = math::sincos(T(two_pi * u2)), b = math::sincos(T(two_pi * u3));
  return {T(r2 * b.cos), T(r1 * a.sin), T(r1 * a.cos), T(r2 * b.sin)};
}

/** A uniformly distributed rotation from a uniform random bit generator of 32 or 64 bits
 *  (std::mt19937, std::mt19937_64, hamilton::splitmix64): uniform_rotation of three uniforms in
 *  [0, 1) of T's precision, drawn in order. constexpr with a constexpr generator:
 *  `splitmix64 g{42}; random_rotation<double>(g)` is the same at compile time and at run time. */
template<real_field_scalar T, detail::full_range_generator G> constexpr quaternion<T> random_rotation(G& g) {
  const T u1 = detail::unit_uniform<T>(g), u2 = detail::unit_uniform<T>(g), u3 = detail::unit_uniform<T>(g);
  return uniform_rotation(u1, u2, u3);
}

}  // namespace hamilton
