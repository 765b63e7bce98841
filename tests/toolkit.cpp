// tests/toolkit.cpp: the rotation toolkit (from_matrix, Euler angles, from_two_vectors, look_at,
// rotation vectors, integrate, swing_twist, random rotations), in
// double and in float, against two oracles:
//  - long double (a 64-bit significand on x86-64: 11 bits beyond double, 40 beyond float), which
//    computes the exact construction of the SAME floating-point inputs to far below the bounds;
//  - Eigen 3.4 (Quaternion(Matrix3), setFromTwoVectors, AngleAxis): both libraries approximate the same
//    exact value, so a tolerance is the sum of two error bounds.
// Notation as in rotations.cpp: u = eps/2 is the unit roundoff of the type under test, and an
// error is stated in eps times the scale of the result (1 for a unit quaternion, θ for a rotation
// vector of angle θ). Each bound is derived beside its property, with the worst value observed
// over 10^4 cases with GCC 12 and Clang 16 on x86-64 (HAMILTON_TEST_WORST=1 prints them).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <rapidcheck/catch.h>

#include <hamilton/axis_angle.hpp>
#include <hamilton/constructions.hpp>
#include <hamilton/euler.hpp>
#include <hamilton/from_matrix.hpp>
#include <hamilton/interpolation.hpp>
#include <hamilton/motion.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/random.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/rotation_vector.hpp>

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

static_assert(std::numeric_limits<L>::digits >= 64, "the oracle needs an extended long double");

template<class F> constexpr bool is_double = std::numeric_limits<F>::digits > 24;
template<class F> constexpr L eps = L(std::numeric_limits<F>::epsilon());
// The widest binary exponent of a generated vector: every |v|² finite in long double, and for
// the Eigen comparisons (max_eigen_exponent, as in eigen.cpp) finite and normal in F.
template<class F> constexpr int max_exponent = is_double<F> ? 1000 : 120;
template<class F> constexpr int max_eigen_exponent = is_double<F> ? 332 : 49;

// Long double helpers ------------------------------------------------------------------------

struct vl {
  L x, y, z;
};
struct ql {
  L w, x, y, z;
};
template<class F> vl widen(const vec3<F>& v) { return {v.x, v.y, v.z}; }
template<class F> ql widen(const quaternion<F>& q) { return {q.w, q.x, q.y, q.z}; }
L dot(const vl& a, const vl& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
vl cross(const vl& a, const vl& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
vl operator-(const vl& a, const vl& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
vl operator*(const vl& a, L s) { return {a.x * s, a.y * s, a.z * s}; }
L length_of(const vl& a) { return std::sqrt(dot(a, a)); }
L length_of(const ql& q) { return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z); }
vl unit(const vl& a) { return a * (1 / length_of(a)); }
vl vec(const ql& q) { return {q.x, q.y, q.z}; }
ql product(const ql& p, const ql& q) {
  return {p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z, p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
          p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x, p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w};
}
ql conjugate(const ql& q) { return {q.w, -q.x, -q.y, -q.z}; }
/** q v q̄ / |q|², the rotation of v by q/|q|. */
vl rotated(const ql& q, const vl& v) {
  const ql r = product(product(q, {0, v.x, v.y, v.z}), conjugate(q));
  const L n = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  return {r.x / n, r.y / n, r.z / n};
}
L distance(const vl& a, const vl& b) { return length_of(a - b); }
L distance(const ql& a, const ql& b) { return length_of(ql{a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z}); }
/** The distance of p from the nearer of ±q. */
L rotation_distance(const ql& p, const ql& q) { return std::fmin(distance(p, q), distance(p, ql{-q.w, -q.x, -q.y, -q.z})); }

// Generators ---------------------------------------------------------------------------------

/** A second vector for u: an unrelated one, or ±u scaled by a power of two and turned off its
 *  direction by a perturbation of relative size 2^-k, k in [1, 64] (nearly parallel, nearly
 *  opposite), or exactly ±u times 2^j (parallel, opposite). */
template<class F> rc::Gen<vec3<F>> partner(const vec3<F>& u, int exponent) {
  const rc::Gen<vec3<F>> unrelated = scaled_vec3<F>(exponent);
  const rc::Gen<vec3<F>> near = rc::gen::apply(
      [u](bool opposite, int j, int k, const vec3<F>& direction) {
        const F s = std::ldexp(F(opposite ? -1 : 1), j), m = std::ldexp(F(1), -k);
        const vec3<F> d = hamilton::normalize(direction);
        const F n = F(std::sqrt(L(u.x) * u.x + L(u.y) * u.y + L(u.z) * u.z));  // |u|
        return vec3<F>{F(u.x * s + d.x * n * m * s), F(u.y * s + d.y * n * m * s), F(u.z * s + d.z * n * m * s)};
      },
      rc::gen::arbitrary<bool>(), rc::gen::inRange(-8, 9), rc::gen::inRange(1, 65), scaled_vec3<F>(0));
  const rc::Gen<vec3<F>> aligned = rc::gen::apply(
      [u](bool opposite, int j) {
        const F s = std::ldexp(F(opposite ? -1 : 1), j);
        return vec3<F>{u.x * s, u.y * s, u.z * s};
      },
      rc::gen::arbitrary<bool>(), rc::gen::inRange(-8, 9));
  return rc::gen::weightedOneOf<vec3<F>>({{2, unrelated}, {3, near}, {1, aligned}});
}

/** A rotation vector: a direction times a magnitude (1 + f) 2^e, e uniform in [-60, 1] (angles
 *  from 1e-18 to 4 rad, past π). */
template<class F> rc::Gen<vec3<F>> rotation_vector() {
  return rc::gen::apply(
      [](const vec3<F>& d, int e, F fraction) {
        const vec3<F> u = hamilton::normalize(d);
        const F m = std::ldexp(F(1) + fraction, e);
        return vec3<F>{u.x * m, u.y * m, u.z * m};
      },
      scaled_vec3<F>(0), rc::gen::inRange(-60, 2), rc::gen::map(rc::gen::inRange(0, 1 << 20), [](int k) { return F(k) / F(1 << 20); }));
}

/** A unit quaternion: normalize of a random one, or a rotation vector's (near the identity too). */
template<class F> rc::Gen<quaternion<F>> unit_quaternion() {
  return rc::gen::weightedOneOf<quaternion<F>>({
      {2, rc::gen::map(scaled_quaternion<F>(max_eigen_exponent<F>), [](const quaternion<F>& q) { return hamilton::normalize(q); })},
      {1, rc::gen::apply([](const vec3<F>& r, bool negate) { return negate ? -from_rotation_vector(r) : from_rotation_vector(r); },
                         rotation_vector<F>(), rc::gen::arbitrary<bool>())},
  });
}

// from_matrix --------------------------------------------------------------------------------

/** A unit quaternion near a half turn too: from_rotation_vector of π − 2^-k about a random axis. */
template<class F> rc::Gen<quaternion<F>> any_rotation() {
  return rc::gen::weightedOneOf<quaternion<F>>({
      {3, unit_quaternion<F>()},
      {1, rc::gen::apply([](const vec3<F>& d, int k) {
                           const vec3<F> u = hamilton::normalize(d);
                           const F a = std::numbers::pi_v<F> - std::ldexp(F(1), -k);
                           return from_rotation_vector(vec3<F>{u.x * a, u.y * a, u.z * a});
                         },
                         scaled_vec3<F>(0), rc::gen::inRange(2, is_double<F> ? 52 : 23))},
  });
}

// from_matrix(to_matrix(q)) == ±q, the oracle q itself. to_matrix's entries are within 2 eps
// (rotations.cpp), a drift Shepperd turns into at most about 3 eps on the quaternion (1 + tr or
// 1 + 2r_ii − tr to 6 eps relatively, at least 1, its root and half: 3u; the off-diagonal
// differences 4 eps over 4 × at least 1/2: 2 eps; the division and product 2u), and a
// Newton–Schulz step, where the defect exceeds 4 eps, another eps or two. Tolerance 8 eps; w >= 0.
// Observed: 2.9 eps (double), 2.8 eps (float).
template<class F> void from_matrix_inverts_to_matrix() {
  const quaternion<F> q = *any_rotation<F>();
  const quaternion<F> back = from_matrix(to_matrix(q));
  RC_LOG() << "q " << q << "\nfrom_matrix(to_matrix(q)) " << back << '\n';
  const L error = rotation_distance(widen(back), widen(q));
  worst_cases().record<F>("from_matrix(to_matrix(q)) - (±q), eps", double(error / eps<F>));
  RC_ASSERT(error <= 8 * eps<F>);
  RC_ASSERT(back.w >= 0);
}

// Against Eigen's Quaternion(Matrix3) (Shepperd's method too) on the same orthogonal matrix: both
// within about 3 eps of its quaternion (above); tolerance 8 eps, as ±. Observed: 3.6 eps (double),
// 4.2 eps (float).
template<class F> void from_matrix_matches_eigen() {
  const quaternion<F> q = *any_rotation<F>();
  const hamilton::mat3<F> m = to_matrix(q);
  Eigen::Matrix<F, 3, 3> em;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) em(i, j) = m.m[i][j];
  const Eigen::Quaternion<F> e(em);
  const quaternion<F> h = from_matrix(m);
  RC_LOG() << "m " << m << "\nhamilton: " << h << "\nEigen:    " << e.w() << ' ' << e.x() << ' ' << e.y() << ' ' << e.z() << '\n';
  const L error = rotation_distance(widen(h), ql{e.w(), e.x(), e.y(), e.z()});
  worst_cases().record<F>("from_matrix vs Eigen Quaternion(Matrix3), eps", double(error / eps<F>));
  RC_ASSERT(error <= 8 * eps<F>);
}

// A drifted matrix M = R S, R = to_matrix(q) and S = I + E with E symmetric, |E_ij| <= 2^-k
// (k from 4, which keeps mᵀm − I's rows below 1/2, to the precision: a sensor's drift down to
// round-off): M's orthogonal polar factor is
// R exactly (M = R S, S symmetric positive definite), so from_matrix(M) is ±q but for rounding:
// R's 2 eps, the product's 3u relative on entries of size about 1, which move the polar factor
// by about as much (S is well conditioned), and each Newton–Schulz step's few eps. Tolerance
// 16 eps. Also, the nearest rotation matrix is R within the same 16 eps, entrywise.
// Observed: 3.8 eps (double), 2.9 eps (float); the matrix 5.5 eps, 6 eps.
template<class F> void from_matrix_of_a_drifted_matrix_is_its_nearest_rotation() {
  const quaternion<F> q = *any_rotation<F>();
  const int k = *rc::gen::inRange(4, std::numeric_limits<F>::digits);
  const F size = std::ldexp(F(1), -k);
  F e[6];
  for (F& x : e) x = size * *rc::gen::map(rc::gen::inRange(-1024, 1025), [](int n) { return F(n) / F(1024); });
  const hamilton::mat3<F> s{{{F(1) + e[0], e[1], e[2]}, {e[1], F(1) + e[3], e[4]}, {e[2], e[4], F(1) + e[5]}}};
  const hamilton::mat3<F> r = to_matrix(q), m = r * s;
  const quaternion<F> h = from_matrix(m);
  const hamilton::mat3<F> n = nearest_rotation(m);
  RC_LOG() << "q " << q << ", drift 2^-" << k << "\nm " << m << "\nfrom_matrix(m) " << h << '\n';
  const L error = rotation_distance(widen(h), widen(q));
  L matrix_error = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) matrix_error = std::fmax(matrix_error, std::fabs(L(n.m[i][j]) - L(r.m[i][j])));
  worst_cases().record<F>("from_matrix(R S) - (±q), eps", double(error / eps<F>));
  worst_cases().record<F>("nearest_rotation(R S) - R, eps", double(matrix_error / eps<F>));
  RC_ASSERT(error <= 16 * eps<F>);
  RC_ASSERT(matrix_error <= 16 * eps<F>);
  RC_ASSERT(try_from_matrix(m).has_value());
}

