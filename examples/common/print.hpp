// examples/common/print.hpp: text for the examples' output: rationals, complex numbers, vectors,
// quaternions and matrices. Example code, not part of hamilton (it uses <string>).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <hamilton.hpp>

namespace example {

// Scalars
/** "n/d", or "n" for an integer: `to_string(rational(-7, 25)) == "-7/25"`. */
inline std::string to_string(const hamilton::rational& r) {
  std::string s = std::to_string(r.numerator());
  if (r.denominator() != 1) s.append("/").append(std::to_string(r.denominator()));
  return s;
}
inline std::string to_string(long long n) { return std::to_string(n); }
inline std::string to_string(int n) { return std::to_string(n); }
/** The shortest of %g that reads back as the same double. */
inline std::string to_string(double v) {
  char text[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    if (std::strtod(text, nullptr) == v) break;
  }
  return text;
}

namespace detail {
template<class T> bool is_negative(const T& v) { return v < T(0); }
// A coefficient written before a unit: "2i", "-i", "(4/5)i" (parentheses keep 4/5 i from
// reading as 4/(5i)). Strings are built by append: GCC 12 warns falsely (-Wrestrict) on
// "literal" + std::string at -O2.
template<class T> std::string coefficient(const T& c, const char* unit) {
  if (c == T(1)) return unit;
  if (c == T(-1)) return std::string("-").append(unit);
  const std::string s = to_string(c);
  if (s.find('/') == std::string::npos) return std::string(s).append(unit);
  return std::string("(").append(s).append(")").append(unit);
}
// " + t" or " - t" for the next term of a sum.
template<class T> std::string next_term(const T& c, const char* unit) {
  return is_negative(c) ? std::string(" - ").append(coefficient(T(-c), unit))
                        : std::string(" + ").append(coefficient(c, unit));
}
}  // namespace detail

/** "a + bi", dropping a zero part: "1", "i", "-1", "-i", "3 - (1/2)i". */
template<class T> std::string to_string(const hamilton::complex<T>& z) {
  if (z.im == T(0)) return to_string(z.re);
  if (z.re == T(0)) return detail::coefficient(z.im, "i");
  return to_string(z.re) + detail::next_term(z.im, "i");
}

/** "w + xi + yj + zk", every term shown: "1/2 + (1/2)i + (1/2)j + (1/2)k", "1 + 2i + 2j + 0k". */
template<class T> std::string to_string(const hamilton::quaternion<T>& q) {
  return to_string(q.w) + detail::next_term(q.x, "i") + detail::next_term(q.y, "j") +
         detail::next_term(q.z, "k");
}

/** "(x, y, z)". */
template<class T> std::string to_string(const hamilton::vec3<T>& v) {
  return std::string("(").append(to_string(v.x)).append(", ").append(to_string(v.y)).append(", ")
      .append(to_string(v.z)).append(")");
}

/** The matrix as three lines "<indent>[ a  b  c ]", each column right-aligned. */
template<class T> std::string to_string(const hamilton::mat3<T>& m, const std::string& indent = "  ") {
  std::array<std::array<std::string, 3>, 3> cell;
  std::array<std::size_t, 3> width{};
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) {
      cell[r][c] = to_string(m(r, c));
      width[c] = std::max(width[c], cell[r][c].size());
    }
  std::string s;
  for (std::size_t r = 0; r < 3; ++r) {
    s.append(indent).append("[");
    for (std::size_t c = 0; c < 3; ++c) s.append(width[c] - cell[r][c].size() + 2, ' ').append(cell[r][c]);
    s.append("  ]\n");
  }
  return s;
}

}  // namespace example
