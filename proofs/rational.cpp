// Proofs for rational.hpp: exact, in lowest terms, ordered. static_assert only.
#include <hamilton/concepts.hpp>
#include <hamilton/rational.hpp>

#include <cstdint>
#include <limits>

namespace {
using hamilton::rational;
constexpr std::int64_t max = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t min = std::numeric_limits<std::int64_t>::min();

static_assert(rational(6, -4).numerator() == -3 && rational(6, -4).denominator() == 2, "lowest terms, positive denominator");
static_assert(rational(0, -5) == 0 && rational(0, -5).denominator() == 1, "zero is 0/1");
static_assert(rational() == 0 && rational(7) == rational(14, 2), "construction");
static_assert(rational(1, 3) + rational(1, 6) == rational(1, 2) && rational(1, 2) - rational(1, 3) == rational(1, 6), "sum and difference");
static_assert(rational(2, 3) * rational(9, 4) == rational(3, 2) && rational(2, 3) / rational(4, 9) == rational(3, 2), "product and quotient");
static_assert(rational(1, 3) / rational(-2) == rational(-1, 6), "dividing by a negative keeps the denominator positive");
static_assert(-rational(3, 7) == rational(-3, 7) && -(-rational(3, 7)) == rational(3, 7), "negation");
static_assert(rational(1, 3) < rational(1, 2) && rational(-1, 2) < rational(-1, 3) && rational(-7, 3) < -2, "ordering");
static_assert(rational(355, 113) < rational(22, 7) && !(rational(22, 7) <= rational(355, 113)), "355/113 < 22/7");
static_assert(rational(max, max - 1) < rational(max - 1, max - 2), "ordering near 2⁶³ without overflow (no cross products)");
static_assert(rational(max - 1, max) < rational(max, max - 1) && rational(1, max) < rational(1, max - 1), "more of it");
static_assert((rational(min) <=> rational(max)) < 0 && rational(min) < rational(min + 1), "the extremes");
static_assert(rational(max, 3) * rational(3, max) == 1, "cross-cancellation keeps large products in range");
static_assert(rational(1, max) + rational(1, max) == rational(2, max), "Knuth's sum divides by gcd(b, d) first: no max² intermediate");
static_assert(double(rational(1, 4)) == 0.25 && float(rational(-3, 2)) == -1.5f, "conversion to floating point");

// Concepts: which scalars are rings and fields
using hamilton::field_scalar, hamilton::real_field_scalar, hamilton::ring_scalar;
static_assert(ring_scalar<rational> && field_scalar<rational> && !real_field_scalar<rational>, "rational is a field, not a real field");
}  // namespace

namespace {
// Exact whenever the result fits: no intermediate may overflow where the result does not
constexpr std::int64_t big = (std::int64_t(1) << 62) + 1;  // odd, not a multiple of 3
static_assert(rational(big, 6) + rational(big, 6) == rational(big, 3), "a sum whose intermediate exceeds 64 bits");
static_assert(rational(min) / rational(min) == 1 && rational(2) / rational(min) == rational(-1, std::int64_t(1) << 62),
              "dividing by INT64_MIN where the quotient fits");
static_assert(rational(min) - rational(min) == 0 && rational(min + 1) - rational(1) == rational(min), "differences at the edge");
static_assert(rational(min, 2) * 2 == rational(min), "INT64_MIN as a product");
}  // namespace
