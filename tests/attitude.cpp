// tests/attitude.cpp: mean and align_vectors, in double and in float, against Eigen 3.4 in long
// double (a 64-bit significand: 11 bits beyond double, 40 beyond float) on the SAME inputs:
//  - mean: Eigen's SelfAdjointEigenSolver on M = Σ wᵢ qᵢ qᵢᵀ formed in long double;
//  - align_vectors: the Kabsch–Umeyama solution by Eigen's JacobiSVD of B = Σ wᵢ tᵢ fᵢᵀ formed in
//    long double (R = U diag(1, 1, det U Vᵀ) Vᵀ), then Eigen's Quaternion(R): an SVD of B, not the
//    4×4 eigenproblem, so an independent method.
// Two bounds each, derived beside the property:
//  - a gap-free one: the computed q's objective (qᵀMq, or ⟨R(q), B⟩) is within a few eps of the
//    optimum, however close the top two eigenvalues are;
//  - the distance of q from the oracle's ±q, within the perturbation over the gap (Davis–Kahan).
// The worst values observed over 10^4 cases (GCC 12, Clang 16, x86-64) are beside each bound;
// HAMILTON_TEST_WORST=1 prints them.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <rapidcheck/catch.h>

#include <hamilton/attitude.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/rotation_vector.hpp>

#include "support/generators.hpp"
#include "support/print.hpp"
#include "support/worst_case.hpp"

