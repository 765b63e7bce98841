// Proofs for functions.hpp: the elementary functions of complex numbers and quaternions, and
// the article's demos, evaluated by the compiler. static_assert only.
#include <hamilton/axis_angle.hpp>
#include <hamilton/functions.hpp>

#include <numbers>

namespace {
using namespace hamilton;
namespace fp = hamilton::math::detail;
using cd = complex<double>;
using qd = quaternion<double>;
constexpr double pi = std::numbers::pi, eps = 0x1p-52;

constexpr bool close(double a, double b, double tolerance) { return fp::abs(a - b) <= tolerance; }
constexpr bool close(const cd& a, const cd& b, double tolerance) { return close(a.re, b.re, tolerance) && close(a.im, b.im, tolerance); }
constexpr bool close(const qd& a, const qd& b, double tolerance) { return norm(a - b) <= tolerance; }

// Euler: e^{iπ} + 1 = 0. The double π is short of π by 1.2e-16, so the exact result for it is
// 0 + 1.2e-16 i: within one ulp of 1 of zero.
constexpr cd euler = exp(cd{0, pi}) + 1.0;
static_assert(euler.re == 0 && close(euler.im, 0, eps), "e^{iπ} + 1 is within 2⁻⁵² of 0");

// The article's second demo: twelve turns of 30° come back to 1
constexpr cd turn = polar(1.0, pi / 6);
constexpr cd twelve_turns = [] {
  cd z = cd::one();
  for (int k = 0; k < 12; ++k) z = z * turn;
  return z;
}();
static_assert(close(twelve_turns, cd::one(), 8 * eps), "(cos 30° + i sin 30°)¹² is within 8 ulps of 1 (measured: 5)");
static_assert(close(pow(turn, 12u), cd::one(), 8 * eps), "and so is pow(turn, 12) by repeated squaring");
static_assert(close(pow(turn, 3u), cd{0, 1}, 4 * eps), "three turns of 30° are i");
static_assert(pow(complex<long long>{0, 1}, 4u) == 1 && pow(complex<long long>{1, 1}, 8u) == 16, "exact powers over the integers");

// abs, arg, polar, sqrt, log
static_assert(abs(cd{3, 4}) == 5 && abs(cd{0x1p1000, 0x1p1000}) == 0x1p1000 * std::numbers::sqrt2, "abs, without overflow");
static_assert(arg(cd{0, 1}) == pi / 2 && arg(cd{-1, 0}) == pi && arg(cd{-1, -0.0}) == -pi, "arg, with the branch cut on the negative axis");
static_assert(sqrt(cd{-4, 0}) == cd{0, 2} && sqrt(cd{-4, -0.0}) == cd{0, -2} && sqrt(cd{3, 4}) == cd{2, 1}, "the principal square root");
static_assert(close(sqrt(cd{1e-300, 1}), cd{std::numbers::sqrt2 / 2, std::numbers::sqrt2 / 2}, eps), "√i, without cancellation");
static_assert(log(cd{-1, 0}) == cd{0, pi} && log(cd{1, 0}) == cd{0, 0}, "log(−1) = iπ, log 1 = 0");
static_assert(close(exp(log(cd{2, -3})), cd{2, -3}, 16 * eps), "exp(log z) = z");
static_assert(close(pow(cd{0, 1}, cd{0, 1}).re, 0.20787957635076193, eps) && close(pow(cd{0, 1}, cd{0, 1}).im, 0, eps),
              "i^i = e^{−π/2}");

// Quaternions: exp, log, pow, sqrt
constexpr qd q{1, 2, 3, 4};
static_assert(close(exp(log(q)), q, 32 * eps), "exp(log q) = q");
static_assert(close(sqrt(q) * sqrt(q), q, 32 * eps) && sqrt(q).w > 0, "√q √q = q, with a positive real part");
static_assert(sqrt(qd{-4, 0, 0, 0}) == qd{0, 2, 0, 0} && sqrt(qd{4, 0, 0, 0}) == qd{2, 0, 0, 0}, "√ of a real");
static_assert(exp(qd{0, 0, 0, 0}) == qd::one() && log(qd::one()) == qd{0, 0, 0, 0}, "exp 0 = 1, log 1 = 0");
static_assert(close(exp(qd{0, pi / 2, 0, 0}), qd{0, 1, 0, 0}, eps), "e^{iπ/2} = i in the quaternions too");
static_assert(close(exp(qd{0, 0x1p-30, 0, 0}), qd{1, 0x1p-30, 0, 0}, eps), "exp of a tiny vector part: no 0/0");
constexpr qd r = from_axis_angle(vec3<double>{1, -2, 2}, 1.2);
static_assert(close(pow(r, 0.5), from_axis_angle(vec3<double>{1, -2, 2}, 0.6), 4 * eps), "r^½ halves the angle");
static_assert(close(pow(r, 3.0), r * r * r, 16 * eps) && close(pow(r, 3u), r * r * r, 4 * eps), "r³, by exp/log and by squaring");
static_assert(close(pow(r, 0.5), sqrt(r), 4 * eps), "r^½ = √r");
}  // namespace
