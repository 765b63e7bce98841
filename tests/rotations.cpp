// tests/rotations.cpp: axis-angle conversions, rotation of vectors, normalize and slerp, in
// double and in float, against two oracles:
//  - Eigen 3.4 (AngleAxis, Quaternion::slerp): both libraries approximate the same exact value,
//    so each tolerance is the sum of two error bounds, hamilton's and Eigen's;
//  - MPFR at 256 bits, computing the exact rotation, normalization and slerp of the SAME
//    floating-point inputs with the helpers below (q v q̄ of doubles needs 3·53 + 4 bits, so
//    the rotation's only rounding is one division at 256 bits); the bound is then hamilton's
//    alone.
// Notation: u = eps/2 is the unit roundoff of the type under test, gamma(n) ~ n u bounds n
// successive roundings (Higham, "Accuracy and Stability of Numerical Algorithms", Lemma 3.1).
// Errors are stated in ulps of the exact component where it cannot cancel (normalize), and
// otherwise in eps times the scale of the result (|v| for a rotation, 1 for a unit quaternion).
// Every bound is derived beside its property, with the worst value observed over 10^4 cases a
// property with GCC 12 and with Clang 16 on x86-64 (HAMILTON_TEST_WORST=1 prints them).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include <mpfr.h>

#include <Eigen/Geometry>
#include <rapidcheck/catch.h>

#include <hamilton/axis_angle.hpp>
#include <hamilton/interpolation.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rotation.hpp>

#include "support/generators.hpp"
#include "support/print.hpp"
#include "support/worst_case.hpp"

namespace {

using hamilton::quaternion;
using hamilton::vec3;
using hamilton_test::scaled_quaternion;
using hamilton_test::scaled_vec3;
using hamilton_test::worst_cases;
using L = long double;

static_assert(std::numeric_limits<L>::digits >= 64, "the Eigen comparisons need an extended long double");

template<class F> constexpr bool is_double = std::numeric_limits<F>::digits > 24;
// The largest binary exponent of a generated quaternion or vector (as in eigen.cpp): every
// squared norm Eigen forms stays finite and normal.
template<class F> constexpr int max_exponent = is_double<F> ? 332 : 49;
template<class F> constexpr F eps = std::numeric_limits<F>::epsilon();
template<class F> constexpr F pi = std::numbers::pi_v<F>;
// 32 denorm_min of absolute slack where a product of float's smallest components (2^-97 and
// below) rounds in the subnormal range.
template<class F> constexpr L underflow_slack = 32 * L(std::numeric_limits<F>::denorm_min());

// MPFR at 256 bits ---------------------------------------------------------------------------

constexpr mpfr_prec_t reference_bits = 256;

/** A 256-bit MPFR number with value semantics; every operation rounds once, to nearest. */
class real {
 public:
  real() { mpfr_init2(v_, reference_bits), mpfr_set_zero(v_, 1); }
  explicit real(double x) : real() { mpfr_set_d(v_, x, MPFR_RNDN); }  // exact
  explicit real(float x) : real() { mpfr_set_flt(v_, x, MPFR_RNDN); }  // exact
  explicit real(int x) : real() { mpfr_set_si(v_, x, MPFR_RNDN); }
  real(const real& o) : real() { mpfr_set(v_, o.v_, MPFR_RNDN); }
  real& operator=(const real& o) {
    mpfr_set(v_, o.v_, MPFR_RNDN);
    return *this;
  }
  ~real() { mpfr_clear(v_); }

  mpfr_ptr get() { return v_; }
  mpfr_srcptr get() const { return v_; }
  /** Rounded to nearest F. */
  template<class F> F to() const {
    if constexpr (is_double<F>) return mpfr_get_d(v_, MPFR_RNDN);
    else return mpfr_get_flt(v_, MPFR_RNDN);
  }
  double to_double() const { return mpfr_get_d(v_, MPFR_RNDN); }

