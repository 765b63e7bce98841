// tests/math/same_bits_rotation.cpp: the rotation tables of a user compute the same bits at
// compile time and at run time: rotation matrices from an axis and an angle (the first 360
// entries one degree apart), quaternion and complex products, rotate, slerp, normalize,
// to_axis_angle, and the toolkit's from_matrix, Euler angles, from_two_vectors, look_at, rotation
// vectors, swing_twist and random rotations
// (1024-entry constexpr tables against the same calls on opaque inputs).
#include "same_bits.hpp"

#include <hamilton.hpp>

namespace {
using hamilton::complex;
using hamilton::quaternion;
using hamilton::vec3;
using same_bits::rng;

// 1024 entries a table (the math functions have 4096): enough to see a contraction (hundreds of
// the 2048 run-time results of each case differ under -ffp-contract=fast), and this file compiles
// in some 25 s with GCC 12 (80 s with 4096)
constexpr std::size_t table_size = 1024;

// ---- Inputs: finite, and within every function's precondition (a violated one would stop the
// compilation); magnitudes 2^-30..2^30 besides the uniform ones, so that products neither
// overflow nor underflow, which GCC refuses in a constant expression.
template<class F> constexpr F uniform(rng& r, double lo, double hi) { return F(lo + (hi - lo) * r.unit()); }
template<class F> constexpr F component(rng& r, std::size_t i) {
  return i % 4 == 3 ? same_bits::random_exponent<F>(r, -30, 30) : uniform<F>(r, -1, 1);
}
template<class F> constexpr std::array<F, table_size> angles(std::uint64_t seed) {
  std::array<F, table_size> v{};
  rng r{seed};
  for (std::size_t i = 0; i < table_size; ++i)
    v[i] = i < 360 ? F(i) * F(0x1.1df46a2529d39p-6) : i % 8 == 7 ? same_bits::random_exponent<F>(r, -30, 10)
                                                                 : uniform<F>(r, -12.566370614359172, 12.566370614359172);
  return v;
}
template<class F> constexpr std::array<vec3<F>, table_size> vectors(std::uint64_t seed) {
  std::array<vec3<F>, table_size> v{};
  rng r{seed};
  for (std::size_t i = 0; i < table_size; ++i) {
    v[i] = {component<F>(r, i), uniform<F>(r, -1, 1), uniform<F>(r, -1, 1)};
    if (v[i] == vec3<F>{}) v[i].y = F(1);  // an axis is not zero
  }
  v[0] = {F(0), F(0), F(1)};
  v[1] = {F(1), F(0), F(0)};
  return v;
}
template<class F> constexpr std::array<quaternion<F>, table_size> quaternions(std::uint64_t seed) {
  std::array<quaternion<F>, table_size> v{};
  rng r{seed};
  for (std::size_t i = 0; i < table_size; ++i) {
    v[i] = {component<F>(r, i), uniform<F>(r, -1, 1), uniform<F>(r, -1, 1), uniform<F>(r, -1, 1)};
    if (v[i] == quaternion<F>::zero()) v[i].w = F(1);
  }
  return v;
}
template<class F> constexpr std::array<quaternion<F>, table_size> unit_quaternions(std::uint64_t seed) {
  std::array<quaternion<F>, table_size> v = quaternions<F>(seed);
  for (quaternion<F>& q : v) q = normalize(q);
  return v;
}

// slerp's second quaternion and its parameter; one in four is close to the first quaternion
template<class F> struct slerp_end {
  quaternion<F> q;
  F t;
};
template<class F> constexpr std::array<slerp_end<F>, table_size> slerp_ends(const std::array<quaternion<F>, table_size>& p,
                                                                            std::uint64_t seed) {
  std::array<slerp_end<F>, table_size> v{};
  rng r{seed};
  const std::array<quaternion<F>, table_size> q = unit_quaternions<F>(seed + 1);
  for (std::size_t i = 0; i < table_size; ++i) {
    const F t = i % 16 == 0 ? F(0) : i % 16 == 1 ? F(1) : uniform<F>(r, 0, 1);
    if (i % 4 == 3) {
      const F e = same_bits::random_exponent<F>(r, -20, -4);
      v[i] = {normalize(p[i] + quaternion<F>{e, -e, e / 2, e / 4}), t};
    } else {
      v[i] = {q[i], t};
    }
  }
  return v;
}

// ---- The tables
template<class F> struct rotation_table {
  using scalar = F;
  static constexpr std::array<F, table_size> a = angles<F>(41);
  static constexpr std::array<vec3<F>, table_size> b = vectors<F>(42);
  static constexpr hamilton::mat3<F> f(F angle, const vec3<F>& axis) { return to_matrix(from_axis_angle(axis, angle)); }
};
template<class F> struct axis_angle_quaternion {
  using scalar = F;
  static constexpr std::array<F, table_size> a = angles<F>(43);
  static constexpr std::array<vec3<F>, table_size> b = vectors<F>(44);
  static constexpr quaternion<F> f(F angle, const vec3<F>& axis) { return from_axis_angle(axis, angle); }
};
template<class F> struct quaternion_product {
  static constexpr std::array<quaternion<F>, table_size> a = quaternions<F>(45), b = quaternions<F>(46);
  using scalar = F;
  static constexpr quaternion<F> f(const quaternion<F>& p, const quaternion<F>& q) { return p * q; }
};
template<class F> struct rotation_composition {
  static constexpr std::array<quaternion<F>, table_size> a = unit_quaternions<F>(47), b = unit_quaternions<F>(48);
  using scalar = F;
  static constexpr quaternion<F> f(const quaternion<F>& p, const quaternion<F>& q) { return p * q * conjugate(p); }
};
template<class F> struct complex_product {
  static constexpr std::array<complex<F>, table_size> a = [] {
    std::array<complex<F>, table_size> v{};
    rng r{49};
    for (std::size_t i = 0; i < table_size; ++i) v[i] = {component<F>(r, i), uniform<F>(r, -1, 1)};
    return v;
  }();
  static constexpr std::array<complex<F>, table_size> b = [] {
    std::array<complex<F>, table_size> v{};
    rng r{50};
    for (std::size_t i = 0; i < table_size; ++i) v[i] = {uniform<F>(r, -1, 1), component<F>(r, i)};
    return v;
  }();
  using scalar = F;
  static constexpr complex<F> f(const complex<F>& p, const complex<F>& q) { return p * q; }
};
template<class F> struct rotated_vector {
  using scalar = F;
  static constexpr std::array<quaternion<F>, table_size> a = unit_quaternions<F>(51);
  static constexpr std::array<vec3<F>, table_size> b = vectors<F>(52);
  static constexpr vec3<F> f(const quaternion<F>& q, const vec3<F>& v) { return rotate(q, v); }
};
template<class F> struct rotation_matrix {
  using scalar = F;
  static constexpr std::array<quaternion<F>, table_size> a = unit_quaternions<F>(53);
  static constexpr std::array<F, table_size> b{};
  static constexpr hamilton::mat3<F> f(const quaternion<F>& q, F) { return to_matrix(q); }
};
template<class F> struct slerp_case {
  using scalar = F;
  static constexpr std::array<quaternion<F>, table_size> a = unit_quaternions<F>(54);
  static constexpr std::array<slerp_end<F>, table_size> b = slerp_ends<F>(a, 55);
  static constexpr quaternion<F> f(const quaternion<F>& p, const slerp_end<F>& e) { return slerp(p, e.q, e.t); }
};
template<class F> struct normalize_case {
  using scalar = F;
  static constexpr std::array<quaternion<F>, table_size> a = quaternions<F>(56);
  static constexpr std::array<F, table_size> b{};
  static constexpr quaternion<F> f(const quaternion<F>& q, F) { return normalize(q); }
};
// to_axis_angle of unit quaternions, with the identity, its negative, the half turns and
// signed zeros among them (the two forms of the quotient meet at φ = π/4: some w = ±|v|)
template<class F> constexpr std::array<quaternion<F>, table_size> axis_angle_inputs(std::uint64_t seed) {
  std::array<quaternion<F>, table_size> v = unit_quaternions<F>(seed);
  v[0] = {F(1), F(0), F(0), F(0)};
  v[1] = {F(-1), F(0), F(0), F(0)};
  v[2] = {F(0), F(0), F(1), F(0)};
  v[3] = {F(-0.0), F(0), F(0), F(1)};
  v[4] = {F(1), F(-0.0), F(0), F(0)};
  for (std::size_t i = 5; i < 16; ++i) v[i] = normalize(quaternion<F>{F(i % 2 ? 1 : -1), F(1), F(0), F(0)} * F(i));
  return v;
}
template<class F> struct axis_angle_case {
  using scalar = F;
  static constexpr std::array<quaternion<F>, table_size> a = axis_angle_inputs<F>(57);
  static constexpr std::array<F, table_size> b{};
  static constexpr hamilton::axis_angle<F> f(const quaternion<F>& q, F) { return to_axis_angle(q); }
};
// The toolkit. from_matrix: rotation matrices, and one in two drifted (R S, S = I + E symmetric,
// |E| up to 2^-6), so that Newton–Schulz steps run too
template<class F> struct from_matrix_case {
  using scalar = F;
  static constexpr std::array<hamilton::mat3<F>, table_size> a = [] {
    std::array<hamilton::mat3<F>, table_size> m{};
    const std::array<quaternion<F>, table_size> q = unit_quaternions<F>(66);
    rng r{67};
    for (std::size_t i = 0; i < table_size; ++i) {
      m[i] = to_matrix(q[i]);
      if (i % 2 == 1) {
        const F e = same_bits::random_exponent<F>(r, -40, -6), f = uniform<F>(r, -1, 1) * e, g = uniform<F>(r, -1, 1) * e;
        m[i] = m[i] * hamilton::mat3<F>{{{F(1) + e, f, g}, {f, F(1) - g, e}, {g, e, F(1) + f}}};
      }
    }
    m[0] = {{{F(1), F(0), F(0)}, {F(0), F(-1), F(0)}, {F(0), F(0), F(-1)}}};  // a half turn: the diagonal pivot
    return m;
  }();
  static constexpr std::array<F, table_size> b{};
  static constexpr quaternion<F> f(const hamilton::mat3<F>& m, F) { return from_matrix(m); }
};
// Euler angles: each entry in sequence i % 24 (its index passed as b, a scalar as the harness
// passes), from_euler of random angles and to_euler of unit
// quaternions (every 8th at gimbal lock: the middle angle at an end of its range)
template<class F> constexpr std::array<F, table_size> sequence_indices() {
  std::array<F, table_size> v{};
  for (std::size_t i = 0; i < table_size; ++i) v[i] = F(i % 24);
  return v;
}
template<class F> struct from_euler_case {
  using scalar = F;
  static constexpr std::array<vec3<F>, table_size> a = [] {
    std::array<vec3<F>, table_size> v{};
    const std::array<F, table_size> t = angles<F>(68);
    rng r{69};
    for (std::size_t i = 0; i < table_size; ++i) v[i] = {t[i], uniform<F>(r, -2, 2), uniform<F>(r, -4, 4)};
    return v;
  }();
  static constexpr std::array<F, table_size> b = sequence_indices<F>();
  static constexpr quaternion<F> f(const vec3<F>& angles, F sequence) {
    return from_euler(hamilton::euler_sequence::all()[std::size_t(sequence)], angles);
  }
};
template<class F> struct to_euler_case {
  using scalar = F;
  static constexpr std::array<quaternion<F>, table_size> a = [] {
    std::array<quaternion<F>, table_size> v = unit_quaternions<F>(70);
    constexpr F pi = F(3.14159265358979323846);
    for (std::size_t i = 7; i < table_size; i += 8) {
      const hamilton::euler_sequence s = hamilton::euler_sequence::all()[i % 24];
      const F middle = s.proper() ? (i % 16 == 7 ? F(0) : pi) : (i % 16 == 7 ? pi / 2 : -pi / 2);
      v[i] = from_euler(s, vec3<F>{F(0.5), middle, F(-1.25)});
    }
    return v;
  }();
  static constexpr std::array<F, table_size> b = sequence_indices<F>();
  static constexpr vec3<F> f(const quaternion<F>& q, F sequence) {
    return to_euler(hamilton::euler_sequence::all()[std::size_t(sequence)], q).angles;
  }
};
// look_at of random forward and up vectors (a pair that try_look_at refuses, parallel within float's
// 4 eps, takes y or x as up instead: no direction is parallel to both)
template<class F> struct look_at_case {
  using scalar = F;
  static constexpr std::array<vec3<F>, table_size> a = vectors<F>(71);
  static constexpr std::array<vec3<F>, table_size> b = [] {
    std::array<vec3<F>, table_size> v = vectors<F>(72);
    for (std::size_t i = 0; i < table_size; ++i)
      if (!hamilton::try_look_at(a[i], v[i]))
        v[i] = hamilton::try_look_at(a[i], vec3<F>{F(0), F(1), F(0)}) ? vec3<F>{F(0), F(1), F(0)} : vec3<F>{F(1), F(0), F(0)};
    return v;
  }();
  static constexpr quaternion<F> f(const vec3<F>& forward, const vec3<F>& up) { return look_at(forward, up); }
};
// mean: three rotations near q (one negated), weighted 1, w and 1/2, w in [0, 2]: the Jacobi
// sweeps run at compile time and at run time alike
template<class F> struct mean_case {
  using scalar = F;
  static constexpr std::array<quaternion<F>, table_size> a = unit_quaternions<F>(80);
  static constexpr std::array<F, table_size> b = [] {
    std::array<F, table_size> v{};
    rng r{81};
    for (F& x : v) x = uniform<F>(r, 0, 2);
    return v;
  }();
  static constexpr quaternion<F> f(const quaternion<F>& q, F w) {
    const quaternion<F> s1 = normalize(quaternion<F>{F(1), F(0.1), F(-0.05), F(0.2)}), s2 = normalize(quaternion<F>{F(1), F(-0.3), F(0.1), F(0)});
    const std::array<quaternion<F>, 3> r{q, q * s1, -(q * s2)};
    return mean(r, std::array<F, 3>{F(1), w, F(0.5)});
  }
};
// align_vectors of u, v and u × v observed turned by a fixed rotation, v's observation off by a
// little (a problem with no exact solution); try_ with the identity where it is degenerate
template<class F> struct align_vectors_case {
  using scalar = F;
  static constexpr std::array<vec3<F>, table_size> a = vectors<F>(82);
  static constexpr std::array<vec3<F>, table_size> b = vectors<F>(83);
  static constexpr quaternion<F> f(const vec3<F>& u, const vec3<F>& v) {
    const quaternion<F> r = normalize(quaternion<F>{F(0.5), F(-1), F(2), F(0.25)});
    const vec3<F> w = cross(u, v);
    const std::array<vec3<F>, 3> from{u, v, w};
    const std::array<vec3<F>, 3> to{rotate(r, u), rotate(r, v) + vec3<F>{F(0.01), F(-0.02), F(0.005)}, rotate(r, w)};
    return hamilton::try_align_vectors(from, to).value_or(quaternion<F>::identity());
  }
};
// random_rotation from splitmix64 seeded by the entry's number (as a scalar: the harness passes
// scalars), and uniform_rotation's ends
template<class F> struct random_rotation_case {
  using scalar = F;
  static constexpr std::array<F, table_size> a = [] {
    std::array<F, table_size> v{};
    for (std::size_t i = 0; i < table_size; ++i) v[i] = F(i);
    return v;
  }();
  static constexpr std::array<F, table_size> b{};
  static constexpr quaternion<F> f(F seed, F) {
    hamilton::splitmix64 g{std::uint64_t(seed) * 7919u};
    return hamilton::random_rotation<F>(g);
  }
};
// The toolkit. from_two_vectors: v unrelated to u, or ±u scaled and nudged by 2^-k of |u| (nearly
// parallel and nearly opposite), or exactly opposite
template<class F> constexpr std::array<vec3<F>, table_size> second_vectors(const std::array<vec3<F>, table_size>& u, std::uint64_t seed) {
  std::array<vec3<F>, table_size> v = vectors<F>(seed);
  rng r{seed + 1};
  for (std::size_t i = 0; i < table_size; ++i) {
    const F s = i % 2 ? F(-3) : F(0.5);
    if (i % 4 == 1) {
      const F e = same_bits::random_exponent<F>(r, -60, -4);
      v[i] = {u[i].x * s + e, u[i].y * s - e, u[i].z * s + e / 2};
    } else if (i % 8 == 3) {
      v[i] = u[i] * s;
    }
  }
  return v;
}
template<class F> struct two_vectors_case {
  using scalar = F;
  static constexpr std::array<vec3<F>, table_size> a = vectors<F>(58);
  static constexpr std::array<vec3<F>, table_size> b = second_vectors<F>(a, 59);
  static constexpr quaternion<F> f(const vec3<F>& u, const vec3<F>& v) { return from_two_vectors(u, v); }
};
// Rotation vectors: directions times angles, one in four tiny (below the series' bound)
template<class F> constexpr std::array<vec3<F>, table_size> rotation_vectors(std::uint64_t seed) {
  std::array<vec3<F>, table_size> v = vectors<F>(seed);
  const std::array<F, table_size> t = angles<F>(seed + 1);
  rng r{seed + 2};
  for (std::size_t i = 0; i < table_size; ++i) {
    const F m = i % 4 == 1 ? same_bits::random_exponent<F>(r, -40, -8) : t[i];
    v[i] = normalize(v[i]) * m;
  }
  v[0] = {F(0), F(0), F(0)};
  return v;
}
template<class F> struct from_rotation_vector_case {
  using scalar = F;
  static constexpr std::array<vec3<F>, table_size> a = rotation_vectors<F>(60);
  static constexpr std::array<F, table_size> b{};
  static constexpr quaternion<F> f(const vec3<F>& r, F) { return from_rotation_vector(r); }
};
template<class F> struct to_rotation_vector_case {
  using scalar = F;
  static constexpr std::array<quaternion<F>, table_size> a = [] {
    std::array<quaternion<F>, table_size> v = axis_angle_inputs<F>(62);
    const std::array<vec3<F>, table_size> r = rotation_vectors<F>(63);
    for (std::size_t i = 16; i < table_size; i += 4) v[i] = from_rotation_vector(r[i]);  // near the identity too
    return v;
  }();
  static constexpr std::array<F, table_size> b{};
  static constexpr vec3<F> f(const quaternion<F>& q, F) { return to_rotation_vector(q); }
};
template<class F> struct swing_twist_case {
  using scalar = F;
  static constexpr std::array<quaternion<F>, table_size> a = [] {
    std::array<quaternion<F>, table_size> v = unit_quaternions<F>(64);
    v[0] = {F(0), F(0.6), F(0.8), F(0)};  // no twist about z: the identity
    return v;
  }();
  static constexpr std::array<vec3<F>, table_size> b = [] {
    std::array<vec3<F>, table_size> v = vectors<F>(65);
    v[0] = {F(0), F(0), F(2)};
    return v;
  }();
  static constexpr hamilton::swing_twist_decomposition<F> f(const quaternion<F>& q, const vec3<F>& axis) { return swing_twist(q, axis); }
};
}  // namespace