namespace {

using hamilton::quaternion;
using hamilton::vec3;
using hamilton_test::scaled_vec3;
using hamilton_test::worst_cases;
using L = long double;
using vector4l = Eigen::Matrix<L, 4, 1>;
using matrix4l = Eigen::Matrix<L, 4, 4>;
using matrix3l = Eigen::Matrix<L, 3, 3>;

static_assert(std::numeric_limits<L>::digits >= 64, "the oracle needs an extended long double");

template<class F> constexpr L eps = L(std::numeric_limits<F>::epsilon());
template<class F> constexpr L root_eps = std::numeric_limits<F>::digits > 24 ? L(0x1p-26) : L(0x1p-12);

template<class F> vector4l widen(const quaternion<F>& q) { return vector4l(q.w, q.x, q.y, q.z); }
template<class F> Eigen::Matrix<L, 3, 1> widen(const vec3<F>& v) { return {v.x, v.y, v.z}; }
/** The distance of p from the nearer of ±q. */
L rotation_distance(const vector4l& p, const vector4l& q) { return std::min((p - q).norm(), (p + q).norm()); }

/** A unit direction (normalize of a generated vector). */
template<class F> rc::Gen<vec3<F>> direction() {
  return rc::gen::map(scaled_vec3<F>(0), [](const vec3<F>& v) { return hamilton::normalize(v); });
}
/** A unit quaternion: normalize of a random one. */
template<class F> rc::Gen<quaternion<F>> any_rotation() {
  return rc::gen::map(hamilton_test::scaled_quaternion<F>(0), [](const quaternion<F>& q) { return hamilton::normalize(q); });
}
/** n weights: all 1, or each in [1/1024, 1] times a common 2^j (the scale must not matter). */
template<class F> std::vector<F> weights_of(std::size_t n) {
  std::vector<F> w(n, F(1));
  if (*rc::gen::arbitrary<bool>()) {
    const int j = *rc::gen::inRange(-60, 61);
    for (F& x : w) x = std::ldexp(F(*rc::gen::inRange(1, 1025)) / F(1024), j);
  }
  return w;
}

// mean ----------------------------------------------------------------------------------------

/** n rotations about a center: center · exp(spread · random direction / 2), spread 2^-k (k from
 *  0 to 30: a tight cluster to rotations far apart), each with a random sign. */
template<class F> std::vector<quaternion<F>> cluster(std::size_t n) {
  const quaternion<F> center = *any_rotation<F>();
  const F spread = std::ldexp(F(1), -*rc::gen::inRange(-1, 31));
  std::vector<quaternion<F>> r;
  for (std::size_t i = 0; i < n; ++i) {
    const vec3<F> d = *direction<F>();
    const F a = spread * F(*rc::gen::inRange(1, 1025)) / F(1024);
    const quaternion<F> q = center * from_rotation_vector(vec3<F>{d.x * a, d.y * a, d.z * a});
    r.push_back(*rc::gen::arbitrary<bool>() ? -q : q);
  }
  return r;
}

// M = Σ wᵢ qᵢ qᵢᵀ in long double rounds each entry by about 16 ulps of long double: nothing beside
// F's eps. hamilton forms M in F: each entry's sum of n terms wᵢ cₐ c_b (relative (n + 2) eps
// each, the weights' quotients another eps) is off by at most (n + 3) eps Σ wᵢ, so ‖δM‖₂ <=
// ‖δM‖_F <= (n + 3) eps Σ wᵢ (the entries' bounds weigh |cₐ c_b|, whose squares sum to 1 per
// term); the Jacobi rotations are backward stable, a few eps ‖M‖ more (Demmel and Veselić 1992).
//  - Gap-free: qᵀMq >= λ₁ − 2 ‖δM‖ − (qᵀq − 1) λ₁ for the computed q: tolerance 2 (n + 8) eps Σwᵢ.
//    Observed: 1.4 (double), 1.5 (float) in units of eps Σwᵢ.
//  - Against the oracle's eigenvector: sin θ <= ‖δM‖ / gap: tolerance 2 (n + 8) eps Σwᵢ / gap,
//    gap = λ₁ − λ₂ of the long double M. Observed: 2.4 (double), 1.9 (float) in eps Σwᵢ / gap.
template<class F> void mean_matches_eigen() {
  const std::size_t n = std::size_t(*rc::gen::inRange(1, 17));
  const std::vector<quaternion<F>> r = cluster<F>(n);
  const std::vector<F> w = weights_of<F>(n);
  const quaternion<F> h = mean(r, w);
  matrix4l m = matrix4l::Zero();
  L total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    m += L(w[i]) * widen(r[i]) * widen(r[i]).transpose();
    total += w[i];
  }
  const Eigen::SelfAdjointEigenSolver<matrix4l> eigen(m);  // ascending eigenvalues
  const L gap = eigen.eigenvalues()(3) - eigen.eigenvalues()(2);
  const vector4l oracle = eigen.eigenvectors().col(3), q = widen(h);
  RC_LOG() << "n " << n << " gap " << double(gap / total) << "\nhamilton " << h << "\n";
  const L shortfall = (eigen.eigenvalues()(3) - q.dot(m * q)) / (eps<F> * total);
  worst_cases().record<F>("mean: optimum - q^T M q, eps sum w", double(shortfall));
  RC_ASSERT(shortfall <= L(2 * (n + 8)));
  const L error = rotation_distance(q, oracle) * gap / (eps<F> * total);
  worst_cases().record<F>("mean vs Eigen eigenvector, eps sum w / gap", double(error));
  RC_ASSERT(error <= L(2 * (n + 8)));
  RC_ASSERT(h.w >= 0);
  // the signs of the inputs change no bit; with all weights 1 the unweighted form is the same
  std::vector<quaternion<F>> flipped = r;
  for (quaternion<F>& x : flipped) x = -x;
  RC_ASSERT(mean(flipped, w) == h);
  RC_ASSERT(mean(r, std::vector<F>(n, F(1))) == mean(r));
}

// align_vectors -------------------------------------------------------------------------------

/** n pairs: directions at random, or all near one direction (within 2^-k, k up to 60: nearly
 *  parallel, degenerate); lengths 2^j, j up to ±4 or ±(F's exponent range / 4), so tiny and huge; to =
 *  the attitude's rotation of from, times another length 2^j, plus noise of relative size 2^-m or
 *  none. */
