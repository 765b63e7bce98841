// tests/integer.cpp: integer quaternions, where the arithmetic is exact and the oracle is the
// algebra itself: Euler's four-square identity |pq|² = |p|²|q|², the commutator
// pq − qp = 2 (0, u × v), and the product expanded from Hamilton's table i² = j² = k² = ijk = −1.
//
// Three readings of "exact in 64 bits":
// - quaternion<std::uint64_t> with full 32-bit components: the products wrap, but unsigned
//   wrap-around is defined and both sides of a polynomial identity with integer coefficients
//   are then equal in Z/2^64, so the identity holds modulo 2^64 exactly;
// - quaternion<__int128> with |components| <= 2^30: |p|², |q|² <= 4 * 2^60 = 2^62, so
//   |p|²|q|² = |pq|² <= 2^124, every component of pq is at most |p||q| <= 2^62 and every partial
//   sum of a product at most 4 * 2^60: nothing comes near 2^127, the identity holds in Z;
// - quaternion<std::int64_t> with |components| <= 2^14: |p|²|q|² <= (4 * 2^28)^2 = 2^60 < 2^63.
#include <cstdint>

#include <rapidcheck/catch.h>

#include <hamilton/quaternion.hpp>
#include <hamilton/vector.hpp>

#include "support/generators.hpp"
#include "support/print.hpp"

namespace {

using hamilton::quaternion;
using hamilton::vec3;
using hamilton_test::centered;
using hamilton_test::i128;
using u64 = std::uint64_t;
using i64 = std::int64_t;

static_assert(hamilton::ring_scalar<i128>, "__int128 is a ring scalar");
static_assert(hamilton::ring_scalar<u64>, "uint64_t is a ring scalar (the ring Z/2^64)");
static_assert(!hamilton::field_scalar<i128> && !hamilton::field_scalar<u64>, "integers are not fields");

/** Any 32-bit components, held in 64 bits. */
rc::Gen<quaternion<u64>> u32_quaternion() {
  const auto c = rc::gen::map(hamilton_test::uniform<std::uint32_t>(), [](std::uint32_t v) -> u64 { return v; });
  return rc::gen::apply([](u64 w, u64 x, u64 y, u64 z) -> quaternion<u64> { return {w, x, y, z}; }, c, c, c, c);
}

/** Components uniform in [-bound, bound]. */
template<class T>
rc::Gen<quaternion<T>> bounded_quaternion(i64 bound) {
  const auto c = rc::gen::map(centered(bound), [](i64 v) -> T { return T(v); });
  return rc::gen::apply([](T w, T x, T y, T z) -> quaternion<T> { return {w, x, y, z}; }, c, c, c, c);
}

/** A pair (p, q) with |components| <= 2^30 whose vector parts are, one time in three, parallel
 *  (q's is an integer multiple of p's, or zero), so that both sides of "commutes iff
 *  u × v == 0" are exercised. */
rc::Gen<std::pair<quaternion<i128>, quaternion<i128>>> commutator_pair() {
  const i64 bound = i64(1) << 30;
  const auto independent = rc::gen::pair(bounded_quaternion<i128>(bound), bounded_quaternion<i128>(bound));
  const auto parallel = rc::gen::apply(
      [](quaternion<i128> p, i64 w, i64 k) -> std::pair<quaternion<i128>, quaternion<i128>> {
        return {p, quaternion<i128>{i128(w), i128(k) * p.x, i128(k) * p.y, i128(k) * p.z}};
      },
      bounded_quaternion<i128>(bound / 8), centered(bound), centered(8));
  return rc::gen::weightedOneOf<std::pair<quaternion<i128>, quaternion<i128>>>({{2, independent}, {1, parallel}});
}

// Hamilton's table for the basis e = (1, i, j, k): e_a e_b = sign[a][b] e_index[a][b].
constexpr int table_index[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
constexpr int table_sign[4][4] = {{1, 1, 1, 1}, {1, -1, 1, -1}, {1, -1, -1, 1}, {1, 1, -1, -1}};

/** p q expanded over the basis: sum over a, b of p_a q_b e_a e_b. */
template<class T>
quaternion<T> product_from_table(const quaternion<T>& p, const quaternion<T>& q) {
  const T pc[4] = {p.w, p.x, p.y, p.z}, qc[4] = {q.w, q.x, q.y, q.z};
  T r[4] = {T(0), T(0), T(0), T(0)};
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      const T term = pc[a] * qc[b];
      r[table_index[a][b]] = table_sign[a][b] > 0 ? T(r[table_index[a][b]] + term) : T(r[table_index[a][b]] - term);
    }
  return {r[0], r[1], r[2], r[3]};
}

}  // namespace

