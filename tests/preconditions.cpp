// tests/preconditions.cpp: bad input at run time. With a counting handler installed (it returns,
// as firmware's may), each violated precondition calls it exactly once, names the right
// condition, and the function returns without undefined behaviour (the sanitizer build runs
// these too); the checked forms return std::nullopt instead. The oracle is the precondition as
// documented in the header, and for the valid inputs the unchecked form. Last, NaN: it passes
// the preconditions and propagates to the results (the error policy of DESIGN.md).
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <rapidcheck/catch.h>

#include <hamilton/attitude.hpp>
#include <hamilton/axis_angle.hpp>
#include <hamilton/complex.hpp>
#include <hamilton/constructions.hpp>
#include <hamilton/euler.hpp>
#include <hamilton/from_matrix.hpp>
#include <hamilton/functions.hpp>
#include <hamilton/interpolation.hpp>
#include <hamilton/motion.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/random.hpp>
#include <hamilton/rational.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/rotation_vector.hpp>

#include "support/generators.hpp"
#include "support/precondition_counter.hpp"
#include "support/print.hpp"

namespace {

using hamilton::complex;
using hamilton::quaternion;
using hamilton::rational;
using hamilton::vec3;
using hamilton_test::precondition_counter;

constexpr std::int64_t int64_max = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t int64_min = std::numeric_limits<std::int64_t>::min();

bool contains(const std::string& text, const char* part) { return text.find(part) != std::string::npos; }

template<class F> bool same_bits(const quaternion<F>& a, const quaternion<F>& b) {
  return std::bit_cast<std::array<unsigned char, sizeof a>>(a) == std::bit_cast<std::array<unsigned char, sizeof b>>(b);
}
template<class F> bool same_bits(const complex<F>& a, const complex<F>& b) {
  return std::bit_cast<std::array<unsigned char, sizeof a>>(a) == std::bit_cast<std::array<unsigned char, sizeof b>>(b);
}

/** A rational quaternion with a non-zero j or k part. */
rc::Gen<quaternion<rational>> with_j_or_k_part() {
  return rc::gen::suchThat(hamilton_test::small_rational_quaternion(),
                           [](const quaternion<rational>& q) { return !(q.y == 0 && q.z == 0); });
}

/** A unit rational quaternion p² / |p|², whose norm is |p|²/|p|² = 1 exactly,
 *  from an integer p with |components| <= 2^6 (small enough for the rotation's intermediates:
 *  denominators divide |p|^4 E <= 2^35, values stay below 2^13). */
rc::Gen<quaternion<rational>> unit_rational_quaternion() {
  const auto c = rc::gen::map(hamilton_test::centered(64), [](std::int64_t v) -> rational { return rational(v); });
  const auto p = rc::gen::suchThat(
      rc::gen::apply([](rational w, rational x, rational y, rational z) -> quaternion<rational> { return {w, x, y, z}; }, c, c,
                     c, c),
      [](const quaternion<rational>& q) { return !(q == quaternion<rational>::zero()); });
  return rc::gen::map(p, [](const quaternion<rational>& q) -> quaternion<rational> { return q * q / squared_norm(q); });
}

// Floating point: bad input, and NaN --------------------------------------------------------

template<class F> bool same_bits(const vec3<F>& a, const vec3<F>& b) {
  return std::bit_cast<std::array<unsigned char, sizeof a>>(a) == std::bit_cast<std::array<unsigned char, sizeof b>>(b);
}
template<class F> bool all_nan(const quaternion<F>& q) { return std::isnan(q.w) && std::isnan(q.x) && std::isnan(q.y) && std::isnan(q.z); }
template<class F> bool all_nan(const vec3<F>& v) { return std::isnan(v.x) && std::isnan(v.y) && std::isnan(v.z); }

/** A zero of either sign. */
template<class F> rc::Gen<F> signed_zero() { return rc::gen::element(F(0), F(-0.0)); }
/** A zero quaternion with zeros of either sign: normalize's precondition treats -0 as 0. */
template<class F> rc::Gen<quaternion<F>> signed_zero_quaternion() {
  return rc::gen::construct<quaternion<F>>(signed_zero<F>(), signed_zero<F>(), signed_zero<F>(), signed_zero<F>());
}
template<class F> rc::Gen<vec3<F>> signed_zero_vec3() { return rc::gen::construct<vec3<F>>(signed_zero<F>(), signed_zero<F>(), signed_zero<F>()); }

/** The exponent range of scaled_quaternion: 2^±300 in double, 2^±40 in float (a squared norm
 *  stays finite and normal). */
template<class F> constexpr int range = std::numeric_limits<F>::digits > 24 ? 300 : 40;

/** A unit quaternion (within a few ulps), normalize of a random one. */
template<class F> rc::Gen<quaternion<F>> unit_quaternion() {
  return rc::gen::map(hamilton_test::scaled_quaternion<F>(range<F>), [](const quaternion<F>& q) { return normalize(q); });
}
/** A quaternion that slerp's precondition rejects: |q|² off 1 by more than 2^-26 (double) or
 *  2^-12 (float): zero, random ones from 2^-300 to 2^300, or within 2^-10 of unit norm. */
template<class F> rc::Gen<quaternion<F>> non_unit_quaternion() {
  const auto off_unit = [](const quaternion<F>& q) {
    const F tolerance = std::numeric_limits<F>::digits > 24 ? F(0x1p-26) : F(0x1p-12);
    return !(std::fabs(squared_norm(q) - F(1)) <= tolerance);
  };
  return rc::gen::weightedOneOf<quaternion<F>>({
      {1, rc::gen::just(quaternion<F>::zero())},
      {4, rc::gen::suchThat(hamilton_test::scaled_quaternion<F>(range<F>), off_unit)},
      {2, rc::gen::suchThat(rc::gen::map(unit_quaternion<F>(), [](const quaternion<F>& q) { return q * F(1 + 0x1p-10); }), off_unit)},
  });
}

/** NaN of either sign. */
template<class F> rc::Gen<F> nan() {
  return rc::gen::element(std::numeric_limits<F>::quiet_NaN(), -std::numeric_limits<F>::quiet_NaN());
}
/** q with its component number `place` replaced by a NaN. */
template<class F> quaternion<F> with_nan(quaternion<F> q, int place, F nan) {
  (place == 0 ? q.w : place == 1 ? q.x : place == 2 ? q.y : q.z) = nan;
  return q;
}
template<class F> vec3<F> with_nan(vec3<F> v, int place, F nan) {
  (place == 0 ? v.x : place == 1 ? v.y : v.z) = nan;
  return v;
}
template<class F> rc::Gen<quaternion<F>> quaternion_with_a_nan() {
  return rc::gen::apply([](const quaternion<F>& q, int place, F n) { return with_nan(q, place, n); },
                        hamilton_test::scaled_quaternion<F>(range<F>), rc::gen::inRange(0, 4), nan<F>());
}
template<class F> rc::Gen<vec3<F>> vec3_with_a_nan() {
  return rc::gen::apply([](const vec3<F>& v, int place, F n) { return with_nan(v, place, n); }, hamilton_test::scaled_vec3<F>(range<F>),
                        rc::gen::inRange(0, 3), nan<F>());
}
/** An angle in [-8, 8] on a grid of 2^-20. */
template<class F> rc::Gen<F> some_angle() {
  return rc::gen::map(hamilton_test::centered(std::int64_t(8) << 20), [](std::int64_t k) { return F(k) / F(1 << 20); });
}
/** t in [0, 1]: 0, 1, or on a grid of 2^-20 in between. */
template<class F> rc::Gen<F> some_fraction() {
  return rc::gen::weightedOneOf<F>({{1, rc::gen::element(F(0), F(1))},
                                    {4, rc::gen::map(rc::gen::resize(100, rc::gen::inRange(0, (1 << 20) + 1)), [](int k) { return F(k) / F(1 << 20); })}});
}

}  // namespace