// Every matrix try_from_matrix accepts gives a unit quaternion and an orthogonal nearest_rotation:
// m = R diag(σ) V with σ² anywhere in the accepted [1/2, 3/2] (the ends included, where Newton–Schulz
// needs its most steps, 6) and R, V rotations, so that mᵀm − I = Vᵀ (diag(σ²) − I) V has rows
// summing to at most 1/2 only for some V: the others are refused, and then checked as refused.
// The oracle for the accepted: |q| = 1 within 4 eps, and nearest_rotation(m)'s defect within 8 eps
// (to_matrix-like rounding of its entries). Observed: |q| 0.75 eps (double), 0.99 eps (float);
// defect 4.1 and 4.0 eps.
template<class F> void from_matrix_of_every_accepted_matrix_is_unit() {
  const hamilton::mat3<F> r = to_matrix(*unit_quaternion<F>()), v = to_matrix(*unit_quaternion<F>());
  F sigma[3];
  for (F& x : sigma) {
    const int end = *rc::gen::inRange(0, 3);  // near 1/2, near 3/2, anywhere between
    const F u = F(*rc::gen::inRange(0, 1 << 20)) / F(1 << 20);
    x = std::sqrt(end == 0 ? F(0.5) + u * F(0x1p-20) : end == 1 ? F(1.5) - u * F(0x1p-20) : F(0.5) + u);
  }
  const hamilton::mat3<F> m = r * hamilton::mat3<F>{{{sigma[0], F(0), F(0)}, {F(0), sigma[1], F(0)}, {F(0), F(0), sigma[2]}}} * v;
  const std::optional<quaternion<F>> q = try_from_matrix(m);
  RC_CLASSIFY(q.has_value(), "accepted");
  if (!q) return;
  const hamilton::mat3<F> n = nearest_rotation(m);
  L defect = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      L d = 0;
      for (int k = 0; k < 3; ++k) d += L(n.m[k][i]) * n.m[k][j];
      defect = std::fmax(defect, std::fabs(d - (i == j ? 1 : 0)));
    }
  RC_LOG() << "m " << m << "\nq " << *q << '\n';
  worst_cases().record<F>("from_matrix of an accepted matrix: |q| - 1, eps", double(std::fabs(length_of(widen(*q)) - 1) / eps<F>));
  worst_cases().record<F>("nearest_rotation of an accepted matrix: defect, eps", double(defect / eps<F>));
  RC_ASSERT(std::fabs(length_of(widen(*q)) - 1) <= 4 * eps<F>);
  RC_ASSERT(defect <= 8 * eps<F>);
}

