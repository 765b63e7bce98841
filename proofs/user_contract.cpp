// proofs/user_contract.cpp: what the user's contract accepts, proven at compile time: signed
// powers, mixed scalar arithmetic that widens (and, as concepts, what it refuses), exactness
// from numeric_limits, Annex G values of infinite quaternions, division by the conjugate.
#include <limits>
#include <type_traits>

#include <hamilton.hpp>

namespace {
using namespace hamilton;
using namespace hamilton::literals;

template<class A, class B> concept addable = requires(A a, B b) { a + b; };
template<class A, class B> concept multipliable = requires(A a, B b) { a * b; };
template<class A, class B> concept times_assignable = requires(A a, B b) { a *= b; };
template<class A> concept normalizable = requires(A a) { normalize(a); };

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr quaternion<double> h{0.5, 0.5, 0.5, 0.5};

// pow with a signed exponent
static_assert(pow(h, -1) == inverse(h), "pow(q, -1) is the inverse, not q^4294967295");
static_assert(pow(h, -2) == inverse(h) * inverse(h), "pow(q, -2) is the inverse squared");
static_assert(pow(h, 0) == 1.0 && pow(h, 1) == h && pow(h, 3) == h * h * h, "pow(q, n) for n = 0, 1, 3");
static_assert(pow(complex<double>{0, 2}, -1) == complex<double>{0, -0.5}, "pow(2i, -1) is -i/2, not NaN");
static_assert(pow(quaternion<rational>{1, 1, 0, 0}, -2) == quaternion<rational>{0, rational(-1, 2), 0, 0},
              "(1 + i)^-2 = -i/2 exactly");
static_assert(pow(quaternion<int>{1, 1, 0, 0}, 2) == quaternion<int>{0, 2, 0, 0}, "(1 + i)^2 = 2i over the integers");
static_assert(pow(1_i, 4LL) == 1 && pow(1_j, 2u) == -1, "i^4 = 1, j^2 = -1 with any integer type");

// Mixed scalars widen
static_assert(std::is_same_v<decltype(0.5 + 1_i), quaternion<double>> && 0.5 + 1_i == quaternion<double>{0.5, 1, 0, 0},
              "0.5 + 1_i is the double quaternion 0.5 + i, not 0 + i");
static_assert(1_i * 0.5 == quaternion<double>{0, 0.5, 0, 0}, "1_i * 0.5 is 0.5i, not 0");
static_assert(1 + 2_i + 3_j + 0.5_k == quaternion<double>{1, 2, 3, 0.5}, "integer and floating literals mix");
static_assert(std::is_same_v<decltype(quaternion<float>{} * 2.0), quaternion<double>>, "float with double is double");
static_assert(std::is_same_v<decltype(quaternion<float>{} * 2), quaternion<float>>, "float with int stays float");
static_assert(quaternion<rational>{1, 2, 3, 4} * 2 == quaternion<rational>{2, 4, 6, 8}, "a rational quaternion times an int");
static_assert(std::is_same_v<decltype(vec3<int>{1, 2, 3} * 0.5), vec3<double>>, "vectors widen too");
static_assert(std::is_same_v<decltype(complex<int>{1, 2} * 0.5), complex<double>>, "complex numbers widen too");
static_assert(h == quaternion<float>{0.5f, 0.5f, 0.5f, 0.5f}, "comparison across scalar types, in the wider one");
// ... and refuse to narrow
static_assert(!multipliable<quaternion<rational>, double>, "a rational quaternion times a double does not compile");
static_assert(!addable<double, quaternion<rational>>, "a double plus a rational quaternion does not compile");
static_assert(!multipliable<quaternion<int>, unsigned>, "signed with unsigned does not compile");
static_assert(!multipliable<quaternion<int>, bool>, "bool is no scalar");
static_assert(!times_assignable<quaternion<int>, double>, "q *= 0.5 into an int quaternion does not compile");
static_assert(!times_assignable<quaternion<float>, double>, "q *= 0.5 into a float quaternion does not compile");
static_assert(times_assignable<quaternion<double>, int>, "q *= 2 into a double quaternion compiles");

// Concepts accept only what works
static_assert(!real_field_scalar<long double> && !normalizable<quaternion<long double>>,
              "long double is no real_field_scalar: hamilton::math has no long double functions");
static_assert(ring_scalar<long double> && field_scalar<long double>, "long double still has the ring and field operations");
static_assert(is_exact_scalar<rational> && is_exact_scalar<int> && !is_exact_scalar<double>, "exactness");

// Infinite values, after C's Annex G
static_assert(normalize(quaternion<double>{inf, 1, 0, 0}) == quaternion<double>{1, 0, 0, 0},
              "an infinite quaternion normalizes to the direction of its infinite components");
static_assert(normalize(quaternion<double>{-inf, 0, 0, 0}) == quaternion<double>{-1, 0, 0, 0}, "the sign is kept");
static_assert(inverse(quaternion<double>{inf, 0, 0, 0}) == 0.0, "1 / inf is 0");
static_assert(inverse(quaternion<double>{1, inf, 2, 0}) == 0.0 && quaternion<double>{1, 2, 3, 4} / quaternion<double>{0, 0, -inf, 0} == 0.0,
              "a finite quaternion divided by an infinite one is 0");
static_assert(normalize(vec3<double>{0, -inf, 3}) == vec3<double>{0, -1, 0}, "vectors too");

// renormalize: one Newton step, the error squared
constexpr quaternion<float> drifted{0.5f * (1 + 1.0f / 4096), 0.5f, 0.5f, 0.5f};  // |q|^2 - 1 = 2^-13 + 2^-26
constexpr float drift_after = squared_norm(renormalize(drifted)) - 1.0f;
static_assert((drift_after < 0 ? -drift_after : drift_after) < 4 * std::numeric_limits<float>::epsilon(),
              "renormalize takes |q|^2 - 1 from 2^-13 to a few ulps");

// Division forms p q̄ / |q|² once: Boost.Math's case, exact here since its quotient's parts are
// k/61 and the products are exact
static_assert(quaternion<double>{4, 5, 7, 8} / quaternion<double>{5, 6, 0, 0} ==
                  quaternion<double>{50.0 / 61, 1.0 / 61, -13.0 / 61, 82.0 / 61},
              "(4 + 5i + 7j + 8k) / (5 + 6i), rounded once a part");
static_assert(quaternion<rational>{4, 5, 7, 8} / quaternion<rational>{5, 6, 0, 0} ==
                  quaternion<rational>{rational(50, 61), rational(1, 61), rational(-13, 61), rational(82, 61)},
              "the same quotient over the rationals");
static_assert(complex<double>{4, 5} / complex<double>{5, 6} == complex<double>{50.0 / 61, 1.0 / 61}, "complex division too");
}  // namespace