TEST_CASE("set_precondition_handler returns the previous handler and nullptr restores the default") {
  const hamilton::precondition_handler original = hamilton::set_precondition_handler(nullptr);
  {
    precondition_counter counter;
    CHECK(hamilton::set_precondition_handler(&precondition_counter::handle) == &precondition_counter::handle);
    (void)inverse(quaternion<double>{});
    CHECK(counter.count() == 1);
  }
  // The guard reinstalled the default (trapping) handler, which nullptr also installs.
  const hamilton::precondition_handler restored = hamilton::set_precondition_handler(original);
  CHECK(restored != &precondition_counter::handle);
  CHECK(restored == hamilton::set_precondition_handler(original));
}

TEST_CASE("inverse(quaternion<double>{}) calls the handler once and returns") {
  precondition_counter counter;
  const quaternion<double> r = inverse(quaternion<double>{});
  CHECK(counter.count() == 1);
  CHECK(contains(counter.last(), "inverse: the quaternion is zero"));
  (void)r;
}

TEST_CASE("p / zero quaternion calls the handler once, for any quaternion<double> p") {
  rc::prop("p / 0 calls the handler once", [] {
    const quaternion<double> p = *hamilton_test::scaled_quaternion<double>(100);
    precondition_counter counter;
    (void)(p / quaternion<double>::zero());
    RC_ASSERT(counter.count() == 1);
    RC_ASSERT(contains(counter.last(), "operator/: the quaternion divisor is zero"));
  });
}

TEST_CASE("inverse(complex<double>{}) and c / complex zero call the handler once") {
  precondition_counter counter;
  (void)inverse(complex<double>{});
  CHECK(counter.take() == 1);
  CHECK(contains(counter.last(), "inverse: the complex number is zero"));
  (void)(complex<double>{3, 4} / complex<double>{});
  CHECK(counter.take() == 1);
  CHECK(contains(counter.last(), "operator/: the complex divisor is zero"));
}

TEST_CASE("rotate and to_matrix of a non-unit rational quaternion call the handler once") {
  rc::prop("|q|^2 != 1: rotate and to_matrix call the handler once", [] {
    const quaternion<rational> q = *rc::gen::suchThat(hamilton_test::small_rational_quaternion(),
                                                      [](const quaternion<rational>& q) { return squared_norm(q) != 1; });
    const vec3<rational> v = *hamilton_test::small_rational_vec3();
    precondition_counter counter;
    (void)rotate(q, v);
    RC_ASSERT(counter.take() == 1);
    RC_ASSERT(contains(counter.last(), "rotate: q is not a unit quaternion"));
    (void)to_matrix(q);
    RC_ASSERT(counter.take() == 1);
  });
}

TEST_CASE("rotate and to_matrix of a unit rational quaternion call no handler and equal rotate_exact and to_matrix_exact") {
  rc::prop("|q|^2 == 1: no handler call, same result as the exact forms", [] {
    const quaternion<rational> q = *unit_rational_quaternion();
    const vec3<rational> v = *hamilton_test::small_rational_vec3();
    precondition_counter counter;
    RC_ASSERT(squared_norm(q) == 1);
    RC_ASSERT(rotate(q, v) == rotate_exact(q, v));
    RC_ASSERT(to_matrix(q) == to_matrix_exact(q));
    RC_ASSERT(counter.count() == 0);
  });
}

TEST_CASE("to_complex of a quaternion with a j or k part calls the handler once") {
  rc::prop("to_complex(w + xi + yj + zk), y or z != 0, calls the handler once", [] {
    const quaternion<rational> q = *with_j_or_k_part();
    precondition_counter counter;
    (void)to_complex(q);
    RC_ASSERT(counter.count() == 1);
    RC_ASSERT(contains(counter.last(), "to_complex: the quaternion has a j or k part"));
  });
}