// try_from_matrix refuses what is not near a rotation (det <= 0, or a row of mᵀm − I summing to
// more than 1/2), the oracle being that definition evaluated in long double: reflections −R, scaled
// rotations c R with c² − 1 beyond ±1/2, a column stretched, singular matrices; and it is
// from_matrix, bit for bit, on what it accepts.
template<class F> void try_from_matrix_refuses_what_is_not_a_rotation() {
  const hamilton::mat3<F> r = to_matrix(*unit_quaternion<F>());
  const int kind = *rc::gen::inRange(0, 4);
  const F c = *rc::gen::element(F(0.5), F(0.75), F(1.125), F(1.25), F(1.5), F(2));
  hamilton::mat3<F> m = r;
  if (kind == 0) m = r * F(-1);                                        // a reflection
  if (kind == 1) m = r * c;                                            // scaled
  if (kind == 2) for (int i = 0; i < 3; ++i) m.m[i][0] = r.m[i][0] * c;  // one column stretched
  if (kind == 3) for (int i = 0; i < 3; ++i) m.m[i][2] = m.m[i][0];      // singular: two equal columns
  L defect = 0;  // the largest row sum of |mᵀm − I|
  for (int i = 0; i < 3; ++i) {
    L row = 0;
    for (int j = 0; j < 3; ++j) {
      L d = 0;
      for (int k = 0; k < 3; ++k) d += L(m.m[k][i]) * m.m[k][j];
      row += std::fabs(d - (i == j ? 1 : 0));
    }
    defect = std::fmax(defect, row);
  }
  const L det = L(m.m[0][0]) * (L(m.m[1][1]) * m.m[2][2] - L(m.m[1][2]) * m.m[2][1]) -
                L(m.m[0][1]) * (L(m.m[1][0]) * m.m[2][2] - L(m.m[1][2]) * m.m[2][0]) +
                L(m.m[0][2]) * (L(m.m[1][0]) * m.m[2][1] - L(m.m[1][1]) * m.m[2][0]);
  RC_PRE((std::fabs(defect - L(0.5)) > L(0.01) && std::fabs(det) > L(0.01)) || kind == 3);  // away from the boundary
  const bool near = defect <= L(0.5) && det > 0;
  const std::optional<quaternion<F>> t = try_from_matrix(m);
  RC_LOG() << "kind " << kind << ", c " << c << ", defect " << double(defect) << ", det " << double(det) << '\n';
  RC_ASSERT(t.has_value() == near);
  if (near) {
    const quaternion<F> f = from_matrix(m);
    RC_ASSERT(t->w == f.w && t->x == f.x && t->y == f.y && t->z == f.z);
  }
}

// Euler angles -------------------------------------------------------------------------------

rc::Gen<hamilton::euler_sequence> any_sequence() {
  return rc::gen::map(rc::gen::inRange(0, 24), [](int n) { return hamilton::euler_sequence::all()[std::size_t(n)]; });
}
/** Angles in the sequence's canonical ranges, the middle one at least 2^-k from its ends
 *  (k in [1, 30]) in one case of three, else uniform. */
template<class F> rc::Gen<vec3<F>> canonical_angles(hamilton::euler_sequence seq) {
  const F pi = std::numbers::pi_v<F>;
  return rc::gen::apply(
      [seq, pi](F u1, F u2, F u3, int k, bool near_end, bool which_end) {
        const F lo = seq.proper() ? F(0) : -pi / 2, hi = seq.proper() ? pi : pi / 2;
        const F middle = near_end ? (which_end ? hi - std::ldexp(u2 + F(1), -k) : lo + std::ldexp(u2 + F(1), -k))
                                  : lo + (hi - lo) * (u2 + F(1)) / F(2);
        return vec3<F>{pi * u1, middle, pi * u3};
      },
      rc::gen::map(rc::gen::inRange(-(1 << 20), (1 << 20) + 1), [](int n) { return F(n) / F(1 << 20); }),
      rc::gen::map(rc::gen::inRange(-(1 << 20), (1 << 20) + 1), [](int n) { return F(n) / F(1 << 20); }),
      rc::gen::map(rc::gen::inRange(-(1 << 20), (1 << 20) + 1), [](int n) { return F(n) / F(1 << 20); }),
      rc::gen::inRange(1, 31), rc::gen::weightedOneOf<bool>({{2, rc::gen::just(false)}, {1, rc::gen::just(true)}}),
      rc::gen::arbitrary<bool>());
}

// from_euler(seq, angles) against Eigen's AngleAxis products: intrinsic "IJK" is
// AngleAxis(a, e_i) * AngleAxis(b, e_j) * AngleAxis(c, e_k), extrinsic the reverse product. Each
// elementary rotation within 1 ulp per component in both (θ/2 exact, cos and sin), two products of
// 4u + 2u each on unit factors: 13u each library, 26u = 13 eps; tolerance 14 eps.
// Observed: 2.1 eps (double), 2.0 eps (float).
template<class F> void from_euler_matches_eigen() {
  const hamilton::euler_sequence seq = *any_sequence();
  const vec3<F> a = *canonical_angles<F>(seq);
  const quaternion<F> h = from_euler(seq, a);
  auto unit = [](int n) { return Eigen::Matrix<F, 3, 1>::Unit(n); };
  const Eigen::AngleAxis<F> r1(a.x, unit(seq.axis(0))), r2(a.y, unit(seq.axis(1))), r3(a.z, unit(seq.axis(2)));
  const Eigen::Quaternion<F> e = seq.intrinsic() ? Eigen::Quaternion<F>(r1) * Eigen::Quaternion<F>(r2) * Eigen::Quaternion<F>(r3)
                                                 : Eigen::Quaternion<F>(r3) * Eigen::Quaternion<F>(r2) * Eigen::Quaternion<F>(r1);
  RC_LOG() << seq.name() << ' ' << a << "\nhamilton: " << h << "\nEigen:    " << e.w() << ' ' << e.x() << ' ' << e.y() << ' ' << e.z() << '\n';
  const L error = rotation_distance(widen(h), ql{e.w(), e.x(), e.y(), e.z()});
  worst_cases().record<F>("from_euler vs Eigen AngleAxis products, eps", double(error / eps<F>));
  RC_ASSERT(error <= 14 * eps<F>);
}

// to_euler(seq, q), in every sequence and for any q (near gimbal lock too): the angles in the
// canonical ranges, the third 0 where gimbal_lock is set, and from_euler of them ±q again, the
// oracle being q. The error: to_euler's angles are not accurate where they are ill-conditioned
// (near gimbal lock), but they are consistent: the half sum and half difference atan2(b, a) and
// atan2(−d, c) are each within an ulp or two of the angle of the rounded (a, b) and (c, d), whose
// own errors (a few u of |q|) move the rebuilt quaternion by that much: with from_euler's 13u,
// about 20u = 10 eps; at gimbal lock the dropped term is below 2 eps. Tolerance 12 eps.
// Observed: 3.7 eps (double), 3.3 eps (float).
template<class F> void to_euler_round_trips() {
  const hamilton::euler_sequence seq = *any_sequence();
  const bool from_angles = *rc::gen::arbitrary<bool>();
  const quaternion<F> q = from_angles ? from_euler(seq, *canonical_angles<F>(seq)) : *any_rotation<F>();
  const hamilton::euler_angles<F> e = to_euler(seq, q);
  const F pi = std::numbers::pi_v<F>;
  RC_LOG() << seq.name() << " q " << q << "\nangles " << e.angles << (e.gimbal_lock ? " (gimbal lock)" : "") << '\n';
  RC_ASSERT(std::fabs(e.angles.x) <= pi);
  RC_ASSERT(std::fabs(e.angles.z) <= pi);
  if (seq.proper()) RC_ASSERT(e.angles.y >= 0 && e.angles.y <= pi);
  else RC_ASSERT(std::fabs(e.angles.y) <= pi / 2);
  if (e.gimbal_lock) RC_ASSERT(e.angles.z == 0);
  const hamilton::euler_angles<F> negated = to_euler(seq, -q);  // q and −q: the same angles, bit for bit
  RC_ASSERT(negated.angles == e.angles);
  RC_ASSERT(negated.gimbal_lock == e.gimbal_lock);
  const L error = rotation_distance(widen(from_euler(seq, e.angles)), widen(q));
  worst_cases().record<F>("from_euler(to_euler(q)) - (±q), eps", double(error / eps<F>));
  RC_ASSERT(error <= 12 * eps<F>);
}

