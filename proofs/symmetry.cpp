// Proofs for symmetry.hpp: the tetrahedral, octahedral and icosahedral rotation groups, in float
// and double, and the cube's group as integer matrices, evaluated by the compiler (Clang proves
// them constexpr). static_assert only, under the compilers' default constexpr limits.
#include <hamilton/math/detail/fp.hpp>
#include <hamilton/matrix.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/symmetry.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>

namespace {
using namespace hamilton;
namespace fp = hamilton::math::detail;
using std::size_t;

// The irrational constants are correctly rounded, proved in exact integer arithmetic: c rounds
// v = (p + √n)/q (q a power of two) correctly iff v lies strictly between c ∓ ulp/2 (v is
// irrational: no tie). With c = M 2^-s, M of the format's digits: A < √n 2^(s+1) < B for
// A, B = (2M ∓ 1) q − p 2^(s+1), compared squared in 128 bits (two 64-bit halves).
struct u128 { std::uint64_t hi, lo; };
constexpr u128 product(std::uint64_t a, std::uint64_t b) {
  const std::uint64_t a1 = a >> 32, a0 = a & 0xffffffffu, b1 = b >> 32, b0 = b & 0xffffffffu;
  const std::uint64_t low = a0 * b0, mid1 = a1 * b0, mid2 = a0 * b1;
  const std::uint64_t mid = (low >> 32) + (mid1 & 0xffffffffu) + (mid2 & 0xffffffffu);
  return {a1 * b1 + (mid1 >> 32) + (mid2 >> 32) + (mid >> 32), (mid << 32) | (low & 0xffffffffu)};
}
constexpr bool operator<(u128 a, u128 b) { return a.hi < b.hi || (a.hi == b.hi && a.lo < b.lo); }
constexpr u128 shifted(std::uint64_t n, int k) {  // n 2^k, for n 2^k < 2^128
  return k >= 64 ? u128{n << (k - 64), 0} : u128{k == 0 ? 0 : n >> (64 - k), n << k};
}
template<class F> constexpr bool correctly_rounds(F c, std::int64_t p, std::uint64_t n, std::int64_t q) {
  int s = 0;
  F m = c;
  while (m < F(std::uint64_t(1) << (std::numeric_limits<F>::digits - 1))) m *= 2, ++s;  // exact
  const std::int64_t big_m = std::int64_t(m), p_scaled = p * (std::int64_t(1) << (s + 1));
  const std::int64_t a = (2 * big_m - 1) * q - p_scaled, b = (2 * big_m + 1) * q - p_scaled;
  const u128 root_squared = shifted(n, 2 * (s + 1));  // (√n 2^(s+1))²
  const bool above_a = a < 0 || product(std::uint64_t(a), std::uint64_t(a)) < root_squared;
  const bool below_b = b > 0 && root_squared < product(std::uint64_t(b), std::uint64_t(b));
  return above_a && below_b;
}
template<class F> constexpr F next_up(F c) { return fp::from_bits<F>(fp::to_bits(c) + 1); }
template<class F> constexpr F next_down(F c) { return fp::from_bits<F>(fp::to_bits(c) - 1); }
template<class F> constexpr bool constant_correctly_rounded(F c, std::int64_t p, std::uint64_t n, std::int64_t q) {
  return correctly_rounds(c, p, n, q) && !correctly_rounds(next_up(c), p, n, q) && !correctly_rounds(next_down(c), p, n, q);
}
template<class F> using constants = detail::polyhedral_constants<F>;
static_assert(constant_correctly_rounded(constants<double>::inv_sqrt2, 0, 2, 2) &&
                  constant_correctly_rounded(constants<float>::inv_sqrt2, 0, 2, 2),
              "1/√2 = √2/2 is correctly rounded in double and float (and neither neighbour is)");
static_assert(constant_correctly_rounded(constants<double>::half_tau, 1, 5, 4) &&
                  constant_correctly_rounded(constants<float>::half_tau, 1, 5, 4),
              "τ/2 = (1 + √5)/4 is correctly rounded in double and float (and neither neighbour is)");
static_assert(constant_correctly_rounded(constants<double>::half_sigma, -1, 5, 4) &&
                  constant_correctly_rounded(constants<float>::half_sigma, -1, 5, 4),
              "σ/2 = 1/(2τ) = (√5 − 1)/4 is correctly rounded in double and float (and neither neighbour is)");
static_assert(constants<double>::inv_sqrt2 == std::numbers::sqrt2 / 2 && constants<double>::half_tau == std::numbers::phi / 2 &&
                  constants<double>::half_sigma == (std::numbers::phi - 1) / 2 &&
                  constants<float>::half_tau == std::numbers::phi_v<float> / 2,
              "the constants agree with <numbers> (halving and φ − 1 are exact)");

// Which scalars: float and double only
template<class T> concept has_groups = requires { tetrahedral_group<T>(); octahedral_group<T>(); icosahedral_group<T>(); };
static_assert(has_groups<float> && has_groups<double> && !has_groups<int> && !has_groups<long double>,
              "the groups are of float and double quaternions (correctly rounded literals), not of int or long double");

// The magnitudes of the components, in order: 0, σ/2, 1/2, 1/√2, τ/2, 1. A component is
// classified as the nearest (0 to 5, and 6 to 10 for −σ/2 ... −1), which keys an element for the
// closure lookups; each lookup is then checked against the bound.
template<class T> constexpr int magnitude_code(T a) {
  const T m = fp::abs(a);
  return m < T(0.15) ? 0 : m < T(0.4) ? 1 : m < T(0.6) ? 2 : m < T(0.76) ? 3 : m < T(0.9) ? 4 : 5;
}
template<class T> constexpr int code(T a) { return a < T(0) && magnitude_code(a) != 0 ? 5 + magnitude_code(a) : magnitude_code(a); }
template<class T> constexpr int key(const quaternion<T>& q) { return ((code(q.w) * 11 + code(q.x)) * 11 + code(q.y)) * 11 + code(q.z); }
template<class T> constexpr bool first_nonzero_negative(const quaternion<T>& q) {  // by the codes
  for (const T c : {q.w, q.x, q.y, q.z})
    if (magnitude_code(c) != 0) return c < T(0);
  return false;
}
// key -> 1 + the element's index (0 for none)
template<class T, size_t N> constexpr std::array<std::uint8_t, 14641> index_of(const std::array<quaternion<T>, N>& g) {
  std::array<std::uint8_t, 14641> t{};
  for (size_t i = 0; i < N; ++i) t[size_t(key(g[i]))] = std::uint8_t(i + 1);
  return t;
}

// The groups, the lookup tables and the tolerances
constexpr auto tf = tetrahedral_group<float>();
constexpr auto td = tetrahedral_group<double>();
constexpr auto of = octahedral_group<float>();
constexpr auto od = octahedral_group<double>();
constexpr auto icf = icosahedral_group<float>();
constexpr auto icd = icosahedral_group<double>();
constexpr auto tf_index = index_of(tf);
constexpr auto td_index = index_of(td);
constexpr auto of_index = index_of(of);
constexpr auto od_index = index_of(od);
constexpr auto icf_index = index_of(icf);
constexpr auto icd_index = index_of(icd);
template<class T> constexpr T eps = std::numeric_limits<T>::epsilon();

// Elements: the identity first, the sign convention, unit, pairwise distinct rotations
template<class T, size_t N> constexpr bool canonical(const std::array<quaternion<T>, N>& g) {
  if (!(g[0] == quaternion<T>::identity())) return false;
  for (const quaternion<T>& q : g) {
    const T c[4] = {q.w, q.x, q.y, q.z};
    size_t i = 0;
    while (i < 4 && c[i] == T(0)) ++i;
    if (i == 4 || !(c[i] > T(0))) return false;
  }
  return true;
}
template<class T, size_t N> constexpr bool unit(const std::array<quaternion<T>, N>& g, T tolerance) {
  for (const quaternion<T>& q : g)
    if (!(fp::abs(T(squared_norm(q) - T(1))) <= tolerance)) return false;
  return true;
}
template<class T> constexpr T largest_difference(const quaternion<T>& p, const quaternion<T>& q) {
  return detail::largest_magnitude(T(p.w - q.w), T(p.x - q.x), T(p.y - q.y), T(p.z - q.z));
}
template<class T, size_t N> constexpr bool distinct_rotations(const std::array<quaternion<T>, N>& g) {
  for (size_t i = 0; i < N; ++i)
    for (size_t j = 0; j < i; ++j)  // by a margin, not by rounding: no q beside q or −q
      if (!(largest_difference(g[i], g[j]) > T(0.1) && largest_difference(g[i], -g[j]) > T(0.1))) return false;
  return true;
}
static_assert(canonical(tf) && canonical(td) && canonical(of) && canonical(od) && canonical(icf) && canonical(icd),
              "each group starts with the identity, and of each ±q holds the one whose first non-zero component is positive");
static_assert(unit(tf, 0.0f) && unit(td, 0.0) && unit(icf, 0.0f) && unit(icd, 0.0) && unit(of, eps<float> / 2) && unit(od, eps<double>),
              "|q|² == 1 exactly in the tetrahedral and icosahedral groups, in the octahedral within eps/2 (float) and eps (double): 1/√2 is rounded");
static_assert(distinct_rotations(tf) && distinct_rotations(td) && distinct_rotations(of) && distinct_rotations(od) &&
                  distinct_rotations(icf) && distinct_rotations(icd),
              "no two elements are the same rotation: q and −q differ from every other element by more than 0.1 in a component");
static_assert([] {
  for (size_t i = 0; i < 12; ++i)
    if (!(of[i] == tf[i] && icf[i] == tf[i] && od[i] == td[i] && icd[i] == td[i])) return false;
  return true;
}(), "the tetrahedral group is the first 12 of the octahedral and of the icosahedral group");
static_assert(td[1] == quaternion<double>::i() && td[4] == quaternion<double>{0.5, 0.5, 0.5, 0.5} &&
                  td[11] == quaternion<double>{0.5, -0.5, -0.5, -0.5} &&
                  od[12] == quaternion<double>{constants<double>::inv_sqrt2, constants<double>::inv_sqrt2, 0, 0} &&
                  od[23] == quaternion<double>{0, 0, constants<double>::inv_sqrt2, -constants<double>::inv_sqrt2} &&
                  icd[12] == quaternion<double>{0, constants<double>::half_tau, 0.5, constants<double>::half_sigma} &&
                  icd[15] == quaternion<double>{0, constants<double>::half_tau, -0.5, -constants<double>::half_sigma} &&
                  icf[59] == quaternion<float>{constants<float>::half_sigma, -0.5f, -constants<float>::half_tau, 0},
              "the documented order: i at 1, ½(1 + i + j + k) at 4, (1 + i)/√2 at 12, ½(τi + j + σk) at 12 of 2I, ...");

// Inverses: the conjugate of each element is an element up to sign, exactly (negation is exact)
template<class T, size_t N> constexpr bool has_inverses(const std::array<quaternion<T>, N>& g, const std::array<std::uint8_t, 14641>& index) {
  for (const quaternion<T>& q : g) {
    const quaternion<T> c = first_nonzero_negative(conjugate(q)) ? -conjugate(q) : conjugate(q);
    const size_t k = index[size_t(key(c))];
    if (k == 0 || !(g[k - 1] == c)) return false;
  }
  return true;
}
static_assert(has_inverses(tf, tf_index) && has_inverses(td, td_index) && has_inverses(of, of_index) && has_inverses(od, od_index) &&
                  has_inverses(icf, icf_index) && has_inverses(icd, icd_index),
              "each group holds the inverse (conjugate) of each element, up to sign, exactly");

// Closure: for a in rows [begin, end) and every b, a * b == ±c for an element c, each component
// of a * b (sign corrected) within `ulps` ulps of c's, and within `zero` of c's zero components
// (an absolute bound: a sum such as (τ/2)² − (1/2)² − (1/2)(τ/2) is 0 in the reals, not after
// rounding). The bounds asserted are the least that hold, each checked to fail one smaller:
// exact in the tetrahedral group; 1 ulp and exact zeros in the octahedral group and in the
// icosahedral in float; 1 ulp and eps/4 at a zero in the icosahedral in double. (The a priori
// first-order bound is 6u = 3 eps a component, u = eps/2: the rounded factors 2u, the products u,
// two levels of sums 2u, each relative to Σ|a_i b_j| <= 1, and c's own rounding u.) Split by
// rows for Clang's step limit (each part takes under 500000 steps).
template<class T> constexpr bool within(T product, T c, unsigned ulps, T zero) {
  return c == T(0) ? fp::abs(product) <= zero : fp::ulp_distance(product, c) <= ulps;
}
template<class T, size_t N>
constexpr bool closed(const std::array<quaternion<T>, N>& g, const std::array<std::uint8_t, 14641>& index, size_t begin, size_t end,
                      unsigned ulps, T zero) {
  for (size_t i = begin; i < end && i < N; ++i)
    for (const quaternion<T>& b : g) {
      quaternion<T> p = g[i] * b;
      if (first_nonzero_negative(p)) p = -p;
      const size_t k = index[size_t(key(p))];
      if (k == 0) return false;
      const quaternion<T>& c = g[k - 1];
      if (!(within(p.w, c.w, ulps, zero) && within(p.x, c.x, ulps, zero) && within(p.y, c.y, ulps, zero) && within(p.z, c.z, ulps, zero)))
        return false;
    }
  return true;
}
static_assert(closed(tf, tf_index, 0, 12, 0, 0.0f) && closed(td, td_index, 0, 12, 0, 0.0),
              "the tetrahedral group is closed under the product up to sign, exactly");
static_assert(closed(of, of_index, 0, 24, 1, 0.0f) && closed(od, od_index, 0, 24, 1, 0.0),
              "the octahedral group is closed under the product up to sign, within 1 ulp a component (zeros exact)");
static_assert(closed(icf, icf_index, 0, 20, 1, 0.0f), "the icosahedral group in float is closed under the product up to sign, within 1 ulp (rows 0-19)");
static_assert(closed(icf, icf_index, 20, 40, 1, 0.0f), "the icosahedral group in float is closed under the product up to sign, within 1 ulp (rows 20-39)");
static_assert(closed(icf, icf_index, 40, 60, 1, 0.0f), "the icosahedral group in float is closed under the product up to sign, within 1 ulp (rows 40-59)");
static_assert(closed(icd, icd_index, 0, 20, 1, eps<double> / 4),
              "the icosahedral group in double is closed under the product up to sign, within 1 ulp, a zero within eps/4 (rows 0-19)");
static_assert(closed(icd, icd_index, 20, 40, 1, eps<double> / 4),
              "the icosahedral group in double is closed under the product up to sign, within 1 ulp, a zero within eps/4 (rows 20-39)");
static_assert(closed(icd, icd_index, 40, 60, 1, eps<double> / 4),
              "the icosahedral group in double is closed under the product up to sign, within 1 ulp, a zero within eps/4 (rows 40-59)");
// The check can fail: a group with one element replaced is not closed
static_assert([] {
  auto broken = td;
  broken[4] = quaternion<double>{0.5, 0.5, 0.5, -0.5} * quaternion<double>{constants<double>::inv_sqrt2, 0, 0, constants<double>::inv_sqrt2};
  return !closed(broken, index_of(broken), 0, 12, 1, 0x1p-50);
}(), "closure fails for a set that is not a group");

// The angles: w = cos(θ/2) (w >= 0) counts the rotations of each angle
struct angle_counts { int identity, half, third, quarter, fifth, two_fifths; };
constexpr bool operator==(const angle_counts& a, const angle_counts& b) {
  return a.identity == b.identity && a.half == b.half && a.third == b.third && a.quarter == b.quarter && a.fifth == b.fifth &&
         a.two_fifths == b.two_fifths;
}
template<class T, size_t N> constexpr angle_counts count_angles(const std::array<quaternion<T>, N>& g) {
  angle_counts n{0, 0, 0, 0, 0, 0};
  for (const quaternion<T>& q : g) {
    if (q.w == T(1)) ++n.identity;
    else if (q.w == T(0)) ++n.half;                               // 180°
    else if (q.w == T(0.5)) ++n.third;                            // 120°: cos 60°
    else if (q.w == constants<T>::inv_sqrt2) ++n.quarter;         // 90°: cos 45°
    else if (q.w == constants<T>::half_tau) ++n.fifth;            // 72°: cos 36° = τ/2
    else if (q.w == constants<T>::half_sigma) ++n.two_fifths;     // 144°: cos 72° = σ/2
  }
  return n;
}
static_assert(count_angles(tf) == angle_counts{1, 3, 8, 0, 0, 0} && count_angles(td) == angle_counts{1, 3, 8, 0, 0, 0},
              "tetrahedral: the identity, 3 half turns (about the axes), 8 turns by 120° (about the vertices)");
static_assert(count_angles(of) == angle_counts{1, 9, 8, 6, 0, 0} && count_angles(od) == angle_counts{1, 9, 8, 6, 0, 0},
              "octahedral: the identity, 9 half turns (3 about the faces, 6 about the edges), 8 by 120°, 6 by ±90°");
static_assert(count_angles(icf) == angle_counts{1, 15, 20, 0, 12, 12} && count_angles(icd) == angle_counts{1, 15, 20, 0, 12, 12},
              "icosahedral: the identity, 15 half turns, 20 turns by 120°, 12 by 72° and 12 by 144°");

// The solids: each rotation maps the vertices of the solid onto themselves
template<class T, size_t N, size_t V>
constexpr bool preserves(const std::array<quaternion<T>, N>& g, const std::array<vec3<T>, V>& vertices, T tolerance) {
  for (const quaternion<T>& q : g)
    for (const vec3<T>& v : vertices) {
      const vec3<T> r = rotate(q, v);
      bool found = false;
      for (const vec3<T>& u : vertices)
        found = found || (fp::abs(T(r.x - u.x)) <= tolerance && fp::abs(T(r.y - u.y)) <= tolerance && fp::abs(T(r.z - u.z)) <= tolerance);
      if (!found) return false;
    }
  return true;
}
template<class T> constexpr std::array<vec3<T>, 4> tetrahedron{{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}};
template<class T> constexpr std::array<vec3<T>, 8> cube{{{1, 1, 1}, {1, 1, -1}, {1, -1, 1}, {1, -1, -1}, {-1, 1, 1}, {-1, 1, -1}, {-1, -1, 1}, {-1, -1, -1}}};
template<class T> constexpr std::array<vec3<T>, 12> icosahedron = [] {  // (0, ±1, ±τ) and its cyclic shifts
  const T t = T(2) * constants<T>::half_tau;
  std::array<vec3<T>, 12> v{};
  size_t n = 0;
  for (const T a : {T(1), T(-1)})
    for (const T b : {t, T(-t)}) {
      v[n++] = {0, a, b};
      v[n++] = {a, b, 0};
      v[n++] = {b, 0, a};
    }
  return v;
}();
static_assert(preserves(tf, tetrahedron<float>, 0.0f) && preserves(td, tetrahedron<double>, 0.0) &&
                  preserves(of, cube<float>, 4 * eps<float>) && preserves(od, cube<double>, 4 * eps<double>),
              "the tetrahedral group maps the tetrahedron onto itself (exactly), the octahedral group the cube (within 4 eps)");
static_assert(preserves(icf, icosahedron<float>, 8 * eps<float>) && preserves(icd, icosahedron<double>, 8 * eps<double>),
              "the icosahedral group maps the icosahedron (0, ±1, ±τ) (and cyclic shifts) onto itself, within 8 eps");
static_assert(!preserves(od, tetrahedron<double>, 0.25) && !preserves(icd, cube<double>, 0.25),
              "the larger groups do not keep the smaller solids (the checks can fail)");

// The integer matrices: signed permutations of determinant 1, exactly closed, distinct, and the
// rotations of the quaternions in the same order
constexpr std::array<mat3<int>, 24> cube_matrices = octahedral_group_matrices();
static_assert([] {
  for (const mat3<int>& m : cube_matrices) {
    if (determinant(m) != 1) return false;
    for (int r = 0; r < 3; ++r) {  // one ±1 a row and a column
      int row_ones = 0, column_ones = 0;
      for (int c = 0; c < 3; ++c) {
        if (m.m[r][c] != 0 && m.m[r][c] != 1 && m.m[r][c] != -1) return false;
        row_ones += m.m[r][c] != 0;
        column_ones += m.m[c][r] != 0;
      }
      if (row_ones != 1 || column_ones != 1) return false;
    }
  }
  return cube_matrices[0] == mat3<int>::identity();
}(), "the octahedral matrices are signed permutation matrices of determinant 1, the identity first");
static_assert([] {
  for (size_t i = 0; i < 24; ++i)
    for (size_t j = 0; j < i; ++j)
      if (cube_matrices[i] == cube_matrices[j]) return false;
  return true;
}(), "the 24 matrices are distinct: all 24 signed permutation matrices of determinant 1");
constexpr bool matrices_closed(size_t begin, size_t end) {
  for (size_t i = begin; i < end; ++i)
    for (const mat3<int>& b : cube_matrices) {
      const mat3<int> p = cube_matrices[i] * b;
      bool found = false;
      for (const mat3<int>& c : cube_matrices) found = found || p == c;
      if (!found) return false;
    }
  return true;
}
static_assert(matrices_closed(0, 8), "the octahedral matrices are closed under the product, exactly (rows 0-7)");
static_assert(matrices_closed(8, 16), "the octahedral matrices are closed under the product, exactly (rows 8-15)");
static_assert(matrices_closed(16, 24), "the octahedral matrices are closed under the product, exactly (rows 16-23)");
template<class T> constexpr bool matrices_match(const std::array<quaternion<T>, 24>& g, T tolerance) {
  for (size_t i = 0; i < 24; ++i) {
    const mat3<T> r = to_matrix(g[i]);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        if (!(fp::abs(T(r.m[a][b] - T(cube_matrices[i].m[a][b]))) <= (i < 12 ? T(0) : tolerance))) return false;
  }
  return true;
}
static_assert(matrices_match(od, 2 * eps<double>) && matrices_match(of, eps<float>),
              "to_matrix(octahedral_group<T>()[i]) is octahedral_group_matrices()[i]: exactly for the first 12, within 2 eps "
              "(double) and eps (float) for the ±1/√2 ones, no closer (1/√2 is rounded: 2 fl(1/√2)² is 1 + eps in double)");
static_assert(cube_matrices[12] * vec3<int>{0, 1, 0} == vec3<int>{0, 0, 1} && cube_matrices[1] * vec3<int>{1, 2, 3} == vec3<int>{1, -2, -3},
              "matrix 12 is the quarter turn about x (y to z), matrix 1 the half turn about x");
}  // namespace
