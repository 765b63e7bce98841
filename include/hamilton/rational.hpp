// hamilton/rational.hpp: an exact constexpr rational over 64-bit integers, in lowest terms.
// Layer 4: includes config.hpp and concepts.hpp. Overflow is never undefined behaviour: in a
// constant evaluation it is a compile error; at run time a precondition violation, after which
// (handler returned, or checks ignored) the result is 0.
#pragma once

#include <compare>
#include <concepts>
#include <cstdint>
#include <limits>

#include "concepts.hpp"
#include "config.hpp"

namespace hamilton {

namespace detail {
constexpr std::uint64_t gcd(std::uint64_t a, std::uint64_t b) noexcept {
  while (b != 0) {
    std::uint64_t t = a % b;
    a = b;
    b = t;
  }
  return a;
}
// |n| without overflow, also for INT64_MIN.
constexpr std::uint64_t magnitude(std::int64_t n) noexcept {
  return n < 0 ? std::uint64_t(0) - std::uint64_t(n) : std::uint64_t(n);
}
// floor(a / b) and the remainder in [0, b), for b > 0.
struct floor_division { std::int64_t quotient, remainder; };
constexpr floor_division floor_divide(std::int64_t a, std::int64_t b) noexcept {
  std::int64_t q = a / b, r = a % b;
  if (r < 0) { --q; r += b; }
  return {q, r};
}
}  // namespace detail

/** An exact rational number n/d with 64-bit n and d, always in lowest terms with d > 0.
 *  `rational(3, 5) * rational(5, 3) == 1`; overflow fails a precondition, never wraps silently. */
class rational {
 public:
  constexpr rational() noexcept = default;

  /** The integer n. Precondition: n fits in 64 bits (an unsigned above INT64_MAX does not;
   *  the result is then 0). */
  template<std::integral I>
  constexpr rational(I n) : numerator_(from_integer(n)) {}  // NOLINT: implicit on purpose

  /** n / d in lowest terms. Precondition: d != 0 (if not: 0). */
  template<std::integral I, std::integral J>
  constexpr rational(I n, J d) {
    *this = reduce(from_integer(n), from_integer(d));
  }

  constexpr std::int64_t numerator() const noexcept { return numerator_; }
  constexpr std::int64_t denominator() const noexcept { return denominator_; }

  /** n / d computed in F (two roundings at most). */
  template<std::floating_point F>
  constexpr explicit operator F() const noexcept { return F(numerator_) / F(denominator_); }

  // Arithmetic: each result is in lowest terms, and exact whenever it fits in 64 bits. Sums use
  // Knuth's method (TAOCP vol. 2, 4.5.1: divide out gcd(b, d) first) with 128-bit intermediates
  // where the compiler has them (elsewhere an intermediate overflow is reported as overflow);
  // products and quotients cancel crosswise first, so their factors are the result's own.
  // A result that does not fit fails a precondition; 0 is returned if the handler returns.
  friend constexpr rational operator+(rational a) noexcept { return a; }
  friend constexpr rational operator-(rational a) {
    return from_magnitudes(a.numerator_ > 0, detail::magnitude(a.numerator_), std::uint64_t(a.denominator_));
  }
  friend constexpr rational operator+(rational a, rational b) { return sum(a, b, false); }
  friend constexpr rational operator-(rational a, rational b) { return sum(a, b, true); }
  friend constexpr rational operator*(rational a, rational b) {
    const std::uint64_t an = detail::magnitude(a.numerator_), bn = detail::magnitude(b.numerator_);
    const std::uint64_t ad = std::uint64_t(a.denominator_), bd = std::uint64_t(b.denominator_);
    const std::uint64_t g1 = nonzero_gcd(an, bd), g2 = nonzero_gcd(bn, ad);
    return product((a.numerator_ < 0) != (b.numerator_ < 0), an / g1, bn / g2, ad / g2, bd / g1);
  }
  /** a / b. Precondition: b != 0 (if not: 0). */
  friend constexpr rational operator/(rational a, rational b) {
    if (b.numerator_ == 0) [[unlikely]] {
      HAMILTON_EXPECTS(b.numerator_ != 0, "rational: division by zero");
      return rational{};
    }
    // (an/ad) / (bn/bd) = (an bd) / (ad bn), cancelling gcd(an, bn) and gcd(ad, bd).
    const std::uint64_t an = detail::magnitude(a.numerator_), bn = detail::magnitude(b.numerator_);
    const std::uint64_t ad = std::uint64_t(a.denominator_), bd = std::uint64_t(b.denominator_);
    const std::uint64_t g1 = nonzero_gcd(an, bn), g2 = nonzero_gcd(ad, bd);
    return product((a.numerator_ < 0) != (b.numerator_ < 0), an / g1, bd / g2, ad / g2, bn / g1);
  }
  constexpr rational& operator+=(rational b) { return *this = *this + b; }
  constexpr rational& operator-=(rational b) { return *this = *this - b; }
  constexpr rational& operator*=(rational b) { return *this = *this * b; }
  constexpr rational& operator/=(rational b) { return *this = *this / b; }

