// firmware/tests/same_bits_rotation.cpp: hamilton's rotation operations compute the same bits at
// run time on the target as at compile time, in float and double (HAMILTON_FIRMWARE_ROTATION_N
// inputs a table): products, rotate, to_matrix, normalize, from_axis_angle, to_axis_angle,
// slerp, from_matrix, Euler angles, rotation vectors, from_two_vectors, look_at, swing_twist,
// mean, align_vectors and random_rotation.
#include <hamilton.hpp>

#include "same_bits.hpp"

#ifndef HAMILTON_FIRMWARE_ROTATION_N
#define HAMILTON_FIRMWARE_ROTATION_N 128
#endif

namespace {
using hamilton::complex;
using hamilton::mat3;
using hamilton::quaternion;
using hamilton::vec3;
using same_bits::random_exponent;
using same_bits::rng;
using same_bits::uniform;
constexpr std::size_t n = HAMILTON_FIRMWARE_ROTATION_N;

// ---- Inputs: finite and within every precondition; one component in four of a random magnitude
// in 2^-30..2^30 (no overflow, no underflow: GCC refuses both in a constant expression)
template<class F> constexpr F component(rng& r, std::size_t i) {
  return i % 4 == 3 ? random_exponent<F>(r, -30, 30) : uniform<F>(r, -1, 1);
}
template<class F> constexpr std::array<F, n> angles(std::uint64_t seed) {
  std::array<F, n> v{};
  rng r{seed};
  for (std::size_t i = 0; i < n; ++i)
    v[i] = i % 8 == 7 ? random_exponent<F>(r, -30, 4) : uniform<F>(r, -12.566370614359172, 12.566370614359172);
  v[0] = F(0);
  return v;
}
template<class F> constexpr std::array<vec3<F>, n> vectors(std::uint64_t seed) {
  std::array<vec3<F>, n> v{};
  rng r{seed};
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = {component<F>(r, i), uniform<F>(r, -1, 1), uniform<F>(r, -1, 1)};
    if (v[i] == vec3<F>{}) v[i].y = F(1);
  }
  v[0] = {F(0), F(0), F(1)};
  return v;
}
template<class F> constexpr std::array<quaternion<F>, n> quaternions(std::uint64_t seed) {
  std::array<quaternion<F>, n> v{};
  rng r{seed};
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = {component<F>(r, i), uniform<F>(r, -1, 1), uniform<F>(r, -1, 1), uniform<F>(r, -1, 1)};
    if (v[i] == quaternion<F>::zero()) v[i].w = F(1);
  }
  return v;
}
template<class F> constexpr std::array<quaternion<F>, n> unit_quaternions(std::uint64_t seed) {
  std::array<quaternion<F>, n> v = quaternions<F>(seed);
  for (quaternion<F>& q : v) q = normalize(q);
  v[0] = quaternion<F>::identity();
  return v;
}
template<class F> constexpr std::array<F, n> zeros() { return std::array<F, n>{}; }
template<class F> constexpr std::array<F, n> sequence_indices() {
  std::array<F, n> v{};
  for (std::size_t i = 0; i < n; ++i) v[i] = F(i % 24);
  return v;
}