TEST_CASE("try_to_complex(q) is nullopt exactly when q has a j or k part and otherwise equals to_complex(q)") {
  rc::prop("try_to_complex against the definition w + xi", [] {
    const quaternion<rational> q = *rc::gen::weightedOneOf<quaternion<rational>>(
        {{1, with_j_or_k_part()},
         {1, rc::gen::map(hamilton_test::small_rational_quaternion(), [](quaternion<rational> p) -> quaternion<rational> {
            return {p.w, p.x, 0, 0};
          })}});
    const bool planar = q.y == 0 && q.z == 0;
    RC_CLASSIFY(planar, "in the 1-i plane");
    precondition_counter counter;
    const std::optional<complex<rational>> c = try_to_complex(q);
    RC_ASSERT(c.has_value() == planar);
    if (planar) {
      RC_ASSERT(*c == (complex<rational>{q.w, q.x}));
      RC_ASSERT(to_complex(q) == *c);
    }
    RC_ASSERT(counter.count() == 0);
  });
}

TEST_CASE("try_inverse(0) is nullopt and try_inverse(q) == inverse(q) otherwise, in double bit for bit and in rational") {
  precondition_counter counter;
  CHECK_FALSE(try_inverse(quaternion<double>::zero()).has_value());
  CHECK_FALSE(try_inverse(quaternion<rational>::zero()).has_value());
  CHECK_FALSE(try_inverse(complex<double>::zero()).has_value());
  CHECK_FALSE(try_inverse(complex<rational>::zero()).has_value());
  CHECK(counter.count() == 0);
  rc::prop("try_inverse(q) == inverse(q), q != 0", [] {
    const quaternion<double> qd = *hamilton_test::scaled_quaternion<double>(300);
    const quaternion<rational> qr = *hamilton_test::small_nonzero_rational_quaternion();
    const complex<double> cd{qd.w, qd.x};
    const complex<double> cd_nonzero = cd == 0.0 ? complex<double>{qd.y, qd.z} : cd;
    const complex<rational> cr{qr.w, qr.x};
    precondition_counter inner;
    const auto td = try_inverse(qd);
    RC_ASSERT(td.has_value());
    RC_ASSERT(same_bits(*td, inverse(qd)));
    const auto tr = try_inverse(qr);
    RC_ASSERT(tr.has_value());
    RC_ASSERT(*tr == inverse(qr));
    RC_ASSERT(*tr * qr == 1);
    const auto tc = try_inverse(cd_nonzero);
    RC_ASSERT(tc.has_value());
    RC_ASSERT(same_bits(*tc, inverse(cd_nonzero)));
    if (!(cr == rational(0))) {
      const auto tcr = try_inverse(cr);
      RC_ASSERT(tcr.has_value());
      RC_ASSERT(*tcr * cr == rational(1));
    }
    RC_ASSERT(inner.count() == 0);
  });
}

TEST_CASE("rational overflow and division by zero call the handler exactly once and return") {
  struct overflow_case {
    const char* what;
    std::function<rational()> run;
    const char* message;
  };
  const overflow_case cases[] = {
      {"rational(INT64_MAX) + 1", [] { return rational(int64_max) + 1; }, "does not fit in 64 bits"},
      {"rational(INT64_MIN) - 1", [] { return rational(int64_min) - 1; }, "does not fit in 64 bits"},
      {"rational(INT64_MAX) * 2", [] { return rational(int64_max) * 2; }, "does not fit in 64 bits"},
      {"rational(1, INT64_MAX) * rational(1, 2)", [] { return rational(1, int64_max) * rational(1, 2); }, "does not fit in 64 bits"},
      {"-rational(INT64_MIN)", [] { return -rational(int64_min); }, "does not fit in 64 bits"},
      {"rational(INT64_MIN, -1)", [] { return rational(int64_min, -1); }, "does not fit in 64 bits"},
      {"rational(1) / rational(INT64_MIN)", [] { return rational(1) / rational(int64_min); }, "does not fit in 64 bits"},
      {"rational(2^63 as uint64_t)", [] { return rational(std::uint64_t(1) << 63); }, "the integer does not fit in 64 bits"},
      {"rational(1, 0)", [] { return rational(1, 0); }, "the denominator is zero"},
      {"rational(1) / rational(0)", [] { return rational(1) / rational(0); }, "division by zero"},
  };
  for (const overflow_case& c : cases) {
    CAPTURE(c.what);
    precondition_counter counter;
    const rational r = c.run();
    CHECK(counter.count() == 1);
    CHECK(contains(counter.last(), c.message));
    CHECK(r == 0);  // the documented value after a returned handler
  }
  // And the neighbours that fit call nothing.
  precondition_counter counter;
  CHECK(rational(int64_max - 1) + 1 == rational(int64_max));
  CHECK(rational(int64_min + 1) - 1 == rational(int64_min));
  CHECK(rational(1, int64_max) * rational(int64_max, 2) == rational(1, 2));
  CHECK(rational(int64_min) / rational(2) == rational(int64_min / 2));
  CHECK(counter.count() == 0);
}

// Floating point: bad input at run time ------------------------------------------------------
// What the functions give after the handler returns is no contract (a defined value, nothing
// more); it is written here for the record: normalize(0) = 0/0 in every component, NaN;
// from_axis_angle(0, θ) = (cos(θ/2), NaN, NaN, NaN) (the axis divided by its norm, 0/0);
// slerp of non-unit p, q: the formula evaluated on them as they are.

#define HAMILTON_BOTH_TYPES(name, body)                                    \
  TEST_CASE(name " (double)") { rc::prop(name " (double)", body<double>); } \
  TEST_CASE(name " (float)") { rc::prop(name " (float)", body<float>); }

