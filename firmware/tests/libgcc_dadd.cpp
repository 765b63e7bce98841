// firmware/tests/libgcc_dadd.cpp: the minimal reproducer of libgcc's ARMv7-M double addition
// (__aeabi_dadd, ieee754-df.S) rounding wrongly when the exponents differ by exactly 33.
//
// A table of (a, b) pairs, most of them near the faulty case (exponent difference 32, 33, 34,
// the larger operand a power of two or not, signs equal or opposite, the low 32 bits of the
// smaller significand below, at and above 2^31, a subnormal), and random pairs. The expected
// sums are computed at compile time by the compiler: GCC folds a double `a + b` in a constant
// expression correctly rounded to nearest (IEEE 754 binary64, ties to even; its real.cc with
// round-to-nearest, independent of the host's FPU), and every one of them is also checked, by a
// static_assert, against soft_double::correct_sum: the exact sum of the integer significands
// (128-bit, written out) rounded to nearest. Then the target adds the same pairs at run time on
// volatile operands (a libgcc call on M0, M3, M4F; an FPU vadd.f64 on M7) and prints each wrong
// sum: a, b, expected, got, ulps off, and how far the exact sum lies above got.
//
// Status 0 when: on M3/M4F the wrong sums are exactly the pairs where
// soft_double::libgcc_v7m_rounds_down holds and the correctly rounded sum is not the sum rounded
// toward −∞, each got being the sum rounded toward −∞ (so this fails if libgcc is fixed, or gets
// worse); on M0 and M7 no sum is wrong.
#include <array>
#include <cstddef>
#include <cstdint>

#include "same_bits.hpp"
#include "soft_double_add.hpp"

