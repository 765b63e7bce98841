// The strict-warnings test: every public header, included the way a user's build includes it
// (-I, not -isystem, so nothing is exempt), and every public function template instantiated
// over float, double, int and rational wherever its concept allows (and with the scalars it
// mixes with), so that each body is compiled. CMakeLists.txt beside it compiles this file with
// -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wdouble-promotion
// -Wold-style-cast -Wcast-qual -Wundef -Werror, unoptimized and at -O2, in each contract mode:
// no warning may come out. Never linked, never run. A new public header is included here, or
// named on a `// not covered: hamilton/x.hpp (why)` line (warnings.every_header checks).
#include "hamilton.hpp"
#include "hamilton/adapters/std_complex.hpp"
#include "hamilton/attitude.hpp"
#include "hamilton/axis_angle.hpp"
#include "hamilton/complex.hpp"
#include "hamilton/concepts.hpp"
#include "hamilton/config.hpp"
#include "hamilton/constructions.hpp"
#include "hamilton/euler.hpp"
#include "hamilton/from_matrix.hpp"
#include "hamilton/functions.hpp"
#include "hamilton/interpolation.hpp"
#include "hamilton/math.hpp"
#include "hamilton/math/exp_log.hpp"
#include "hamilton/math/hypot.hpp"
#include "hamilton/math/inverse_trig.hpp"
#include "hamilton/math/sqrt.hpp"
#include "hamilton/math/trig.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/motion.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/random.hpp"
#include "hamilton/rational.hpp"
#include "hamilton/rotation.hpp"
#include "hamilton/rotation_vector.hpp"
#include "hamilton/symmetry.hpp"
#include "hamilton/vector.hpp"

#include <complex>
#include <cstddef>
#include <cstdint>

// Defined nowhere (the file is only compiled): every result goes here, so that the optimizer
// keeps the code in which -O2 finds its warnings.
void consume(const void* data, std::size_t size);

// The class templates, all members
template struct hamilton::quaternion<float>;
template struct hamilton::quaternion<double>;
template struct hamilton::quaternion<int>;
template struct hamilton::quaternion<hamilton::rational>;
template struct hamilton::complex<float>;
template struct hamilton::complex<double>;
template struct hamilton::complex<int>;
template struct hamilton::complex<hamilton::rational>;
template struct hamilton::vec3<float>;
template struct hamilton::vec3<double>;
template struct hamilton::vec3<int>;
template struct hamilton::vec3<hamilton::rational>;
template struct hamilton::mat3<float>;
template struct hamilton::mat3<double>;
template struct hamilton::mat3<int>;
template struct hamilton::mat3<hamilton::rational>;
template struct hamilton::axis_angle<float>;
template struct hamilton::axis_angle<double>;
template struct hamilton::math::sincos_result<float>;
template struct hamilton::math::sincos_result<double>;
template struct hamilton::euler_angles<float>;
template struct hamilton::euler_angles<double>;
template struct hamilton::swing_twist_decomposition<float>;
template struct hamilton::swing_twist_decomposition<double>;