namespace {

template<class F> void normalize_of_zero_calls_the_handler_once() {
  const quaternion<F> zero = *signed_zero_quaternion<F>();
  precondition_counter counter;
  (void)normalize(zero);
  RC_ASSERT(counter.count() == 1);
  RC_ASSERT(contains(counter.last(), "normalize: the quaternion is zero"));
}

template<class F> void from_axis_angle_with_a_zero_axis_calls_the_handler_once() {
  const vec3<F> axis = *signed_zero_vec3<F>();
  const F theta = *some_angle<F>();
  precondition_counter counter;
  (void)hamilton::from_axis_angle(axis, theta);
  RC_ASSERT(counter.count() == 1);
  RC_ASSERT(contains(counter.last(), "from_axis_angle: the axis is zero, infinite or NaN"));
}

// One call even when both are non-unit: slerp checks both in one precondition.
template<class F> void slerp_of_non_unit_quaternions_calls_the_handler_once() {
  const int which = *rc::gen::inRange(0, 3);  // p non-unit, q non-unit, both
  const quaternion<F> p = which == 1 ? *unit_quaternion<F>() : *non_unit_quaternion<F>();
  const quaternion<F> q = which == 0 ? *unit_quaternion<F>() : *non_unit_quaternion<F>();
  const F t = *some_fraction<F>();
  RC_LOG() << "|p|^2 = " << hamilton_test::show_scalar(squared_norm(p)) << ", |q|^2 = " << hamilton_test::show_scalar(squared_norm(q)) << '\n';
  precondition_counter counter;
  (void)slerp(p, q, t);
  RC_ASSERT(counter.count() == 1);
  RC_ASSERT(contains(counter.last(), "slerp: "));
}

template<class F> void slerp_of_unit_quaternions_calls_nothing() {
  const quaternion<F> p = *unit_quaternion<F>(), q = *unit_quaternion<F>();
  const F t = *some_fraction<F>();
  precondition_counter counter;
  (void)slerp(p, q, t);
  RC_ASSERT(counter.count() == 0);
}

// try_normalize against the unchecked form, bit for bit, over 2^±1000 (double) and 2^±100
// (float), both ends of the range included through normalize's power-of-two scaling.
template<class F> void try_normalize_is_nullopt_at_zero_and_normalize_elsewhere() {
  constexpr bool is_double = std::numeric_limits<F>::digits > 24;
  const bool zero = *rc::gen::weightedOneOf<bool>({{1, rc::gen::just(true)}, {4, rc::gen::just(false)}});
  RC_CLASSIFY(zero, "zero");
  precondition_counter counter;
  if (zero) {
    RC_ASSERT(!try_normalize(*signed_zero_quaternion<F>()).has_value());
  } else {
    const quaternion<F> q = *hamilton_test::scaled_quaternion<F>(is_double ? 1000 : 100);
    const std::optional<quaternion<F>> t = try_normalize(q);
    RC_ASSERT(t.has_value());
    RC_ASSERT(same_bits(*t, normalize(q)));
  }
  RC_ASSERT(counter.count() == 0);
}

template<class F> void try_from_axis_angle_is_nullopt_for_a_zero_axis_and_from_axis_angle_elsewhere() {
  constexpr bool is_double = std::numeric_limits<F>::digits > 24;
  const bool zero = *rc::gen::weightedOneOf<bool>({{1, rc::gen::just(true)}, {4, rc::gen::just(false)}});
  const F theta = *some_angle<F>();
  RC_CLASSIFY(zero, "zero axis");
  precondition_counter counter;
  if (zero) {
    RC_ASSERT(!try_from_axis_angle(*signed_zero_vec3<F>(), theta).has_value());
  } else {
    const vec3<F> axis = *hamilton_test::scaled_vec3<F>(is_double ? 1000 : 100);
    const std::optional<quaternion<F>> t = try_from_axis_angle(axis, theta);
    RC_ASSERT(t.has_value());
    RC_ASSERT(same_bits(*t, hamilton::from_axis_angle(axis, theta)));
  }
  RC_ASSERT(counter.count() == 0);
}

// NaN propagates (DESIGN.md, error policy: NaN in, NaN out, as in C), and a NaN passes the
// preconditions: no handler call. The exception is from_axis_angle's axis, which must be a
// finite direction (so that a bad axis fails constant evaluation at the precondition, not inside
// the math): a NaN there calls the handler once, and the result is still NaN. The oracle is that
// contract; where an output does not depend on the NaN input, the test says what it is instead.

// normalize: |q| is NaN, so every component q_i / |q| is.
template<class F> void normalize_of_a_nan_is_nan() {
  const quaternion<F> q = *quaternion_with_a_nan<F>();
  precondition_counter counter;
  const quaternion<F> n = normalize(q);
  const std::optional<quaternion<F>> t = try_normalize(q);
  RC_LOG() << "normalize(" << q << ") = " << n << '\n';
  RC_ASSERT(all_nan(n));
  RC_ASSERT(t.has_value());
  RC_ASSERT(all_nan(*t));
  RC_ASSERT(counter.count() == 0);
}

// from_axis_angle: a NaN angle makes sin and cos NaN, so all four components; an infinite angle
// too (sin and cos of ±inf are NaN). A NaN axis component makes |axis|, hence x, y and z, NaN,
// while w = cos(θ/2) does not depend on the axis and is exactly that.
template<class F> void from_axis_angle_of_a_nan_is_nan() {
  const vec3<F> axis = *hamilton_test::scaled_vec3<F>(range<F>);
  const F bad_angle = *rc::gen::element(std::numeric_limits<F>::quiet_NaN(), -std::numeric_limits<F>::quiet_NaN(),
                                        std::numeric_limits<F>::infinity(), -std::numeric_limits<F>::infinity());
  const vec3<F> bad_axis = *vec3_with_a_nan<F>();
  const F theta = *some_angle<F>();
  precondition_counter counter;
  const quaternion<F> a = hamilton::from_axis_angle(axis, bad_angle);
  RC_ASSERT(counter.take() == 0);  // a NaN or infinite angle is no violation: NaN out
  const quaternion<F> b = hamilton::from_axis_angle(bad_axis, theta);
  RC_ASSERT(counter.take() == 1);  // a NaN axis violates the precondition (finite, not zero), once
  RC_ASSERT(contains(counter.last(), "from_axis_angle: the axis is zero, infinite or NaN"));
  RC_LOG() << "from_axis_angle(" << axis << ", " << hamilton_test::show_scalar(bad_angle) << ") = " << a << "\nfrom_axis_angle(" << bad_axis
           << ", " << hamilton_test::show_scalar(theta) << ") = " << b << '\n';
  RC_ASSERT(all_nan(a));
  RC_ASSERT(std::isnan(b.x) && std::isnan(b.y) && std::isnan(b.z));
  RC_ASSERT(b.w == hamilton::math::cos(theta / F(2)));
}

// slerp: a NaN component in p or q makes Ω NaN, and a NaN t the coefficients: four NaNs. The
// endpoints are the documented exceptions: t = 0 returns p as it is, t = 1 returns q (a NaN
// dot product is not < 0, so q is not negated).
template<class F> void slerp_of_a_nan_is_nan() {
  const int which = *rc::gen::inRange(0, 3);  // NaN in p, in q, or t NaN
  const quaternion<F> p = which == 0 ? *quaternion_with_a_nan<F>() : *unit_quaternion<F>();
  const quaternion<F> q = which == 1 ? *quaternion_with_a_nan<F>() : *unit_quaternion<F>();
  const F t = which == 2 ? *nan<F>() : *some_fraction<F>();
  precondition_counter counter;
  const quaternion<F> s = slerp(p, q, t);
  RC_LOG() << "slerp(" << p << ", " << q << ", " << hamilton_test::show_scalar(t) << ") = " << s << '\n';
  if (which != 2 && t == F(0)) {
    RC_ASSERT(same_bits(s, p));
  } else if (which != 2 && t == F(1)) {
    RC_ASSERT(same_bits(s, q));  // dot(p, q) is NaN, not < 0
  } else {
    RC_ASSERT(all_nan(s));
  }
  RC_ASSERT(counter.count() == 0);
}

// rotate: a NaN in q reaches every component through t = 2 u × v and u × t (w multiplies t); a
// NaN in v reaches its own component through v and the other two through t.
template<class F> void rotate_of_a_nan_is_nan() {
  const bool in_q = *rc::gen::arbitrary<bool>();
  const quaternion<F> q = in_q ? *quaternion_with_a_nan<F>() : *unit_quaternion<F>();
  const vec3<F> v = in_q ? *hamilton_test::scaled_vec3<F>(range<F>) : *vec3_with_a_nan<F>();
  precondition_counter counter;
  const vec3<F> r = rotate(q, v);
  RC_LOG() << "rotate(" << q << ", " << v << ") = " << r << '\n';
  RC_ASSERT(all_nan(r));
  RC_ASSERT(counter.count() == 0);
}

// The toolkit's preconditions: from_two_vectors and swing_twist take finite, non-zero vectors
// (a zero, infinite or NaN one: one handler call, NaN components), to_rotation_vector a unit
// quaternion, from_rotation_vector a vector of finite length (a NaN or infinite component: one
// call, NaN components); the try_ forms return nullopt where the precondition fails and the
// plain form's bits elsewhere.
template<class F> rc::Gen<vec3<F>> bad_vector() {
  constexpr F inf = std::numeric_limits<F>::infinity();
  return rc::gen::weightedOneOf<vec3<F>>({{2, signed_zero_vec3<F>()}, {1, vec3_with_a_nan<F>()},
                                           {1, rc::gen::just(vec3<F>{F(1), -inf, F(0)})}});
}
template<class F> void from_two_vectors_of_a_bad_vector_calls_the_handler_once() {
  const vec3<F> good = *hamilton_test::scaled_vec3<F>(range<F>), bad = *bad_vector<F>();
  const bool first = *rc::gen::arbitrary<bool>();
  const vec3<F> u = first ? bad : good, v = first ? good : bad;
  precondition_counter counter;
  const quaternion<F> q = from_two_vectors(u, v);
  RC_LOG() << "from_two_vectors(" << u << ", " << v << ") = " << q << '\n';
  RC_ASSERT(counter.take() == 1);
  RC_ASSERT(contains(counter.last(), "from_two_vectors: u or v is zero, infinite or NaN"));
  RC_ASSERT(all_nan(q));
  RC_ASSERT(!try_from_two_vectors(u, v).has_value());
  RC_ASSERT(counter.count() == 0);
}
template<class F> void try_from_two_vectors_is_from_two_vectors_for_good_vectors() {
  const vec3<F> u = *hamilton_test::scaled_vec3<F>(range<F>), v = *hamilton_test::scaled_vec3<F>(range<F>);
  precondition_counter counter;
  const std::optional<quaternion<F>> t = try_from_two_vectors(u, v);
  RC_ASSERT(t.has_value());
  RC_ASSERT(same_bits(*t, from_two_vectors(u, v)));
  RC_ASSERT(counter.count() == 0);
}
template<class F> void swing_twist_about_a_bad_axis_calls_the_handler_once() {
  const quaternion<F> q = *unit_quaternion<F>();
  const vec3<F> axis = *bad_vector<F>();
  precondition_counter counter;
  const hamilton::swing_twist_decomposition<F> st = swing_twist(q, axis);
  RC_ASSERT(counter.count() == 1);
  RC_ASSERT(contains(counter.last(), "swing_twist: the axis is zero, infinite or NaN"));
  RC_ASSERT(all_nan(st.swing) && all_nan(st.twist));
}
// from_matrix and nearest_rotation: a matrix not near a rotation (a reflection, a scaled
// rotation, zero, a NaN entry) calls the handler once and gives NaN; a rotation calls nothing.
template<class F> void from_matrix_of_a_non_rotation_calls_the_handler_once() {
  const hamilton::mat3<F> r = to_matrix(*unit_quaternion<F>());
  precondition_counter counter;
  (void)from_matrix(r);
  RC_ASSERT(counter.take() == 0);
  const int kind = *rc::gen::inRange(0, 4);
  hamilton::mat3<F> m = kind == 0 ? r * F(-1) : kind == 1 ? r * F(2) : kind == 2 ? hamilton::mat3<F>{} : r;
  if (kind == 3) m.m[1][2] = std::numeric_limits<F>::quiet_NaN();
  const quaternion<F> q = from_matrix(m);
  RC_ASSERT(counter.take() == 1);
  RC_ASSERT(contains(counter.last(), "from_matrix: the matrix is not near a rotation"));
  RC_ASSERT(all_nan(q));
  const hamilton::mat3<F> n = nearest_rotation(m);
  RC_ASSERT(counter.take() == 1);
  RC_ASSERT(contains(counter.last(), "nearest_rotation: the matrix is not near a rotation"));
  RC_ASSERT(std::isnan(n.m[0][0]) && std::isnan(n.m[2][2]));
}

// look_at: forward and up finite, non-zero and not parallel; uniform_rotation: uniforms in [0, 1]
template<class F> void look_at_and_uniform_rotation_check_their_preconditions() {
  const vec3<F> f = *hamilton_test::scaled_vec3<F>(range<F>);
  precondition_counter counter;
  const F s = std::ldexp(F(1), *rc::gen::inRange(-20, 21)) * F(*rc::gen::element(1, -1));
  const quaternion<F> parallel = look_at(f, vec3<F>{f.x * s, f.y * s, f.z * s});
  RC_ASSERT(counter.take() == 1);
  RC_ASSERT(contains(counter.last(), "look_at: forward or up is zero, infinite or NaN, or they are parallel"));
  RC_ASSERT(all_nan(parallel));
  RC_ASSERT(!try_look_at(f, vec3<F>{f.x * s, f.y * s, f.z * s}).has_value());
  (void)look_at(*bad_vector<F>(), f);
  RC_ASSERT(counter.take() == 1);
  (void)hamilton::uniform_rotation(F(0.5), F(1.5), F(0));
  RC_ASSERT(counter.take() == 1);
  RC_ASSERT(contains(counter.last(), "uniform_rotation: a uniform is outside [0, 1]"));
  (void)hamilton::uniform_rotation(F(0), F(1), F(0.5));
  RC_ASSERT(counter.take() == 0);
  (void)angular_velocity(*unit_quaternion<F>(), *unit_quaternion<F>(), F(0));
  RC_ASSERT(counter.take() == 1);
  RC_ASSERT(contains(counter.last(), "angular_velocity: dt is zero"));
}

template<class F> void rotation_vectors_check_their_preconditions() {
  precondition_counter counter;
  (void)to_rotation_vector(*unit_quaternion<F>());
  (void)from_rotation_vector(*hamilton_test::scaled_vec3<F>(range<F>));
  RC_ASSERT(counter.take() == 0);
  (void)to_rotation_vector(*non_unit_quaternion<F>());
  RC_ASSERT(counter.take() == 1);
  RC_ASSERT(contains(counter.last(), "to_rotation_vector: q is not a unit quaternion"));
  (void)to_euler("ZYX", *non_unit_quaternion<F>());
  RC_ASSERT(counter.take() == 1);
  RC_ASSERT(contains(counter.last(), "to_euler: q is not a unit quaternion"));
  (void)to_euler("zxz", *unit_quaternion<F>());
  RC_ASSERT(counter.take() == 0);
  const vec3<F> bad = *rc::gen::weightedOneOf<vec3<F>>({{1, vec3_with_a_nan<F>()},
                                                       {1, rc::gen::just(vec3<F>{F(0), std::numeric_limits<F>::infinity(), F(1)})}});
  const quaternion<F> q = from_rotation_vector(bad);
  RC_LOG() << "from_rotation_vector(" << bad << ") = " << q << '\n';
  RC_ASSERT(counter.take() == 1);
  RC_ASSERT(contains(counter.last(), "from_rotation_vector: |r| is not finite"));
  RC_ASSERT(all_nan(q));
}

}  // namespace