template<class F> struct wahba_case {
  std::vector<vec3<F>> from, to;
  std::vector<F> weights;
};
template<class F> wahba_case<F> observations(std::size_t n) {
  // lengths within 2^±4 mostly; in a quarter of the cases 2^±(F's exponent range / 4), where the
  // weights eᵢ are so unequal that most problems are degenerate
  const int range = *rc::gen::inRange(0, 4) == 0 ? std::numeric_limits<F>::max_exponent / 4 : 4;
  const quaternion<F> attitude = *any_rotation<F>();
  const bool near_parallel = *rc::gen::inRange(0, 4) == 0;
  const vec3<F> base = *direction<F>();
  const F closeness = std::ldexp(F(1), -*rc::gen::inRange(0, 61));
  const bool noisy = *rc::gen::arbitrary<bool>();
  const F noise = std::ldexp(F(1), -*rc::gen::inRange(1, 40));
  wahba_case<F> c;
  for (std::size_t i = 0; i < n; ++i) {
    vec3<F> d = *direction<F>();
    if (near_parallel) d = hamilton::normalize(vec3<F>{base.x + closeness * d.x, base.y + closeness * d.y, base.z + closeness * d.z});
    const F a = std::ldexp(F(1), *rc::gen::inRange(-range, range + 1)), b = std::ldexp(F(1), *rc::gen::inRange(-range, range + 1));
    vec3<F> t = rotate(attitude, d);
    if (noisy) {
      const vec3<F> e = *direction<F>();
      t = vec3<F>{t.x + noise * e.x, t.y + noise * e.y, t.z + noise * e.z};
    }
    c.from.push_back(vec3<F>{d.x * a, d.y * a, d.z * a});
    c.to.push_back(vec3<F>{t.x * b, t.y * b, t.z * b});
  }
  c.weights = weights_of<F>(n);
  return c;
}

// The oracle: B = Σ eᵢ t̂ᵢ f̂ᵢᵀ, eᵢ = wᵢ |fᵢ| |tᵢ|, over Σ eᵢ (scaled: the lengths reach 2^±500), in
// long double; B = U S Vᵀ; the optimum R = U diag(1, 1, d) Vᵀ, d = det U Vᵀ, whose ⟨R, B⟩ is
// s₁ + s₂ + d s₃, the largest eigenvalue of Davenport's K, and the gap to the next is 2 (s₂ + d s₃)
// (Markley 1988). hamilton's B is off by about (n + 6) eps Σeᵢ entrywise (the directions 2 eps
// each, the weights' mantissa products and quotients 3, the sums n), K by up to three times that;
// ‖δK‖₂ <= 4 ‖δK‖_max. So:
//  - gap-free: ⟨R(q), B⟩ >= optimum − 2 ‖δK‖: tolerance 8 (n + 8) eps (in units of Σeᵢ = 1);
//    observed 2.1 (double), 1.7 (float);
//  - against the oracle: sin θ <= ‖δK‖ / gap: tolerance 8 (n + 8) eps / gap; observed 2.7
//    (double), 2.5 (float) in eps / gap.
// try_align_vectors refuses gaps at most √eps (Σeᵢ = 1); the oracle's gap and hamilton's differ by
// ‖δK‖, so only gaps clear of √eps by a factor 2 are checked.
template<class F> void align_vectors_matches_eigen() {
  const std::size_t n = std::size_t(*rc::gen::inRange(2, 13));
  const wahba_case<F> c = observations<F>(n);
  std::vector<L> e(n);
  L largest_log = -std::numeric_limits<L>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const L lf = std::log2(widen(c.from[i]).norm()), lt = std::log2(widen(c.to[i]).norm());
    e[i] = std::log2(L(c.weights[i])) + lf + lt;  // log2 eᵢ
    largest_log = std::max(largest_log, e[i]);
  }
  matrix3l b = matrix3l::Zero();
  L total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const L weight = std::exp2(e[i] - largest_log);
    b += weight * widen(c.to[i]).normalized() * widen(c.from[i]).normalized().transpose();
    total += weight;
  }
  b /= total;
  const Eigen::JacobiSVD<matrix3l> svd(b, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const L d = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? L(-1) : L(1);
  const Eigen::Matrix<L, 3, 1> s = svd.singularValues();
  const matrix3l r = svd.matrixU() * Eigen::DiagonalMatrix<L, 3>(1, 1, d) * svd.matrixV().transpose();
  const Eigen::Quaternion<L> oracle(r);
  const L optimum = s(0) + s(1) + d * s(2), gap = 2 * (s(1) + d * s(2));
  RC_TAG(gap > 2 * root_eps<F> ? "well posed" : gap < root_eps<F> / 2 ? "degenerate" : "near the threshold");
  // the checking align_vectors only where try_align_vectors says the problem is well posed (a
  // degenerate one is a precondition failure: the sanitizer build's ENFORCE mode aborts on it)
  const std::optional<quaternion<F>> checked = try_align_vectors(c.from, c.to, c.weights);
  if (!checked) {
    RC_ASSERT(!(gap > 2 * root_eps<F>));
    return;
  }
  RC_ASSERT(!(gap < root_eps<F> / 2));
  const quaternion<F> h = align_vectors(c.from, c.to, c.weights);
  RC_ASSERT(*checked == h);
  const vector4l q = widen(h);
  const Eigen::Quaternion<L> qh(q(0), q(1), q(2), q(3));
  const L achieved = (qh.normalized().toRotationMatrix().cwiseProduct(b)).sum();
  RC_LOG() << "n " << n << " gap " << double(gap) << "\nhamilton " << h << "\n";
  const L shortfall = (optimum - achieved) / eps<F>;
  worst_cases().record<F>("align_vectors: optimum - <R(q), B>, eps", double(shortfall));
  RC_ASSERT(shortfall <= L(8 * (n + 8)));
  const L error = rotation_distance(q, vector4l(oracle.w(), oracle.x(), oracle.y(), oracle.z())) * gap / eps<F>;
  worst_cases().record<F>("align_vectors vs Eigen SVD, eps / gap", double(error));
  RC_ASSERT(error <= L(8 * (n + 8)));
  RC_ASSERT(h.w >= 0);
}

