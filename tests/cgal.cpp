// tests/cgal.cpp: exact rotations against CGAL's exact kernels, compared exactly, and
// hamilton::rational against CGAL::Exact_rational (GMP's mpq_class) on the same inputs.
// Two kernels: Simple_cartesian<Exact_rational>, and Epeck, whose FT is a lazy exact number
// (an interval, with the exact mpq computed when a comparison needs it).
// CGAL's target adds -frounding-math for GCC, which then refuses floating-point constant
// evaluation: this file has no static_assert on float or double.
#include <compare>
#include <cstdint>
#include <limits>

#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Simple_cartesian.h>
#include <rapidcheck/catch.h>

#include <hamilton/matrix.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rational.hpp>
#include <hamilton/rotation.hpp>

#include "support/generators.hpp"
#include "support/precondition_counter.hpp"
#include "support/print.hpp"

namespace {

using hamilton::mat3;
using hamilton::quaternion;
using hamilton::rational;
using hamilton::vec3;
using hamilton_test::precondition_counter;
using hamilton_test::small_nonzero_rational_quaternion;
using hamilton_test::small_rational_quaternion;
using hamilton_test::small_rational_vec3;

using exact_rational = CGAL::Exact_rational;
using rational_kernel = CGAL::Simple_cartesian<exact_rational>;
using lazy_kernel = CGAL::Epeck;
using lazy_number = lazy_kernel::FT;

// The concepts hold for CGAL's exact number types (concept checks, no floating point).
static_assert(hamilton::ring_scalar<exact_rational> && hamilton::field_scalar<exact_rational>,
              "CGAL::Exact_rational is a ring and a field scalar");
static_assert(hamilton::ring_scalar<lazy_number> && hamilton::field_scalar<lazy_number>,
              "Epeck::FT is a ring and a field scalar");
static_assert(hamilton::is_exact_scalar<exact_rational> && hamilton::is_exact_scalar<lazy_number>,
              "CGAL's exact numbers are exact scalars, so rotate checks |q|^2 == 1 exactly");

// Conversions from hamilton::rational (written `-> NT` and assigned to an NT: mpq_class's
// expression templates must not leak out of a lambda or an auto)
template<class NT> NT to_number(const rational& r) {
  const NT n(long(r.numerator())), d(long(r.denominator()));
  const NT x = n / d;
  return x;
}
template<class NT> quaternion<NT> to_number(const quaternion<rational>& q) {
  return {to_number<NT>(q.w), to_number<NT>(q.x), to_number<NT>(q.y), to_number<NT>(q.z)};
}
template<class NT> vec3<NT> to_number(const vec3<rational>& v) { return {to_number<NT>(v.x), to_number<NT>(v.y), to_number<NT>(v.z)}; }
template<class NT> mat3<NT> to_number(const mat3<rational>& m) {
  mat3<NT> r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = to_number<NT>(m.m[i][j]);
  return r;
}

// Kernel properties --------------------------------------------------------------------------

template<class K>
struct kernel_properties {
  using NT = typename K::FT;
  using point = typename K::Point_3;

  static point to_point(const vec3<NT>& v) { return point(v.x, v.y, v.z); }

  /** CGAL's affine map with hamilton's to_matrix_exact(q) as its linear part, translation 0. */
  static CGAL::Aff_transformation_3<K> linear_map(const quaternion<NT>& q) {
    const mat3<NT> m = to_matrix_exact(q);
    const NT zero(0);
    return CGAL::Aff_transformation_3<K>(m(0, 0), m(0, 1), m(0, 2), zero, m(1, 0), m(1, 1), m(1, 2), zero, m(2, 0),
                                         m(2, 1), m(2, 2), zero);
  }

  // rotate_exact(q, p) == (Aff_transformation_3 of to_matrix_exact(q))(p), exactly.
  static void rotate_exact_equals_affine_map() {
    const quaternion<NT> q = to_number<NT>(*small_nonzero_rational_quaternion());
    const vec3<NT> v = to_number<NT>(*small_rational_vec3());
    const vec3<NT> r = rotate_exact(q, v);
    RC_LOG() << "rotate_exact: " << r << '\n';
    RC_ASSERT(linear_map(q).transform(to_point(v)) == to_point(r));
  }