HAMILTON_BOTH_TYPES("normalize(zero quaternion, zeros of either sign) calls the handler once and returns",
                    normalize_of_zero_calls_the_handler_once)
HAMILTON_BOTH_TYPES("from_axis_angle(zero axis, θ) calls the handler once and returns, for any θ",
                    from_axis_angle_with_a_zero_axis_calls_the_handler_once)
HAMILTON_BOTH_TYPES("slerp(p, q, t) with p or q not unit (|q|^2 - 1 beyond 2^-26, 2^-12 in float) calls the handler once and returns",
                    slerp_of_non_unit_quaternions_calls_the_handler_once)
HAMILTON_BOTH_TYPES("slerp(p, q, t) of unit quaternions calls no handler", slerp_of_unit_quaternions_calls_nothing)
HAMILTON_BOTH_TYPES("try_normalize(0) is nullopt and try_normalize(q) == normalize(q) bit for bit otherwise",
                    try_normalize_is_nullopt_at_zero_and_normalize_elsewhere)
HAMILTON_BOTH_TYPES("try_from_axis_angle(0, θ) is nullopt and try_from_axis_angle(axis, θ) == from_axis_angle(axis, θ) bit for bit otherwise",
                    try_from_axis_angle_is_nullopt_for_a_zero_axis_and_from_axis_angle_elsewhere)