TEST_CASE("|p q|^2 == |p|^2 |q|^2 modulo 2^64 in quaternion<uint64_t> with 32-bit components (four-square identity)") {
  rc::prop("four-square identity in Z/2^64", [] {
    const quaternion<u64> p = *u32_quaternion(), q = *u32_quaternion();
    RC_ASSERT(squared_norm(p * q) == squared_norm(p) * squared_norm(q));
  });
}

TEST_CASE("|p q|^2 == |p|^2 |q|^2 exactly in quaternion<__int128> with |components| <= 2^30 (four-square identity)") {
  rc::prop("four-square identity in Z", [] {
    const quaternion<i128> p = *bounded_quaternion<i128>(i64(1) << 30), q = *bounded_quaternion<i128>(i64(1) << 30);
    RC_ASSERT(squared_norm(p * q) == squared_norm(p) * squared_norm(q));
  });
}

TEST_CASE("|p q|^2 == |p|^2 |q|^2 exactly in quaternion<int64_t> with |components| <= 2^14 (four-square identity)") {
  rc::prop("four-square identity in int64", [] {
    const quaternion<i64> p = *bounded_quaternion<i64>(i64(1) << 14), q = *bounded_quaternion<i64>(i64(1) << 14);
    RC_ASSERT(squared_norm(p * q) == squared_norm(p) * squared_norm(q));
  });
}

TEST_CASE("p * q == the expansion over Hamilton's table i^2 = j^2 = k^2 = ijk = -1 in quaternion<uint64_t> modulo 2^64") {
  rc::prop("product against the basis table, Z/2^64", [] {
    const quaternion<u64> p = *u32_quaternion(), q = *u32_quaternion();
    RC_ASSERT(p * q == product_from_table(p, q));
  });
}

TEST_CASE("p * q == the expansion over Hamilton's table i^2 = j^2 = k^2 = ijk = -1 in quaternion<__int128>") {
  rc::prop("product against the basis table, Z", [] {
    const quaternion<i128> p = *bounded_quaternion<i128>(i64(1) << 30), q = *bounded_quaternion<i128>(i64(1) << 30);
    RC_ASSERT(p * q == product_from_table(p, q));
  });
}

TEST_CASE("p * q - q * p == 2 (0, u x v) modulo 2^64 in quaternion<uint64_t> with 32-bit components") {
  rc::prop("commutator in Z/2^64", [] {
    const quaternion<u64> p = *u32_quaternion(), q = *u32_quaternion();
    RC_ASSERT(p * q - q * p == hamilton::pure(cross(vec(p), vec(q)) * u64(2)));
  });
}

TEST_CASE("p * q != q * p exactly when u x v != 0 in quaternion<__int128> (non-commutativity)") {
  rc::prop("commutes iff the vector parts are parallel, in Z", [] {
    const auto [p, q] = *commutator_pair();
    const vec3<i128> c = cross(vec(p), vec(q));
    const bool parallel = c == vec3<i128>{0, 0, 0};
    RC_CLASSIFY(parallel, "parallel vector parts");
    RC_LOG() << "u x v = " << c << '\n';
    RC_ASSERT((p * q == q * p) == parallel);
    RC_ASSERT(p * q - q * p == hamilton::pure(c * i128(2)));
  });
}