// to_euler(seq, from_euler(seq, a)) == a for canonical angles whose middle is d >= 2^-30 (and 16 eps)
// from its ends (where the angles are unique; gimbal lock is within about 4 eps of them): the first and third are ill-conditioned by 1/sin d (their
// half sum and half difference are atan2 of terms of size cos and sin of the half middle angle),
// the middle one is not. Tolerance: 16 eps / sin d for the first and third (from_euler's 13u on
// the quaternion, over the smaller of |(a, b)| and |(c, d)|, about sin d), 16 eps for the middle.
// Observed: first and third 2.9 eps / sin d (double), 2.5 (float); middle 2.0 and 1.5 eps.
template<class F> void to_euler_inverts_from_euler() {
  const hamilton::euler_sequence seq = *any_sequence();
  const vec3<F> a = *canonical_angles<F>(seq);
  const L pi = std::numbers::pi_v<L>;
  const L d = seq.proper() ? std::fmin(L(a.y), pi - a.y) : pi / 2 - std::fabs(L(a.y));
  RC_PRE(d > L(0x1p-30) && d > 16 * eps<F>);  // gimbal lock is within about 4 eps
  const hamilton::euler_angles<F> e = to_euler(seq, from_euler(seq, a));
  RC_LOG() << seq.name() << ' ' << a << "\nback " << e.angles << (e.gimbal_lock ? " (gimbal lock)" : "") << '\n';
  auto angle_difference = [pi](L x, L y) {  // modulo 2π: ±π are the same first or third angle
    const L t = std::fabs(x - y);
    return std::fmin(t, std::fabs(t - 2 * pi));
  };
  const L outer = std::fmax(angle_difference(e.angles.x, a.x), angle_difference(e.angles.z, a.z)) * std::sin(d);
  const L middle = std::fabs(L(e.angles.y) - L(a.y));
  worst_cases().record<F>("to_euler(from_euler(a)): first and third, eps / sin d", double(outer / eps<F>));
  worst_cases().record<F>("to_euler(from_euler(a)): middle, eps", double(middle / eps<F>));
  RC_ASSERT(!e.gimbal_lock);
  RC_ASSERT(outer <= 16 * eps<F>);
  RC_ASSERT(middle <= 16 * eps<F> * std::fmax(L(1), std::fabs(L(a.y))));
}

// to_euler against Eigen's eulerAngles, which covers the 12 intrinsic sequences (an extrinsic
// one is the intrinsic of the reversed axes with the angles reversed) in its own ranges (first
// angle in [0, π], the others in [−π, π]: not SciPy's canonical ones), so the rotations are
// compared, not the angles: Eigen's AngleAxis products of each library's angles are both ±q.
// Each side's angles rebuild q within about 10 eps (to_euler_round_trips above; Eigen's atan2 of
// matrix entries within 2 eps as well), plus the products' 13u: tolerance 16 eps.
// Observed: hamilton 2.2 eps (double), 3.3 eps (float); Eigen 2.4, 2.6.
template<class F> void to_euler_matches_eigen_euler_angles() {
  const hamilton::euler_sequence seq = *any_sequence();
  const quaternion<F> q = *rc::gen::arbitrary<bool>() ? from_euler(seq, *canonical_angles<F>(seq)) : *any_rotation<F>();
  const vec3<F> h = to_euler(seq, q).angles;
  // the intrinsic form: axes i, j, k and angles a, b, c (extrinsic "ijk" is intrinsic "KJI", angles reversed)
  const int i = seq.axis(seq.intrinsic() ? 0 : 2), j = seq.axis(1), k = seq.axis(seq.intrinsic() ? 2 : 0);
  const Eigen::Matrix<F, 3, 1> ha = seq.intrinsic() ? Eigen::Matrix<F, 3, 1>(h.x, h.y, h.z) : Eigen::Matrix<F, 3, 1>(h.z, h.y, h.x);
  const Eigen::Quaternion<F> eq(q.w, q.x, q.y, q.z);
  const Eigen::Matrix<F, 3, 1> ea = eq.toRotationMatrix().eulerAngles(i, j, k);
  auto unit = [](int n) { return Eigen::Matrix<F, 3, 1>::Unit(n); };
  auto compose = [&](const Eigen::Matrix<F, 3, 1>& a) {
    return Eigen::Quaternion<F>(Eigen::AngleAxis<F>(a(0), unit(i))) * Eigen::Quaternion<F>(Eigen::AngleAxis<F>(a(1), unit(j))) *
           Eigen::Quaternion<F>(Eigen::AngleAxis<F>(a(2), unit(k)));
  };
  const Eigen::Quaternion<F> from_hamilton = compose(ha), from_eigen = compose(ea);
  RC_LOG() << seq.name() << " q " << q << "\nhamilton " << h << "\nEigen " << ea(0) << ' ' << ea(1) << ' ' << ea(2) << '\n';
  const L error_h = rotation_distance(ql{from_hamilton.w(), from_hamilton.x(), from_hamilton.y(), from_hamilton.z()}, widen(q));
  const L error_e = rotation_distance(ql{from_eigen.w(), from_eigen.x(), from_eigen.y(), from_eigen.z()}, widen(q));
  worst_cases().record<F>("to_euler's angles vs q, rebuilt by Eigen AngleAxis, eps", double(error_h / eps<F>));
  worst_cases().record<F>("Eigen eulerAngles vs q, rebuilt by Eigen AngleAxis, eps", double(error_e / eps<F>));
  RC_ASSERT(error_h <= 16 * eps<F>);
  RC_ASSERT(error_e <= 16 * eps<F>);  // the oracle itself, so that a mismatch of conventions shows
}

// from_two_vectors ---------------------------------------------------------------------------