  // |Rp - Rp'|² == |p - p'|², exactly, with CGAL::squared_distance (p' is the origin at times).
  static void rotate_exact_preserves_squared_distance() {
    const quaternion<NT> q = to_number<NT>(*small_nonzero_rational_quaternion());
    const vec3<NT> a = to_number<NT>(*small_rational_vec3());
    const vec3<NT> b = *rc::gen::weightedOneOf<vec3<NT>>(
        {{3, rc::gen::map(small_rational_vec3(), [](const vec3<rational>& v) -> vec3<NT> { return to_number<NT>(v); })},
         {1, rc::gen::just(vec3<NT>{NT(0), NT(0), NT(0)})}});
    const point ra = to_point(rotate_exact(q, a)), rb = to_point(rotate_exact(q, b));
    RC_ASSERT(CGAL::squared_distance(ra, rb) == CGAL::squared_distance(to_point(a), to_point(b)));
  }

  // orientation(Rp1, Rp2, Rp3, Rp4) == orientation(p1, p2, p3, p4), exactly; one time in three
  // p4 = p1 + s (p2 - p1) + t (p3 - p1) is coplanar, so COPLANAR is exercised as well.
  static void rotate_exact_preserves_orientation() {
    const quaternion<NT> q = to_number<NT>(*small_nonzero_rational_quaternion());
    const vec3<NT> p1 = to_number<NT>(*small_rational_vec3()), p2 = to_number<NT>(*small_rational_vec3()),
                   p3 = to_number<NT>(*small_rational_vec3());
    const bool coplanar = *rc::gen::weightedElement<bool>({{2, false}, {1, true}});
    vec3<NT> p4 = to_number<NT>(*small_rational_vec3());
    if (coplanar) {
      const auto small = rc::gen::apply([](std::int64_t n, std::int64_t d) -> rational { return rational(n, d); },
                                        hamilton_test::centered(16), rc::gen::resize(100, rc::gen::inRange<std::int64_t>(1, 9)));
      const NT s = to_number<NT>(*small), t = to_number<NT>(*small);
      p4 = p1 + (p2 - p1) * s + (p3 - p1) * t;
    }
    const CGAL::Orientation before = CGAL::orientation(to_point(p1), to_point(p2), to_point(p3), to_point(p4));
    const CGAL::Orientation after = CGAL::orientation(to_point(rotate_exact(q, p1)), to_point(rotate_exact(q, p2)),
                                                      to_point(rotate_exact(q, p3)), to_point(rotate_exact(q, p4)));
    RC_CLASSIFY(before == CGAL::COPLANAR, "coplanar");
    RC_ASSERT(int(after) == int(before));
    if (coplanar) RC_ASSERT(int(before) == int(CGAL::COPLANAR));
  }
};

using rational_kernel_properties = kernel_properties<rational_kernel>;
using lazy_kernel_properties = kernel_properties<lazy_kernel>;

// hamilton::rational against Exact_rational ---------------------------------------------------
//
// Why the small inputs cannot overflow 64 bits. A quaternion is (a, b, c, d)/D and a vector
// (e, f, g)/E with |numerators| <= 2^10 and 1 <= D, E <= 2^7. Every intermediate of the
// product, the inverse, the sandwich and the sandwich matrix is a polynomial in these of degree
// at most 2 in q and 1 in v, so its denominator divides M = D²E <= 2^21 (D_p D_q <= 2^14 for
// a product), and its value is at most 4 |q|²|v| <= 4 (4 * 2^20 / D²)(2 * 2^10 / E) = 2^35 / M.
// hamilton::rational's addition forms a.n (b.d / g) = x_a lcm(a.d, b.d) and its product
// (a.n/g1)(b.n/g2), the numerator of the reduced result: each is at most |value| * M <= 2^35.
// The final division by |s|² = N/D² (N <= 2^22) gives numerators at most |v| E N <= 2^40.
// So everything stays below 2^41, far from 2^63; each property also asserts that the handler
// was never called.

// The property body shared by the four operations: hamilton's result, converted, equals
// Exact_rational's on the same inputs, with no precondition failure on the way.
#define HAMILTON_ASSERT_SAME_AS_EXACT(hamilton_result, exact_result)           \
  do {                                                                         \
    precondition_counter counter_;                                             \
    const auto h_ = (hamilton_result);                                         \
    RC_ASSERT(counter_.count() == 0);                                          \
    RC_LOG() << "hamilton::rational: " << h_ << '\n';                          \
    RC_ASSERT(to_number<exact_rational>(h_) == (exact_result));                \
  } while (false)

void product_equals_exact_rational() {
  const quaternion<rational> p = *small_rational_quaternion(), q = *small_rational_quaternion();
  HAMILTON_ASSERT_SAME_AS_EXACT(p * q, to_number<exact_rational>(p) * to_number<exact_rational>(q));
}
void inverse_equals_exact_rational() {
  const quaternion<rational> q = *small_nonzero_rational_quaternion();
  HAMILTON_ASSERT_SAME_AS_EXACT(inverse(q), inverse(to_number<exact_rational>(q)));
}
void rotate_exact_equals_exact_rational() {
  const quaternion<rational> q = *small_nonzero_rational_quaternion();
  const vec3<rational> v = *small_rational_vec3();
  HAMILTON_ASSERT_SAME_AS_EXACT(rotate_exact(q, v), rotate_exact(to_number<exact_rational>(q), to_number<exact_rational>(v)));
}
void to_matrix_exact_equals_exact_rational() {
  const quaternion<rational> q = *small_nonzero_rational_quaternion();
  HAMILTON_ASSERT_SAME_AS_EXACT(to_matrix_exact(q), to_matrix_exact(to_number<exact_rational>(q)));
}

// Full 64-bit numerators and denominators: any bit width, the extremes, and equal or nearly
// equal pairs, so that the continued-fraction comparison meets ties and long expansions.
constexpr std::int64_t int64_max = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t int64_min = std::numeric_limits<std::int64_t>::min();

rc::Gen<std::int64_t> wide_integer() {
  return rc::gen::weightedOneOf<std::int64_t>({
      {4, rc::gen::apply([](std::int64_t v, int shift) -> std::int64_t { return v >> shift; },
                         hamilton_test::uniform<std::int64_t>(), rc::gen::resize(100, rc::gen::inRange(0, 64)))},
      {1, rc::gen::element<std::int64_t>(0, 1, -1, int64_max, int64_min, int64_max - 1, int64_min + 1)},
  });
}
rc::Gen<std::int64_t> wide_denominator() {
  return rc::gen::map(wide_integer(), [](std::int64_t d) -> std::int64_t {
    return d == 0 ? 1 : d == int64_min ? int64_max : d < 0 ? -d : d;
  });
}
rc::Gen<rational> wide_rational() {
  return rc::gen::apply([](std::int64_t n, std::int64_t d) -> rational { return rational(n, d); }, wide_integer(),
                        wide_denominator());
}
rc::Gen<std::pair<rational, rational>> wide_pair() {
  return rc::gen::weightedOneOf<std::pair<rational, rational>>({
      {4, rc::gen::pair(wide_rational(), wide_rational())},
      {1, rc::gen::map(wide_rational(), [](rational a) -> std::pair<rational, rational> { return {a, a}; })},
      // n/d against (n ± 1)/d and n/(d ± 1): adjacent values, long common expansions
      {1, rc::gen::apply(
              [](std::int64_t n, std::int64_t d, int which) -> std::pair<rational, rational> {
                const std::int64_t n2 = n == int64_max ? n - 1 : n + 1;
                const std::int64_t d2 = d == int64_max ? d - 1 : d + 1;
                return {rational(n, d), which ? rational(n2, d) : rational(n, d2)};
              },
              wide_integer(), wide_denominator(), rc::gen::element(0, 1))},
  });
}

bool fits_in_64_bits(const exact_rational& x) { return x.get_num().fits_slong_p() && x.get_den().fits_slong_p(); }

}  // namespace

