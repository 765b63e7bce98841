// tests/eigen.cpp: hamilton's floating-point quaternion algebra and rotations against Eigen 3.4,
// in double and in float, on random quaternions from 2^-332 to 2^332 (about 1e-100 to 1e100)
// in double and from 2^-49 to 2^49 (about 1e-15 to 1e15) in float, so that every squared norm
// stays a finite normal number in Eigen, which does not rescale.
//
// Tolerances. u = eps/2 is the unit roundoff and gamma(n) = n u / (1 - n u) bounds the relative
// error of n successive roundings (Higham, "Accuracy and Stability of Numerical Algorithms",
// 2nd ed., Lemma 3.1). Both libraries approximate the same exact value, so each tolerance is the
// sum of two error bounds, hamilton's and Eigen's, derived beside each property. A bound is
// stated against the scale of the exact result (|p||q| for a product, |v| for a rotation...),
// never against the component itself, which may cancel to nearly zero. Scales and differences
// are computed in long double (a 64-bit significand on x86-64, and an exponent range that no
// scale here leaves), whose own rounding is far below the margins. Every bound also allows
// 32 denorm_min of absolute error: a rounding in the subnormal range may lose half a
// denorm_min, and the products of float's smallest components (2^-97) fall there.
// Observed worst cases over 3 * 10^5 draws (GCC 12 and Clang 16, x86-64), in eps of the same
// scale: product 1.8, squared_norm 2.0, norm 1.4, normalize 1.5, inverse 2.6, rotate and
// to_matrix 0 (Eigen evaluates the same formulas in the same order), rotate_exact 6.2,
// to_matrix_exact 6.0, sandwich 3.8: the bounds hold with room, and still catch a wrong sign.
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <rapidcheck/catch.h>

#include <hamilton/quaternion.hpp>
#include <hamilton/rotation.hpp>

#include "support/generators.hpp"
#include "support/print.hpp"