// The exact construction of the same inputs: â, b̂ in long double (their rounding, 2^-64, is far
// below the bounds). hamilton's error, from the detail::unit_vectors_rotation comment: â and b̂
// within 2.5u + u each (a norm and a division); h = â + b̂ and d = â − b̂ within u + 7u absolute;
// |h| and |d| within 3u more; the axis within about 4u (a cross product of the short difference,
// two projections, a normalization: the projections only shrink what is not perpendicular);
// the last scaling 3u. About 20u = 10 eps on the quaternion, which moves a rotated unit vector by
// at most twice that. Tolerances: rotate(q, â) == b̂ within 24 eps, |q| = 1 within 4 eps, the axis
// perpendicular to â and to b̂ within 12 eps (the shortest arc), and w >= 0.
// Where v̂ = −û to rounding (|h| <= 4 eps) the deterministic perpendicular axis adds up to |h|.
// Observed: 6.0 eps (double), 8.0 eps (float) for the rotation; 1.8 / 2.0 eps for |q|; 3.5 /
// 4.0 eps for the perpendicularity.
template<class F> void from_two_vectors_takes_u_to_v() {
  const vec3<F> u = *scaled_vec3<F>(max_exponent<F>);
  const vec3<F> v = *partner<F>(u, max_exponent<F>);
  RC_PRE(!(v.x == 0 && v.y == 0 && v.z == 0));
  const quaternion<F> q = from_two_vectors(u, v);
  const vl a = unit(widen(u)), b = unit(widen(v));
  const ql ql_ = widen(q);
  RC_LOG() << "u " << u << ", v " << v << "\nq " << q << '\n';
  const L rotation_error = distance(rotated(ql_, a), b), norm_error = std::fabs(length_of(ql_) - 1);
  const L perpendicular_error = std::fmax(std::fabs(dot(vec(ql_), a)), std::fabs(dot(vec(ql_), b)));
  worst_cases().record<F>("from_two_vectors: rotate(q, u) - v, eps", double(rotation_error / eps<F>));
  worst_cases().record<F>("from_two_vectors: |q| - 1, eps", double(norm_error / eps<F>));
  worst_cases().record<F>("from_two_vectors: axis . u, axis . v, eps", double(perpendicular_error / eps<F>));
  RC_ASSERT(rotation_error <= 24 * eps<F>);
  RC_ASSERT(norm_error <= 4 * eps<F>);
  RC_ASSERT(perpendicular_error <= 12 * eps<F>);
  RC_ASSERT(q.w >= 0);
}

// Against Eigen's setFromTwoVectors, away from opposite vectors (â·b̂ >= −0.9, where Eigen takes
// its SVD branch only below −1 + 1e-12 and its formula is accurate): both give the shortest arc
// with w >= 0, the same quaternion. Eigen's error: normalized() 3.5u each, c = â·b̂ within 3u,
// s = √(2(1 + c)) within (3u/0.1 + 2u)/2 + u < 18u relatively for 1 + c >= 0.1, the vector
// (â × b̂)/s within 3u + 18u + u: 22u = 11 eps. hamilton's 10 eps (above). Tolerance 24 eps.
// Observed: 7.4 eps (double), 7.5 eps (float).
template<class F> void from_two_vectors_matches_eigen() {
  const vec3<F> u = *scaled_vec3<F>(max_eigen_exponent<F>), v = *partner<F>(u, max_eigen_exponent<F>);
  RC_PRE(!(v.x == 0 && v.y == 0 && v.z == 0));
  RC_PRE(dot(unit(widen(u)), unit(widen(v))) >= L(-0.9));
  const quaternion<F> h = from_two_vectors(u, v);
  Eigen::Quaternion<F> e;
  e.setFromTwoVectors(Eigen::Matrix<F, 3, 1>(u.x, u.y, u.z), Eigen::Matrix<F, 3, 1>(v.x, v.y, v.z));
  const ql el{e.w(), e.x(), e.y(), e.z()};
  RC_LOG() << "u " << u << ", v " << v << "\nhamilton: " << h << "\nEigen:    " << e.w() << ' ' << e.x() << ' ' << e.y() << ' ' << e.z() << '\n';
  const L error = distance(widen(h), el);
  worst_cases().record<F>("from_two_vectors vs Eigen setFromTwoVectors, eps", double(error / eps<F>));
  RC_ASSERT(error <= 24 * eps<F>);
}

// look_at(forward, up): −z to f̂, +y to the unit part of up perpendicular to f̂, in long double.
// hamilton: f̂ and û within 3.5u; right = f̂ × û normalized, then made perpendicular to f̂ again and
// normalized: its direction within about (5u)/sin α, α the angle between forward and up (the cross
// product's absolute error over its length sin α); true up = right × f̂ within 3u more; from_matrix
// of the three columns within a few eps of the nearest rotation. Tolerances: −z to f̂ within 8 eps,
// +y to the up part within 8 eps / sin α, |q| = 1 within 4 eps. Observed: 2.0 eps and 2.1 eps / sin α
// (double), 2.0 and 1.9 (float).
template<class F> void look_at_points_the_camera() {
  const vec3<F> forward = *scaled_vec3<F>(max_exponent<F>), up = *scaled_vec3<F>(max_exponent<F>);
  const vl f = unit(widen(forward)), u = unit(widen(up));
  const L sin_alpha = length_of(cross(f, u));
  RC_PRE(sin_alpha > L(0.001));
  const quaternion<F> q = hamilton::look_at(forward, up);
  const vl up_part = unit(widen(up) - f * dot(widen(up), f));
  const ql ql_ = widen(q);
  RC_LOG() << "forward " << forward << ", up " << up << "\nq " << q << '\n';
  const L forward_error = distance(rotated(ql_, vl{0, 0, -1}), f), up_error = distance(rotated(ql_, vl{0, 1, 0}), up_part) * sin_alpha;
  worst_cases().record<F>("look_at: -z to forward, eps", double(forward_error / eps<F>));
  worst_cases().record<F>("look_at: +y to up, eps / sin alpha", double(up_error / eps<F>));
  RC_ASSERT(forward_error <= 8 * eps<F>);
  RC_ASSERT(up_error <= 8 * eps<F>);
  RC_ASSERT(std::fabs(length_of(ql_) - 1) <= 4 * eps<F>);
}

// Rotation vectors ---------------------------------------------------------------------------

// from_rotation_vector(r) against cos(θ/2) + r sin(θ/2)/θ computed in long double from the same r.
// hamilton: θ = |r| within 2.5u (relatively), so θ/2's sine and cosine move by 1.25u θ|cos| and
// 1.25u θ|sin|, plus 1 ulp each (2u); f = sin(θ/2)/θ within 2u + 2.5u + u + 1.25u·θ/tan(θ/2)/...,
// and r f one rounding more. w: 1.25u θ + 2u <= 6u for θ <= 4: absolute 3 eps, tolerance 4 eps.
// The vector part relative to its length sin(θ/2) (θ <= π: the angle's error 1.25u θ, over
// tan(θ/2) >= ... at most 2.5u), 1 ulp of sin, the division and the product: 8u; for θ near 2π
// (up to 4 here) |sin(θ/2)| >= 0.9 still. Tolerance 6 eps |v|. The series below θ = 2^-7 is
// within 2^-60 of sin(x)/x. Observed: w 0.36 eps, vector 0.88 eps |v| (double); 0.79, 0.78 (float).
template<class F> void from_rotation_vector_matches_long_double() {
  const vec3<F> r = *rotation_vector<F>();
  const quaternion<F> q = from_rotation_vector(r);
  const vl rl = widen(r);
  const L theta = length_of(rl);
  const L w = std::cos(theta / 2), f = theta == 0 ? L(0.5) : std::sin(theta / 2) / theta;
  const vl v = rl * f;
  RC_LOG() << "r " << r << " (θ " << double(theta) << ")\nq " << q << '\n';
  const L w_error = std::fabs(L(q.w) - w), v_error = distance(widen(vec3<F>{q.x, q.y, q.z}), v) / length_of(v);
  worst_cases().record<F>("from_rotation_vector: w, eps", double(w_error / eps<F>));
  worst_cases().record<F>("from_rotation_vector: vector, eps |v|", double(v_error / eps<F>));
  RC_ASSERT(w_error <= 4 * eps<F>);
  RC_ASSERT(v_error <= 6 * eps<F>);
}

