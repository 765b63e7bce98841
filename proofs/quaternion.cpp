// Proofs for quaternion.hpp: the algebra, checked by the compiler. static_assert only.
#include <hamilton/quaternion.hpp>
#include <hamilton/rational.hpp>

#include <array>
#include <cstddef>

namespace {
using namespace hamilton;
using namespace hamilton::literals;
using qi = quaternion<long long>;
using qr = quaternion<rational>;

constexpr qi one = qi::one(), i = qi::i(), j = qi::j(), k = qi::k();

// Hamilton's rules
static_assert(i * i == -1 && j * j == -1 && k * k == -1, "i² = j² = k² = −1");
static_assert(i * j * k == -1, "ijk = −1");
static_assert(i * j == k && j * i == -k, "ij = k = −ji");
static_assert(j * k == i && k * j == -i, "jk = i = −kj");
static_assert(k * i == j && i * k == -j, "ki = j = −ik");
static_assert(one * i == i && i * one == i, "1 is the identity");
static_assert(1_i == i && 2_j == 2 * j && 3_k == k * 3, "the literals are the units");
static_assert(1 + 2_i + 3_j + 4_k == qi{1, 2, 3, 4}, "literals and reals read as written");
static_assert(0.5_j == quaternion<double>{0, 0, 0.5, 0}, "floating literals");
static_assert(qi{5, 0, 0, 0} == 5 && 5 + qi::zero() == qi{5, 0, 0, 0}, "a real is a quaternion with no vector part");

// Samples: small integer quaternions with no structure
constexpr std::array<qi, 6> samples{{{1, 2, 3, 4}, {-2, 0, 5, 1}, {3, -1, -4, 2}, {0, 7, -3, -6}, {9, 1, 1, -1}, {-5, -8, 2, 3}}};

constexpr qi p{1, 2, 3, 4}, q{-2, 0, 5, 1};
static_assert(p * q != q * p, "the product does not commute: (1+2i+3j+4k)(−2+5j+k) differs from (−2+5j+k)(1+2i+3j+4k)");
static_assert(p * q - q * p == 2 * make_quaternion(0LL, cross(vec(p), vec(q))), "pq − qp = 2 p.v × q.v");
static_assert(real(p * q) == real(q * p), "pq and qp share their real part");

template<class F> constexpr bool for_all_samples(F property) {
  for (const qi& a : samples)
    for (const qi& b : samples)
      for (const qi& c : samples)
        if (!property(a, b, c)) return false;
  return true;
}
static_assert(for_all_samples([](qi a, qi b, qi c) { return (a * b) * c == a * (b * c); }), "the product is associative");
static_assert(for_all_samples([](qi a, qi b, qi c) { return a * (b + c) == a * b + a * c && (a + b) * c == a * c + b * c; }),
              "the product distributes over the sum on both sides");
static_assert(for_all_samples([](qi a, qi b, qi) { return conjugate(a * b) == conjugate(b) * conjugate(a); }),
              "conjugate(p q) = conjugate(q) conjugate(p)");
static_assert(for_all_samples([](qi a, qi b, qi) { return squared_norm(a * b) == squared_norm(a) * squared_norm(b); }),
              "|pq|² = |p|²|q|²: the norm is multiplicative");
static_assert(for_all_samples([](qi a, qi, qi) { return a * conjugate(a) == squared_norm(a) && conjugate(a) * a == squared_norm(a); }),
              "q q̄ = q̄ q = |q|²");
static_assert(for_all_samples([](qi a, qi b, qi) { return dot(a, b) == real(a * conjugate(b)); }), "p·q = Re(p q̄)");

// Exhaustively over every pair with components in {−1, 0, 1} (81² pairs)
constexpr bool norm_multiplicative_on_small_cube() {
  std::array<qi, 81> all{};
  for (std::size_t n = 0; n < 81; ++n)
    all[n] = {static_cast<long long>(n % 3) - 1, static_cast<long long>(n / 3 % 3) - 1,
              static_cast<long long>(n / 9 % 3) - 1, static_cast<long long>(n / 27) - 1};
  for (const qi& a : all)
    for (const qi& b : all)
      if (squared_norm(a * b) != squared_norm(a) * squared_norm(b)) return false;
  return true;
}
static_assert(norm_multiplicative_on_small_cube(), "|pq|² = |p|²|q|² for all 6561 pairs in {−1,0,1}⁴");

// Unit norm is preserved exactly over the rationals
constexpr qr a{rational(3, 5), rational(4, 5), 0, 0}, b{rational(5, 13), 0, rational(12, 13), 0};
static_assert(squared_norm(a) == 1 && squared_norm(b) == 1, "(3/5, 4/5, 0, 0) and (5/13, 0, 12/13, 0) are unit");
static_assert(a * b == qr{rational(15, 65), rational(20, 65), rational(36, 65), rational(48, 65)}, "their product, by hand");
static_assert(squared_norm(a * b) == 1 && squared_norm(b * a) == 1, "the product of unit quaternions is unit, exactly");
static_assert(squared_norm(a * b * a * b * b) == 1, "and so is any product of them");

// Inverse and division over a field
constexpr qr r{1, rational(-2, 3), rational(1, 2), 5};
static_assert(r * inverse(r) == 1 && inverse(r) * r == 1, "q q⁻¹ = q⁻¹ q = 1 over the rationals");
static_assert(inverse(a) == conjugate(a), "the inverse of a unit quaternion is its conjugate");
static_assert(inverse(r * a) == inverse(a) * inverse(r), "(pq)⁻¹ = q⁻¹ p⁻¹");
static_assert((r / a) * a == r && r / r == 1, "right division: (p/q) q = p");
static_assert(1 / r == inverse(r), "s / q = s q⁻¹");
static_assert(*try_inverse(r) == inverse(r) && !try_inverse(qr::zero()).has_value(), "try_inverse: a value, or nullopt at zero");
static_assert(inverse(quaternion<double>{0, 0, 2, 0}) == quaternion<double>{0, 0, -0.5, 0}, "a floating inverse, exactly");
static_assert(inverse(quaternion<double>{0, 0x1p1000, 0, 0}) == quaternion<double>{0, -0x1p-1000, 0, 0},
              "a huge floating inverse: the squared norm would overflow, the scaled one does not");

// Parts and the complex plane inside
static_assert(real(p) == 1 && vec(p) == vec3<long long>{2, 3, 4} && make_quaternion(real(p), vec(p)) == p, "real and vector parts");
static_assert(pure(vec3<long long>{1, 0, 0}) == i, "a vector as a pure quaternion");
static_assert(to_quaternion(complex<long long>{3, 4}) == qi{3, 4, 0, 0}, "the complex plane is the 1-i plane");
static_assert(to_complex(qi{3, 4, 0, 0}) == complex<long long>{3, 4} && *try_to_complex(qi{3, 4, 0, 0}) == complex<long long>{3, 4}, "and back");
static_assert(!try_to_complex(qi{3, 4, 1, 0}).has_value() && !try_to_complex(qi{3, 4, 0, 1}).has_value(), "not with a j or k part");
static_assert(to_quaternion(complex<long long>{1, 2} * complex<long long>{3, -1}) == to_quaternion(complex<long long>{1, 2}) * to_quaternion(complex<long long>{3, -1}),
              "the embedding respects the product");

// What each operation asks of its scalar: a ring has the product, only a field the inverse
template<class T> concept has_product = requires(quaternion<T> x) { x * x; conjugate(x); squared_norm(x); dot(x, x); };
template<class T> concept has_inverse = requires(quaternion<T> x) { inverse(x); try_inverse(x); x / x; };
static_assert(has_product<int> && has_product<long long> && has_product<rational> && has_product<double>, "a ring has the product");
static_assert(!has_inverse<int> && !has_inverse<long long>, "inverse(quaternion<int>) does not compile: int is no field");
static_assert(has_inverse<rational> && has_inverse<double> && has_inverse<float>, "inverse(quaternion<rational>) compiles");
}  // namespace