 private:
  mpfr_t v_;
};

template<class Op> real apply(Op op, const real& a, const real& b) {
  real r;
  op(r.get(), a.get(), b.get(), MPFR_RNDN);
  return r;
}
real operator+(const real& a, const real& b) { return apply(mpfr_add, a, b); }
real operator-(const real& a, const real& b) { return apply(mpfr_sub, a, b); }
real operator*(const real& a, const real& b) { return apply(mpfr_mul, a, b); }
real operator/(const real& a, const real& b) { return apply(mpfr_div, a, b); }
bool operator<(const real& a, const real& b) { return mpfr_less_p(a.get(), b.get()) != 0; }
bool operator<=(const real& a, const real& b) { return mpfr_lessequal_p(a.get(), b.get()) != 0; }
bool is_zero(const real& a) { return mpfr_zero_p(a.get()) != 0; }
template<class Fn> real apply(Fn fn, const real& a) {
  real r;
  fn(r.get(), a.get(), MPFR_RNDN);
  return r;
}
real sqrt(const real& a) { return apply(mpfr_sqrt, a); }
real sin(const real& a) { return apply(mpfr_sin, a); }
real abs(const real& a) { return apply(mpfr_abs, a); }
real atan2(const real& y, const real& x) { return apply(mpfr_atan2, y, x); }
real max(const real& a, const real& b) { return a < b ? b : a; }

/** The value with 25 significant digits, for failure messages. */
std::string show(const real& a) {
  char* text = nullptr;
  if (mpfr_asprintf(&text, "%.25Rg", a.get()) < 0) return "?";
  std::string s(text);
  mpfr_free_str(text);
  return s;
}

/** For RapidCheck's "Expands to:" line. */
std::ostream& operator<<(std::ostream& os, const real& a) { return os << show(a); }

/** The ulp of F at the exact value x: 2^(e − digits) for |x| in [2^(e−1), 2^e), and
 *  denorm_min in the subnormal range (and at 0). */
template<class F> real ulp_of(const real& x) {
  constexpr int digits = std::numeric_limits<F>::digits;
  constexpr int min_e = std::numeric_limits<F>::min_exponent;  // 2^(min_e − 1) is the smallest normal
  const long e = is_zero(x) ? min_e : std::max<long>(mpfr_get_exp(x.get()), min_e);
  real r(1);
  mpfr_mul_2si(r.get(), r.get(), e - digits, MPFR_RNDN);
  return r;
}

/** |computed − exact| in ulps of F at the exact value. */
template<class F> double ulps(F computed, const real& exact) { return (abs(real(computed) - exact) / ulp_of<F>(exact)).to_double(); }

// Quaternions and vectors in MPFR, and the exact operations on the same inputs
struct exact_quaternion {
  real w, x, y, z;
};
struct exact_vec3 {
  real x, y, z;
};
template<class F> exact_quaternion exact(const quaternion<F>& q) { return {real(q.w), real(q.x), real(q.y), real(q.z)}; }
template<class F> exact_vec3 exact(const vec3<F>& v) { return {real(v.x), real(v.y), real(v.z)}; }
std::array<real, 4> components(const exact_quaternion& q) { return {q.w, q.x, q.y, q.z}; }
std::array<real, 3> components(const exact_vec3& v) { return {v.x, v.y, v.z}; }
template<class F> std::array<F, 4> components(const quaternion<F>& q) { return {q.w, q.x, q.y, q.z}; }
template<class F> std::array<F, 3> components(const vec3<F>& v) { return {v.x, v.y, v.z}; }

real dot(const exact_quaternion& p, const exact_quaternion& q) { return p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z; }
real dot(const exact_vec3& a, const exact_vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
real norm(const exact_quaternion& q) { return sqrt(dot(q, q)); }
exact_quaternion operator*(const real& s, const exact_quaternion& q) { return {s * q.w, s * q.x, s * q.y, s * q.z}; }
exact_quaternion operator+(const exact_quaternion& p, const exact_quaternion& q) { return {p.w + q.w, p.x + q.x, p.y + q.y, p.z + q.z}; }
exact_quaternion operator-(const exact_quaternion& p, const exact_quaternion& q) { return {p.w - q.w, p.x - q.x, p.y - q.y, p.z - q.z}; }
exact_vec3 operator*(const real& s, const exact_vec3& v) { return {s * v.x, s * v.y, s * v.z}; }
exact_vec3 operator+(const exact_vec3& a, const exact_vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
exact_vec3 operator-(const exact_vec3& a, const exact_vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
exact_vec3 cross(const exact_vec3& a, const exact_vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
real norm(const exact_vec3& v) { return sqrt(dot(v, v)); }

/** q/|q|, each component rounded once at 256 bits after an exact sum of squares. */
exact_quaternion exact_normalize(const exact_quaternion& q) { return (real(1) / norm(q)) * q; }

/** The rotation of v by the rotation that q represents, q v q⁻¹ = q v q̄ / |q|²: with u = vec(q),
 *  ((w² − u·u) v + 2 (u·v) u + 2 w (u × v)) / |q|², exact but for the final division. */
exact_vec3 exact_rotation(const exact_quaternion& q, const exact_vec3& v) {
  const exact_vec3 u{q.x, q.y, q.z};
  const real two(2);
  const exact_vec3 sandwich = (q.w * q.w - dot(u, u)) * v + (two * dot(u, v)) * u + (two * q.w) * cross(u, v);
  return (real(1) / dot(q, q)) * sandwich;
}

/** The angle between the directions of p and r, 2 atan2(|p̂ − r̂|, |p̂ + r̂|) (p̂ = p/|p|). */
real exact_angle(const exact_quaternion& p, const exact_quaternion& r) {
  const exact_quaternion a = exact_normalize(p), b = exact_normalize(r);
  return real(2) * atan2(norm(a - b), norm(a + b));
}

/** Shoemake's slerp of the given p and r (r already the chosen q or −q), evaluated exactly:
 *  (sin((1 − t)Ω) p + sin(tΩ) r) / sin Ω, Ω the angle between them; (1 − t) p + t r for Ω = 0.
 *  Exactly p at t = 0 and r at t = 1, as hamilton's slerp promises. */
exact_quaternion exact_slerp(const exact_quaternion& p, const exact_quaternion& r, const real& omega, const real& t) {
  const real s = real(1) - t;
  if (is_zero(omega)) return s * p + t * r;
  const real sin_omega = sin(omega);
  return (sin(s * omega) / sin_omega) * p + (sin(t * omega) / sin_omega) * r;
}

// Generators ---------------------------------------------------------------------------------

/** A value in [lo, hi] on a grid of (hi − lo) 2^(1 − digits), shrinking towards lo. */
template<class F> rc::Gen<F> uniform_real(F lo, F hi) {
  constexpr std::uint64_t steps = std::uint64_t(1) << (std::numeric_limits<F>::digits - 1);
  return rc::gen::map(rc::gen::resize(100, rc::gen::inRange<std::uint64_t>(0, steps + 1)),
                      [lo, hi](std::uint64_t k) -> F { return lo + (hi - lo) * (F(k) / F(steps)); });
}
/** 2^-k times a value in [1, 2), k in [k_lo, k_hi]: a log-uniform magnitude. */
template<class F> rc::Gen<F> log_uniform(int k_lo, int k_hi) {
  return rc::gen::apply([](F m, int k) -> F { return std::ldexp(m, -k); }, uniform_real<F>(1, 2),
                        rc::gen::resize(100, rc::gen::inRange(k_lo, k_hi + 1)));
}
template<class F> rc::Gen<F> either_sign(rc::Gen<F> g) {
  return rc::gen::apply([](F x, bool negative) -> F { return negative ? -x : x; }, std::move(g), rc::gen::arbitrary<bool>());
}

/** An angle: mostly uniform in [−2π, 2π], also 0, ±π, 2π, tiny (2^-60..2^-1) and large (to 10^4). */
template<class F> rc::Gen<F> angle() {
  return rc::gen::weightedOneOf<F>({
      {6, uniform_real<F>(-2 * pi<F>, 2 * pi<F>)},
      {1, rc::gen::element(F(0), pi<F>, -pi<F>, 2 * pi<F>)},
      {1, either_sign(log_uniform<F>(1, 60))},
      {1, uniform_real<F>(F(-1e4), F(1e4))},
  });
}

/** An interpolation parameter in [0, 1]: mostly uniform; also 0, 1/2, 1, 2^-k and 1 − 2^-k. */
template<class F> rc::Gen<F> fraction() {
  constexpr int digits = std::numeric_limits<F>::digits;
  return rc::gen::weightedOneOf<F>({
      {6, uniform_real<F>(0, 1)},
      {1, rc::gen::element(F(0), F(0.5), F(1))},
      {1, log_uniform<F>(1, 60)},
      {1, rc::gen::map(rc::gen::resize(100, rc::gen::inRange(1, digits)), [](int k) -> F { return F(1) - std::ldexp(F(1), -k); })},
  });
}

/** A binary exponent at the ends of F's range: the top 9 binades (a leading component up to
 *  2^1023 in double, so |q| up to 2^1024), or the bottom 70 (components down to denorm_min). */
template<class F> rc::Gen<int> extreme_exponent() {
  constexpr int top = std::numeric_limits<F>::max_exponent - 1;                                  // 1023, 127
  constexpr int bottom = std::numeric_limits<F>::min_exponent - std::numeric_limits<F>::digits;  // -1074, -149
  return rc::gen::weightedOneOf<int>({{1, rc::gen::inRange(top - 8, top + 1)}, {1, rc::gen::inRange(bottom + 1, bottom + 70)}});
}

/** A unit quaternion as programs make them: normalize(q) of a random q, or from_axis_angle. */
template<class F> rc::Gen<quaternion<F>> unit_quaternion() {
  return rc::gen::weightedOneOf<quaternion<F>>({
      {2, rc::gen::map(scaled_quaternion<F>(max_exponent<F>), [](const quaternion<F>& q) { return normalize(q); })},
      {1, rc::gen::apply([](const vec3<F>& axis, F theta) { return hamilton::from_axis_angle(axis, theta); },
                         scaled_vec3<F>(max_exponent<F>), angle<F>())},
  });
}

/** A second unit quaternion for p: an unrelated one, or p turned by an angle from 2^-12 to 2π
 *  about a random axis; either, half the time, negated (the other hemisphere). */
template<class F> rc::Gen<quaternion<F>> partner(const quaternion<F>& p) {
  const rc::Gen<quaternion<F>> turned = rc::gen::apply(
      [p](const vec3<F>& axis, F theta) { return p * hamilton::from_axis_angle(axis, theta); }, scaled_vec3<F>(max_exponent<F>),
      either_sign(rc::gen::map(log_uniform<F>(-2, 12), [](F a) { return a < 2 * pi<F> ? a : 2 * pi<F>; })));
  return rc::gen::apply([](const quaternion<F>& q, bool negate) { return negate ? -q : q; },
                        rc::gen::weightedOneOf<quaternion<F>>({{1, unit_quaternion<F>()}, {2, turned}}), rc::gen::arbitrary<bool>());
}

// Eigen conversions, and long double helpers -------------------------------------------------

template<class F> Eigen::Quaternion<F> to_eigen(const quaternion<F>& q) { return {q.w, q.x, q.y, q.z}; }
template<class F> Eigen::Matrix<F, 3, 1> to_eigen(const vec3<F>& v) { return {v.x, v.y, v.z}; }
template<class F> quaternion<F> from_eigen(const Eigen::Quaternion<F>& q) { return {q.w(), q.x(), q.y(), q.z()}; }
template<class F> vec3<F> from_eigen(const Eigen::Matrix<F, 3, 1>& v) { return {v.x(), v.y(), v.z()}; }

template<class F> L norm_ld(const vec3<F>& v) { return std::sqrt(L(v.x) * L(v.x) + L(v.y) * L(v.y) + L(v.z) * L(v.z)); }
template<class F, std::size_t N> L max_difference(const std::array<F, N>& a, const std::array<F, N>& b) {
  L m = 0;
  for (std::size_t i = 0; i < N; ++i) m = std::fmax(m, std::fabs(L(a[i]) - L(b[i])));
  return m;
}
template<class F> L max_difference(const quaternion<F>& a, const quaternion<F>& b) { return max_difference(components(a), components(b)); }
template<class F> L max_difference(const vec3<F>& a, const vec3<F>& b) { return max_difference(components(a), components(b)); }

/** The angle between unit p and the nearer of ±q in four dimensions, Eigen's θ = acos |p·q|,
 *  as 2 atan2(|p − r|, |p + r|) in long double. */
template<class F> L separation(const quaternion<F>& p, const quaternion<F>& q) {
  const L sign = L(p.w) * q.w + L(p.x) * q.x + L(p.y) * q.y + L(p.z) * q.z < 0 ? -1 : 1;
  const std::array<F, 4> a = components(p), b = components(q);
  L minus = 0, plus = 0;
  for (int i = 0; i < 4; ++i) {
    minus += (L(a[i]) - sign * b[i]) * (L(a[i]) - sign * b[i]);
    plus += (L(a[i]) + sign * b[i]) * (L(a[i]) + sign * b[i]);
  }
  return 2 * std::atan2(std::sqrt(minus), std::sqrt(plus));
}

template<class F> bool same_bits(F a, F b) { return std::signbit(a) == std::signbit(b) && (a == b || (a != a && b != b)); }
template<class F> bool same_bits(const quaternion<F>& a, const quaternion<F>& b) {
  return same_bits(a.w, b.w) && same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

// Against Eigen ------------------------------------------------------------------------------

// from_axis_angle(axis, θ) against Quaternion(AngleAxis(θ, axis.normalized())), the exact value
// being cos(θ/2) + û sin(θ/2) with û = axis/|axis|. θ/2 is exact. w: each library's cos is within
// 1 ulp (at most u below 1). Vector part, relative to |û_i sin|: hamilton's norm(axis) (3
// squares, 2 sums, a square root: gamma(3)/2 + u = 2.5u), a division and a product (2u) and sin
// (1 ulp, 2u): 6.5u; Eigen's normalized() (2.5u + u) then its product and sin (3u): 6.5u.
// Tolerance: 13u + underflow slack, i.e. 6.5 eps, absolute (every component is at most 1): 7 eps.
// Observed: 0.5 eps (double), 1 eps (float).
template<class F> void from_axis_angle_matches_eigen() {
  const vec3<F> axis = *scaled_vec3<F>(max_exponent<F>);
  const F theta = *angle<F>();
  const quaternion<F> h = hamilton::from_axis_angle(axis, theta);
  const Eigen::Matrix<F, 3, 1> unit_axis = to_eigen(axis).normalized();
  const quaternion<F> e = from_eigen<F>(Eigen::Quaternion<F>(Eigen::AngleAxis<F>(theta, unit_axis)));
  RC_LOG() << "axis " << axis << ", angle " << hamilton_test::show_scalar(theta) << "\nhamilton: " << h << "\nEigen:    " << e << '\n';
  const L error = max_difference(h, e);
  worst_cases().record<F>("from_axis_angle vs Eigen, eps", double(error / eps<F>));
  RC_ASSERT(error <= 7 * eps<F> + underflow_slack<F>);
}

// to_axis_angle(q) against AngleAxis(q). The conventions differ: hamilton's angle is
// 2 atan2(|v|, w) in [0, 2π], Eigen's 2 atan2(|v|, |w|) in [0, π] with the axis negated when
// w < 0; so hamilton's (θ, a) is compared as (2π − θ, −a) when w < 0, the same rotation. (With
// v = 0 the axis is a convention, x in both, and only the angles are compared.)
// Angle: |v| is within 2.5u relatively, which moves atan2(|v|, w) by at most |v||w|/|q|² times
// that, 1.25u; atan2 adds 1 ulp (2u·2 for hamilton's results in [π/2, π], 2u for Eigen's in
// [0, π/2]); doubled: hamilton 10.5u, Eigen 6.5u. Tolerance: 17u = 8.5 eps, absolute: 9 eps.
// Axis: v_i / |v|, 3.5u in each library. Tolerance: 7u = 3.5 eps, absolute: 4 eps.
// Observed: angle 2.9 eps (double), 2.5 eps (float); axis 2 eps, 1.5 eps.
template<class F> void to_axis_angle_matches_eigen() {
  const quaternion<F> q = *unit_quaternion<F>();
  const hamilton::axis_angle<F> h = to_axis_angle(q);
  const Eigen::AngleAxis<F> e{to_eigen(q)};
  const bool flip = q.w < 0;
  const L angle = flip ? 2 * std::numbers::pi_v<L> - h.angle : L(h.angle);
  RC_LOG() << "q " << q << "\nhamilton: axis " << h.axis << ", angle " << hamilton_test::show_scalar(h.angle)
           << "\nEigen:    axis " << from_eigen<F>(e.axis()) << ", angle " << hamilton_test::show_scalar(e.angle()) << '\n';
  const L angle_error = std::fabs(angle - L(e.angle()));
  worst_cases().record<F>("to_axis_angle vs Eigen, angle, eps", double(angle_error / eps<F>));
  RC_ASSERT(angle_error <= 9 * eps<F>);
  if (!(q.x == 0 && q.y == 0 && q.z == 0)) {
    const vec3<F> axis = flip ? -h.axis : h.axis;
    const L axis_error = max_difference(axis, from_eigen<F>(e.axis()));
    worst_cases().record<F>("to_axis_angle vs Eigen, axis, eps", double(axis_error / eps<F>));
    RC_ASSERT(axis_error <= 4 * eps<F>);
  }
}

// slerp(p, q, t) against p.slerp(t, q), with p and q at least 10^-3 rad apart (θ = acos |p·q|),
// far from Eigen's switch to a linear blend at |p·q| >= 1 − eps. Eigen, against the exact
// slerp of the same inputs: its p·q is within gamma(4) plus the inputs' distance from unit
// norm (each within 3u) of cos θ: 10u, which moves acos by 10u / sin θ; the coefficients
// sin(tθ)/sin θ change by at most 0.4 sin θ times that (their derivative in θ is below
// 0.4 sin θ for θ in [0, π/2]): 4u; their own roundings (1 − t, a product, sin, sin θ and a
// division) add 7u, so each is within 12u (at most 1); the blend adds 3 roundings on a result of
// norm 1 and components at most 1 each: 12u (|p_i| + |q_i|) + 3u <= 27u. hamilton: 31u (the
// bound of the MPFR comparison below). Tolerance: 58u = 29 eps, absolute: 30 eps.
// Observed: 2 eps (double and float).
template<class F> void slerp_matches_eigen() {
  const quaternion<F> p = *unit_quaternion<F>();
  const quaternion<F> q = *partner(p);
  const F t = *fraction<F>();
  RC_PRE(separation(p, q) >= L(1e-3));
  const quaternion<F> h = slerp(p, q, t);
  const quaternion<F> e = from_eigen<F>(to_eigen(p).slerp(t, to_eigen(q)));
  RC_LOG() << "p " << p << "\nq " << q << "\nt " << hamilton_test::show_scalar(t) << "\nhamilton: " << h << "\nEigen:    " << e << '\n';
  const L error = max_difference(h, e);
  worst_cases().record<F>("slerp vs Eigen, eps", double(error / eps<F>));
  RC_ASSERT(error <= 30 * eps<F>);
}

// rotate(from_axis_angle(axis, θ), v) against AngleAxis(θ, axis.normalized()) * v, which Eigen
// evaluates as toRotationMatrix() * v. hamilton: from_axis_angle's q is within
// √(u² + (6.5u)²) = 6.6u of the exact unit quaternion (see above); the rotation formula
// v + 2w (u × v) + 2 u × (u × v) changes by at most 4.83 |Δq||v| (the norm of its derivative in q
// at |q| = 1), 32u|v|; the formula's own roundings add at most 20u|v| (derived for the MPFR
// comparison below): 52u|v|. Eigen: its axis is within 3.5u per component of û, which moves
// cos θ I + (1 − cos θ) ûûᵀ + sin θ [û]× by 4.24 |Δû| <= 26u; the entries round within 6u each
// (10.4u |v| on a row) and the product adds gamma(3) |v|: 39u|v|. Tolerance: 91u |v| = 45.5 eps |v|:
// 46 eps |v|. Observed: 4.9 eps |v| (double and float).
template<class F> void rotate_from_axis_angle_matches_eigen() {
  const vec3<F> axis = *scaled_vec3<F>(max_exponent<F>);
  const F theta = *angle<F>();
  const vec3<F> v = *scaled_vec3<F>(max_exponent<F>);
  const vec3<F> h = rotate(hamilton::from_axis_angle(axis, theta), v);
  const vec3<F> e = from_eigen<F>(Eigen::Matrix<F, 3, 1>(Eigen::AngleAxis<F>(theta, to_eigen(axis).normalized()) * to_eigen(v)));
  RC_LOG() << "axis " << axis << ", angle " << hamilton_test::show_scalar(theta) << ", v " << v << "\nhamilton: " << h
           << "\nEigen:    " << e << '\n';
  const L error = max_difference(h, e);
  worst_cases().record<F>("rotate(from_axis_angle) vs Eigen AngleAxis * v, eps |v|", double(error / (eps<F> * norm_ld(v))));
  RC_ASSERT(error <= 46 * eps<F> * norm_ld(v) + underflow_slack<F>);
}

// The batch rotate(q, in, out) against its definition, the oracle rotate(q, in[i]) one at a
// time: the same bits (the batch loop may be vectorized; each lane does the same IEEE
// operations), also in place (in and out the same vectors).
template<class F> void batch_rotate_is_elementwise() {
  const quaternion<F> q = *unit_quaternion<F>();
  const std::vector<vec3<F>> in = *rc::gen::container<std::vector<vec3<F>>>(scaled_vec3<F>(max_exponent<F>));
  std::vector<vec3<F>> out(in.size()), in_place = in;
  rotate(q, in, out);
  rotate(q, in_place, in_place);
  for (std::size_t i = 0; i < in.size(); ++i) {
    const vec3<F> one = rotate(q, in[i]);
    RC_LOG() << "q " << q << ", v " << in[i] << "\none at a time: " << one << "\nbatch:        " << out[i] << '\n';
    RC_ASSERT(std::memcmp(&out[i], &one, sizeof one) == 0);
    RC_ASSERT(std::memcmp(&in_place[i], &one, sizeof one) == 0);
  }
}

// Against MPFR -------------------------------------------------------------------------------

// rotate(q, v) against the exact rotation R v by the rotation q represents (q/|q|), for q unit as
// normalize and from_axis_angle make them. The two-cross-product form is, exactly,
// R v + η (R v − v) with η = |q|² − 1 (it is q v q̄ − η v, and q v q̄ = (1 + η) R v), so the bound
// has a term |η (R v − v)_i| that is the input's, not the rounding's; η is computed exactly.
// Rounding, per component, with |w|, |u| <= 1: t = 2 u × v within 4u|u||v| per component; w t
// within 6u|w||u||v|; u × t within 12u|u|²|v| (its own 4u|u|²|v| and 8u|u|²|v| carried from t);
// the two sums 2u (|v| + 2|w||u||v| + 2|u|²|v|): in all (2 + 10|w||u| + 16|u|²) u|v|, at most 19.5u|v|
// on the unit circle |w|² + |u|² = 1. Bound: 20u|v| = 10 eps |v|, plus |η (R v − v)_i|.
// Observed: 6.0 eps |v| (double), 4.7 eps |v| (float) in all; the rounding alone (against the
// exact R v + η (R v − v)) 2.5 and 2.6 eps |v|.
template<class F> void rotate_matches_mpfr() {
  const quaternion<F> q = *unit_quaternion<F>();
  const vec3<F> v = *scaled_vec3<F>(max_exponent<F>);
  const vec3<F> h = rotate(q, v);
  const exact_quaternion eq = exact(q);
  const exact_vec3 ev = exact(v);
  const exact_vec3 r = exact_rotation(eq, ev);
  const real eta = dot(eq, eq) - real(1);
  const real scale = real(eps<F>) * norm(ev);
  RC_LOG() << "q " << q << ", |q|^2 - 1 = " << show(eta) << "\nv " << v << "\nhamilton: " << h << "\nexact:    {" << show(r.x) << ", "
           << show(r.y) << ", " << show(r.z) << "}\n";
  const std::array<F, 3> c = components(h);
  const std::array<real, 3> x = components(r), drift = components(r - ev);
  for (int i = 0; i < 3; ++i) {
    const real error = abs(real(c[i]) - x[i]);
    const real input_part = abs(eta * drift[i]);
    worst_cases().record<F>("rotate vs MPFR, eps |v|", (error / scale).to_double());
    worst_cases().record<F>("rotate vs MPFR, rounding alone, eps |v|", (abs(real(c[i]) - (x[i] + eta * drift[i])) / scale).to_double());
    RC_ASSERT(error <= real(10) * scale + input_part + real(double(underflow_slack<F>)));
  }
}

// normalize(q) against the exact q/|q|, in ulps of each exact component. norm(q) is the square
// root of a sum of four squares (each term rounded once, then three sums: gamma(4) = 4u) whether
// or not it scales by a power of two first (exact), so it is within 2u + u = 3u of |q|; the
// division adds u: each component is within 4u relatively of the exact one, which is below
// 4 ulps (an ulp is at least u times the value). The components of q/|q| here are normal (the
// smallest generated component is 2^-77 of the largest). Bound: 4 ulps.
// Observed: 2.4 ulps (double), 1.9 ulps (float); at the extremes below 2.1 and 2.4 ulps.
template<class F> void check_normalize_against_mpfr(const quaternion<F>& q, const char* name) {
  const quaternion<F> h = normalize(q);
  const exact_quaternion n = exact_normalize(exact(q));
  RC_LOG() << "q " << q << "\nhamilton: " << h << "\nexact:    {" << show(n.w) << ", " << show(n.x) << ", " << show(n.y) << ", "
           << show(n.z) << "}\n";
  const std::array<F, 4> c = components(h);
  const std::array<real, 4> x = components(n);
  for (int i = 0; i < 4; ++i) {
    const double error = ulps(c[i], x[i]);
    worst_cases().record<F>(name, error);
    RC_ASSERT(error <= 4.0);
  }
}
template<class F> void normalize_matches_mpfr() {
  check_normalize_against_mpfr(*scaled_quaternion<F>(is_double<F> ? 1000 : 100), "normalize vs MPFR, 2^-1000..2^1000, ulps");
}
// The same at the ends of the range: |q| from the subnormals (components down to denorm_min)
// to beyond the largest finite value (components up to 2^1023, |q| up to 2^1024), where
// q / norm(q) would divide by a norm rounded to a few bits or by infinity.
template<class F> void normalize_extremes_match_mpfr() {
  const int e = *extreme_exponent<F>();
  const quaternion<F> unit_sized = *scaled_quaternion<F>(0);
  const quaternion<F> q{std::ldexp(unit_sized.w, e), std::ldexp(unit_sized.x, e), std::ldexp(unit_sized.y, e), std::ldexp(unit_sized.z, e)};
  RC_PRE(!(q == quaternion<F>::zero()));
  check_normalize_against_mpfr(q, "normalize vs MPFR, extremes, ulps");
}

// from_axis_angle(axis, θ) against the exact cos(θ/2) + û sin(θ/2), û = axis/|axis|, for axes of
// every magnitude (2^±1000 and both ends of the range, as for normalize), in ulps of each exact
// component. θ/2 is exact; w = cos(θ/2) is within 1 ulp; a vector component is within 6.5u
// relatively (see from_axis_angle_matches_eigen: |axis| 2.5u, division and product 2u, sin 2u),
// which is below 6.5 ulps. Bound: 7 ulps. Observed: w 0.55 ulp, vector part 2.85 ulps (double);
// 0.5 and 2.9 ulps (float).
template<class F> void from_axis_angle_matches_mpfr() {
  const int e = *rc::gen::weightedOneOf<int>({{1, extreme_exponent<F>()}, {1, rc::gen::inRange(is_double<F> ? -1000 : -100, is_double<F> ? 1001 : 101)}});
  const vec3<F> unit_sized = *scaled_vec3<F>(0);
  const vec3<F> axis{std::ldexp(unit_sized.x, e), std::ldexp(unit_sized.y, e), std::ldexp(unit_sized.z, e)};
  RC_PRE(!(axis == vec3<F>{0, 0, 0}));
  const F theta = *angle<F>();
  const quaternion<F> h = hamilton::from_axis_angle(axis, theta);
  const exact_vec3 a = exact(axis);
  const real half = real(theta) / real(2), sin_half = sin(half);
  real cos_half;
  mpfr_cos(cos_half.get(), half.get(), MPFR_RNDN);
  const exact_quaternion x{cos_half, (sin_half / norm(a)) * a.x, (sin_half / norm(a)) * a.y, (sin_half / norm(a)) * a.z};
  RC_LOG() << "axis " << axis << ", angle " << hamilton_test::show_scalar(theta) << "\nhamilton: " << h << "\nexact:    {" << show(x.w)
           << ", " << show(x.x) << ", " << show(x.y) << ", " << show(x.z) << "}\n";
  const std::array<F, 4> c = components(h);
  const std::array<real, 4> xs = components(x);
  for (int i = 0; i < 4; ++i) {
    const double error = ulps(c[i], xs[i]);
    worst_cases().record<F>(i == 0 ? "from_axis_angle vs MPFR, w, ulps" : "from_axis_angle vs MPFR, vector, ulps", error);
    RC_ASSERT(error <= 7.0);
  }
}

// slerp(p, q, t) against the exact slerp of the same inputs (exact_slerp), for unit p and q.
// With r = ±q: |p − r| and |p + r| are each within 4u relatively (a rounded difference, a sum of
// squares 2u, a square root u), which moves Ω = 2 atan2(|p − r|, |p + r|) by at most 8u
// relatively (the relative condition number of atan2 is at most 1 for each operand), atan2's
// ulp adds 2u: 10u. The coefficients sin(tΩ)/sin Ω and sin((1−t)Ω)/sin Ω have relative
// condition at most 1 in Ω, in t and in 1 − t (for Ω <= π/2), so that 10u carries over, and the
// roundings of 1 − t, tΩ, the two sinc (3u each), t·sinc and the division add 10u: 20u. The
// blend p_i c0 + r_i c1 adds 2u, on |p_i| c0 + |r_i| c1 <= c0 + c1 <= 1/cos(Ω/2) <= √2: 31u,
// absolute. The reference uses the true angle between p and r, hamilton's formula an angle that
// differs by (|p| − |r|)²/Ω relatively, whose effect (Ω² times that) is far below an ulp.
// Bound: 31u = 15.5 eps, absolute: 16 eps. Observed: 1.7 eps (double and float).
template<class F> void slerp_matches_mpfr() {
  const quaternion<F> p = *unit_quaternion<F>();
  const quaternion<F> q = *partner(p);
  const F t = *fraction<F>();
  const quaternion<F> h = slerp(p, q, t);
  const quaternion<F> r = dot(p, q) < F(0) ? -q : q;  // hamilton's choice of the shorter arc
  const exact_quaternion ep = exact(p), er = exact(r);
  const exact_quaternion s = exact_slerp(ep, er, exact_angle(ep, er), real(t));
  RC_LOG() << "p " << p << "\nq " << q << "\nt " << hamilton_test::show_scalar(t) << "\nhamilton: " << h << "\nexact:    {" << show(s.w)
           << ", " << show(s.x) << ", " << show(s.y) << ", " << show(s.z) << "}\n";
  const std::array<F, 4> c = components(h);
  const std::array<real, 4> x = components(s);
  for (int i = 0; i < 4; ++i) {
    const double error = (abs(real(c[i]) - x[i]) / real(eps<F>)).to_double();
    worst_cases().record<F>("slerp vs MPFR, eps", error);
    RC_ASSERT(error <= 16.0);
  }
}

// slerp's endpoints, bit for bit: exactly p at t = 0, and at t = 1 exactly q when dot(p, q) >= 0
// and −q when dot(p, q) < 0 (the shorter arc); the oracle is the documented contract.
template<class F> void slerp_endpoints_are_exact() {
  const quaternion<F> p = *unit_quaternion<F>();
  const quaternion<F> q = *partner(p);
  const quaternion<F> far_end = dot(p, q) < F(0) ? -q : q;
  RC_CLASSIFY(dot(p, q) < F(0), "dot(p, q) < 0");
  const quaternion<F> at_0 = slerp(p, q, F(0)), at_1 = slerp(p, q, F(1));
  RC_LOG() << "p " << p << "\nq " << q << "\ndot " << hamilton_test::show_scalar(dot(p, q)) << "\nslerp(p, q, 0) " << at_0
           << "\nslerp(p, q, 1) " << at_1 << '\n';
  RC_ASSERT(same_bits(at_0, p));
  RC_ASSERT(same_bits(at_1, far_end));
}

// Nearly equal and nearly opposite quaternions ------------------------------------------------
//
// For an Ω below 10^-3 the bound of slerp_matches_mpfr tightens: the coefficients then depend on
// Ω only through 1 + O(Ω²), so Ω's error no longer matters, and sinc evaluates to within u of
// 1; c1 = t·sinc(tΩ)/sinc(Ω) is within 4u, c0 (with the rounding of 1 − t) within 5u, and the
// blend adds 2u on |p_i| c0 + |r_i| c1 <= c0 + c1 = 1 + O(Ω²): 7u = 3.5 eps, absolute. Bound:
// 4 eps per component. The norm of the result: the exact slerp's is within max(|p| − 1, |r| − 1)
// of 1 (a convex blend up to O(Ω²)), and the rounding moves it by at most Σ |Δ_i| |s_i| <= 2 · 3.5
// eps. Bound: 7 eps + max(||p| − 1|, ||r| − 1|). Monotone in t: on the grid t = k/16 the exact
// angle from p to the computed slerp strictly increases (and from r strictly decreases; compared
// as cosines, p̂·ŝ and r̂·ŝ, at 256 bits); a step
// is Ω/16 >= 3·10^-10 rad, the rounding moves a point by at most 8 eps ~ 2·10^-15 rad (double;
// in float, Ω/16 ~ 3·10^-5 against 10^-6).
// Observed over the three cases: 1.14 eps from MPFR (double), 1.15 eps (float); | |s| − 1 | 1.6
// eps (double), 1.56 eps (float).

/** What the near cases check, for p, q with r = ±q the nearer: at t = k/16 and at `t_random`. */
template<class F> void check_near_slerp(const quaternion<F>& p, const quaternion<F>& q, F t_random) {
  const quaternion<F> r = dot(p, q) < F(0) ? -q : q;
  const exact_quaternion ep = exact(p), er = exact(r);
  const real omega = exact_angle(ep, er);
  const real input_norm_error = max(abs(norm(ep) - real(1)), abs(norm(er) - real(1)));
  RC_LOG() << "p " << p << "\nq " << q << "\ndot(p, q) " << hamilton_test::show_scalar(dot(p, q)) << " (1 - dot = "
           << hamilton_test::show_scalar(F(1) - dot(p, q)) << "), angle " << show(omega) << '\n';
  const real norm_p = norm(ep), norm_r = norm(er);
  real previous_cos_p(2), previous_cos_r(-2);  // cosines of the angles from p and from r
  for (int k = 0; k <= 17; ++k) {
    const F t = k == 17 ? t_random : F(k) / F(16);
    const quaternion<F> h = slerp(p, q, t);
    const exact_quaternion s = exact_slerp(ep, er, omega, real(t));
    const exact_quaternion eh = exact(h);
    const std::array<F, 4> c = components(h);
    const std::array<real, 4> x = components(s);
    double error = 0;
    bool finite = true;
    for (int i = 0; i < 4; ++i) {
      finite = finite && std::isfinite(c[i]);
      error = std::max(error, (abs(real(c[i]) - x[i]) / real(eps<F>)).to_double());
    }
    const real norm_error = abs(norm(eh) - real(1));
    const bool unit = norm_error <= real(7) * real(eps<F>) + input_norm_error;
    // the angle from p grows and the angle from r shrinks: cos p̂·ŝ falls, r̂·ŝ rises
    const real cos_p = dot(ep, eh) / (norm_p * norm(eh)), cos_r = dot(er, eh) / (norm_r * norm(eh));
    const bool monotone = k > 16 || (cos_p < previous_cos_p && previous_cos_r < cos_r);
    worst_cases().record<F>("near slerp vs MPFR, eps", error);
    worst_cases().record<F>("near slerp |s| - 1, eps", (norm_error / real(eps<F>)).to_double());
    if (!finite || error > 4.0 || !unit || !monotone)  // the log of the failing t only (the others cost time)
      RC_LOG() << "t " << hamilton_test::show_scalar(t) << ": hamilton " << h << "\n    exact {" << show(s.w) << ", " << show(s.x) << ", "
               << show(s.y) << ", " << show(s.z) << "}\n    error " << error << " eps, |s| - 1 = " << show(norm(eh) - real(1))
               << "\n    cos from p " << show(cos_p) << " (before: " << show(previous_cos_p) << "), from r " << show(cos_r)
               << " (before: " << show(previous_cos_r) << ")\n";
    RC_ASSERT(finite);
    RC_ASSERT(error <= 4.0);
    RC_ASSERT(unit);
    RC_ASSERT(monotone);
    if (k <= 16) previous_cos_p = cos_p, previous_cos_r = cos_r;
  }
}

/** 1 − eps: the computed dot product of the near pairs below. */
template<class F> constexpr F one_minus_eps = F(1) - eps<F>;

/** Pairs p, q whose computed dot(p, q) is exactly 1 − eps (1 − 2^-52 in double): p a signed unit
 *  axis e_a and q = ±((1 − eps) e_a + s e_b), s = √(1 − (1 − eps)²) rounded (2^-25.5 in double);
 *  or a random unit p and q = normalize(p + 2^-26 √2 d) for a random unit d orthogonal to p, kept
 *  when its computed dot is exactly 1 − eps. */
template<class F> rc::Gen<std::array<quaternion<F>, 2>> dot_one_minus_eps_pair() {
  const rc::Gen<std::array<quaternion<F>, 2>> axes = rc::gen::apply(
      [](int a, int b_offset, bool negative, bool negative_s) {
        constexpr F w = one_minus_eps<F>;
        const F s = std::sqrt(F(1) - w * w);
        std::array<F, 4> p{}, q{};
        const int b = (a + b_offset) % 4;
        p[a] = negative ? F(-1) : F(1);
        q[a] = negative ? -w : w;
        q[b] = negative_s ? -s : s;
        return std::array<quaternion<F>, 2>{quaternion<F>{p[0], p[1], p[2], p[3]}, quaternion<F>{q[0], q[1], q[2], q[3]}};
      },
      rc::gen::inRange(0, 4), rc::gen::inRange(1, 4), rc::gen::arbitrary<bool>(), rc::gen::arbitrary<bool>());
  const rc::Gen<std::array<quaternion<F>, 2>> random = rc::gen::suchThat(
      rc::gen::apply(
          [](const quaternion<F>& p, const quaternion<F>& g) {
            // d: the part of g orthogonal to p, normalized (a g along p gives {p, p}, which the
            // filter drops); ε² / 2 = eps puts 1 − cos ε at eps.
            const quaternion<F> orthogonal = g - p * dot(p, g);
            if (!(norm(orthogonal) > F(0.25))) return std::array<quaternion<F>, 2>{p, p};
            const F epsilon = std::sqrt(2 * eps<F>);
            return std::array<quaternion<F>, 2>{p, normalize(p + normalize(orthogonal) * epsilon)};
          },
          unit_quaternion<F>(), scaled_quaternion<F>(0)),
      [](const std::array<quaternion<F>, 2>& pq) { return !(pq[0] == pq[1]) && dot(pq[0], pq[1]) == one_minus_eps<F>; });
  return rc::gen::weightedOneOf<std::array<quaternion<F>, 2>>({{1, axes}, {1, random}});
}

template<class F> void slerp_at_dot_one_minus_eps() {
  const auto [p, q] = *dot_one_minus_eps_pair<F>();
  RC_ASSERT(dot(p, q) == one_minus_eps<F>);  // the construction's premise
  check_near_slerp(p, q, *fraction<F>());
}

template<class F> void slerp_at_dot_minus_one_plus_eps() {
  const auto [p, q] = *dot_one_minus_eps_pair<F>();
  RC_ASSERT(dot(p, -q) == -one_minus_eps<F>);  // the construction's premise
  check_near_slerp(p, -q, *fraction<F>());
}

// p and p turned by 10^-8 rad about a random axis (double only: in float such quaternions are
// equal or a few ulps apart), also with the turned one negated.
void slerp_of_rotations_1e_8_apart() {
  const quaternion<double> p = *unit_quaternion<double>();
  const vec3<double> axis = *scaled_vec3<double>(max_exponent<double>);
  const bool negate = *rc::gen::arbitrary<bool>();
  const quaternion<double> turned = p * hamilton::from_axis_angle(axis, 1e-8);
  const quaternion<double> q = negate ? -turned : turned;
  // The construction's premise: the rotations are 10^-8 rad apart (the quaternions half that)
  const double apart = 2 * exact_angle(exact(p), exact(turned)).to_double();
  RC_LOG() << "rotations " << hamilton_test::show_scalar(apart) << " rad apart\n";
  RC_ASSERT(std::fabs(apart - 1e-8) <= 1e-14);
  check_near_slerp(p, q, *fraction<double>());
}

}  // namespace

// One ctest test each; the name says the oracle and the bound.
#define HAMILTON_ROTATION_PROPERTY(name, body)                             \
  TEST_CASE(name " (double)") { rc::prop(name " (double)", body<double>); } \
  TEST_CASE(name " (float)") { rc::prop(name " (float)", body<float>); }

HAMILTON_ROTATION_PROPERTY("from_axis_angle(axis, θ) == Eigen Quaternion(AngleAxis(θ, axis.normalized())) within 7 eps",
                           from_axis_angle_matches_eigen)
HAMILTON_ROTATION_PROPERTY("to_axis_angle(q) == Eigen AngleAxis(q), as the same rotation, within 9 eps (angle) and 4 eps (axis)",
                           to_axis_angle_matches_eigen)
HAMILTON_ROTATION_PROPERTY("slerp(p, q, t) == Eigen p.slerp(t, q) within 30 eps, p and q at least 1e-3 rad apart",
                           slerp_matches_eigen)
HAMILTON_ROTATION_PROPERTY("rotate(from_axis_angle(axis, θ), v) == Eigen AngleAxis(θ, axis.normalized()) * v within 46 eps |v|",
                           rotate_from_axis_angle_matches_eigen)
HAMILTON_ROTATION_PROPERTY("rotate(q, in, out) == rotate(q, in[i]) for every i, bit for bit, also in place",
                           batch_rotate_is_elementwise)
HAMILTON_ROTATION_PROPERTY("rotate(unit q, v) == exact rotation by q/|q| (MPFR) within 10 eps |v| + |(|q|^2 - 1)(Rv - v)|",
                           rotate_matches_mpfr)
HAMILTON_ROTATION_PROPERTY("normalize(q) == exact q/|q| (MPFR) within 4 ulps, |q| from 2^-1000 to 2^1000", normalize_matches_mpfr)
HAMILTON_ROTATION_PROPERTY("normalize(q) == exact q/|q| (MPFR) within 4 ulps, |q| subnormal or beyond the largest finite value",
                           normalize_extremes_match_mpfr)
HAMILTON_ROTATION_PROPERTY("from_axis_angle(axis, θ) == exact cos(θ/2) + û sin(θ/2) (MPFR) within 7 ulps, |axis| from subnormal to 2^1024",
                           from_axis_angle_matches_mpfr)
HAMILTON_ROTATION_PROPERTY("slerp(p, q, t) == exact slerp of the same inputs (MPFR) within 16 eps", slerp_matches_mpfr)
HAMILTON_ROTATION_PROPERTY("slerp(p, q, 0) == p and slerp(p, q, 1) == (dot(p, q) >= 0 ? q : -q) bit for bit",
                           slerp_endpoints_are_exact)
HAMILTON_ROTATION_PROPERTY("slerp at dot(p, q) == 1 - eps: finite, unit within 7 eps, within 4 eps of MPFR, monotone in t",
                           slerp_at_dot_one_minus_eps)
HAMILTON_ROTATION_PROPERTY("slerp at dot(p, q) == -1 + eps: finite, unit within 7 eps, within 4 eps of MPFR, monotone in t",
                           slerp_at_dot_minus_one_plus_eps)
TEST_CASE("slerp of rotations 1e-8 rad apart: finite, unit within 7 eps, within 4 eps of MPFR, monotone in t (double)") {
  rc::prop("slerp of rotations 1e-8 rad apart (double)", slerp_of_rotations_1e_8_apart);
}

// Division: p / q = p q̄ / |q|², against MPFR ------------------------------------------------
// Oracle: the exact quotient p q̄ / |q|² at 256 bits (the products and sums of two 53-bit
// numbers are exact there; the one division rounds at 2^-256). Bound, derived: with s = q 2^k
// and t = p 2^j scaled exactly, each part of t s̄ is a sum of 4 products rounded with an error of
// at most γ4 Σ|t_a s_b| ≤ γ4 |t| |s| (Cauchy–Schwarz), |s|² has a relative error of at most γ4,
// and the division adds u: |computed − exact| ≤ (2 γ4 + u) |p|/|q| ≈ 9u = 4.5 eps times |p/q|
// a part (quaternions; complex numbers: 2 γ2 + u = 2.5 eps). Cancelling inputs (q near p, near
// −p, or a part of the quotient near 0) are where p * inverse(q) rounds the inverse first and
// loses more; Boost.Math's (4, 5, 7, 8) / (5 + 6i) is one.
namespace {
template<class F> rc::Gen<quaternion<F>> near(const quaternion<F>& p) {
  return rc::gen::map(rc::gen::inRange(-1000, 1000), [p](int d) -> quaternion<F> {
    const F e = F(d) * eps<F>;
    return {p.w * (1 + e), p.x * (1 - e), p.y, p.z * (1 + 2 * e)};
  });
}
template<class F> double quotient_error_in_eps(const quaternion<F>& p, const quaternion<F>& q) {
  const exact_quaternion a = exact(p), b = exact(q);
  const real n = dot(b, b);
  // p q̄, with q̄ = (b.w, −b.x, −b.y, −b.z)
  const exact_quaternion r{a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z, a.x * b.w - a.w * b.x - a.y * b.z + a.z * b.y,
                           a.x * b.z - a.w * b.y + a.y * b.w - a.z * b.x, a.y * b.x - a.w * b.z - a.x * b.y + a.z * b.w};
  const exact_quaternion exact_quotient = (real(1) / n) * r;
  const quaternion<F> c = p / q;
  const real size = norm(exact_quotient) * real(eps<F>);
  double worst = 0;
  const std::array<F, 4> got = components(c);
  const std::array<real, 4> want = components(exact_quotient);
  for (int i = 0; i < 4; ++i)
    if (!is_zero(abs(real(got[i]) - want[i]))) worst = std::max(worst, (abs(real(got[i]) - want[i]) / size).to_double());
  return worst;
}
template<class F> void division_is_within_its_bound() {
  const quaternion<F> p = *scaled_quaternion<F>(max_exponent<F> / 2);
  const int kind = *rc::gen::inRange(0, 3);
  const quaternion<F> q = kind == 0 ? *scaled_quaternion<F>(max_exponent<F> / 2) : kind == 1 ? *near(p) : -*near(p);
  RC_CLASSIFY(kind == 0, "independent");
  RC_CLASSIFY(kind != 0, "cancelling: q near ±p");
  const double e = quotient_error_in_eps(p, q);
  RC_LOG() << "error " << e << " eps of |p/q|\n";
  RC_ASSERT(e <= 4.5);
}
}  // namespace

TEST_CASE("p / q is within 4.5 eps |p/q| a component of the exact quotient, in MPFR (double)") {
  rc::prop("p / q against MPFR (double)", division_is_within_its_bound<double>);
}
TEST_CASE("p / q is within 4.5 eps |p/q| a component of the exact quotient, in MPFR (float)") {
  rc::prop("p / q against MPFR (float)", division_is_within_its_bound<float>);
}
TEST_CASE("Boost.Math's (4 + 5i + 7j + 8k) / (5 + 6i) is correctly rounded a component, and well within the bound") {
  const quaternion<double> p{4, 5, 7, 8}, q{5, 6, 0, 0};
  CHECK(p / q == quaternion<double>{50.0 / 61, 1.0 / 61, -13.0 / 61, 82.0 / 61});
  CHECK(quotient_error_in_eps(p, q) <= 0.5);
  const quaternion<float> pf{4, 5, 7, 8}, qf{5, 6, 0, 0};
  CHECK(pf / qf == quaternion<float>{50.0f / 61, 1.0f / 61, -13.0f / 61, 82.0f / 61});
}
TEST_CASE("complex a / b is within 2.5 eps |a/b| a part of the exact quotient, in MPFR") {
  rc::prop("a / b against MPFR (double)", [] {
    const quaternion<double> p = *scaled_quaternion<double>(150), q = *scaled_quaternion<double>(150);
    const hamilton::complex<double> a{p.w, p.x}, b{q.w, q.x};
    if (b == 0.0) return;
    const real n = real(b.re) * real(b.re) + real(b.im) * real(b.im);
    const real re = (real(a.re) * real(b.re) + real(a.im) * real(b.im)) / n;
    const real im = (real(a.im) * real(b.re) - real(a.re) * real(b.im)) / n;
    const hamilton::complex<double> c = a / b;
    const real size = sqrt(re * re + im * im) * real(eps<double>);
    RC_ASSERT(abs(real(c.re) - re) <= real(2.5) * size);
    RC_ASSERT(abs(real(c.im) - im) <= real(2.5) * size);
  });
}
TEST_CASE("p / q of integer-valued quaternions is correctly rounded a component, as one division of exact values") {
  // With |components| < 2^20 the parts of p q̄ and |q|² are exact in double, so the quotient's
  // parts are exact values divided once: correctly rounded (within 0.5 ulp of each part, however
  // small the part). p * inverse(q), which rounds q's inverse first, is not (Boost.Math's case).
  rc::prop("integer-valued p / q against MPFR, per part", [] {
    const auto c = rc::gen::map(hamilton_test::centered(1 << 20), [](std::int64_t v) { return double(v); });
    const quaternion<double> p{*c, *c, *c, *c};
    const quaternion<double> q = *rc::gen::suchThat(rc::gen::construct<quaternion<double>>(c, c, c, c),
                                                    [](const quaternion<double>& x) { return !(x == 0.0); });
    const exact_quaternion a = exact(p), b = exact(q);
    const real n = dot(b, b);
    const std::array<real, 4> want{(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z) / n,
                                   (a.x * b.w - a.w * b.x - a.y * b.z + a.z * b.y) / n,
                                   (a.x * b.z - a.w * b.y + a.y * b.w - a.z * b.x) / n,
                                   (a.y * b.x - a.w * b.z - a.x * b.y + a.z * b.w) / n};
    const std::array<double, 4> got = components(p / q);
    for (int i = 0; i < 4; ++i) RC_ASSERT(ulps(got[std::size_t(i)], want[std::size_t(i)]) <= 0.5);
  });
}