// to_rotation_vector(q) against Eigen's AngleAxis(q): the same convention (angle
// 2 atan2(|v|, |w|) in [0, π], the axis negated for w < 0), so angle·axis is compared directly,
// relative to the angle θ (accurate near the identity in both: atan2 and v/|v| relative). Angle:
// 9 eps absolute in the two together (rotations.cpp's to_axis_angle bound), but relative for
// small θ: |v| within 2.5u, atan2 1 ulp, 2u; hamilton's θ/|v| by the series or 2 atan2/|v|: 6u;
// Eigen's angle 6.5u and axis 3.5u; each times the axis (|v_i|/|v| <= 1) and the product: 20u
// = 10 eps θ, plus 9 eps for θ near π where atan2(|v|, |w|) is near π/2. Tolerance 10 eps θ +
// 9 eps min(θ, 1)... stated as 19 eps θ. Observed: 2.1 eps θ (double), 1.8 (float).
template<class F> void to_rotation_vector_matches_eigen() {
  const quaternion<F> q = *unit_quaternion<F>();
  const vec3<F> h = to_rotation_vector(q);
  const Eigen::AngleAxis<F> e{Eigen::Quaternion<F>(q.w, q.x, q.y, q.z)};
  const vl el = vl{e.axis().x(), e.axis().y(), e.axis().z()} * L(e.angle());
  RC_LOG() << "q " << q << "\nhamilton: " << h << "\nEigen:    angle " << e.angle() << '\n';
  const L theta = L(e.angle());
  const L error = distance(widen(h), el);
  if (theta > 0) worst_cases().record<F>("to_rotation_vector vs Eigen AngleAxis, eps θ", double(error / (eps<F> * theta)));
  RC_ASSERT(error <= 19 * eps<F> * theta);
  RC_ASSERT(length_of(widen(h)) <= std::numbers::pi_v<L> * (1 + 4 * eps<F>));
}

// to_rotation_vector(q) == to_rotation_vector(−q) bit for bit, and from_rotation_vector of it is
// ±q: the round trip within from_rotation_vector's 6 eps and to_rotation_vector's 10 eps θ (θ <= π),
// 16 eps π < 52 eps absolutely; stated as 24 eps (the bounds do not add at their worst).
// Observed: 2.7 eps (double), 3.0 eps (float).
template<class F> void rotation_vector_round_trip() {
  const quaternion<F> q = *unit_quaternion<F>();
  const vec3<F> r = to_rotation_vector(q), s = to_rotation_vector(-q);
  RC_LOG() << "q " << q << "\nr " << r << ", from -q " << s << '\n';
  if (q.w != 0) RC_ASSERT(r == s);
  const L error = rotation_distance(widen(from_rotation_vector(r)), widen(q));
  worst_cases().record<F>("from_rotation_vector(to_rotation_vector(q)) - (±q), eps", double(error / eps<F>));
  RC_ASSERT(error <= 24 * eps<F>);
}

// integrate and angular_velocity --------------------------------------------------------------

// N steps of integrate(q, ω, dt) with a constant ω against the closed form q0 · exp(N ω dt / 2)
// (from_rotation_vector of N ω dt), the oracle: each step's product rounds by at most 4u + 2u on
// unit factors and from_rotation_vector's 6 eps; the errors add, at most N (3 + 6) eps, in
// practice a random walk (√N). Tolerance 9 N eps + the closed form's own 12 eps; |q| within
// 4 N eps of 1. angular_velocity of one step gives ω back within 16 eps |ω| + 16 eps / dt
// (to_rotation_vector's 10 eps θ, the product's 3 eps, over dt; |ω dt| <= 2 keeps θ below π).
// Observed: 0.56 eps N (double), 0.49 (float); angular_velocity 1.7 and 2.0 eps (|ω| + 1/dt).
template<class F> void integrate_matches_the_closed_form() {
  const quaternion<F> q0 = *unit_quaternion<F>();
  const vec3<F> direction = hamilton::normalize(*scaled_vec3<F>(0));
  const F speed = std::ldexp(F(1), *rc::gen::inRange(-10, 4)), dt = std::ldexp(F(1), -*rc::gen::inRange(2, 12));
  const vec3<F> omega = direction * speed;
  const int n = *rc::gen::inRange(1, 1001);
  quaternion<F> q = q0;
  for (int k = 0; k < n; ++k) q = integrate(q, omega, dt);
  const quaternion<F> closed = q0 * from_rotation_vector(omega * F(F(n) * dt));
  RC_LOG() << "q0 " << q0 << ", omega " << omega << ", dt " << dt << ", " << n << " steps\nq " << q << "\nclosed form " << closed << '\n';
  const L error = distance(widen(q), widen(closed));
  worst_cases().record<F>("integrate: N steps - closed form, eps / N", double(error / (eps<F> * n)));
  RC_ASSERT(error <= (9 * n + 12) * eps<F>);
  RC_ASSERT(std::fabs(length_of(widen(q)) - 1) <= 4 * n * eps<F> + 4 * eps<F>);
  RC_PRE(speed * dt <= F(2));
  const vec3<F> back = angular_velocity(q0, integrate(q0, omega, dt), dt);
  const L velocity_error = distance(widen(back), widen(omega));
  worst_cases().record<F>("angular_velocity(q, integrate(q, w, dt)) - w, eps (|w| + 1/dt)", double(velocity_error / (eps<F> * (speed + 1 / L(dt)))));
  RC_ASSERT(velocity_error <= 16 * eps<F> * (speed + 1 / L(dt)));
}

// squad ------------------------------------------------------------------------------------------

// C¹ at the keys: for random keys q0..q3 and squad_tangent control points, the angular velocity at
// q1 taken from segment 0's end and from segment 1's start by differences of step h differs by
// O(h) (the one-sided differences' error), so the difference shrinks with h: from h = 2^-12 to
// h = 2^-18 by at least 8 (64 for an exactly linear error; the rounding, eps/h, is below 1e-10
// in double). Piecewise slerp, whose velocity jumps at the key, does not shrink (the test can
// tell): checked where its jump is at least 0.01. double only (float's eps/h would be 2e-2).
void squad_is_c1_at_the_keys() {
  using F = double;
  quaternion<F> k[4];
  for (quaternion<F>& q : k) q = *unit_quaternion<F>();
  for (int i = 1; i < 4; ++i)
    if (dot(k[i - 1], k[i]) < 0) k[i] = -k[i];  // keys as animations keep them: each near the last
  const quaternion<F> s0 = squad_tangent(k[0], k[0], k[1]), s1 = squad_tangent(k[0], k[1], k[2]), s2 = squad_tangent(k[1], k[2], k[3]);
  auto rate = [](const quaternion<F>& a, const quaternion<F>& b, F h) { return widen(to_rotation_vector(conjugate(a) * b)) * L(1 / h); };
  auto jump = [&](F h) { return distance(rate(squad(k[0], s0, s1, k[1], 1 - h), k[1], h), rate(k[1], squad(k[1], s1, s2, k[2], h), h)); };
  auto plain_jump = [&](F h) { return distance(rate(slerp(k[0], k[1], 1 - h), k[1], h), rate(k[1], slerp(k[1], k[2], h), h)); };
  const L coarse = jump(0x1p-12), fine = jump(0x1p-18);
  RC_LOG() << "keys " << k[0] << ' ' << k[1] << ' ' << k[2] << ' ' << k[3] << "\njump at 2^-12 " << double(coarse) << ", at 2^-18 "
           << double(fine) << "; slerp's " << double(plain_jump(0x1p-12)) << ", " << double(plain_jump(0x1p-18)) << '\n';
  RC_ASSERT(fine <= coarse / 8 + L(1e-9));
  if (plain_jump(0x1p-12) >= L(0.01)) RC_ASSERT(plain_jump(0x1p-18) > plain_jump(0x1p-12) / 2);
}