// Exact observations (but for rotate's rounding, 2 eps) of three orthogonal directions f̂ᵢ with
// lengths 2^j (weights eᵢ = 4^j): B = R Σ eᵢ f̂ᵢ f̂ᵢᵀ has the singular values eᵢ, d = 1, so the gap
// 2 (s₂ + s₃) is at least 4 min eᵢ (over Σeᵢ), and q is the attitude within 8 (n + 8) eps / gap as
// above, n = 3. Observed: 2.7 (double), 2.8 (float) in eps / that bound on the gap.
template<class F> void align_vectors_recovers_the_attitude() {
  const quaternion<F> attitude = *any_rotation<F>();
  const vec3<F> a = *direction<F>();
  const vec3<F> side = cross(a, *direction<F>());
  RC_PRE(norm(side) > F(0.25));  // a second direction well off the first
  const vec3<F> p = hamilton::normalize(side);
  const vec3<F> k = cross(a, p);
  std::vector<vec3<F>> from, to;
  F smallest = std::numeric_limits<F>::max(), total = 0;
  for (const vec3<F>& v : {a, p, k}) {
    const int j = *rc::gen::inRange(-2, 3);  // the gap >= 4 min eᵢ / Σeᵢ >= 5e-3: well posed in float too
    const vec3<F> f{std::ldexp(v.x, j), std::ldexp(v.y, j), std::ldexp(v.z, j)};
    from.push_back(f);
    to.push_back(rotate(attitude, f));
    const F e = std::ldexp(F(1), 2 * j);
    smallest = std::min(smallest, e);
    total += e;
  }
  const L gap_bound = L(4) * smallest / total;
  const quaternion<F> h = align_vectors(from, to);
  const L error = rotation_distance(widen(h), widen(attitude)) * gap_bound / eps<F>;
  worst_cases().record<F>("align_vectors of exact observations vs the attitude, eps / gap bound", double(error));
  RC_ASSERT(error <= L(8 * (3 + 8)));
}

}  // namespace

#define HAMILTON_ATTITUDE_PROPERTY(name, body)                              \
  TEST_CASE(name " (double)") { rc::prop(name " (double)", body<double>); } \
  TEST_CASE(name " (float)") { rc::prop(name " (float)", body<float>); }

HAMILTON_ATTITUDE_PROPERTY("mean(r, w): q^T M q within 2 (n + 8) eps sum w of Eigen's top eigenvalue, q within 2 (n + 8) eps sum w / gap "
                           "of its eigenvector (long double); the inputs' signs change no bit",
                           mean_matches_eigen)
HAMILTON_ATTITUDE_PROPERTY("align_vectors(f, t, w): <R(q), B> within 8 (n + 8) eps of the Kabsch optimum, q within 8 (n + 8) eps / gap "
                           "of Eigen's SVD solution (long double); try_align_vectors refuses exactly the gaps below sqrt(eps)",
                           align_vectors_matches_eigen)
HAMILTON_ATTITUDE_PROPERTY("align_vectors of exact observations of three orthogonal directions is the attitude within 88 eps / gap",
                           align_vectors_recovers_the_attitude)