namespace warnings_test {
using namespace hamilton;

template<class X> void keep(const X& x) { consume(&x, sizeof x); }

// The concepts hold where the sections below assume them
static_assert(ring_scalar<int> && ring_scalar<rational> && ring_scalar<float> && ring_scalar<double>);
static_assert(field_scalar<rational> && field_scalar<float> && field_scalar<double> && !field_scalar<int>);
static_assert(real_field_scalar<float> && real_field_scalar<double> && !real_field_scalar<rational>);
static_assert(is_exact_scalar<int> && is_exact_scalar<rational> && !is_exact_scalar<double>);
static_assert(enable_field_scalar<double> && !enable_field_scalar<int> && enable_real_field_scalar<float>);

// Over a ring: int, rational, float, double
template<class T> void ring(const T& a, const T& b, unsigned n, int k, std::size_t index) {
  // vec3
  const vec3<T> u{a, b, a}, v = vec3{b, a, b};
  keep(u + v); keep(u - v); keep(+u); keep(-u); keep(u * a); keep(a * u);
  keep(u == v); keep(u != v);
  vec3<T> w = u;
  w += v; w -= v; w *= a;
  keep(w); keep(dot(u, v)); keep(cross(u, v)); keep(squared_norm(u));
  // mat3
  mat3<T> m = mat3<T>::from_rows(u, v, w);
  const mat3<T> identity = mat3<T>::identity();
  m(index, index) = a;
  keep(identity(index, 0)); keep(row(m, index)); keep(column(m, index));
  keep(m == identity); keep(m != identity);
  keep(m * u); keep(m * identity); keep(m * a); keep(a * m); keep(m + identity); keep(m - identity);
  keep(transpose(m)); keep(determinant(m)); keep(trace(m));
  // complex
  const complex<T> c{a, b}, d = complex{b, a};
  keep(real(c)); keep(imag(c));
  keep(c == d); keep(c != d); keep(c == a); keep(c != a);
  keep(+c); keep(-c); keep(c + d); keep(c - d); keep(c * d);
  keep(c + a); keep(a + c); keep(c - a); keep(a - c); keep(c * a); keep(a * c);
  complex<T> e = c;
  e += d; e -= d; e *= d;
  keep(e); keep(conjugate(c)); keep(squared_norm(c)); keep(dot(c, d));
  keep(pow(c, n)); keep(pow(c, k)); keep(pow(c, std::int64_t(k)));
  keep(complex<T>::zero()); keep(complex<T>::one()); keep(complex<T>::i());
  // quaternion
  const quaternion<T> p{a, b, a, b}, q = quaternion{b, a, b, a};
  keep(quaternion<T>::zero()); keep(quaternion<T>::one()); keep(quaternion<T>::identity());
  keep(quaternion<T>::i()); keep(quaternion<T>::j()); keep(quaternion<T>::k());
  keep(real(p)); keep(vec(p)); keep(make_quaternion(a, u)); keep(pure(u));
  keep(p == q); keep(p != q); keep(p == a); keep(p != a);
  keep(+p); keep(-p); keep(p + q); keep(p - q); keep(p * q);
  keep(p + a); keep(a + p); keep(p - a); keep(a - p); keep(p * a); keep(a * p);
  quaternion<T> r = p;
  r += q; r -= q; r *= q; r *= a;
  keep(r); keep(conjugate(p)); keep(dot(p, q)); keep(squared_norm(p));
  keep(pow(p, n)); keep(pow(p, k)); keep(pow(p, std::int64_t(k)));
  keep(to_quaternion(c)); keep(try_to_complex(p)); keep(to_complex(p));
  // rotations and interpolation that need no division
  keep(sandwich(p, u)); keep(sandwich_matrix(p)); keep(rotate(p, u)); keep(to_matrix(p));
  keep(lerp(p, q, a));
  vec3<T> batch[2] = {u, u};
  rotate(p, batch, batch);
  keep(batch[1]);
}
template void ring<int>(const int&, const int&, unsigned, int, std::size_t);
template void ring<rational>(const rational&, const rational&, unsigned, int, std::size_t);
template void ring<float>(const float&, const float&, unsigned, int, std::size_t);
template void ring<double>(const double&, const double&, unsigned, int, std::size_t);

// Over a field: rational, float, double
template<class T> void field(const T& a, const T& b) {
  const vec3<T> u{a, b, a};
  keep(u / a);
  vec3<T> w = u;
  w /= a;
  keep(w);
  const complex<T> c{a, b}, d{b, a};
  keep(c / a); keep(c / d); keep(a / c); keep(inverse(c)); keep(try_inverse(c));
  complex<T> e = c;
  e /= d; e /= a;
  keep(e);
  const quaternion<T> p{a, b, a, b}, q{b, a, b, a};
  keep(p / a); keep(p / q); keep(a / p); keep(inverse(p)); keep(try_inverse(p));
  quaternion<T> r = p;
  r /= q; r /= a;
  keep(r);
  keep(rotate_exact(p, u)); keep(to_matrix_exact(p));
}
template void field<rational>(const rational&, const rational&);
template void field<float>(const float&, const float&);
template void field<double>(const double&, const double&);

// Over a real field: float, double
template<class T> void real_field(const T& a, const T& b) {
  const vec3<T> u{a, b, a};
  keep(norm(u)); keep(normalize(u)); keep(try_normalize(u));
  const quaternion<T> p{a, b, a, b}, q{b, a, b, a};
  keep(norm(p)); keep(normalize(p)); keep(try_normalize(p)); keep(renormalize(p));
  keep(from_axis_angle(u, a)); keep(from_unit_axis_angle(u, a)); keep(try_from_axis_angle(u, a)); keep(to_axis_angle(p));
  keep(angular_distance(p, q));
  keep(nlerp(p, q, a)); keep(slerp(p, q, a));
  // the toolkit
  const mat3<T> m = to_matrix(normalize(p));
  keep(from_matrix(m)); keep(try_from_matrix(m)); keep(nearest_rotation(m));
  for (const euler_sequence s : euler_sequence::all()) { keep(from_euler(s, u)); keep(to_euler(s, normalize(p))); }
  keep(from_euler("ZYX", u)); keep(euler_sequence::parse("xyz")); keep(euler_sequence("XYZ").name());
  keep(from_rotation_vector(u)); keep(to_rotation_vector(normalize(p)));
  keep(from_two_vectors(u, vec3<T>{b, a, b})); keep(try_from_two_vectors(u, vec3<T>{b, a, b})); keep(swing_twist(p, u));
  keep(look_at(u, vec3<T>{b, a, b})); keep(try_look_at(u, vec3<T>{b, a, b}));
  splitmix64 g{7};
  keep(uniform_rotation(a, b, a)); keep(random_rotation<T>(g));
  keep(integrate(p, u, a)); keep(angular_velocity(p, q, a));
  keep(squad(p, q, p, q, a)); keep(squad_tangent(p, q, p));
  {
    const quaternion<T> rotations[2] = {p, q};
    const T weights[2] = {a, b};
    const vec3<T> from[2] = {u, u}, to[2] = {u, u};
    keep(mean(rotations)); keep(mean(rotations, weights));
    keep(align_vectors(from, to)); keep(align_vectors(from, to, weights));
    keep(try_align_vectors(from, to)); keep(try_align_vectors(from, to, weights));
  }
  keep(tetrahedral_group<T>()); keep(octahedral_group<T>()); keep(icosahedral_group<T>());
  keep(octahedral_group_matrices());
  keep(exp(p)); keep(log(p)); keep(pow(p, a)); keep(sqrt(p));
  const complex<T> c{a, b}, d{b, a};
  keep(abs(c)); keep(arg(c)); keep(polar(a, b));
  keep(exp(c)); keep(log(c)); keep(sqrt(c)); keep(pow(c, d)); keep(pow(c, a));
  // hamilton::math
  keep(math::sqrt(a)); keep(math::hypot(a, b));
  keep(math::sin(a)); keep(math::cos(a)); keep(math::sincos(a)); keep(math::tan(a));
  keep(math::asin(a)); keep(math::acos(a)); keep(math::atan(a)); keep(math::atan2(a, b));
  keep(math::exp(a)); keep(math::log(a));
  // adapters/std_complex.hpp
  keep(to_std_complex(c)); keep(from_std_complex(std::complex<T>(a, b)));
}
template void real_field<float>(const float&, const float&);
template void real_field<double>(const double&, const double&);

// Mixed scalar types, wherever hamilton accepts the mix (it computes in the wider type; the
// mixes it refuses are in proofs/compile_fail/): an algebra over T with a scalar U, and with an
// algebra over U
template<class T, class U> void mixed(const T& a, const U& s) {
  const vec3<T> v{a, a, a};
  const mat3<T> m = mat3<T>::identity();
  const complex<T> c{a, a};
  const quaternion<T> p{a, a, a, a};
  const complex<U> d{s, s};
  const quaternion<U> q{s, s, s, s};
  if constexpr (requires { v * s; }) { keep(v * s); keep(s * v); }
  if constexpr (requires { v / s; }) keep(v / s);
  if constexpr (requires(vec3<T> w) { w *= s; }) { vec3<T> w = v; w *= s; keep(w); }
  if constexpr (requires(vec3<T> w) { w /= s; }) { vec3<T> w = v; w /= s; keep(w); }
  if constexpr (requires { m * s; }) { keep(m * s); keep(s * m); }
  if constexpr (requires { c * s; }) {
    keep(c == s); keep(c != s); keep(c + s); keep(s + c); keep(c - s); keep(s - c); keep(c * s); keep(s * c);
  }
  if constexpr (requires { c / s; }) { keep(c / s); keep(s / c); }
  if constexpr (requires(complex<T> e) { e *= s; }) { complex<T> e = c; e *= s; keep(e); }
  if constexpr (requires(complex<T> e) { e /= s; }) { complex<T> e = c; e /= s; keep(e); }
  if constexpr (requires { c * d; }) { keep(c == d); keep(c != d); keep(c + d); keep(c - d); keep(c * d); }
  if constexpr (requires { c / d; }) keep(c / d);
  if constexpr (requires { p * s; }) {
    keep(p == s); keep(p != s); keep(p + s); keep(s + p); keep(p - s); keep(s - p); keep(p * s); keep(s * p);
  }
  if constexpr (requires { p / s; }) { keep(p / s); keep(s / p); }
  if constexpr (requires(quaternion<T> r) { r *= s; }) { quaternion<T> r = p; r *= s; keep(r); }
  if constexpr (requires(quaternion<T> r) { r /= s; }) { quaternion<T> r = p; r /= s; keep(r); }
  if constexpr (requires { p * q; }) { keep(p == q); keep(p != q); keep(p + q); keep(p - q); keep(p * q); }
  if constexpr (requires { p / q; }) keep(p / q);
}
template<class T> void mixed_with_each(const T& a, int i, long long l, unsigned u, const rational& r, float f, double d) {
  mixed(a, i); mixed(a, l); mixed(a, u); mixed(a, r); mixed(a, f); mixed(a, d);
}
template void mixed_with_each<int>(const int&, int, long long, unsigned, const rational&, float, double);
template void mixed_with_each<rational>(const rational&, int, long long, unsigned, const rational&, float, double);
template void mixed_with_each<float>(const float&, int, long long, unsigned, const rational&, float, double);
template void mixed_with_each<double>(const double&, int, long long, unsigned, const rational&, float, double);

// Detail templates that no public function reaches, but that a user's build compiles
template<class F> void detail_helpers(F a, F b) {
  keep(math::detail::ulp_distance(a, b)); keep(math::detail::round_to_nearest_integer(a));
}
template void detail_helpers<float>(float, float);
template void detail_helpers<double>(double, double);

// rational itself, from each kind of integer
void rational_arithmetic(int i, unsigned j, long long k, std::uint64_t l, std::int8_t m) {
  const rational a(i), b(j, k), c(l), d(m, i), e = k;
  keep(a.numerator()); keep(a.denominator());
  keep(static_cast<float>(b)); keep(static_cast<double>(b));
  keep(+a); keep(-a); keep(a + b); keep(a - b); keep(a * b); keep(a / b);
  rational f = c;
  f += d; f -= d; f *= d; f /= d;
  keep(f);
  keep(a == b); keep(a != b); keep(a < b); keep(a <= b); keep(a > b); keep(a >= b); keep(a <=> e);
  keep(a == i); keep(i < b);
}

// Literals, the precondition handler, the version
void literals_and_config() {
  {
    using namespace hamilton::literals;
    keep(1 + 2_i + 3_j + 4_k); keep(0.5_i + 0.25_j + 0.125_k); keep(0.5 + 1_i); keep(1_i * 0.5);
    keep(1 + 2_i + 0.5_j);
  }
  {
    using namespace hamilton::complex_literals;
    keep(3 + 4_i); keep(0.5_i); keep(0.5 + 1_i);
  }
  const precondition_handler previous = set_precondition_handler(&default_precondition_handler);
  keep(set_precondition_handler(previous));
  keep(HAMILTON_VERSION_MAJOR * 10000 + HAMILTON_VERSION_MINOR * 100 + HAMILTON_VERSION_PATCH);
}

}  // namespace warnings_test
