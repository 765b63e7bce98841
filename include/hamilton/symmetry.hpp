// hamilton/symmetry.hpp: the rotation groups of the regular polyhedra as unit quaternions (the
// tetrahedral, octahedral and icosahedral groups, of 12, 24 and 60 rotations) and the octahedral
// group as exact integer matrices. Layer 7: includes quaternion.hpp, matrix.hpp and rotation.hpp
// (for sandwich_matrix).
#pragma once

#include <array>
#include <concepts>
#include <cstddef>

#include "concepts.hpp"
#include "detail/scalar.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "rotation.hpp"

// The elements are published facts: the binary polyhedral groups 2T, 2O and 2I of Conway and
// Smith, "On Quaternions and Octonions" (A K Peters, 2003), chapter 3: 2T is ±1, ±i, ±j, ±k and
// ½(±1 ± i ± j ± k); 2O adds the 24 (±a ± b)/√2 for two distinct a, b of 1, i, j, k; 2I adds the
// 96 ½(±0 ± i ± σj ± τk) with the coordinates evenly permuted, τ = (1 + √5)/2 the golden ratio
// and σ = τ − 1 = 1/τ. Each group of rotations is one of each ±q of these (q and −q are the same
// rotation).

namespace hamilton {
namespace detail {
// The irrational components, correctly rounded from the exact value (in float from it, not
// through the double: no double rounding; computed to 400 bits with mpmath, and
// proofs/symmetry.cpp proves each correctly rounded in exact integer arithmetic).
template<class T> struct polyhedral_constants;
template<> struct polyhedral_constants<float> {
  static constexpr float inv_sqrt2 = 0x1.6a09e6p-1f;     // 1/√2 = 0.70710678118654752440...
  static constexpr float half_tau = 0x1.9e377ap-1f;      // τ/2 = (1 + √5)/4 = 0.80901699437494742410...
  static constexpr float half_sigma = 0x1.3c6ef4p-2f;    // σ/2 = 1/(2τ) = (√5 − 1)/4 = 0.30901699437494742410...
};
template<> struct polyhedral_constants<double> {
  static constexpr double inv_sqrt2 = 0x1.6a09e667f3bcdp-1;
  static constexpr double half_tau = 0x1.9e3779b97f4a8p-1;
  static constexpr double half_sigma = 0x1.3c6ef372fe950p-2;
};

// The 24 rotations of the cube as integer quaternions n (|n|² = 4 or 2), one of each ±n, the first
// non-zero component positive: q = n/2 or n/√2. In order: 2, 2i, 2j, 2k; 1 ± i ± j ± k, the signs
// of (i, j, k) counting +++, ++−, +−+, ..., −−−; then a ± b for the pairs (a, b) = (1, i), (1, j),
// (1, k), (i, j), (i, k), (j, k), + before −.
// (A template, as octahedral_group_matrices below, so that a translation unit that does not use
// them instantiates nothing of quaternion<int> and mat3<int>: 5% of the umbrella's compile time.)
template<std::signed_integral I = int> constexpr std::array<quaternion<I>, 24> octahedral_numerators() {
  std::array<quaternion<I>, 24> g{};
  g[0] = {2, 0, 0, 0};
  g[1] = {0, 2, 0, 0};
  g[2] = {0, 0, 2, 0};
  g[3] = {0, 0, 0, 2};
  for (int s = 0; s < 8; ++s) g[std::size_t(4 + s)] = {1, s & 4 ? -1 : 1, s & 2 ? -1 : 1, s & 1 ? -1 : 1};
  std::size_t n = 12;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b)
      for (int sign : {1, -1}) {
        int c[4] = {0, 0, 0, 0};
        c[a] = 1;
        c[b] = sign;
        g[n++] = {c[0], c[1], c[2], c[3]};
      }
  return g;
}

template<class T> constexpr quaternion<T> scaled_numerator(const quaternion<int>& n) {
  const T s = squared_norm(n) == 4 ? T(1) / T(2) : polyhedral_constants<T>::inv_sqrt2;  // exact products
  return {T(T(n.w) * s), T(T(n.x) * s), T(T(n.y) * s), T(T(n.z) * s)};
}

// The 12 even permutations of (0, 1, σ, τ) over (w, x, y, z) (0 zero, 1 one, s σ, t τ; each halved
// in the group): by the place of the 0 (w, x, y, z), then by the first non-zero value, τ, 1, σ.
inline constexpr char icosian_patterns[12][5] = {"0t1s", "01st", "0st1", "t0s1", "10ts", "s01t",
                                                 "t10s", "1s0t", "st01", "ts10", "1ts0", "s1t0"};
}  // namespace detail

/** The 12 rotations of the regular tetrahedron (vertices (1, 1, 1), (1, −1, −1), (−1, 1, −1),
 *  (−1, −1, 1)) as unit quaternions, the binary tetrahedral group 2T (the Hurwitz units) up to
 *  sign: of each ±q the one whose first non-zero component of w, x, y, z is positive. In order:
 *  1, i, j, k (the identity and the half turns about the axes), then ½(1 ± i ± j ± k), the signs
 *  of (x, y, z) counting +++, ++−, +−+, +−−, −++, −+−, −−+, −−− (the turns by 120°). Exact: the
 *  components are 0, ±1 and ±1/2. The first 12 of octahedral_group and of icosahedral_group.
 *  `for (auto q : tetrahedral_group<double>()) rotate(q, v);` */