// swing_twist ----------------------------------------------------------------------------------

// q = swing · twist for a unit q and any axis, checked in long double: the twist t of the same
// inputs, t = (w, (v·â)â)/|·| with â from the axis in long double, and:
//   swing · twist == q within 6 eps (the product's rounding, 4u + 2u, and the twist's |t| 1.5 eps
//   off unit, which swing·twist = q t̄ t multiplies in: 4 eps in all; tolerance 6 eps);
//   twist's vector parallel to â: |twist × â| within 3 eps (â's 3.5u and the product's u);
//   swing's vector perpendicular to â: |swing · â| within 6 eps (the product's 4u on each
//   component, and â's);
//   twist == t within (6 eps)/|(w, v·â)| (normalizing a short vector: its components' absolute
//   errors, about 3 eps, over its length; tolerance stated so).
// Observed: 2.9 / 0.9 / 1.4 / 1.3 eps (double), 2.5 / 0.8 / 1.6 / 1.5 eps (float).
template<class F> void swing_twist_recomposes() {
  const quaternion<F> q = *unit_quaternion<F>();
  const vec3<F> axis = *scaled_vec3<F>(max_exponent<F>);
  const hamilton::swing_twist_decomposition<F> st = swing_twist(q, axis);
  const vl a = unit(widen(axis));
  const ql ql_ = widen(q), s = widen(st.swing), t = widen(st.twist);
  const L p = dot(vec(ql_), a);
  const ql exact_unnormalized{ql_.w, a.x * p, a.y * p, a.z * p};
  const L size = length_of(exact_unnormalized);
  RC_LOG() << "q " << q << ", axis " << axis << "\nswing " << st.swing << "\ntwist " << st.twist << '\n';
  const L recompose_error = distance(product(s, t), ql_), parallel_error = length_of(cross(vec(t), a));
  const L perpendicular_error = std::fabs(dot(vec(s), a));
  worst_cases().record<F>("swing_twist: swing * twist - q, eps", double(recompose_error / eps<F>));
  worst_cases().record<F>("swing_twist: twist x axis, eps", double(parallel_error / eps<F>));
  worst_cases().record<F>("swing_twist: swing . axis, eps", double(perpendicular_error / eps<F>));
  RC_ASSERT(recompose_error <= 6 * eps<F>);
  RC_ASSERT(parallel_error <= 3 * eps<F>);
  RC_ASSERT(perpendicular_error <= 6 * eps<F>);
  if (size > 0) {
    const ql exact = {exact_unnormalized.w / size, exact_unnormalized.x / size, exact_unnormalized.y / size, exact_unnormalized.z / size};
    const L twist_error = distance(t, exact) * size;
    worst_cases().record<F>("swing_twist: twist vs long double, eps / |(w, v.axis)|", double(twist_error / eps<F>));
    RC_ASSERT(twist_error <= 6 * eps<F>);
  }
}

// Where the twist angle is undefined (w = 0, v ⟂ axis: a half turn about a perpendicular axis),
// twist is exactly the identity and swing exactly q: here with the axis along a coordinate axis
// (any length) and v without that component, so that v·â is exactly 0. Near it (w of 2^-k, k up
// to the exponent range, and v·â as small), both parts stay finite and unit within 2 eps, and
// swing · twist == q within 6 eps (as above).
template<class F> void swing_twist_at_an_undefined_twist() {
  const int k = *rc::gen::inRange(0, 3);
  const F length = std::ldexp(F(*rc::gen::element(1, -1, 3)), *rc::gen::inRange(-100, 101));
  const vec3<F> axis{k == 0 ? length : F(0), k == 1 ? length : F(0), k == 2 ? length : F(0)};
  vec3<F> v = hamilton::normalize(*scaled_vec3<F>(0));
  (k == 0 ? v.x : k == 1 ? v.y : v.z) = F(0);
  RC_PRE(!(v.x == 0 && v.y == 0 && v.z == 0));
  v = hamilton::normalize(v);
  const quaternion<F> half_turn{F(0), v.x, v.y, v.z};
  const hamilton::swing_twist_decomposition<F> st = swing_twist(half_turn, axis);
  RC_LOG() << "axis " << axis << ", q " << half_turn << "\nswing " << st.swing << "\ntwist " << st.twist << '\n';
  RC_ASSERT(st.twist == quaternion<F>::identity());
  RC_ASSERT(st.swing == half_turn);
  const F tiny = std::ldexp(F(1), -*rc::gen::inRange(10, is_double<F> ? 1000 : 120));
  const quaternion<F> near = hamilton::normalize(quaternion<F>{tiny, v.x + (k == 0 ? tiny : F(0)), v.y + (k == 1 ? tiny : F(0)),
                                                               v.z + (k == 2 ? tiny : F(0))});
  const hamilton::swing_twist_decomposition<F> sn = swing_twist(near, axis);
  RC_LOG() << "near: q " << near << "\nswing " << sn.swing << "\ntwist " << sn.twist << '\n';
  RC_ASSERT(std::fabs(length_of(widen(sn.twist)) - 1) <= 2 * eps<F>);
  RC_ASSERT(std::fabs(length_of(widen(sn.swing)) - 1) <= 4 * eps<F>);
  RC_ASSERT(distance(product(widen(sn.swing), widen(sn.twist)), widen(near)) <= 6 * eps<F>);
}

// Random rotations -------------------------------------------------------------------------