// ---- The cases
template<class F> struct product_case {
  using scalar = F;
  static constexpr std::array<quaternion<F>, n> a = quaternions<F>(45), b = quaternions<F>(46);
  static constexpr quaternion<F> f(const quaternion<F>& p, const quaternion<F>& q) { return p * q; }
};
template<class F> struct composition_case {
  using scalar = F;
  static constexpr std::array<quaternion<F>, n> a = unit_quaternions<F>(47), b = unit_quaternions<F>(48);
  static constexpr quaternion<F> f(const quaternion<F>& p, const quaternion<F>& q) { return p * q * conjugate(p); }
};
template<class F> struct complex_product_case {
  using scalar = F;
  static constexpr std::array<complex<F>, n> a = [] {
    std::array<complex<F>, n> v{};
    rng r{49};
    for (std::size_t i = 0; i < n; ++i) v[i] = {component<F>(r, i), uniform<F>(r, -1, 1)};
    return v;
  }();
  static constexpr std::array<complex<F>, n> b = [] {
    std::array<complex<F>, n> v{};
    rng r{50};
    for (std::size_t i = 0; i < n; ++i) v[i] = {uniform<F>(r, -1, 1), component<F>(r, i)};
    return v;
  }();
  static constexpr complex<F> f(const complex<F>& p, const complex<F>& q) { return p * q; }
};
template<class F> struct rotate_case {
  using scalar = F;
  static constexpr std::array<quaternion<F>, n> a = unit_quaternions<F>(51);
  static constexpr std::array<vec3<F>, n> b = vectors<F>(52);
  static constexpr vec3<F> f(const quaternion<F>& q, const vec3<F>& v) { return rotate(q, v); }
};
template<class F> struct to_matrix_case {
  using scalar = F;
  static constexpr std::array<quaternion<F>, n> a = unit_quaternions<F>(53);
  static constexpr std::array<F, n> b = zeros<F>();
  static constexpr mat3<F> f(const quaternion<F>& q, F) { return to_matrix(q); }
};
template<class F> struct normalize_case {
  using scalar = F;
  static constexpr std::array<quaternion<F>, n> a = quaternions<F>(56);
  static constexpr std::array<F, n> b = zeros<F>();
  static constexpr quaternion<F> f(const quaternion<F>& q, F) { return normalize(q); }
};
template<class F> struct from_axis_angle_case {
  using scalar = F;
  static constexpr std::array<F, n> a = angles<F>(43);
  static constexpr std::array<vec3<F>, n> b = vectors<F>(44);
  static constexpr quaternion<F> f(F angle, const vec3<F>& axis) { return from_axis_angle(axis, angle); }
};
template<class F> struct to_axis_angle_case {
  using scalar = F;
  static constexpr std::array<quaternion<F>, n> a = [] {
    std::array<quaternion<F>, n> v = unit_quaternions<F>(57);
    v[1] = {F(-1), F(0), F(0), F(0)};
    v[2] = {F(0), F(0), F(1), F(0)};
    v[3] = {F(-0.0), F(0), F(0), F(1)};
    return v;
  }();
  static constexpr std::array<F, n> b = zeros<F>();
  static constexpr hamilton::axis_angle<F> f(const quaternion<F>& q, F) { return to_axis_angle(q); }
};
// slerp: the second end and t; one pair in four nearly equal
template<class F> struct slerp_end {
  quaternion<F> q;
  F t;
};
template<class F> struct slerp_case {
  using scalar = F;
  static constexpr std::array<quaternion<F>, n> a = unit_quaternions<F>(54);
  static constexpr std::array<slerp_end<F>, n> b = [] {
    std::array<slerp_end<F>, n> v{};
    const std::array<quaternion<F>, n> q = unit_quaternions<F>(55);
    rng r{56};
    for (std::size_t i = 0; i < n; ++i) {
      const F t = i % 16 == 0 ? F(0) : i % 16 == 1 ? F(1) : uniform<F>(r, 0, 1);
      if (i % 4 == 3) {
        const F e = random_exponent<F>(r, -20, -4);
        v[i] = {normalize(a[i] + quaternion<F>{e, -e, e / 2, e / 4}), t};
      } else {
        v[i] = {q[i], t};
      }
    }
    return v;
  }();
  static constexpr quaternion<F> f(const quaternion<F>& p, const slerp_end<F>& e) { return slerp(p, e.q, e.t); }
};
// from_matrix: rotation matrices, one in two drifted by a small symmetric factor; a half turn
template<class F> struct from_matrix_case {
  using scalar = F;
  static constexpr std::array<mat3<F>, n> a = [] {
    std::array<mat3<F>, n> m{};
    const std::array<quaternion<F>, n> q = unit_quaternions<F>(66);
    rng r{67};
    for (std::size_t i = 0; i < n; ++i) {
      m[i] = to_matrix(q[i]);
      if (i % 2 == 1) {
        const F e = random_exponent<F>(r, -40, -6), f = uniform<F>(r, -1, 1) * e, g = uniform<F>(r, -1, 1) * e;
        m[i] = m[i] * mat3<F>{{{F(1) + e, f, g}, {f, F(1) - g, e}, {g, e, F(1) + f}}};
      }
    }
    m[0] = {{{F(1), F(0), F(0)}, {F(0), F(-1), F(0)}, {F(0), F(0), F(-1)}}};
    return m;
  }();
  static constexpr std::array<F, n> b = zeros<F>();
  static constexpr quaternion<F> f(const mat3<F>& m, F) { return from_matrix(m); }
};
// Euler angles: entry i in sequence i % 24; to_euler with every 8th at gimbal lock
template<class F> struct from_euler_case {
  using scalar = F;
  static constexpr std::array<vec3<F>, n> a = [] {
    std::array<vec3<F>, n> v{};
    const std::array<F, n> t = angles<F>(68);
    rng r{69};
    for (std::size_t i = 0; i < n; ++i) v[i] = {t[i], uniform<F>(r, -2, 2), uniform<F>(r, -4, 4)};
    return v;
  }();
  static constexpr std::array<F, n> b = sequence_indices<F>();
  static constexpr quaternion<F> f(const vec3<F>& angles, F sequence) {
    return from_euler(hamilton::euler_sequence::all()[std::size_t(sequence)], angles);
  }
};
template<class F> struct to_euler_case {
  using scalar = F;
  static constexpr std::array<quaternion<F>, n> a = [] {
    std::array<quaternion<F>, n> v = unit_quaternions<F>(70);
    constexpr F pi = F(3.14159265358979323846);
    for (std::size_t i = 7; i < n; i += 8) {
      const hamilton::euler_sequence s = hamilton::euler_sequence::all()[i % 24];
      const F middle = s.proper() ? (i % 16 == 7 ? F(0) : pi) : (i % 16 == 7 ? pi / 2 : -pi / 2);
      v[i] = from_euler(s, vec3<F>{F(0.5), middle, F(-1.25)});
    }
    return v;
  }();
  static constexpr std::array<F, n> b = sequence_indices<F>();
  static constexpr vec3<F> f(const quaternion<F>& q, F sequence) {
    return to_euler(hamilton::euler_sequence::all()[std::size_t(sequence)], q).angles;
  }
};
// Rotation vectors: directions times angles, one in four tiny
template<class F> constexpr std::array<vec3<F>, n> rotation_vectors(std::uint64_t seed) {
  std::array<vec3<F>, n> v = vectors<F>(seed);
  const std::array<F, n> t = angles<F>(seed + 1);
  rng r{seed + 2};
  for (std::size_t i = 0; i < n; ++i) v[i] = normalize(v[i]) * (i % 4 == 1 ? random_exponent<F>(r, -40, -8) : t[i]);
  v[0] = {F(0), F(0), F(0)};
  return v;
}
template<class F> struct from_rotation_vector_case {
  using scalar = F;
  static constexpr std::array<vec3<F>, n> a = rotation_vectors<F>(60);
  static constexpr std::array<F, n> b = zeros<F>();
  static constexpr quaternion<F> f(const vec3<F>& r, F) { return from_rotation_vector(r); }
};
template<class F> struct to_rotation_vector_case {
  using scalar = F;
  static constexpr std::array<quaternion<F>, n> a = [] {
    std::array<quaternion<F>, n> v = unit_quaternions<F>(62);
    const std::array<vec3<F>, n> r = rotation_vectors<F>(63);
    for (std::size_t i = 1; i < n; i += 4) v[i] = from_rotation_vector(r[i]);  // near the identity too
    return v;
  }();
  static constexpr std::array<F, n> b = zeros<F>();
  static constexpr vec3<F> f(const quaternion<F>& q, F) { return to_rotation_vector(q); }
};
// from_two_vectors: unrelated, nearly parallel or opposite (scaled, nudged by 2^-k), exactly opposite
template<class F> struct from_two_vectors_case {
  using scalar = F;
  static constexpr std::array<vec3<F>, n> a = vectors<F>(58);
  static constexpr std::array<vec3<F>, n> b = [] {
    std::array<vec3<F>, n> v = vectors<F>(59);
    rng r{60};
    for (std::size_t i = 0; i < n; ++i) {
      const F s = i % 2 ? F(-3) : F(0.5);
      if (i % 4 == 1) {
        const F e = random_exponent<F>(r, -60, -4);
        v[i] = {a[i].x * s + e, a[i].y * s - e, a[i].z * s + e / 2};
      } else if (i % 8 == 3) {
        v[i] = a[i] * s;
      }
    }
    return v;
  }();
  static constexpr quaternion<F> f(const vec3<F>& u, const vec3<F>& v) { return from_two_vectors(u, v); }
};
// look_at: a pair that try_look_at refuses takes y or x as up instead
template<class F> struct look_at_case {
  using scalar = F;
  static constexpr std::array<vec3<F>, n> a = vectors<F>(71);
  static constexpr std::array<vec3<F>, n> b = [] {
    std::array<vec3<F>, n> v = vectors<F>(72);
    for (std::size_t i = 0; i < n; ++i)
      if (!hamilton::try_look_at(a[i], v[i]))
        v[i] = hamilton::try_look_at(a[i], vec3<F>{F(0), F(1), F(0)}) ? vec3<F>{F(0), F(1), F(0)} : vec3<F>{F(1), F(0), F(0)};
    return v;
  }();
  static constexpr quaternion<F> f(const vec3<F>& forward, const vec3<F>& up) { return look_at(forward, up); }
};
template<class F> struct swing_twist_case {
  using scalar = F;
  static constexpr std::array<quaternion<F>, n> a = [] {
    std::array<quaternion<F>, n> v = unit_quaternions<F>(64);
    v[1] = {F(0), F(0.6), F(0.8), F(0)};  // no twist about z
    return v;
  }();
  static constexpr std::array<vec3<F>, n> b = [] {
    std::array<vec3<F>, n> v = vectors<F>(65);
    v[1] = {F(0), F(0), F(2)};
    return v;
  }();
  static constexpr hamilton::swing_twist_decomposition<F> f(const quaternion<F>& q, const vec3<F>& axis) {
    return swing_twist(q, axis);
  }
};
// mean of three rotations near q (one negated), weighted 1, w and 1/2: the Jacobi sweeps
template<class F> struct mean_case {
  using scalar = F;
  static constexpr std::array<quaternion<F>, n> a = unit_quaternions<F>(80);
  static constexpr std::array<F, n> b = [] {
    std::array<F, n> v{};
    rng r{81};
    for (F& x : v) x = uniform<F>(r, 0, 2);
    return v;
  }();
  static constexpr quaternion<F> f(const quaternion<F>& q, F w) {
    const quaternion<F> s1 = normalize(quaternion<F>{F(1), F(0.1), F(-0.05), F(0.2)}),
                        s2 = normalize(quaternion<F>{F(1), F(-0.3), F(0.1), F(0)});
    const std::array<quaternion<F>, 3> r{q, q * s1, -(q * s2)};
    return mean(r, std::array<F, 3>{F(1), w, F(0.5)});
  }
};
// align_vectors of u, v, u × v seen turned by a fixed rotation, v's observation a little off
template<class F> struct align_vectors_case {
  using scalar = F;
  static constexpr std::array<vec3<F>, n> a = vectors<F>(82);
  static constexpr std::array<vec3<F>, n> b = vectors<F>(83);
  static constexpr quaternion<F> f(const vec3<F>& u, const vec3<F>& v) {
    const quaternion<F> r = normalize(quaternion<F>{F(0.5), F(-1), F(2), F(0.25)});
    const vec3<F> w = cross(u, v);
    const std::array<vec3<F>, 3> from{u, v, w};
    const std::array<vec3<F>, 3> to{rotate(r, u), rotate(r, v) + vec3<F>{F(0.01), F(-0.02), F(0.005)}, rotate(r, w)};
    return hamilton::try_align_vectors(from, to).value_or(quaternion<F>::identity());
  }
};
template<class F> struct random_rotation_case {
  using scalar = F;
  static constexpr std::array<F, n> a = [] {
    std::array<F, n> v{};
    for (std::size_t i = 0; i < n; ++i) v[i] = F(i);
    return v;
  }();
  static constexpr std::array<F, n> b = zeros<F>();
  static constexpr quaternion<F> f(F seed, F) {
    hamilton::splitmix64 g{std::uint64_t(seed) * 7919u};
    return hamilton::random_rotation<F>(g);
  }
};
}  // namespace

int main() {
  using same_bits::check_both;
  check_both<product_case>("product");
  check_both<composition_case>("p * q * conjugate(p)");
  check_both<complex_product_case>("complex product");
  check_both<rotate_case>("rotate");
  check_both<to_matrix_case>("to_matrix");
  check_both<normalize_case>("normalize");
  check_both<from_axis_angle_case>("from_axis_angle");
  check_both<to_axis_angle_case>("to_axis_angle");
  check_both<slerp_case>("slerp");
  check_both<from_matrix_case>("from_matrix");
  check_both<from_euler_case>("from_euler");
  check_both<to_euler_case>("to_euler");
  check_both<from_rotation_vector_case>("from_rotation_vector");
  check_both<to_rotation_vector_case>("to_rotation_vector");
  check_both<from_two_vectors_case>("from_two_vectors");
  check_both<look_at_case>("look_at");
  check_both<swing_twist_case>("swing_twist");
  check_both<mean_case, 4>("mean");
  check_both<align_vectors_case, 4>("align_vectors");
  check_both<random_rotation_case>("random_rotation");
  return same_bits::summary("same bits, rotations");
}