template<real_field_scalar T>
  requires detail::is_ieee_scalar<T>
constexpr std::array<quaternion<T>, 12> tetrahedral_group() {
  const std::array<quaternion<int>, 24> n = detail::octahedral_numerators();
  std::array<quaternion<T>, 12> g{};
  for (std::size_t i = 0; i < g.size(); ++i) g[i] = detail::scaled_numerator<T>(n[i]);
  return g;
}

/** The 24 rotations of the cube and of the octahedron (axis-aligned) as unit quaternions, the
 *  binary octahedral group 2O up to sign: of each ±q the one whose first non-zero component of
 *  w, x, y, z is positive. In order: tetrahedral_group (12), then (a ± b)/√2 for the pairs
 *  (a, b) = (1, i), (1, j), (1, k) (the turns by ±90° about x, y, z), (i, j), (i, k), (j, k) (the
 *  half turns about the edge axes), + before −. The components are 0, ±1, ±1/2 and ±1/√2, the
 *  last correctly rounded. octahedral_group_matrices() has the same rotations in the same order.
 *  `octahedral_group<float>()[12]` is (1 + i)/√2, the quarter turn about x. */
template<real_field_scalar T>
  requires detail::is_ieee_scalar<T>
constexpr std::array<quaternion<T>, 24> octahedral_group() {
  const std::array<quaternion<int>, 24> n = detail::octahedral_numerators();
  std::array<quaternion<T>, 24> g{};
  for (std::size_t i = 0; i < g.size(); ++i) g[i] = detail::scaled_numerator<T>(n[i]);
  return g;
}

/** The 24 rotations of the cube as exact integer matrices, the signed permutation matrices of
 *  determinant 1, in the order of octahedral_group: `to_matrix(octahedral_group<T>()[i])` is
 *  `octahedral_group_matrices()[i]` to rounding (exactly but for the ±1/√2 elements, whose
 *  matrices have entries within 2 eps of it: 1/√2 is rounded). Row-major, acting on column
 *  vectors, as to_matrix. `octahedral_group_matrices()[12] * vec3<int>{0, 1, 0} == vec3<int>{0, 0, 1}`. */
template<std::signed_integral I = int> constexpr std::array<mat3<I>, 24> octahedral_group_matrices() {
  const std::array<quaternion<I>, 24> n = detail::octahedral_numerators<I>();
  std::array<mat3<I>, 24> g{};
  for (std::size_t i = 0; i < g.size(); ++i) {
    const mat3<I> s = sandwich_matrix(n[i]);  // |n|² R, exactly
    const I d = squared_norm(n[i]);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) g[i].m[r][c] = s.m[r][c] / d;
  }
  return g;
}

/** The 60 rotations of the regular icosahedron and dodecahedron (the icosahedron's vertices
 *  (0, ±1, ±τ) and their cyclic shifts, τ = (1 + √5)/2 the golden ratio) as unit quaternions, the
 *  binary icosahedral group 2I (the unit icosians) up to sign: of each ±q the one whose first
 *  non-zero component of w, x, y, z is positive. In order: tetrahedral_group (12), then the 48
 *  of ½(0, 1, σ, τ), σ = 1/τ, with the values evenly permuted over (w, x, y, z) and signed: the
 *  permutations by the place of the 0 (w, x, y, z), then by the first non-zero value (τ, 1, σ), so
 *  ½(τi + j + σk), ½(i + σj + τk), ½(σi + τj + k), ½(τ + σj + k), ...; for each, the signs of its
 *  second and third non-zero components counting ++, +−, −+, −−. The components are 0, ±1/2,
 *  ±τ/2 and ±σ/2 = ±1/(2τ), the last two correctly rounded. Angles: the identity, 15 half turns,
 *  20 turns by 120°, 12 by 72° and 12 by 144°. `icosahedral_group<double>()[12]` is ½(τi + j + σk). */
template<real_field_scalar T>
  requires detail::is_ieee_scalar<T>
constexpr std::array<quaternion<T>, 60> icosahedral_group() {
  using constants = detail::polyhedral_constants<T>;
  std::array<quaternion<T>, 60> g{};
  const std::array<quaternion<T>, 12> t = tetrahedral_group<T>();
  for (std::size_t i = 0; i < t.size(); ++i) g[i] = t[i];
  std::size_t n = t.size();
  for (const auto& pattern : detail::icosian_patterns)
    for (int s = 0; s < 4; ++s) {
      T c[4] = {};
      int nonzero = 0;
      for (int i = 0; i < 4; ++i) {
        const char v = pattern[i];
        if (v == '0') continue;
        const T magnitude = v == 't' ? constants::half_tau : v == 's' ? constants::half_sigma : T(1) / T(2);
        // the first non-zero positive, the second and third signed by s's bits 1 and 0
        const bool negative = (nonzero == 1 && (s & 2)) || (nonzero == 2 && (s & 1));
        c[i] = negative ? T(-magnitude) : magnitude;
        ++nonzero;
      }
      g[n++] = {c[0], c[1], c[2], c[3]};
    }
  return g;
}

}  // namespace hamilton
