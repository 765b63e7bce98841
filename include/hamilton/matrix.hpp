// hamilton/matrix.hpp: mat3, the 3x3 matrix of a rotation: row-major, acting on column vectors.
// Layer 5: includes concepts.hpp and vector.hpp.
#pragma once

#include <cstddef>
#include <type_traits>

#include "concepts.hpp"
#include "detail/scalar.hpp"
#include "vector.hpp"

namespace hamilton {

/** A 3x3 matrix stored by rows, acting on column vectors: `v' = M * v`. An aggregate:
 *  `mat3<int>{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}`; `m(r, c)` is row r, column c. */
template<class T>
struct mat3 {
  T m[3][3];

  constexpr T& operator()(std::size_t row, std::size_t column) { return m[row][column]; }
  constexpr const T& operator()(std::size_t row, std::size_t column) const { return m[row][column]; }

  /** The identity matrix. */
  static constexpr mat3 identity() { return {{{T(1), T(0), T(0)}, {T(0), T(1), T(0)}, {T(0), T(0), T(1)}}}; }
  /** The matrix whose rows are `a`, `b`, `c`. */
  static constexpr mat3 from_rows(const vec3<T>& a, const vec3<T>& b, const vec3<T>& c) {
    return {{{a.x, a.y, a.z}, {b.x, b.y, b.z}, {c.x, c.y, c.z}}};
  }
};

/** Row r of `a`. */
template<ring_scalar T> constexpr vec3<T> row(const mat3<T>& a, std::size_t r) { return {a.m[r][0], a.m[r][1], a.m[r][2]}; }
/** Column c of `a`. */
template<ring_scalar T> constexpr vec3<T> column(const mat3<T>& a, std::size_t c) { return {a.m[0][c], a.m[1][c], a.m[2][c]}; }

template<ring_scalar T>
constexpr bool operator==(const mat3<T>& a, const mat3<T>& b) {
  for (std::size_t r = 0; r < 3; ++r)
    if (!(row(a, r) == row(b, r))) return false;
  return true;
}

/** M v, the matrix acting on a column vector. */
template<ring_scalar T> constexpr vec3<T> operator*(const mat3<T>& a, const vec3<T>& v) {
  return {dot(row(a, 0), v), dot(row(a, 1), v), dot(row(a, 2), v)};
}
/** A B: `(A * B) * v == A * (B * v)`. */
template<ring_scalar T> constexpr mat3<T> operator*(const mat3<T>& a, const mat3<T>& b) {
  mat3<T> p{};
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) p.m[r][c] = dot(row(a, r), column(b, c));
  return p;
}
// With a scalar: mixed types compute in the wider one, as for vectors.
template<ring_scalar T, detail::scalar_operand<T> U>
constexpr mat3<detail::mixed_scalar_t<T, U>> operator*(const mat3<T>& a, const U& s) {
  using C = detail::mixed_scalar_t<T, U>;
  return mat3<C>::from_rows(row(a, 0) * s, row(a, 1) * s, row(a, 2) * s);
}
template<ring_scalar T, detail::scalar_operand<T> U>
constexpr mat3<detail::mixed_scalar_t<T, U>> operator*(const U& s, const mat3<T>& a) { return a * s; }
template<ring_scalar T> constexpr mat3<T> operator+(const mat3<T>& a, const mat3<T>& b) {
  return mat3<T>::from_rows(row(a, 0) + row(b, 0), row(a, 1) + row(b, 1), row(a, 2) + row(b, 2));
}
template<ring_scalar T> constexpr mat3<T> operator-(const mat3<T>& a, const mat3<T>& b) {
  return mat3<T>::from_rows(row(a, 0) - row(b, 0), row(a, 1) - row(b, 1), row(a, 2) - row(b, 2));
}

/** Aᵀ. */
template<ring_scalar T> constexpr mat3<T> transpose(const mat3<T>& a) {
  return mat3<T>::from_rows(column(a, 0), column(a, 1), column(a, 2));
}
/** det A, the triple product of the rows: `det(identity) == 1`. */
template<ring_scalar T> constexpr T determinant(const mat3<T>& a) { return dot(row(a, 0), cross(row(a, 1), row(a, 2))); }
/** tr A = a00 + a11 + a22. */
template<ring_scalar T> constexpr T trace(const mat3<T>& a) { return T(a.m[0][0] + a.m[1][1] + a.m[2][2]); }

}  // namespace hamilton