HAMILTON_BOTH_TYPES("normalize(q) and try_normalize(q) with a NaN component are NaN in every component, no handler call",
                    normalize_of_a_nan_is_nan)
// mean and align_vectors: an empty range, a non-unit rotation, sizes that differ, a negative or
// NaN weight, a degenerate problem each call the handler once, with the documented result; good
// arguments call nothing.
template<class F> void mean_and_align_vectors_check_their_preconditions() {
  const quaternion<F> p = *unit_quaternion<F>(), q = *unit_quaternion<F>();
  const std::vector<quaternion<F>> two{p, q};
  precondition_counter counter;
  (void)mean(two);
  (void)mean(two, std::vector<F>{F(1), F(2)});
  RC_ASSERT(counter.take() == 0);
  RC_ASSERT(mean(std::vector<quaternion<F>>{}) == quaternion<F>::identity());
  RC_ASSERT(counter.take() == 1);
  RC_ASSERT(contains(counter.last(), "mean: there are no rotations"));
  (void)mean(std::vector<quaternion<F>>{p, q * F(2)});
  RC_ASSERT(counter.take() == 1);
  RC_ASSERT(contains(counter.last(), "mean: a rotation is not a unit quaternion"));
  const int kind = *rc::gen::inRange(0, 3);
  const std::vector<F> bad = kind == 0 ? std::vector<F>{F(1), F(-1)} : kind == 1 ? std::vector<F>{F(1), std::numeric_limits<F>::quiet_NaN()}
                                                                               : std::vector<F>{F(0), F(0)};
  RC_ASSERT(mean(two, bad) == quaternion<F>::identity());
  RC_ASSERT(counter.take() == 1);
  RC_ASSERT(contains(counter.last(), "mean: a weight is negative, NaN or infinite, or none is positive"));
  (void)mean(two, std::vector<F>{F(1)});
  RC_ASSERT(counter.take() == 1);
  RC_ASSERT(contains(counter.last(), "mean: the weights and the rotations differ in number"));

  const std::vector<vec3<F>> from{vec3<F>{F(1), F(0), F(0)}, vec3<F>{F(0), F(1), F(0)}};
  const std::vector<vec3<F>> to{rotate(p, from[0]), rotate(p, from[1])};
  (void)align_vectors(from, to);
  (void)align_vectors(from, to, std::vector<F>{F(1), F(3)});
  RC_ASSERT(counter.take() == 0);
  const std::vector<vec3<F>> parallel{from[0], from[0] * F(2)};
  const quaternion<F> degenerate = align_vectors(parallel, std::vector<vec3<F>>{to[0], to[0]});
  RC_ASSERT(counter.take() == 1);
  RC_ASSERT(contains(counter.last(), "align_vectors: the problem is degenerate"));
  RC_ASSERT(std::fabs(squared_norm(degenerate) - F(1)) <= 4 * std::numeric_limits<F>::epsilon());  // still a rotation
  RC_ASSERT(align_vectors(from, std::vector<vec3<F>>{to[0]}) == quaternion<F>::identity());
  RC_ASSERT(counter.take() == 1);
  (void)align_vectors(from, to, bad);
  RC_ASSERT(counter.take() == 1);
  RC_ASSERT(!try_align_vectors(from, to, bad) && !try_align_vectors(parallel, to));
  RC_ASSERT(counter.take() == 0);
}