  // Comparison: lowest terms make equality memberwise; ordering compares continued fractions,
  // so it never multiplies and never overflows.
  friend constexpr bool operator==(rational a, rational b) noexcept {
    return a.numerator_ == b.numerator_ && a.denominator_ == b.denominator_;
  }
  friend constexpr std::strong_ordering operator<=>(rational a, rational b) noexcept {
    std::int64_t n1 = a.numerator_, d1 = a.denominator_, n2 = b.numerator_, d2 = b.denominator_;
    bool flipped = false;  // comparing reciprocals reverses the order
    for (;;) {
      const auto [q1, r1] = detail::floor_divide(n1, d1);
      const auto [q2, r2] = detail::floor_divide(n2, d2);
      if (q1 != q2) return flipped ? q2 <=> q1 : q1 <=> q2;
      if (r1 == 0 || r2 == 0) {
        const std::strong_ordering o = (r2 == 0) <=> (r1 == 0);  // an integer alone is smaller
        return flipped ? 0 <=> o : o;
      }
      // r1/d1 against r2/d2 is d2/r2 against d1/r1.
      n1 = d1; d1 = r1; n2 = d2; d2 = r2;
      flipped = !flipped;
    }
  }

 private:
  std::int64_t numerator_ = 0;
  std::int64_t denominator_ = 1;

  template<std::integral I>
  static constexpr std::int64_t from_integer(I n) {
    if constexpr (std::is_unsigned_v<I> && sizeof(I) >= sizeof(std::int64_t)) {
      if (n > I(std::numeric_limits<std::int64_t>::max())) [[unlikely]] {
        HAMILTON_EXPECTS(n <= I(std::numeric_limits<std::int64_t>::max()), "rational: the integer does not fit in 64 bits");
        return 0;
      }
    }
    return std::int64_t(n);
  }
  static constexpr std::uint64_t nonzero_gcd(std::uint64_t a, std::uint64_t b) noexcept {
    const std::uint64_t g = detail::gcd(a, b);
    return g == 0 ? 1 : g;
  }
  // The result of an overflow: reported (a compile error in constant evaluation), then 0.
  static constexpr rational overflowed(bool fits) {
    HAMILTON_EXPECTS(fits, "rational: the result does not fit in 64 bits");
    return rational{};
  }
  // ±n/d from magnitudes already in lowest terms, d > 0; 0 if it does not fit.
  static constexpr rational from_magnitudes(bool negative, std::uint64_t n, std::uint64_t d) {
    constexpr std::uint64_t max = std::uint64_t(std::numeric_limits<std::int64_t>::max());
    const bool fits = d <= max && n <= max + (negative ? 1 : 0);
    if (!fits) [[unlikely]] return overflowed(fits);
    rational r;
    r.numerator_ = negative ? std::int64_t(std::uint64_t(0) - n) : std::int64_t(n);  // modular: defined
    r.denominator_ = std::int64_t(d);
    return r;
  }
  // ±(n1 n2)/(d1 d2), the factors already cancelled crosswise.
  static constexpr rational product(bool negative, std::uint64_t n1, std::uint64_t n2, std::uint64_t d1,
                                    std::uint64_t d2) {
    std::uint64_t n{}, d{};
    const bool overflow = __builtin_mul_overflow(n1, n2, &n) || __builtin_mul_overflow(d1, d2, &d);
    if (overflow) [[unlikely]] return overflowed(!overflow);
    return from_magnitudes(negative && n != 0, n, d);
  }
  // a ± b: t = an (bd/g) ± bn (ad/g) with g = gcd(ad, bd), then g2 = gcd(t, g) and the result
  // (t/g2) / ((ad/g)(bd/g2)) is in lowest terms (Knuth).
  static constexpr rational sum(rational a, rational b, bool subtract) {
    const std::uint64_t ad = std::uint64_t(a.denominator_), bd = std::uint64_t(b.denominator_);
    const std::uint64_t g = detail::gcd(ad, bd);
#if defined(__SIZEOF_INT128__)
    __extension__ typedef __int128 wide;
    __extension__ typedef unsigned __int128 wide_magnitude;
    const wide x = wide(a.numerator_) * wide(bd / g), y = wide(b.numerator_) * wide(ad / g);
    const wide t = subtract ? x - y : x + y;  // |t| < 2^127: each product is below 2^126
    const wide_magnitude m = t < 0 ? wide_magnitude(-t) : wide_magnitude(t);
    const std::uint64_t g2 = nonzero_gcd(std::uint64_t(m % g), g);
    const wide_magnitude n = m / g2, d = wide_magnitude(ad / g) * wide_magnitude(bd / g2);
    constexpr wide_magnitude max = wide_magnitude(~std::uint64_t(0));
    const bool fits = n <= max && d <= max;
    if (!fits) [[unlikely]] return overflowed(fits);
    return from_magnitudes(t < 0, std::uint64_t(n), std::uint64_t(d));
#else
    std::int64_t x{}, y{}, t{}, d{};
    bool overflow = __builtin_mul_overflow(a.numerator_, std::int64_t(bd / g), &x) ||
                    __builtin_mul_overflow(b.numerator_, std::int64_t(ad / g), &y) ||
                    (subtract ? __builtin_sub_overflow(x, y, &t) : __builtin_add_overflow(x, y, &t));
    const std::uint64_t g2 = overflow ? 1 : nonzero_gcd(detail::magnitude(t), g);
    overflow = overflow || __builtin_mul_overflow(std::int64_t(ad / g), std::int64_t(bd / g2), &d);
    if (overflow) [[unlikely]] return overflowed(!overflow);
    return from_magnitudes(t < 0, detail::magnitude(t) / g2, std::uint64_t(d));
#endif
  }
  static constexpr rational reduce(std::int64_t n, std::int64_t d) {
    if (d == 0) [[unlikely]] {
      HAMILTON_EXPECTS(d != 0, "rational: the denominator is zero");
      return rational{};
    }
    const std::uint64_t un = detail::magnitude(n), ud = detail::magnitude(d);
    const std::uint64_t g = detail::gcd(un, ud);
    return from_magnitudes((n < 0) != (d < 0) && n != 0, un / g, ud / g);
  }
};

}  // namespace hamilton