TEST_CASE("rotate_exact(q, p) == CGAL Aff_transformation_3 of to_matrix_exact(q) applied to p, exactly in Exact_rational") {
  rc::prop("rotate_exact against Aff_transformation_3, Simple_cartesian<Exact_rational>",
           rational_kernel_properties::rotate_exact_equals_affine_map);
}
TEST_CASE("rotate_exact(q, p) == CGAL Aff_transformation_3 of to_matrix_exact(q) applied to p, exactly in Epeck") {
  rc::prop("rotate_exact against Aff_transformation_3, Epeck", lazy_kernel_properties::rotate_exact_equals_affine_map);
}
TEST_CASE("rotate_exact preserves CGAL::squared_distance exactly in Exact_rational") {
  rc::prop("squared_distance preserved, Simple_cartesian<Exact_rational>",
           rational_kernel_properties::rotate_exact_preserves_squared_distance);
}
TEST_CASE("rotate_exact preserves CGAL::squared_distance exactly in Epeck") {
  rc::prop("squared_distance preserved, Epeck", lazy_kernel_properties::rotate_exact_preserves_squared_distance);
}
TEST_CASE("rotate_exact preserves CGAL::orientation of four points exactly in Exact_rational") {
  rc::prop("orientation preserved, Simple_cartesian<Exact_rational>",
           rational_kernel_properties::rotate_exact_preserves_orientation);
}
TEST_CASE("rotate_exact preserves CGAL::orientation of four points exactly in Epeck") {
  rc::prop("orientation preserved, Epeck", lazy_kernel_properties::rotate_exact_preserves_orientation);
}

