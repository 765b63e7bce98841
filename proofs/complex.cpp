// Proofs for complex.hpp: the plane's algebra. static_assert only.
#include <hamilton/complex.hpp>
#include <hamilton/rational.hpp>

namespace {
using namespace hamilton;
using namespace hamilton::complex_literals;
using ci = complex<long long>;
using cr = complex<rational>;

constexpr ci one = ci::one(), i = ci::i();
static_assert(i * i == -1, "i² = −1");
static_assert(3 + 4_i == ci{3, 4} && 0.5_i == complex<double>{0, 0.5}, "the literals");

// The article's first demo: multiplying by i turns a point a quarter turn
static_assert(one * i == i && i * i == -one && -one * i == -i && -i * i == one, "1 → i → −1 → −i → 1");
static_assert(ci{3, 1} * i == ci{-1, 3}, "(x, y) · i = (−y, x): a quarter turn counterclockwise");
static_assert(i * i * i * i == one, "four quarter turns are a whole turn");

constexpr ci p{2, -3}, q{-1, 5};
static_assert(p * q == q * p, "the complex product commutes");
static_assert(squared_norm(p * q) == squared_norm(p) * squared_norm(q), "|pq|² = |p|²|q|²");
static_assert(conjugate(p * q) == conjugate(p) * conjugate(q), "conjugation is multiplicative");
static_assert(p * conjugate(p) == squared_norm(p), "z z̄ = |z|²");
static_assert(dot(p, q) == real(p * conjugate(q)), "the inner product is Re(p q̄)");

constexpr cr r{rational(1, 2), rational(-3, 4)};
static_assert(r * inverse(r) == 1 && (cr{2, 1} / r) * r == cr{2, 1}, "z z⁻¹ = 1 and (w / z) z = w over the rationals");
static_assert(*try_inverse(r) == inverse(r) && !try_inverse(cr::zero()).has_value(), "try_inverse: nullopt at zero");
static_assert(complex<double>{1, 1} / complex<double>{0, 2} == complex<double>{0.5, -0.5}, "division by the conjugate, exactly here");
static_assert(complex<double>{0x1p1000, 0x1p1000} / complex<double>{0x1p1000, 0x1p1000} == 1.0, "without overflow in |b|²");

template<class T> concept has_inverse = requires(complex<T> z) { inverse(z); z / z; };
static_assert(!has_inverse<int> && has_inverse<rational> && has_inverse<double>, "inverse needs a field");
}  // namespace
