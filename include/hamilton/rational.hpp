// hamilton/rational.hpp: an exact constexpr rational over 64-bit integers, in lowest terms.
// Layer 4: includes config.hpp and concepts.hpp. Overflow is never undefined behaviour: in a
// constant evaluation it is a compile error, at run time a HAMILTON_EXPECTS failure.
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
constexpr std::int64_t checked_add(std::int64_t a, std::int64_t b) noexcept {
  std::int64_t r{};
  HAMILTON_EXPECTS(!__builtin_add_overflow(a, b, &r), "rational arithmetic fits in 64 bits");
  return r;
}
constexpr std::int64_t checked_mul(std::int64_t a, std::int64_t b) noexcept {
  std::int64_t r{};
  HAMILTON_EXPECTS(!__builtin_mul_overflow(a, b, &r), "rational arithmetic fits in 64 bits");
  return r;
}
constexpr std::int64_t checked_neg(std::int64_t a) noexcept {
  HAMILTON_EXPECTS(a != std::numeric_limits<std::int64_t>::min(), "rational arithmetic fits in 64 bits");
  return std::int64_t(std::uint64_t(0) - std::uint64_t(a));  // wraps (defined) if the handler returned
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

  /** The integer n. */
  template<std::integral I>
  constexpr rational(I n) noexcept : numerator_(from_integer(n)) {}  // NOLINT: implicit on purpose

  /** n / d in lowest terms. Precondition: d != 0. */
  template<std::integral I, std::integral J>
  constexpr rational(I n, J d) noexcept {
    *this = reduce(from_integer(n), from_integer(d));
  }

  constexpr std::int64_t numerator() const noexcept { return numerator_; }
  constexpr std::int64_t denominator() const noexcept { return denominator_; }

  /** The nearest-ish floating-point value, n / d computed in F. */
  template<std::floating_point F>
  constexpr explicit operator F() const noexcept { return F(numerator_) / F(denominator_); }

  // Arithmetic: each result is in lowest terms (Knuth, TAOCP vol. 2, 4.5.1, keeps the
  // intermediates small by dividing out common factors before multiplying).
  friend constexpr rational operator+(rational a) noexcept { return a; }
  friend constexpr rational operator-(rational a) noexcept {
    return raw(detail::checked_neg(a.numerator_), a.denominator_);
  }
  friend constexpr rational operator+(rational a, rational b) noexcept {
    const std::int64_t g = std::int64_t(detail::gcd(std::uint64_t(a.denominator_), std::uint64_t(b.denominator_)));
    const std::int64_t t = detail::checked_add(detail::checked_mul(a.numerator_, b.denominator_ / g),
                                               detail::checked_mul(b.numerator_, a.denominator_ / g));
    const std::int64_t g2 = std::int64_t(detail::gcd(detail::magnitude(t), std::uint64_t(g)));
    return raw(t / g2, detail::checked_mul(a.denominator_ / g, b.denominator_ / g2));
  }
  friend constexpr rational operator-(rational a, rational b) noexcept { return a + -b; }
  friend constexpr rational operator*(rational a, rational b) noexcept {
    const std::int64_t g1 = gcd_with(a.numerator_, b.denominator_);
    const std::int64_t g2 = gcd_with(b.numerator_, a.denominator_);
    return raw(detail::checked_mul(a.numerator_ / g1, b.numerator_ / g2),
               detail::checked_mul(a.denominator_ / g2, b.denominator_ / g1));
  }
  /** a / b. Precondition: b != 0. */
  friend constexpr rational operator/(rational a, rational b) noexcept {
    HAMILTON_EXPECTS(b.numerator_ != 0, "the divisor is not zero");
    if (b.numerator_ == 0) return rational{};
    const bool negative = b.numerator_ < 0;
    const rational reciprocal = raw(negative ? detail::checked_neg(b.denominator_) : b.denominator_,
                                    negative ? detail::checked_neg(b.numerator_) : b.numerator_);
    return a * reciprocal;
  }
  constexpr rational& operator+=(rational b) noexcept { return *this = *this + b; }
  constexpr rational& operator-=(rational b) noexcept { return *this = *this - b; }
  constexpr rational& operator*=(rational b) noexcept { return *this = *this * b; }
  constexpr rational& operator/=(rational b) noexcept { return *this = *this / b; }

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
  static constexpr std::int64_t from_integer(I n) noexcept {
    if constexpr (std::is_unsigned_v<I> && sizeof(I) >= sizeof(std::int64_t)) {
      HAMILTON_EXPECTS(n <= I(std::numeric_limits<std::int64_t>::max()), "the integer fits in 64 bits");
    }
    return std::int64_t(n);
  }
  static constexpr std::int64_t gcd_with(std::int64_t n, std::int64_t d) noexcept {
    const std::uint64_t g = detail::gcd(detail::magnitude(n), std::uint64_t(d));
    return g == 0 ? 1 : std::int64_t(g);
  }
  // n/d already in lowest terms, d > 0 (or the handler returned; the value is then defined).
  static constexpr rational raw(std::int64_t n, std::int64_t d) noexcept {
    rational r;
    r.numerator_ = n;
    r.denominator_ = d;
    return r;
  }
  static constexpr rational reduce(std::int64_t n, std::int64_t d) noexcept {
    HAMILTON_EXPECTS(d != 0, "the denominator is not zero");
    if (d == 0) return rational{};
    const bool negative = (n < 0) != (d < 0);
    std::uint64_t un = detail::magnitude(n), ud = detail::magnitude(d);
    const std::uint64_t g = detail::gcd(un, ud);
    un /= g;
    ud /= g;
    constexpr std::uint64_t max = std::uint64_t(std::numeric_limits<std::int64_t>::max());
    HAMILTON_EXPECTS(ud <= max && un <= max + (negative ? 1 : 0), "rational arithmetic fits in 64 bits");
    return raw(negative ? std::int64_t(std::uint64_t(0) - un) : std::int64_t(un), std::int64_t(ud));
  }
};

}  // namespace hamilton
