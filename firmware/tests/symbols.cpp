// firmware/tests/symbols.cpp: an image that calls every public operation of hamilton on opaque
// inputs, for the symbol test (cmake/check_symbols.cmake): what a firmware that uses all of
// hamilton links. HAMILTON_FIRMWARE_SCALARS selects the scalars: 1 float, 2 double, 3 both.
#include <hamilton.hpp>

#include "semihosting.hpp"

#ifndef HAMILTON_FIRMWARE_SCALARS
#define HAMILTON_FIRMWARE_SCALARS 3
#endif

namespace {
using namespace hamilton;

template<class F> [[gnu::noinline]] F opaque(F x) {
  volatile F v = x;
  return v;
}
// Every result goes through a volatile, so that nothing is optimized away (the image's one byte
// of RAM of its own)
volatile unsigned char sink;
template<class X> void keep(const X& x) {
  static_assert(std::is_trivially_copyable_v<X>);
  const auto* p = reinterpret_cast<const unsigned char*>(&x);
  for (std::size_t i = 0; i < sizeof(X); ++i) sink = p[i];
}

template<class F> void all_operations() {
  const F a = opaque(F(0.25)), b = opaque(F(-0.5)), t = opaque(F(0.3));
  const quaternion<F> p{opaque(F(0.5)), opaque(F(0.5)), opaque(F(-0.5)), opaque(F(0.5))};
  const quaternion<F> q = normalize(quaternion<F>{opaque(F(1)), a, b, t});
  const quaternion<F> r = normalize(quaternion<F>{b, opaque(F(1)), t, a});
  const vec3<F> u{a, b, opaque(F(1))}, v{opaque(F(1)), t, b}, w{t, opaque(F(2)), a};
  const complex<F> c{a, b}, d{t, opaque(F(1))};

  // hamilton::math
  keep(math::sqrt(a)), keep(math::hypot(a, b)), keep(math::sin(a)), keep(math::cos(a)), keep(math::sincos(a));
  keep(math::tan(a)), keep(math::asin(a)), keep(math::acos(a)), keep(math::atan(a)), keep(math::atan2(a, b));
  keep(math::exp(a)), keep(math::log(t));
  // algebra
  keep(p + q), keep(p - q), keep(p * q), keep(p / q), keep(p * a), keep(p / a), keep(a * p), keep(-p), keep(p == q);
  keep(conjugate(p)), keep(squared_norm(p)), keep(norm(p)), keep(dot(p, q)), keep(inverse(p)), keep(normalize(p));
  keep(try_normalize(p).value_or(q)), keep(try_inverse(p).value_or(q));
  keep(c + d), keep(c - d), keep(c * d), keep(c / d), keep(conjugate(c)), keep(inverse(c)), keep(try_inverse(c).value_or(d));
  keep(abs(c)), keep(arg(c)), keep(polar(a, b)), keep(exp(c)), keep(log(d)), keep(pow(c, d)), keep(pow(c, t)), keep(pow(c, 3));
  keep(sqrt(c));
  keep(exp(p)), keep(log(q)), keep(pow(q, t)), keep(pow(q, 3)), keep(sqrt(q));
  keep(u + v), keep(dot(u, v)), keep(cross(u, v)), keep(normalize(u));
  // rotations
  keep(from_axis_angle(u, a)), keep(to_axis_angle(q)), keep(rotate(q, u)), keep(to_matrix(q));
  keep(from_matrix(to_matrix(r))), keep(try_from_matrix(to_matrix(r)).value_or(q));
  for (const euler_sequence s : euler_sequence::all()) {
    keep(from_euler(s, u)), keep(to_euler(s, q).angles);
  }
  keep(from_rotation_vector(u)), keep(to_rotation_vector(q)), keep(from_two_vectors(u, v));
  keep(look_at(u, v)), keep(try_look_at(u, v).value_or(q)), keep(swing_twist(q, w));
  // interpolation, motion
  keep(lerp(q, r, t)), keep(nlerp(q, r, t)), keep(slerp(q, r, t));
  keep(squad(q, r, p, q, t)), keep(squad_tangent(q, r, p));
  keep(integrate(q, u, t)), keep(angular_velocity(q, r, t));
  // estimation, random, groups
  const std::array<quaternion<F>, 3> rotations{q, r, p};
  const std::array<F, 3> weights{a, t, opaque(F(1))};
  keep(mean(rotations)), keep(mean(rotations, weights));
  const std::array<vec3<F>, 3> from{u, v, w}, to{rotate(r, u), rotate(r, v), rotate(r, w)};
  keep(align_vectors(from, to)), keep(align_vectors(from, to, weights)), keep(try_align_vectors(from, to).value_or(q));
  keep(uniform_rotation(a, t, opaque(F(0.75))));
  splitmix64 g{opaque(std::uint64_t(42))};
  keep(random_rotation<F>(g));
  keep(tetrahedral_group<F>()[std::size_t(opaque(5))]), keep(octahedral_group<F>()[std::size_t(opaque(7))]);
  keep(icosahedral_group<F>()[std::size_t(opaque(11))]);
}
}  // namespace

int main() {
#if HAMILTON_FIRMWARE_SCALARS & 1
  all_operations<float>();
#endif
#if HAMILTON_FIRMWARE_SCALARS & 2
  all_operations<double>();
#endif
  firmware::write("symbols: every operation ran\n");
  return 0;
}