HAMILTON_BOTH_TYPES("from_axis_angle with a NaN or infinite angle is all NaN; with a NaN axis component (one handler call) x, y, z are NaN and w is cos(θ/2)",
                    from_axis_angle_of_a_nan_is_nan)
HAMILTON_BOTH_TYPES("slerp with a NaN in p, q or t is all NaN, but exactly p at t = 0 and q at t = 1; no handler call",
                    slerp_of_a_nan_is_nan)
HAMILTON_BOTH_TYPES("rotate(q, v) with a NaN in q or v is NaN in every component, no handler call", rotate_of_a_nan_is_nan)
HAMILTON_BOTH_TYPES("from_two_vectors with a zero, infinite or NaN vector calls the handler once and is NaN; try_from_two_vectors is nullopt",
                    from_two_vectors_of_a_bad_vector_calls_the_handler_once)
HAMILTON_BOTH_TYPES("try_from_two_vectors(u, v) == from_two_vectors(u, v) bit for bit for finite non-zero u and v, no handler call",
                    try_from_two_vectors_is_from_two_vectors_for_good_vectors)
HAMILTON_BOTH_TYPES("swing_twist about a zero, infinite or NaN axis calls the handler once and gives NaN parts",
                    swing_twist_about_a_bad_axis_calls_the_handler_once)
HAMILTON_BOTH_TYPES("look_at of parallel, zero or NaN vectors, uniform_rotation of a uniform outside [0, 1], angular_velocity with dt = 0 call the handler once",
                    look_at_and_uniform_rotation_check_their_preconditions)
HAMILTON_BOTH_TYPES("from_matrix and nearest_rotation of a reflection, 2R, zero or a NaN entry call the handler once and give NaN",
                    from_matrix_of_a_non_rotation_calls_the_handler_once)
HAMILTON_BOTH_TYPES("mean and align_vectors with an empty range, a non-unit rotation, differing sizes, a bad weight or a degenerate problem call the handler once; try_align_vectors none",
                    mean_and_align_vectors_check_their_preconditions)
HAMILTON_BOTH_TYPES("to_rotation_vector and to_euler of a non-unit q and from_rotation_vector of a NaN or infinite r call the handler once",
                    rotation_vectors_check_their_preconditions)

