// tests/support/print.hpp: operator<< for hamilton's types, test-only (the library has no
// iostream), so that RapidCheck prints a counterexample and RC_ASSERT its operands readably.
// Floating point is printed with max_digits10 digits, so a printed value reads back exactly.
#pragma once

#include <ios>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>
#include <type_traits>

#include <hamilton/complex.hpp>
#include <hamilton/matrix.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rational.hpp>
#include <hamilton/vector.hpp>

namespace hamilton_test {

__extension__ typedef __int128 i128;
__extension__ typedef unsigned __int128 u128;

inline std::string to_string(u128 v) {
  std::string digits;
  do {
    digits.insert(digits.begin(), char('0' + int(v % 10)));
    v /= 10;
  } while (v != 0);
  return digits;
}
inline std::string to_string(i128 v) {
  const u128 magnitude = v < 0 ? u128(0) - u128(v) : u128(v);
  return (v < 0 ? "-" : "") + to_string(magnitude);
}

/** Writes one scalar: floating point round-trippable, 128-bit integers in decimal, a CGAL lazy
 *  number by its exact value, anything else with its own operator<<. */
template<class T>
void write_scalar(std::ostream& os, const T& v) {
  if constexpr (std::is_floating_point_v<T>) {
    const auto precision = os.precision(std::numeric_limits<T>::max_digits10);
    os << v;
    os.precision(precision);
  } else if constexpr (std::is_same_v<T, i128> || std::is_same_v<T, u128>) {
    os << to_string(v);
  } else if constexpr (requires { v.exact(); }) {
    os << v.exact();
  } else {
    os << v;
  }
}

/** A scalar as write_scalar writes it. */
template<class T>
std::string show_scalar(const T& v) {
  std::ostringstream os;
  write_scalar(os, v);
  return os.str();
}

}  // namespace hamilton_test

namespace hamilton {

inline std::ostream& operator<<(std::ostream& os, const rational& r) {
  os << r.numerator();
  if (r.denominator() != 1) os << '/' << r.denominator();
  return os;
}

template<class T>
std::ostream& operator<<(std::ostream& os, const quaternion<T>& q) {
  os << "quaternion{";
  hamilton_test::write_scalar(os, q.w);
  os << ", ";
  hamilton_test::write_scalar(os, q.x);
  os << ", ";
  hamilton_test::write_scalar(os, q.y);
  os << ", ";
  hamilton_test::write_scalar(os, q.z);
  return os << '}';
}

template<class T>
std::ostream& operator<<(std::ostream& os, const vec3<T>& v) {
  os << "vec3{";
  hamilton_test::write_scalar(os, v.x);
  os << ", ";
  hamilton_test::write_scalar(os, v.y);
  os << ", ";
  hamilton_test::write_scalar(os, v.z);
  return os << '}';
}

template<class T>
std::ostream& operator<<(std::ostream& os, const complex<T>& c) {
  os << "complex{";
  hamilton_test::write_scalar(os, c.re);
  os << ", ";
  hamilton_test::write_scalar(os, c.im);
  return os << '}';
}

template<class T>
std::ostream& operator<<(std::ostream& os, const mat3<T>& m) {
  os << "mat3{";
  for (int r = 0; r < 3; ++r) {
    os << (r ? ", {" : "{");
    for (int c = 0; c < 3; ++c) {
      if (c) os << ", ";
      hamilton_test::write_scalar(os, m.m[r][c]);
    }
    os << '}';
  }
  return os << '}';
}

}  // namespace hamilton