TEST_CASE("rotation table double: to_matrix(from_axis_angle(axis, angle)) at compile time equals run time bit for bit") {
  CHECK(same_bits::mismatches<rotation_table<double>>() == 0);
}
TEST_CASE("rotation table float: to_matrix(from_axis_angle(axis, angle)) at compile time equals run time bit for bit") {
  CHECK(same_bits::mismatches<rotation_table<float>>() == 0);
}
TEST_CASE("from_axis_angle double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<axis_angle_quaternion<double>>() == 0);
}
TEST_CASE("from_axis_angle float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<axis_angle_quaternion<float>>() == 0);
}
TEST_CASE("quaternion product double: p * q at compile time equals run time bit for bit") {
  CHECK(same_bits::mismatches<quaternion_product<double>>() == 0);
}
TEST_CASE("quaternion product float: p * q at compile time equals run time bit for bit") {
  CHECK(same_bits::mismatches<quaternion_product<float>>() == 0);
}
TEST_CASE("rotation composition double: p * q * conjugate(p) at compile time equals run time bit for bit") {
  CHECK(same_bits::mismatches<rotation_composition<double>>() == 0);
}
TEST_CASE("rotation composition float: p * q * conjugate(p) at compile time equals run time bit for bit") {
  CHECK(same_bits::mismatches<rotation_composition<float>>() == 0);
}
TEST_CASE("complex product double: p * q at compile time equals run time bit for bit") {
  CHECK(same_bits::mismatches<complex_product<double>>() == 0);
}
TEST_CASE("complex product float: p * q at compile time equals run time bit for bit") {
  CHECK(same_bits::mismatches<complex_product<float>>() == 0);
}
TEST_CASE("rotate double: rotate(q, v) at compile time equals run time bit for bit") {
  CHECK(same_bits::mismatches<rotated_vector<double>>() == 0);
}
TEST_CASE("rotate float: rotate(q, v) at compile time equals run time bit for bit") {
  CHECK(same_bits::mismatches<rotated_vector<float>>() == 0);
}
TEST_CASE("to_matrix double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<rotation_matrix<double>>() == 0);
}
TEST_CASE("to_matrix float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<rotation_matrix<float>>() == 0);
}
TEST_CASE("slerp double: slerp(p, q, t) at compile time equals run time bit for bit") {
  CHECK(same_bits::mismatches<slerp_case<double>>() == 0);
}
TEST_CASE("slerp float: slerp(p, q, t) at compile time equals run time bit for bit") {
  CHECK(same_bits::mismatches<slerp_case<float>>() == 0);
}
TEST_CASE("normalize double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<normalize_case<double>>() == 0);
}
TEST_CASE("normalize float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<normalize_case<float>>() == 0);
}
TEST_CASE("to_axis_angle double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<axis_angle_case<double>>() == 0);
}
TEST_CASE("to_axis_angle float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<axis_angle_case<float>>() == 0);
}
TEST_CASE("from_two_vectors double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<two_vectors_case<double>>() == 0);
}
TEST_CASE("from_two_vectors float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<two_vectors_case<float>>() == 0);
}
TEST_CASE("from_rotation_vector double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<from_rotation_vector_case<double>>() == 0);
}
TEST_CASE("from_rotation_vector float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<from_rotation_vector_case<float>>() == 0);
}
TEST_CASE("to_rotation_vector double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<to_rotation_vector_case<double>>() == 0);
}
TEST_CASE("to_rotation_vector float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<to_rotation_vector_case<float>>() == 0);
}
TEST_CASE("swing_twist double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<swing_twist_case<double>>() == 0);
}
TEST_CASE("swing_twist float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<swing_twist_case<float>>() == 0);
}
TEST_CASE("from_matrix double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<from_matrix_case<double>>() == 0);
}
TEST_CASE("from_matrix float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<from_matrix_case<float>>() == 0);
}
TEST_CASE("from_euler double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<from_euler_case<double>>() == 0);
}
TEST_CASE("from_euler float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<from_euler_case<float>>() == 0);
}
TEST_CASE("to_euler double: the compile-time table equals the run-time calls bit for bit, gimbal lock included") {
  CHECK(same_bits::mismatches<to_euler_case<double>>() == 0);
}
TEST_CASE("to_euler float: the compile-time table equals the run-time calls bit for bit, gimbal lock included") {
  CHECK(same_bits::mismatches<to_euler_case<float>>() == 0);
}
TEST_CASE("look_at double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<look_at_case<double>>() == 0);
}
TEST_CASE("look_at float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<look_at_case<float>>() == 0);
}
TEST_CASE("random_rotation double: a table from splitmix64 seeds at compile time equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<random_rotation_case<double>>() == 0);
}
TEST_CASE("random_rotation float: a table from splitmix64 seeds at compile time equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<random_rotation_case<float>>() == 0);
}
TEST_CASE("mean double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<mean_case<double>, 32>() == 0);
}
TEST_CASE("mean float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<mean_case<float>, 32>() == 0);
}
TEST_CASE("align_vectors double: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<align_vectors_case<double>, 32>() == 0);
}
TEST_CASE("align_vectors float: the compile-time table equals the run-time calls bit for bit") {
  CHECK(same_bits::mismatches<align_vectors_case<float>, 32>() == 0);
}