TEST_CASE("p * q in hamilton::rational == p * q in CGAL::Exact_rational") {
  rc::prop("product, rational against Exact_rational", product_equals_exact_rational);
}
TEST_CASE("inverse(q) in hamilton::rational == inverse(q) in CGAL::Exact_rational") {
  rc::prop("inverse, rational against Exact_rational", inverse_equals_exact_rational);
}
TEST_CASE("rotate_exact(q, v) in hamilton::rational == rotate_exact(q, v) in CGAL::Exact_rational") {
  rc::prop("rotate_exact, rational against Exact_rational", rotate_exact_equals_exact_rational);
}
TEST_CASE("to_matrix_exact(q) in hamilton::rational == to_matrix_exact(q) in CGAL::Exact_rational") {
  rc::prop("to_matrix_exact, rational against Exact_rational", to_matrix_exact_equals_exact_rational);
}

TEST_CASE("rational comparisons == CGAL::Exact_rational comparisons on full 64-bit numerators and denominators") {
  rc::prop("== < <=> against mpq_class", [] {
    const auto [a, b] = *wide_pair();
    const exact_rational x = to_number<exact_rational>(a), y = to_number<exact_rational>(b);
    precondition_counter counter;
    RC_ASSERT((a == b) == (x == y));
    RC_ASSERT((a < b) == (x < y));
    RC_ASSERT((a <=> b) == (cmp(x, y) <=> 0));
    RC_ASSERT((b <=> a) == (cmp(y, x) <=> 0));
    RC_ASSERT(counter.count() == 0);  // comparison never overflows
  });
}

TEST_CASE("rational + - * / == CGAL::Exact_rational when the result fits, else the handler runs, on full 64-bit inputs") {
  // Sound and complete on every input: a result without a handler call is the exact one, an
  // exact result that does not fit in 64 bits always calls the handler, and one that fits never
  // does (* and / cancel crosswise, so their factors are the result's; + and - have 128-bit
  // intermediates on this 64-bit host, where __int128 exists).
  rc::prop("+ - * / against mpq_class, overflow reported", [] {
    const auto [a, b] = *wide_pair();
    const exact_rational x = to_number<exact_rational>(a), y = to_number<exact_rational>(b);
    const int operation = *rc::gen::inRange(0, 4);
    if (operation == 3 && b == 0) return;  // division by zero is tested in preconditions.cpp
    precondition_counter counter;
    const rational r = operation == 0 ? a + b : operation == 1 ? a - b : operation == 2 ? a * b : a / b;
    exact_rational exact;
    switch (operation) {
      case 0: exact = x + y; break;
      case 1: exact = x - y; break;
      case 2: exact = x * y; break;
      default: exact = x / y; break;
    }
    const bool fits = fits_in_64_bits(exact);
    RC_LOG() << "operation " << "+-*/"[operation] << ", exact " << exact << ", hamilton " << r << ", handler calls "
             << counter.count() << '\n';
    RC_CLASSIFY(!fits, "overflow");
    if (counter.count() == 0) RC_ASSERT(fits && to_number<exact_rational>(r) == exact);
    if (!fits) RC_ASSERT(counter.count() >= 1);
    if (fits) RC_ASSERT(counter.count() == 0);
  });
}

TEST_CASE("rational + - * / == CGAL::Exact_rational on 31-bit numerators and denominators, no handler call") {
  // |n|, d < 2^31: Knuth's intermediates a.n (b.d / g) are below 2^62 and their sum below
  // 2^63, and a product of two 31-bit numbers is below 2^62, so nothing overflows.
  rc::prop("+ - * / against mpq_class", [] {
    const auto c = hamilton_test::centered((std::int64_t(1) << 31) - 1);
    const auto d = rc::gen::resize(100, rc::gen::inRange<std::int64_t>(1, std::int64_t(1) << 31));
    const rational a(*c, *d), b(*c, *d);
    const exact_rational x = to_number<exact_rational>(a), y = to_number<exact_rational>(b);
    precondition_counter counter;
    RC_ASSERT(to_number<exact_rational>(a + b) == exact_rational(x + y));
    RC_ASSERT(to_number<exact_rational>(a - b) == exact_rational(x - y));
    RC_ASSERT(to_number<exact_rational>(a * b) == exact_rational(x * y));
    if (!(b == 0)) RC_ASSERT(to_number<exact_rational>(a / b) == exact_rational(x / y));
    RC_ASSERT(counter.count() == 0);
  });
}