namespace {

using hamilton::mat3;
using hamilton::quaternion;
using hamilton::vec3;
using hamilton_test::scaled_quaternion;
using hamilton_test::scaled_vec3;
using L = long double;

static_assert(std::numeric_limits<L>::digits >= 64, "the error arithmetic needs an extended long double");

// The largest binary exponent of a generated quaternion or vector: 2^332 > 1e100, 2^49 ~ 5.6e14.
template<class F> constexpr int max_exponent = std::numeric_limits<F>::digits > 24 ? 332 : 49;

template<class F> L unit_roundoff() { return L(std::numeric_limits<F>::epsilon()) / 2; }
template<class F> L gamma(int n) { return n * unit_roundoff<F>() / (1 - n * unit_roundoff<F>()); }
template<class F> L eps() { return L(std::numeric_limits<F>::epsilon()); }
template<class F> L underflow_slack() { return 32 * L(std::numeric_limits<F>::denorm_min()); }

// Conversions (Eigen's constructor takes w, x, y, z; its coeffs() are x, y, z, w)
template<class F> Eigen::Quaternion<F> to_eigen(const quaternion<F>& q) { return {q.w, q.x, q.y, q.z}; }
template<class F> Eigen::Matrix<F, 3, 1> to_eigen(const vec3<F>& v) { return {v.x, v.y, v.z}; }
template<class F> quaternion<F> from_eigen(const Eigen::Quaternion<F>& q) { return {q.w(), q.x(), q.y(), q.z()}; }
template<class F> vec3<F> from_eigen(const Eigen::Matrix<F, 3, 1>& v) { return {v.x(), v.y(), v.z()}; }
template<class F> mat3<F> from_eigen(const Eigen::Matrix<F, 3, 3>& m) {
  return {{{m(0, 0), m(0, 1), m(0, 2)}, {m(1, 0), m(1, 1), m(1, 2)}, {m(2, 0), m(2, 1), m(2, 2)}}};
}

// Norms and componentwise errors, in long double (norm_ld, not norm: hamilton::norm is found by ADL)
template<class F> L norm_ld(const quaternion<F>& q) {
  return std::sqrt(L(q.w) * L(q.w) + L(q.x) * L(q.x) + L(q.y) * L(q.y) + L(q.z) * L(q.z));
}
template<class F> L norm_ld(const vec3<F>& v) { return std::sqrt(L(v.x) * L(v.x) + L(v.y) * L(v.y) + L(v.z) * L(v.z)); }
template<class F> L difference(F a, F b) { return std::fabs(L(a) - L(b)); }
template<class F> L max_difference(const quaternion<F>& a, const quaternion<F>& b) {
  return std::fmax(std::fmax(difference(a.w, b.w), difference(a.x, b.x)), std::fmax(difference(a.y, b.y), difference(a.z, b.z)));
}
template<class F> L max_difference(const vec3<F>& a, const vec3<F>& b) {
  return std::fmax(std::fmax(difference(a.x, b.x), difference(a.y, b.y)), difference(a.z, b.z));
}
template<class F> L max_difference(const mat3<F>& a, const mat3<F>& b) {
  L m = 0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m = std::fmax(m, difference(a.m[r][c], b.m[r][c]));
  return m;
}

// q / |q| with std::sqrt: a unit quaternion to within a few u, as rotate and to_matrix require.
template<class F> quaternion<F> normalized(const quaternion<F>& q) { return q / F(std::sqrt(hamilton::squared_norm(q))); }

template<class F> bool same_bits(F a, F b) { return std::signbit(a) == std::signbit(b) && (a == b || (a != a && b != b)); }

// Product: each component of p q is p dotted with a signed permutation of q, four products
// summed in some order (Eigen's SSE code uses another order than hamilton), so its error is at
// most gamma(4) sum |p_a q_b| <= gamma(4) |p||q| (Cauchy-Schwarz) in each library.
// Tolerance: 2 gamma(4) |p||q| per component, about 4 eps |p||q|.
template<class F> void product_matches_eigen() {
  const quaternion<F> p = *scaled_quaternion<F>(max_exponent<F>);
  const quaternion<F> q = *scaled_quaternion<F>(max_exponent<F>);
  const quaternion<F> h = p * q;
  const quaternion<F> e = from_eigen<F>(to_eigen(p) * to_eigen(q));
  RC_LOG() << "hamilton: " << h << "\nEigen:    " << e << '\n';
  const L error = max_difference(h, e);
  const L tolerance = 2 * gamma<F>(4) * norm_ld(p) * norm_ld(q) + underflow_slack<F>();
  RC_ASSERT(error <= tolerance);
}

// Conjugate: a negation of x, y and z, which is exact: both must agree bit for bit, signed
// zeros included.
template<class F> void conjugate_matches_eigen() {
  const quaternion<F> q = *scaled_quaternion<F>(max_exponent<F>);
  const quaternion<F> h = conjugate(q);
  const quaternion<F> e = from_eigen<F>(to_eigen(q).conjugate());
  RC_LOG() << "hamilton: " << h << "\nEigen:    " << e << '\n';
  RC_ASSERT(same_bits(h.w, e.w));
  RC_ASSERT(same_bits(h.x, e.x));
  RC_ASSERT(same_bits(h.y, e.y));
  RC_ASSERT(same_bits(h.z, e.z));
}

// Squared norm: four squares summed, all terms non-negative, so each library is within
// gamma(4) |q|^2 of the exact value. Tolerance: 2 gamma(4) |q|^2, a relative error of 4 eps.
template<class F> void squared_norm_matches_eigen() {
  const quaternion<F> q = *scaled_quaternion<F>(max_exponent<F>);
  const F h = squared_norm(q);
  const F e = to_eigen(q).squaredNorm();
  RC_LOG() << "hamilton: " << hamilton_test::show_scalar(h) << "\nEigen:    " << hamilton_test::show_scalar(e) << '\n';
  const L error = difference(h, e);
  const L tolerance = 2 * gamma<F>(4) * norm_ld(q) * norm_ld(q) + underflow_slack<F>();
  RC_ASSERT(error <= tolerance);
}

// Norm: hamilton forms the sum of squares directly where that cannot overflow or underflow, and
// otherwise scales by a power of two first (exactly), so in both cases its result, like
// Eigen's sqrt(squaredNorm()), is sqrt(|q|^2 (1 + gamma(4))) rounded: within gamma(4)/2 + u
// (3u) of |q|. Tolerance: 6u = 3 eps |q|.
template<class F> void norm_matches_eigen() {
  const quaternion<F> q = *scaled_quaternion<F>(max_exponent<F>);
  const F h = norm(q);
  const F e = to_eigen(q).norm();
  RC_LOG() << "hamilton: " << hamilton_test::show_scalar(h) << "\nEigen:    " << hamilton_test::show_scalar(e) << '\n';
  const L error = difference(h, e);
  const L tolerance = 3 * eps<F>() * norm_ld(q) + underflow_slack<F>();
  RC_ASSERT(error <= tolerance);
}

// Normalize: each library divides the components by its norm, which is within 3u of |q| (see
// norm): each component of q/|q| (at most 1) is then within 4u. Tolerance: 8u = 4 eps, absolute.
template<class F> void normalize_matches_eigen() {
  const quaternion<F> q = *scaled_quaternion<F>(max_exponent<F>);
  const quaternion<F> h = normalize(q);
  const quaternion<F> e = from_eigen<F>(to_eigen(q).normalized());
  RC_LOG() << "hamilton: " << h << "\nEigen:    " << e << '\n';
  const L error = max_difference(h, e);
  RC_ASSERT(error <= 4 * eps<F>());
}

// Inverse: hamilton scales by the largest component m first: s = q/m (1 rounding), n = |s|^2
// (3 for a square of a rounded value, 3 for the sum), then s_i / n / m (2): each component is
// within gamma(9) |q_i| / |q|^2 <= gamma(9) / |q| of the exact q̄_i / |q|^2. Eigen divides q̄ by
// its squaredNorm: gamma(4) + 1 rounding, gamma(5) / |q|. Tolerance: (gamma(9) + gamma(5)) / |q|
// per component, about 7 eps / |q|.
template<class F> void inverse_matches_eigen() {
  const quaternion<F> q = *scaled_quaternion<F>(max_exponent<F>);
  const quaternion<F> h = inverse(q);
  const quaternion<F> e = from_eigen<F>(to_eigen(q).inverse());
  RC_LOG() << "hamilton: " << h << "\nEigen:    " << e << '\n';
  const L error = max_difference(h, e);
  const L tolerance = (gamma<F>(9) + gamma<F>(5)) / norm_ld(q) + underflow_slack<F>();
  RC_ASSERT(error <= tolerance);
}

// Rotation by a unit quaternion: both evaluate t = 2 u×v, v' = v + w t + u×t (Eigen's
// _transformVector is the same formula), on the same q, so its remaining distance from unit
// norm affects both alike. With |w|, |u| <= 1: each component of t is within 2 gamma(2) of
// |u||v|, so |Δt| <= 2 sqrt(2) gamma(2) |v|; carried through w t (1 rounding), u×t
// (gamma(2) on |u||t| <= 2|v|, plus |u||Δt|) and the two sums (gamma(2) on |v| + 2|v| + 2|v|),
// each library is within 28 u |v| per component. Tolerance: 56 u |v| = 28 eps |v|.
template<class F> void rotate_matches_eigen() {
  const quaternion<F> q = normalized(*scaled_quaternion<F>(max_exponent<F>));
  const vec3<F> v = *scaled_vec3<F>(max_exponent<F>);
  const vec3<F> h = rotate(q, v);
  const vec3<F> e = from_eigen<F>(to_eigen(q) * to_eigen(v));
  RC_LOG() << "unit q:   " << q << "\nhamilton: " << h << "\nEigen:    " << e << '\n';
  const L error = max_difference(h, e);
  const L tolerance = 28 * eps<F>() * norm_ld(v) + underflow_slack<F>();
  RC_ASSERT(error <= tolerance);
}

// Rotation matrix of a unit quaternion: a diagonal entry 1 - 2(y² + z²) takes 2 gamma(2) + u,
// an off-diagonal 2(xy - wz) takes gamma(2) (2|xy| + 2|wz| <= |q|^2 = 1), so each library is
// within 5 u of the exact entry, and the entries are at most 1. Eigen computes (2y)y etc.: the
// same roundings. Tolerance: 10 u = 5 eps, absolute.
template<class F> void to_matrix_matches_eigen() {
  const quaternion<F> q = normalized(*scaled_quaternion<F>(max_exponent<F>));
  const mat3<F> h = to_matrix(q);
  const mat3<F> e = from_eigen<F>(to_eigen(q).toRotationMatrix());
  RC_LOG() << "unit q:   " << q << "\nhamilton: " << h << "\nEigen:    " << e << '\n';
  const L error = max_difference(h, e);
  RC_ASSERT(error <= 5 * eps<F>());
}

// Rotation by any non-zero quaternion, against Eigen's q.normalized() * v.
// hamilton: s = q/m rounds each component (a change of direction of at most u, which turns
// the result by at most 2u|v|); sandwich(s, v) = (w² - u·u) v + 2 (u·v) u + 2w (u×v) is within
// (gamma(5) + 2 gamma(4) + gamma(3) + 7u) |s|^2 |v| ~ 24 u |s|^2 |v|, and dividing by the rounded
// |s|^2 adds gamma(5): 31 u |v| in all. Eigen: normalizing rounds the direction (2u|v|) and
// leaves |q̂|^2 = 1 + η with |η| <= 8u, which the two-cross-product formula turns into an error
// of 2|η||v| = 16 u |v|, then the formula's 28 u |v|: 46 u |v|. Tolerance: 80 u |v| = 40 eps |v|.
template<class F> void rotate_exact_matches_eigen() {
  const quaternion<F> q = *scaled_quaternion<F>(max_exponent<F>);
  const vec3<F> v = *scaled_vec3<F>(max_exponent<F>);
  const vec3<F> h = rotate_exact(q, v);
  const vec3<F> e = from_eigen<F>(to_eigen(q).normalized() * to_eigen(v));
  RC_LOG() << "hamilton: " << h << "\nEigen:    " << e << '\n';
  const L error = max_difference(h, e);
  const L tolerance = 40 * eps<F>() * norm_ld(v) + underflow_slack<F>();
  RC_ASSERT(error <= tolerance);
}

// Rotation matrix of any non-zero quaternion, against Eigen's q.normalized().toRotationMatrix().
// hamilton: 2u from rounding s = q/m, gamma(4) for an entry of sandwich_matrix(s) relative to
// |s|^2, gamma(5) for the division by the rounded |s|^2: 11 u. Eigen: 2u of direction, 2|η| =
// 16u from |q̂|^2 = 1 + η (an entry of R(q̂) is R + η (R - I)), 5u for the entries: 23 u.
// Tolerance: 34 u = 17 eps, absolute (the entries are at most 1).
template<class F> void to_matrix_exact_matches_eigen() {
  const quaternion<F> q = *scaled_quaternion<F>(max_exponent<F>);
  const mat3<F> h = to_matrix_exact(q);
  const mat3<F> e = from_eigen<F>(to_eigen(q).normalized().toRotationMatrix());
  RC_LOG() << "hamilton: " << h << "\nEigen:    " << e << '\n';
  const L error = max_difference(h, e);
  RC_ASSERT(error <= 17 * eps<F>());
}

// The sandwich q v q̄ of a non-unit q (no normalization on either side), against Eigen's
// (q * (0, v) * q.conjugate()).vec(). hamilton: 24 u |q|^2 |v| (as in rotate_exact, with |q|
// for |s|). Eigen: r = q (0, v) is within gamma(4) |q||v| per component, so |Δr| <= 2 gamma(4)
// |q||v|; r q̄ adds gamma(4) |r||q|: 12 u |q|^2 |v|. Tolerance: 36 u |q|^2 |v| = 18 eps |q|^2 |v|.
// Ranges: 2^±150 (double) and 2^±30, 2^±20 (float) keep |q|^2 |v| finite and normal.
template<class F> void sandwich_matches_eigen() {
  constexpr bool is_double = std::numeric_limits<F>::digits > 24;
  const quaternion<F> q = *scaled_quaternion<F>(is_double ? 150 : 30);
  const vec3<F> v = *scaled_vec3<F>(is_double ? 150 : 20);
  const vec3<F> h = sandwich(q, v);
  const Eigen::Quaternion<F> eq = to_eigen(q);
  const Eigen::Quaternion<F> ev(F(0), v.x, v.y, v.z);
  const vec3<F> e = from_eigen<F>(Eigen::Matrix<F, 3, 1>((eq * ev * eq.conjugate()).vec()));
  RC_LOG() << "hamilton: " << h << "\nEigen:    " << e << '\n';
  const L error = max_difference(h, e);
  const L tolerance = 18 * eps<F>() * norm_ld(q) * norm_ld(q) * norm_ld(v) + underflow_slack<F>();
  RC_ASSERT(error <= tolerance);
}

}  // namespace