// Infinite components at run time, after C's Annex G (the same values proofs/user_contract.cpp
// proves at compile time): the direction of the infinite components for normalize, 0 for the
// inverse and for division by an infinite quaternion; NaN anywhere gives NaN. No handler call.
TEST_CASE("normalize, inverse and division of infinite quaternions follow Annex G, at run time") {
  rc::prop("infinite components: direction, zero; NaN gives NaN", [] {
    constexpr double inf = std::numeric_limits<double>::infinity();
    const quaternion<double> finite = *hamilton_test::scaled_quaternion<double>(300);
    const int place = *rc::gen::inRange(0, 4);
    const bool negative = *rc::gen::arbitrary<bool>();
    std::array<double, 4> c{finite.w, finite.x, finite.y, finite.z};
    c[std::size_t(place)] = negative ? -inf : inf;
    const quaternion<double> q{c[0], c[1], c[2], c[3]};
    std::array<double, 4> d{0, 0, 0, 0};
    d[std::size_t(place)] = negative ? -1 : 1;
    precondition_counter counter;
    const quaternion<double> n = normalize(q);
    RC_ASSERT(n == (quaternion<double>{d[0], d[1], d[2], d[3]}));
    RC_ASSERT(inverse(q) == 0.0);
    RC_ASSERT(finite / q == 0.0);
    RC_ASSERT(norm(q) == inf);
    quaternion<double> with_nan = q;
    with_nan.w = std::numeric_limits<double>::quiet_NaN();
    if (place == 0) with_nan.x = inf;
    RC_ASSERT(all_nan(normalize(with_nan)));
    RC_ASSERT(all_nan(inverse(with_nan)));
    RC_ASSERT(counter.count() == 0);
  });
}

TEST_CASE("renormalize keeps a long chain of float products within rotate's tolerance") {
  rc::prop("10000 products, renormalized every 100, pass rotate's precondition", [] {
    precondition_counter counter;
    quaternion<float> q = quaternion<float>::one();
    const quaternion<float> step = normalize(*hamilton_test::scaled_quaternion<float>(0));
    for (int i = 1; i <= 10000; ++i) {
      q = q * step;
      if (i % 100 == 0) q = hamilton::renormalize(q);
    }
    const float drift = squared_norm(q) - 1.0f;
    RC_ASSERT(std::fabs(drift) < 1e-5f);
    (void)rotate(q, vec3<float>{1, 0, 0});
    RC_ASSERT(counter.count() == 0);
  });
}

// The special values each function's comment states (functions.hpp, quaternion.hpp), at run
// time: ±0, ±inf and NaN components.
TEST_CASE("exp, log, sqrt, abs, arg of quaternions and complex numbers give the documented special values") {
  using std::isnan;
  constexpr double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  constexpr double pi = 3.141592653589793;
  precondition_counter counter;
  using Q = quaternion<double>;
  using C = complex<double>;
  CHECK(exp(Q{-inf, 0, 0, 0}) == 0.0);
  const Q e = exp(Q{inf, 0, 0, 0});
  CHECK((e.w == inf && isnan(e.x) && isnan(e.y) && isnan(e.z)));
  CHECK(all_nan(exp(Q{nan, 1, 0, 0})));
  CHECK(all_nan(exp(Q{0, inf, 0, 0})));
  CHECK(log(Q{0, 0, 0, 0}) == Q{-inf, 0, 0, 0});
  CHECK(log(Q{-0.0, 0, 0, 0}) == Q{-inf, 0, 0, 0});
  CHECK(log(Q{-1, 0, 0, 0}) == Q{0, pi, 0, 0});
  CHECK(log(Q{inf, 0, 0, 0}) == Q{inf, 0, 0, 0});
  CHECK(isnan(log(Q{nan, 0, 0, 0}).w));
  CHECK(same_bits(sqrt(Q{-0.0, 0, 0, 0}), Q{-0.0, 0, 0, 0}));
  CHECK(sqrt(Q{-4, 0, 0, 0}) == Q{0, 2, 0, 0});
  CHECK(sqrt(Q{inf, 0, 0, 0}) == Q{inf, 0, 0, 0});
  CHECK(sqrt(Q{-inf, 0, 0, 0}) == Q{0, inf, 0, 0});
  CHECK(all_nan(sqrt(Q{nan, 0, 0, 0})));
  CHECK(log(C{0, 0}) == C{-inf, 0});
  CHECK(log(C{-0.0, 0}) == C{-inf, pi});
  CHECK(same_bits(sqrt(C{-0.0, -0.0}), C{0, -0.0}));
  CHECK(sqrt(C{-inf, 1}) == C{0, inf});
  const C s = sqrt(C{inf, nan});
  CHECK((s.re == inf && isnan(s.im)));
  CHECK(abs(C{inf, nan}) == inf);
  CHECK(arg(C{-0.0, -0.0}) == -pi);
  CHECK(counter.count() == 0);
}

TEST_CASE("over the rationals, inverse(0), p / 0, q / 0 and rotate_exact(0, v) call the handler once and return zero") {
  precondition_counter counter;
  const quaternion<rational> p{1, 2, 3, 4};
  CHECK(inverse(quaternion<rational>{}) == quaternion<rational>::zero());
  CHECK(counter.take() == 1);
  CHECK(p / quaternion<rational>{} == quaternion<rational>::zero());
  CHECK(counter.take() == 1);
  CHECK(p / rational(0) == quaternion<rational>::zero());
  CHECK(counter.take() == 1);
  CHECK(inverse(complex<rational>{}) == complex<rational>::zero());
  CHECK(counter.take() == 1);
  CHECK(rotate_exact(quaternion<rational>{}, vec3<rational>{1, 2, 3}) == vec3<rational>{0, 0, 0});
  CHECK(counter.take() == 1);
  CHECK(hamilton::pow(quaternion<int>{1, 1, 0, 0}, -2) == quaternion<int>::zero());
  CHECK(counter.take() == 1);
  CHECK(contains(counter.last(), "pow: a negative exponent"));
}