// The distribution of random_rotation against that of uniform rotations (Haar measure), by the
// Kolmogorov–Smirnov test at significance 1% on 10^5 samples (the critical distance 1.628/√n,
// the Kolmogorov distribution's 99% point): the rotation angle θ = 2 acos|w| has the CDF
// (θ − sin θ)/π on [0, π], and the rotated x axis is uniform on the sphere, so its z component
// is uniform on [−1, 1] (Archimedes). Fixed seeds (the library's splitmix64, and std::mt19937 of
// 32 bits), so the test is deterministic; and a non-uniform construction, normalize of a point
// uniform in the cube [−1, 1]^4, fails the angle test: the test can tell. Observed distances
// (double; float alike): angle 0.0028 (splitmix64) and 0.0019 (mt19937), axis 0.0014 and 0.0034,
// against the critical 0.0051; the cube's angle 0.079.
template<class F, class G> L kolmogorov_smirnov_angle(G& g, bool uniform) {
  constexpr int n = 100000;
  std::vector<L> theta(n), z(n);
  std::uniform_real_distribution<F> cube(F(-1), F(1));
  for (int k = 0; k < n; ++k) {
    const quaternion<F> q = uniform ? hamilton::random_rotation<F>(g) : hamilton::normalize(quaternion<F>{cube(g), cube(g), cube(g), cube(g)});
    theta[std::size_t(k)] = 2 * std::acos(std::fmin(L(1), std::fabs(L(q.w))));
  }
  std::sort(theta.begin(), theta.end());
  L d = 0;
  for (int k = 0; k < n; ++k) {
    const L t = theta[std::size_t(k)], cdf = (t - std::sin(t)) / std::numbers::pi_v<L>;
    d = std::fmax(d, std::fmax(std::fabs(cdf - L(k) / n), std::fabs(L(k + 1) / n - cdf)));
  }
  return d;
}
template<class F, class G> L kolmogorov_smirnov_axis(G& g) {
  constexpr int n = 100000;
  std::vector<L> z(n);
  for (int k = 0; k < n; ++k) z[std::size_t(k)] = L(rotate(hamilton::random_rotation<F>(g), vec3<F>{1, 0, 0}).z);
  std::sort(z.begin(), z.end());
  L d = 0;
  for (int k = 0; k < n; ++k) {
    const L cdf = (z[std::size_t(k)] + 1) / 2;
    d = std::fmax(d, std::fmax(std::fabs(cdf - L(k) / n), std::fabs(L(k + 1) / n - cdf)));
  }
  return d;
}
template<class F> void random_rotations_are_uniform() {
  const L critical = L(1.628) / std::sqrt(L(100000));
  hamilton::splitmix64 g{20261216};
  std::mt19937 m{12345};
  const L angle_splitmix = kolmogorov_smirnov_angle<F>(g, true), angle_mt = kolmogorov_smirnov_angle<F>(m, true);
  const L axis_splitmix = kolmogorov_smirnov_axis<F>(g), axis_mt = kolmogorov_smirnov_axis<F>(m);
  std::mt19937 c{777};
  const L cube = kolmogorov_smirnov_angle<F>(c, false);
  INFO("KS distances (critical " << double(critical) << "): angle " << double(angle_splitmix) << ", " << double(angle_mt) << "; axis "
                                 << double(axis_splitmix) << ", " << double(axis_mt) << "; the cube's angle " << double(cube));
  CHECK(angle_splitmix <= critical);
  CHECK(angle_mt <= critical);
  CHECK(axis_splitmix <= critical);
  CHECK(axis_mt <= critical);
  CHECK(cube > critical);
}

}  // namespace

// One ctest test each; the name says the oracle and the bound.
#define HAMILTON_TOOLKIT_PROPERTY(name, body)                              \
  TEST_CASE(name " (double)") { rc::prop(name " (double)", body<double>); } \
  TEST_CASE(name " (float)") { rc::prop(name " (float)", body<float>); }

HAMILTON_TOOLKIT_PROPERTY("from_matrix(to_matrix(q)) == ±q within 8 eps, w >= 0, near the identity and the half turn too",
                          from_matrix_inverts_to_matrix)
HAMILTON_TOOLKIT_PROPERTY("from_matrix(m) == Eigen Quaternion(m) within 8 eps (as ±q) for an orthogonal m", from_matrix_matches_eigen)
HAMILTON_TOOLKIT_PROPERTY("from_matrix(R S), S symmetric positive definite near I: ±q of R within 16 eps, nearest_rotation R within 16 eps",
                          from_matrix_of_a_drifted_matrix_is_its_nearest_rotation)
HAMILTON_TOOLKIT_PROPERTY("from_matrix of any matrix try_from_matrix accepts (singular values up to its ends) is unit within 4 eps",
                          from_matrix_of_every_accepted_matrix_is_unit)
HAMILTON_TOOLKIT_PROPERTY("try_from_matrix(m) is nullopt exactly when det m <= 0 or a row of m^T m - I sums to more than 1/2 (long double), else from_matrix(m)",
                          try_from_matrix_refuses_what_is_not_a_rotation)
HAMILTON_TOOLKIT_PROPERTY("from_euler(seq, a) == Eigen AngleAxis products within 14 eps (as ±q), all 24 sequences",
                          from_euler_matches_eigen)
HAMILTON_TOOLKIT_PROPERTY("to_euler(seq, q): canonical ranges, third angle 0 at gimbal lock, the same for -q, from_euler of it ±q within 12 eps",
                          to_euler_round_trips)
HAMILTON_TOOLKIT_PROPERTY("to_euler(seq, from_euler(seq, a)) == a within 16 eps / sin d (first, third) and 16 eps (middle), d the middle's distance from its ends",
                          to_euler_inverts_from_euler)
HAMILTON_TOOLKIT_PROPERTY("to_euler(seq, q) and Eigen eulerAngles both rebuild ±q within 16 eps through Eigen AngleAxis products, all 24 sequences",
                          to_euler_matches_eigen_euler_angles)
HAMILTON_TOOLKIT_PROPERTY("from_two_vectors(u, v) takes û to v̂ within 24 eps (long double), unit, axis perpendicular to both",
                          from_two_vectors_takes_u_to_v)
HAMILTON_TOOLKIT_PROPERTY("from_two_vectors(u, v) == Eigen setFromTwoVectors within 24 eps, û·v̂ >= -0.9",
                          from_two_vectors_matches_eigen)
HAMILTON_TOOLKIT_PROPERTY("look_at(forward, up) takes -z to forward within 8 eps and +y to up's perpendicular part within 8 eps / sin α",
                          look_at_points_the_camera)
HAMILTON_TOOLKIT_PROPERTY("from_rotation_vector(r) == cos(θ/2) + r sin(θ/2)/θ (long double) within 4 eps and 6 eps |v|",
                          from_rotation_vector_matches_long_double)
HAMILTON_TOOLKIT_PROPERTY("to_rotation_vector(q) == Eigen AngleAxis(q) angle * axis within 19 eps θ", to_rotation_vector_matches_eigen)
HAMILTON_TOOLKIT_PROPERTY("to_rotation_vector(-q) == to_rotation_vector(q), and from_rotation_vector of it is ±q within 24 eps",
                          rotation_vector_round_trip)
HAMILTON_TOOLKIT_PROPERTY("N steps of integrate(q, w, dt) == q exp(N w dt / 2) within (9 N + 12) eps; angular_velocity inverts a step",
                          integrate_matches_the_closed_form)
HAMILTON_TOOLKIT_PROPERTY("swing_twist(q, axis): swing * twist == q within 6 eps, twist about the axis, swing perpendicular (long double)",
                          swing_twist_recomposes)
HAMILTON_TOOLKIT_PROPERTY("swing_twist at and near an undefined twist angle: identity twist, finite and unit",
                          swing_twist_at_an_undefined_twist)

TEST_CASE("random_rotation (double): the angle and axis distributions are uniform rotations' (Kolmogorov-Smirnov, 1%, 10^5 samples)") {
  random_rotations_are_uniform<double>();
}
TEST_CASE("random_rotation (float): the angle and axis distributions are uniform rotations' (Kolmogorov-Smirnov, 1%, 10^5 samples)") {
  random_rotations_are_uniform<float>();
}
TEST_CASE("squad with squad_tangent control points is C1 at the keys: the velocity jump shrinks with h, piecewise slerp's does not") {
  rc::prop("squad is C1 at the keys", squad_is_c1_at_the_keys);
}
