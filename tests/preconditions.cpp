// tests/preconditions.cpp: bad input at run time. With a counting handler installed (it returns,
// as firmware's may), each violated precondition calls it exactly once, names the right
// condition, and the function returns without undefined behaviour (the sanitizer build runs
// these too); the checked forms return std::nullopt instead. The oracle is the precondition as
// documented in the header, and for the valid inputs the unchecked form.
#include <array>
#include <bit>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include <rapidcheck/catch.h>

#include <hamilton/complex.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rational.hpp>
#include <hamilton/rotation.hpp>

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
  CHECK(contains(counter.last(), "the quaternion is not zero"));
  (void)r;
}

TEST_CASE("p / zero quaternion calls the handler once, for any quaternion<double> p") {
  rc::prop("p / 0 calls the handler once", [] {
    const quaternion<double> p = *hamilton_test::scaled_quaternion<double>(100);
    precondition_counter counter;
    (void)(p / quaternion<double>::zero());
    RC_ASSERT(counter.count() == 1);
    RC_ASSERT(contains(counter.last(), "the divisor is not zero"));
  });
}

TEST_CASE("inverse(complex<double>{}) and c / complex zero call the handler once") {
  precondition_counter counter;
  (void)inverse(complex<double>{});
  CHECK(counter.take() == 1);
  CHECK(contains(counter.last(), "the complex number is not zero"));
  (void)(complex<double>{3, 4} / complex<double>{});
  CHECK(counter.take() == 1);
  CHECK(contains(counter.last(), "the divisor is not zero"));
}

TEST_CASE("rotate and to_matrix of a non-unit rational quaternion call the handler once") {
  rc::prop("|q|^2 != 1: rotate and to_matrix call the handler once", [] {
    const quaternion<rational> q = *rc::gen::suchThat(hamilton_test::small_rational_quaternion(),
                                                      [](const quaternion<rational>& q) { return squared_norm(q) != 1; });
    const vec3<rational> v = *hamilton_test::small_rational_vec3();
    precondition_counter counter;
    (void)rotate(q, v);
    RC_ASSERT(counter.take() == 1);
    RC_ASSERT(contains(counter.last(), "the quaternion is a unit quaternion"));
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
    RC_ASSERT(contains(counter.last(), "the quaternion lies in the 1-i plane"));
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
      {"rational(INT64_MAX) + 1", [] { return rational(int64_max) + 1; }, "fits in 64 bits"},
      {"rational(INT64_MIN) - 1", [] { return rational(int64_min) - 1; }, "fits in 64 bits"},
      {"rational(INT64_MAX) * 2", [] { return rational(int64_max) * 2; }, "fits in 64 bits"},
      {"rational(1, INT64_MAX) * rational(1, 2)", [] { return rational(1, int64_max) * rational(1, 2); }, "fits in 64 bits"},
      {"-rational(INT64_MIN)", [] { return -rational(int64_min); }, "fits in 64 bits"},
      {"rational(INT64_MIN, -1)", [] { return rational(int64_min, -1); }, "fits in 64 bits"},
      {"rational(1) / rational(INT64_MIN)", [] { return rational(1) / rational(int64_min); }, "fits in 64 bits"},
      {"rational(2^63 as uint64_t)", [] { return rational(std::uint64_t(1) << 63); }, "the integer fits in 64 bits"},
      {"rational(1, 0)", [] { return rational(1, 0); }, "the denominator is not zero"},
      {"rational(1) / rational(0)", [] { return rational(1) / rational(0); }, "the divisor is not zero"},
  };
  for (const overflow_case& c : cases) {
    CAPTURE(c.what);
    precondition_counter counter;
    const rational r = c.run();
    CHECK(counter.count() == 1);
    CHECK(contains(counter.last(), c.message));
    CHECK(r.denominator() != 0);  // a defined value, even if meaningless
  }
  // And the neighbours that fit call nothing.
  precondition_counter counter;
  CHECK(rational(int64_max - 1) + 1 == rational(int64_max));
  CHECK(rational(int64_min + 1) - 1 == rational(int64_min));
  CHECK(rational(1, int64_max) * rational(int64_max, 2) == rational(1, 2));
  CHECK(rational(int64_min) / rational(2) == rational(int64_min / 2));
  CHECK(counter.count() == 0);
}