// One ctest test each; the name says the oracle and the tolerance.
#define HAMILTON_EIGEN_PROPERTY(name, body)                                \
  TEST_CASE(name " (double)") { rc::prop(name " (double)", body<double>); } \
  TEST_CASE(name " (float)") { rc::prop(name " (float)", body<float>); }

HAMILTON_EIGEN_PROPERTY("p * q == Eigen p * q within 4 eps |p||q|", product_matches_eigen)
HAMILTON_EIGEN_PROPERTY("conjugate(q) == Eigen q.conjugate() bit for bit", conjugate_matches_eigen)
HAMILTON_EIGEN_PROPERTY("squared_norm(q) == Eigen q.squaredNorm() within 4 eps |q|^2", squared_norm_matches_eigen)
HAMILTON_EIGEN_PROPERTY("norm(q) == Eigen q.norm() within 3 eps |q|", norm_matches_eigen)
HAMILTON_EIGEN_PROPERTY("normalize(q) == Eigen q.normalized() within 4 eps", normalize_matches_eigen)
HAMILTON_EIGEN_PROPERTY("inverse(q) == Eigen q.inverse() within 7 eps / |q|", inverse_matches_eigen)
HAMILTON_EIGEN_PROPERTY("rotate(unit q, v) == Eigen q * v within 28 eps |v|", rotate_matches_eigen)
HAMILTON_EIGEN_PROPERTY("to_matrix(unit q) == Eigen q.toRotationMatrix() within 5 eps", to_matrix_matches_eigen)
HAMILTON_EIGEN_PROPERTY("rotate_exact(q, v) == Eigen q.normalized() * v within 40 eps |v|", rotate_exact_matches_eigen)
HAMILTON_EIGEN_PROPERTY("to_matrix_exact(q) == Eigen q.normalized().toRotationMatrix() within 17 eps",
                        to_matrix_exact_matches_eigen)
HAMILTON_EIGEN_PROPERTY("sandwich(q, v) == Eigen (q * (0, v) * q.conjugate()).vec() within 18 eps |q|^2 |v|",
                        sandwich_matches_eigen)