namespace {
using soft_double::libgcc_v7m_rounds_down;
using soft_double::libgcc_v7m_sum;

struct pair {
  std::uint64_t a, b;
};
constexpr std::uint64_t one = 0x3ff0000000000000u;
// 2^k, and −2^(k−33)·(1 + f/2^52): exponent difference 33
constexpr std::uint64_t power(int k) { return std::uint64_t(k + 1023) << 52; }
constexpr std::uint64_t make(bool negative, int k, std::uint64_t f) {
  return (negative ? soft_double::sign_bit : 0) | (std::uint64_t(k + 1023) << 52) | (f & (soft_double::hidden - 1));
}

constexpr std::size_t hand_picked = 48, random_pairs = 216, count = hand_picked + random_pairs;
constexpr std::array<pair, count> pairs = [] {
  std::array<pair, count> v{};
  std::size_t i = 0;
  const std::uint64_t f = 0x321a862ed2949u;  // the fraction of the colleague's t = 0xbde321a862ed2949
  v[i++] = {one, 0xbde321a862ed2949u};  // 1 + t, t = −2^-33·(1 + u): the example
  v[i++] = {0xbde321a862ed2949u, one};  // the operands swapped
  // Low 32 bits of the smaller significand: below 2^31 (wrong), above (right), 2^31 with the
  // result's last bit odd or even (the tie), zero (exact)
  const std::uint64_t upper = f & 0xfffff00000000u;
  for (const std::uint64_t low : {0x00000001u, 0x62ed2949u, 0x7fffffffu, 0x80000000u, 0x80000001u, 0xc0000000u, 0xffffffffu, 0u}) {
    for (const std::uint64_t up : {upper, upper | 0x100000000u}) {  // bit 32: the result's last bit
      v[i++] = {one, make(true, -33, up | low)};                   // 1 − y
      if (low == 0x62ed2949u || low == 0x80000000u || low == 0xc0000000u) {
        v[i++] = {make(true, 0, 0), make(false, -33, up | low)};    // −1 + y
        v[i++] = {make(false, 0, 1), make(true, -33, up | low)};    // (1 + 2^-52) − y: below 1 too
        v[i++] = {make(false, 0, 0x100000), make(true, -33, up | low)};  // (1 + 2^-32) − y: not below 1
      }
    }
  }
  // The same sum in other binades, same signs, differences 32 and 34
  v[i++] = {power(700), make(true, 667, f)};
  v[i++] = {power(-500), make(true, -533, f)};
  v[i++] = {make(true, -500, 0), make(false, -533, f)};
  v[i++] = {one, make(false, -33, f)};       // same sign
  v[i++] = {one, make(true, -32, f)};        // difference 32
  v[i++] = {one, make(true, -34, f)};        // difference 34
  v[i++] = {one, make(true, -34, f | 0x80000000u)};
  // A subnormal: 2^-989 − 0x0.000062ed2949·2^-1022 (Lad_d counts its exponent field as 1)
  v[i++] = {power(-989), 0x80000000'62ed2949u};
  v[i++] = {power(-989), 0x80000000'92ed2949u};
  while (i < hand_picked) v[i++] = {power(3), make(true, -30, f ^ (i * 0x9e3779b9u))};
  // Random: exponent difference 33 with the larger a power of two (both orders of operands and
  // of signs), other differences near it, anything
  same_bits::rng r{2026};
  for (std::size_t k = 0; k < random_pairs; ++k) {
    const int e = int(r.next() % 1400) - 700, kind = int(k % 4);
    const bool s = r.next() & 1;
    const std::uint64_t big = kind == 3 ? make(s, e, r.next() & (k % 8 == 3 ? 0xfffffu : ~std::uint64_t(0))) : make(s, e, 0);
    const int diff = kind == 2 ? 30 + int(r.next() % 8) : 33;
    const std::uint64_t small = make(kind == 1 ? s : !s, e - diff, r.next());
    v[i++] = k % 8 < 4 ? pair{big, small} : pair{small, big};
  }
  return v;
}();

// The compiler's sums, and the exact integer check of each
constexpr std::array<std::uint64_t, count> expected = [] {
  std::array<std::uint64_t, count> s{};
  for (std::size_t i = 0; i < count; ++i) s[i] = std::bit_cast<std::uint64_t>(std::bit_cast<double>(pairs[i].a) + std::bit_cast<double>(pairs[i].b));
  return s;
}();
constexpr bool all_exact = [] {
  for (std::size_t i = 0; i < count; ++i)
    if (expected[i] != soft_double::correct_sum(pairs[i].a, pairs[i].b)) return false;
  return true;
}();
static_assert(all_exact, "the compiler's constexpr sums are not the exactly computed correctly rounded sums");
static_assert(expected[0] == 0x3fefffffffecde58u && libgcc_v7m_sum(pairs[0].a, pairs[0].b) == 0x3fefffffffecde57u);

// What the target should get: libgcc's model on M3/M4F, the correct sum elsewhere
constexpr std::array<std::uint64_t, count> predicted = [] {
  std::array<std::uint64_t, count> s{};
  for (std::size_t i = 0; i < count; ++i)
    s[i] = soft_double::target_has_v7m_libgcc_dadd ? libgcc_v7m_sum(pairs[i].a, pairs[i].b) : expected[i];
  return s;
}();
constexpr std::size_t in_the_case = [] {
  std::size_t n = 0;
  for (const pair& p : pairs) n += libgcc_v7m_rounds_down(p.a, p.b);
  return n;
}();

[[gnu::noinline]] double run_time_add(double a, double b) { return a + b; }
std::int64_t ulps(std::uint64_t got, std::uint64_t want) {  // got − want in ulps, toward +∞ positive
  const auto key = [](std::uint64_t x) { return x >> 63 ? -std::int64_t(x & ~soft_double::sign_bit) : std::int64_t(x); };
  return key(got) - key(want);
}
}  // namespace

int main() {
  using same_bits::opaque;
  std::size_t wrong = 0, predicted_wrong = 0, unexplained = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint64_t got = std::bit_cast<std::uint64_t>(
        run_time_add(opaque(std::bit_cast<double>(pairs[i].a)), opaque(std::bit_cast<double>(pairs[i].b))));
    const bool is_wrong = got != expected[i], should_be_wrong = predicted[i] != expected[i];
    wrong += is_wrong;
    predicted_wrong += should_be_wrong;
    const bool ok = got == predicted[i];
    unexplained += !ok;
    if (!is_wrong && ok) continue;
    firmware::line l;
    l << (ok ? "  wrong sum " : "  UNEXPECTED ") << unsigned(i) << ": ";
    l.hex(pairs[i].a, 16) << " + ";
    l.hex(pairs[i].b, 16) << ": expected ";
    l.hex(expected[i], 16) << ", got ";
    l.hex(got, 16) << ", " << int(ulps(got, expected[i])) << " ulp";
    if (!ok) {
      l << " (predicted ";
      l.hex(predicted[i], 16) << ')';
    } else {
      // how far the exact sum is from got, in thousandths of an ulp
      const soft_double::sum_result down = soft_double::add(pairs[i].a, pairs[i].b, soft_double::rounding::downward);
      const std::uint32_t above = got >> 63 ? (down.below_ulp ? std::uint32_t(0u - down.below_ulp) : 0u) : down.below_ulp;
      l << "; exact sum = got + 0." << unsigned((std::uint64_t(above) * 1000) >> 32) / 100
        << unsigned((std::uint64_t(above) * 1000) >> 32) / 10 % 10 << unsigned((std::uint64_t(above) * 1000) >> 32) % 10 << " ulp";
    }
    l.end();
  }
  firmware::line l;
  l << "libgcc_dadd, " << HAMILTON_FIRMWARE_TARGET_NAME << ": " << unsigned(wrong) << " of " << unsigned(count)
    << " sums wrong, " << unsigned(unexplained) << " not as predicted";
  l.end();
  l << "  predicted wrong: " << unsigned(predicted_wrong) << " ("
    << (soft_double::target_has_v7m_libgcc_dadd ? "ARMv7-M libgcc: exponent difference 33, opposite signs, sum below the larger's binade, correct sum above the exact one; "
                                                : "correctly rounding target; ")
    << unsigned(in_the_case) << " pairs where the ARMv7-M libgcc rounds toward -inf)";
  l.end();
  return unexplained ? 1 : 0;
}
