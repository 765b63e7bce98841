// hamilton/quaternion.hpp: quaternion<T>, the algebra a + bi + cj + dk with
// i² = j² = k² = ijk = −1, stored scalar first (w, x, y, z).
// Layer 6: includes concepts.hpp, vector.hpp, complex.hpp, detail/scalar.hpp.
#pragma once

#include <concepts>
#include <limits>
#include <optional>
#include <type_traits>

#include "complex.hpp"
#include "concepts.hpp"
#include "detail/scalar.hpp"
#include "detail/norm.hpp"
#include "detail/simd.hpp"
#include "vector.hpp"

namespace hamilton {

/** The quaternion w + xi + yj + zk over a ring T. An aggregate, scalar first:
 *  `quaternion<int>{1, 2, 3, 4}` is 1 + 2i + 3j + 4k. */
template<class T>
struct quaternion {
  T w, x, y, z;

  static constexpr quaternion zero() { return {T(0), T(0), T(0), T(0)}; }
  static constexpr quaternion one() { return {T(1), T(0), T(0), T(0)}; }
  /** The identity rotation, which is `one()`. */
  static constexpr quaternion identity() { return one(); }
  static constexpr quaternion i() { return {T(0), T(1), T(0), T(0)}; }
  static constexpr quaternion j() { return {T(0), T(0), T(1), T(0)}; }
  static constexpr quaternion k() { return {T(0), T(0), T(0), T(1)}; }
};

template<class T> quaternion(T, T, T, T) -> quaternion<T>;

// Parts
/** The real (scalar) part w. */
template<ring_scalar T> HAMILTON_INLINE constexpr T real(const quaternion<T>& q) { return q.w; }
/** The vector (imaginary) part (x, y, z). */
template<ring_scalar T> HAMILTON_INLINE constexpr vec3<T> vec(const quaternion<T>& q) { return {q.x, q.y, q.z}; }
/** The quaternion w + v. */
template<ring_scalar T> HAMILTON_INLINE constexpr quaternion<T> make_quaternion(const T& w, const vec3<T>& v) { return {w, v.x, v.y, v.z}; }
/** The pure quaternion 0 + v, as which a vector is rotated. */
template<ring_scalar T> HAMILTON_INLINE constexpr quaternion<T> pure(const vec3<T>& v) { return {T(0), v.x, v.y, v.z}; }

// Comparison, also with a real scalar s, which is s + 0i + 0j + 0k.
template<ring_scalar T> HAMILTON_INLINE constexpr bool operator==(const quaternion<T>& p, const quaternion<T>& q) {
  return bool(p.w == q.w) && bool(p.x == q.x) && bool(p.y == q.y) && bool(p.z == q.z);
}
template<ring_scalar T, detail::scalar_operand<T> U> HAMILTON_INLINE constexpr bool operator==(const quaternion<T>& q, const U& s) {
  using C = detail::mixed_scalar_t<T, U>;
  return bool(C(q.w) == C(s)) && bool(q.x == T(0)) && bool(q.y == T(0)) && bool(q.z == T(0));
}

// Ring operations
template<ring_scalar T> HAMILTON_INLINE constexpr quaternion<T> operator+(const quaternion<T>& q) { return q; }
template<ring_scalar T> HAMILTON_INLINE constexpr quaternion<T> operator-(const quaternion<T>& q) { return {T(-q.w), T(-q.x), T(-q.y), T(-q.z)}; }
template<ring_scalar T> HAMILTON_INLINE constexpr quaternion<T> operator+(const quaternion<T>& p, const quaternion<T>& q) {
  return {T(p.w + q.w), T(p.x + q.x), T(p.y + q.y), T(p.z + q.z)};
}
template<ring_scalar T> HAMILTON_INLINE constexpr quaternion<T> operator-(const quaternion<T>& p, const quaternion<T>& q) {
  return {T(p.w - q.w), T(p.x - q.x), T(p.y - q.y), T(p.z - q.z)};
}
/** The Hamilton product, which does not commute: `i * j == k`, `j * i == -k`.
 *  (p.w + p.v)(q.w + q.v) = p.w q.w − p.v·q.v + p.w q.v + q.w p.v + p.v × q.v, each component
 *  summed in pairs: w = (p.w q.w − p.y q.y) − (p.x q.x + p.z q.z), and so on. */
//  The pairs keep the chain of dependent additions two deep, and give the vector form (run time,
//  float and double on targets with vector units, detail/simd.hpp) its shape: the same bits in a
//  third of the instructions. Where g++ targets FMA (x86 -mfma, -march=native) and the scalar
//  form runs, the subtracted terms' factors are negated first (a − b c is a + (−b) c, the same
//  bits): lanes that mix + and − let g++ 12's vectorizer fuse them into vfmaddsub even under
//  -ffp-contract=off, which would change the bits. Elsewhere the plain form. (Integers: always
//  plain, −INT_MIN.)
template<ring_scalar T> HAMILTON_INLINE constexpr quaternion<T> operator*(const quaternion<T>& p, const quaternion<T>& q) {
  if constexpr (detail::simd_product_scalar<T>) {
    if (!__builtin_is_constant_evaluated()) return detail::simd_product(p, q);
  }
  if constexpr (std::is_floating_point_v<T> && detail::gcc_fuses_mixed_lanes) {
    const T nx = -p.x, ny = -p.y, nz = -p.z;
    return {(p.w * q.w + ny * q.y) + (nx * q.x + nz * q.z),
            (p.w * q.x + p.y * q.z) + (p.x * q.w + nz * q.y),
            (p.w * q.y + p.y * q.w) + (p.z * q.x + nx * q.z),
            (p.w * q.z + ny * q.x) + (p.x * q.y + p.z * q.w)};
  } else {
    return {T(T(p.w * q.w - p.y * q.y) - T(p.x * q.x + p.z * q.z)),
            T(T(p.w * q.x + p.y * q.z) + T(p.x * q.w - p.z * q.y)),
            T(T(p.w * q.y + p.y * q.w) + T(p.z * q.x - p.x * q.z)),
            T(T(p.w * q.z - p.y * q.x) + T(p.x * q.y + p.z * q.w))};
  }
}

namespace detail {
/** q with each component converted to C: the widening step of mixed arithmetic. */
template<class C, class T> HAMILTON_INLINE constexpr quaternion<C> widen(const quaternion<T>& q) {
  if constexpr (std::is_same_v<C, T>) return q;
  else return {C(q.w), C(q.x), C(q.y), C(q.z)};
}
}  // namespace detail

// With a real scalar s, which commutes with every quaternion. Mixed types compute in the wider
// one: `0.5 + 1_i` is quaternion<double>{0.5, 1, 0, 0}; where that would narrow (a rational
// quaternion times a double, int with unsigned) the expression does not compile.
template<ring_scalar T, detail::scalar_operand<T> U>
HAMILTON_INLINE constexpr quaternion<detail::mixed_scalar_t<T, U>> operator+(const quaternion<T>& q, const U& s) {
  using C = detail::mixed_scalar_t<T, U>;
  return {C(C(q.w) + C(s)), C(q.x), C(q.y), C(q.z)};
}
template<ring_scalar T, detail::scalar_operand<T> U>
HAMILTON_INLINE constexpr quaternion<detail::mixed_scalar_t<T, U>> operator+(const U& s, const quaternion<T>& q) {
  using C = detail::mixed_scalar_t<T, U>;
  return {C(C(s) + C(q.w)), C(q.x), C(q.y), C(q.z)};
}
template<ring_scalar T, detail::scalar_operand<T> U>
HAMILTON_INLINE constexpr quaternion<detail::mixed_scalar_t<T, U>> operator-(const quaternion<T>& q, const U& s) {
  using C = detail::mixed_scalar_t<T, U>;
  return {C(C(q.w) - C(s)), C(q.x), C(q.y), C(q.z)};
}
template<ring_scalar T, detail::scalar_operand<T> U>
HAMILTON_INLINE constexpr quaternion<detail::mixed_scalar_t<T, U>> operator-(const U& s, const quaternion<T>& q) {
  using C = detail::mixed_scalar_t<T, U>;
  return {C(C(s) - C(q.w)), C(-C(q.x)), C(-C(q.y)), C(-C(q.z))};
}
template<ring_scalar T, detail::scalar_operand<T> U>
HAMILTON_INLINE constexpr quaternion<detail::mixed_scalar_t<T, U>> operator*(const quaternion<T>& q, const U& s) {
  using C = detail::mixed_scalar_t<T, U>;
  const C c = C(s);
  return {C(C(q.w) * c), C(C(q.x) * c), C(C(q.y) * c), C(C(q.z) * c)};
}
template<ring_scalar T, detail::scalar_operand<T> U>
HAMILTON_INLINE constexpr quaternion<detail::mixed_scalar_t<T, U>> operator*(const U& s, const quaternion<T>& q) {
  using C = detail::mixed_scalar_t<T, U>;
  const C c = C(s);
  return {C(c * C(q.w)), C(c * C(q.x)), C(c * C(q.y)), C(c * C(q.z))};
}
/** q / s. Precondition: s != 0 (if a handler returns: the IEEE quotients in floating point,
 *  zero for exact scalars). */
template<ring_scalar T, detail::scalar_operand<T> U>
  requires field_scalar<detail::mixed_scalar_t<T, U>>
HAMILTON_INLINE constexpr quaternion<detail::mixed_scalar_t<T, U>> operator/(const quaternion<T>& q, const U& s) {
  using C = detail::mixed_scalar_t<T, U>;
  const C c = C(s);
  if (!HAMILTON_CHECK(!(c == C(0)), "operator/: the quaternion's divisor is zero")) {
    if constexpr (is_exact_scalar<C>) return quaternion<C>::zero();
  }
  return {C(C(q.w) / c), C(C(q.x) / c), C(C(q.y) / c), C(C(q.z) / c)};
}

/** q̄ = w − xi − yj − zk; `conjugate(p * q) == conjugate(q) * conjugate(p)`. */
template<ring_scalar T> HAMILTON_INLINE constexpr quaternion<T> conjugate(const quaternion<T>& q) { return {q.w, T(-q.x), T(-q.y), T(-q.z)}; }
/** The four-dimensional inner product p.w q.w + p.x q.x + p.y q.y + p.z q.z, summed in pairs:
 *  (p.w q.w + p.y q.y) + (p.x q.x + p.z q.z) (at run time, float and double on targets with vector
 *  units, one vector product and two additions of halves, detail/simd.hpp: the same bits). */
template<ring_scalar T> HAMILTON_INLINE constexpr T dot(const quaternion<T>& p, const quaternion<T>& q) {
  if constexpr (detail::simd_scalar<T>) {
    if (!__builtin_is_constant_evaluated()) return detail::simd_dot(p, q);
  }
  return T(T(p.w * q.w + p.y * q.y) + T(p.x * q.x + p.z * q.z));
}
/** |q|² = q q̄ = w² + x² + y² + z²; `squared_norm(p * q) == squared_norm(p) * squared_norm(q)`. */
template<ring_scalar T> HAMILTON_INLINE constexpr T squared_norm(const quaternion<T>& q) { return dot(q, q); }

namespace detail {
// |q|² for the plain-range test (detail/norm.hpp): squared_norm at run time (an overflow gives
// inf, which fails the test), in constant evaluation only where it cannot overflow: the same bits.
template<class T> HAMILTON_INLINE constexpr T plain_squared_norm(const quaternion<T>& q) {
  if (__builtin_is_constant_evaluated()) return plain_sum_of_squares(q.w, q.x, q.y, q.z);
  return squared_norm(q);
}
template<class T> HAMILTON_INLINE constexpr bool is_zero(const quaternion<T>& q) {
  return bool(q.w == T(0)) && bool(q.x == T(0)) && bool(q.y == T(0)) && bool(q.z == T(0));
}
// For float and double, the k that puts q's largest component in [1, 2) (0 when it is zero, inf
// or NaN), so that s = q 2^k, computed exactly (but for components 2^1000 times smaller than
// the largest), has |s|² in [1, 4]: it neither overflows nor underflows.
template<class T> constexpr int unit_exponent(const quaternion<T>& q) {
  const T m = largest_magnitude(q.w, q.x, q.y, q.z);
  return math::detail::is_finite(m) && m != T(0) ? unit_scale_shift(m) : 0;
}
template<class T> HAMILTON_INLINE constexpr quaternion<T> scaled(const quaternion<T>& q, int k) {
  return {scaled_by(q.w, k), scaled_by(q.x, k), scaled_by(q.y, k), scaled_by(q.z, k)};
}
template<class T> constexpr bool has_nan(const quaternion<T>& q) {
  namespace fp = math::detail;
  return fp::is_nan(q.w) || fp::is_nan(q.x) || fp::is_nan(q.y) || fp::is_nan(q.z);
}
template<class T> constexpr bool has_inf(const quaternion<T>& q) {
  namespace fp = math::detail;
  return fp::is_inf(q.w) || fp::is_inf(q.x) || fp::is_inf(q.y) || fp::is_inf(q.z);
}
template<class T> constexpr quaternion<T> all_nan() {
  constexpr T n = std::numeric_limits<T>::quiet_NaN();
  return {n, n, n, n};
}
// The direction of q's infinite components, as C's Annex G treats an infinite complex number:
// ±1 where a component is ±inf, +0 or −0 (its sign) where it is finite.
template<class T> constexpr quaternion<T> infinite_direction(const quaternion<T>& q) {
  return {sign_at_infinity(q.w), sign_at_infinity(q.x), sign_at_infinity(q.y), sign_at_infinity(q.z)};
}
// q⁻¹ for q != 0. Exact scalars (and other non-IEEE types): q̄ / |q|². float and double:
// q⁻¹ = (s̄ / |s|²) 2^k with s = q 2^k as above, rounded once more only if the result is
// subnormal; an infinite q (no NaN) has the inverse 0 (signed as q̄), as 1/inf; NaN gives NaN.
template<class T> constexpr quaternion<T> inverse_of_non_finite(const quaternion<T>& q) {
  namespace fp = math::detail;
  if (has_nan(q)) return all_nan<T>();
  return {fp::copy_sign(T(0), q.w), fp::copy_sign(T(0), T(-q.x)), fp::copy_sign(T(0), T(-q.y)), fp::copy_sign(T(0), T(-q.z))};
}
// The uncommon inputs of the inverse, out of line: huge, tiny, infinite or NaN components.
template<class T> [[gnu::cold, gnu::noinline]] constexpr quaternion<T> inverse_uncommon(const quaternion<T>& q) {
  if (!math::detail::is_finite(largest_magnitude(q.w, q.x, q.y, q.z))) return inverse_of_non_finite(q);
  const int k = unit_exponent(q);
  const quaternion<T> s = scaled(q, k);
  const T n = squared_norm(s);
  return scaled(quaternion<T>{s.w / n, -s.x / n, -s.y / n, -s.z / n}, k);
}
template<class T> HAMILTON_INLINE constexpr quaternion<T> unchecked_inverse(const quaternion<T>& q) {
  if constexpr (!is_ieee_scalar<T>) {
    const T n = squared_norm(q);
    return {T(q.w / n), T(-q.x / n), T(-q.y / n), T(-q.z / n)};
  } else {
    // The common case, one test: |q|² in the plain range (detail/norm.hpp), where scaling would
    // change nothing but the exponents
    const T n = plain_squared_norm(q);
    if (is_plain_sum(n)) [[likely]] {
      if constexpr (simd_scalar<T>) {
        if (!__builtin_is_constant_evaluated()) return simd_conjugate_divided(q, n);
      }
      return {q.w / n, -q.x / n, -q.y / n, -q.z / n};
    }
    return inverse_uncommon(q);
  }
}
// p q⁻¹ = p q̄ / |q|² for q != 0: the product with the conjugate first, then one division a
// component, so that nothing is rounded before the cancellation in the product. float and
// double: p and q are first scaled by the powers of two that put their largest components in
// [1, 2) (exactly), so that neither p q̄ nor |q|² overflows or underflows, and the quotient is
// scaled back (rounded only if it is subnormal or overflows). An infinite q divides as its
// inverse 0 multiplies; NaN gives NaN.
// The uncommon inputs of the division, out of line: p or q huge, tiny, infinite or NaN.
template<class T>
[[gnu::cold, gnu::noinline]] constexpr quaternion<T> divide_uncommon(const quaternion<T>& p, const quaternion<T>& q) {
  if (!math::detail::is_finite(largest_magnitude(q.w, q.x, q.y, q.z))) return p * inverse_of_non_finite(q);
  const int k = unit_exponent(q), j = unit_exponent(p);
  const quaternion<T> s = scaled(q, k);
  const T n = squared_norm(s);
  const quaternion<T> r = scaled(p, j) * conjugate(s);
  return scaled(quaternion<T>{r.w / n, r.x / n, r.y / n, r.z / n}, k - j);
}
template<class T> HAMILTON_INLINE constexpr quaternion<T> unchecked_divide(const quaternion<T>& p, const quaternion<T>& q) {
  if constexpr (!is_ieee_scalar<T>) {
    const T n = squared_norm(q);
    const quaternion<T> r = p * conjugate(q);
    return {T(r.w / n), T(r.x / n), T(r.y / n), T(r.z / n)};
  } else {
    // The common case, one test each: |p|² and |q|² in the plain range, where the products and
    // |q|² neither overflow nor lose precision to underflow (a subnormal product is 2^-900 below
    // |p||q|)
    const T n = plain_squared_norm(q);
    if (is_plain_sum(n) && is_plain_sum(plain_squared_norm(p))) [[likely]] {
      if constexpr (simd_product_scalar<T>) {
        if (!__builtin_is_constant_evaluated()) return simd_divide(p, q, n);
      }
      const quaternion<T> r = p * conjugate(q);
      return {r.w / n, r.x / n, r.y / n, r.z / n};
    }
    return divide_uncommon(p, q);
  }
}
}  // namespace detail

/** q⁻¹ = q̄ / |q|², so that `q * inverse(q) == 1`. Needs a field: `inverse(quaternion<int>)` does
 *  not compile. Precondition: q != 0; `try_inverse` is the checked form (if a handler returns:
 *  NaN components in floating point, zero for exact scalars). In floating point, huge and tiny
 *  q work (scaled by a power of two), an infinite q (no NaN) inverts to 0 with the signs of q̄,
 *  and a NaN component gives NaN components. */
template<field_scalar T> HAMILTON_INLINE constexpr quaternion<T> inverse(const quaternion<T>& q) {
  if (!HAMILTON_CHECK(!detail::is_zero(q), "inverse: the quaternion is zero")) {
    if constexpr (is_exact_scalar<T>) return quaternion<T>::zero();
  }
  return detail::unchecked_inverse(q);
}
/** q⁻¹, or nullopt when q == 0. */
template<field_scalar T> constexpr std::optional<quaternion<T>> try_inverse(const quaternion<T>& q) {
  if (detail::is_zero(q)) return std::nullopt;
  return detail::unchecked_inverse(q);
}
/** Right division p / q = p q⁻¹ (so `(p / q) * q == p`), computed as p q̄ / |q|²: one rounding
 *  fewer than `p * inverse(q)`, within 4.5 eps |p / q| a component (tests/rotations.cpp).
 *  Precondition: q != 0 (if a handler returns: NaN components in floating point, zero for exact
 *  scalars). */
template<field_scalar T> HAMILTON_INLINE constexpr quaternion<T> operator/(const quaternion<T>& p, const quaternion<T>& q) {
  if (!HAMILTON_CHECK(!detail::is_zero(q), "operator/: the quaternion divisor is zero")) {
    if constexpr (is_exact_scalar<T>) return quaternion<T>::zero();
  }
  return detail::unchecked_divide(p, q);
}
/** s / q = s q⁻¹. Precondition: q != 0. */
template<ring_scalar T, detail::scalar_operand<T> U>
  requires field_scalar<detail::mixed_scalar_t<T, U>>
HAMILTON_INLINE constexpr quaternion<detail::mixed_scalar_t<T, U>> operator/(const U& s, const quaternion<T>& q) {
  using C = detail::mixed_scalar_t<T, U>;
  return quaternion<C>{C(s), C(0), C(0), C(0)} / detail::widen<C>(q);
}

// Mixed algebras: a quaternion over T with one over U computes in the wider type (as above):
// `1 + 2_i + 0.5_j` is a quaternion<double>.
template<ring_scalar T, ring_scalar U> requires detail::mixable<T, U>
HAMILTON_INLINE constexpr bool operator==(const quaternion<T>& p, const quaternion<U>& q) {
  using C = detail::mixed_scalar_t<T, U>;
  return detail::widen<C>(p) == detail::widen<C>(q);
}
template<ring_scalar T, ring_scalar U> requires detail::mixable<T, U>
HAMILTON_INLINE constexpr quaternion<detail::mixed_scalar_t<T, U>> operator+(const quaternion<T>& p, const quaternion<U>& q) {
  using C = detail::mixed_scalar_t<T, U>;
  return detail::widen<C>(p) + detail::widen<C>(q);
}
template<ring_scalar T, ring_scalar U> requires detail::mixable<T, U>
HAMILTON_INLINE constexpr quaternion<detail::mixed_scalar_t<T, U>> operator-(const quaternion<T>& p, const quaternion<U>& q) {
  using C = detail::mixed_scalar_t<T, U>;
  return detail::widen<C>(p) - detail::widen<C>(q);
}
template<ring_scalar T, ring_scalar U> requires detail::mixable<T, U>
HAMILTON_INLINE constexpr quaternion<detail::mixed_scalar_t<T, U>> operator*(const quaternion<T>& p, const quaternion<U>& q) {
  using C = detail::mixed_scalar_t<T, U>;
  return detail::widen<C>(p) * detail::widen<C>(q);
}
template<ring_scalar T, ring_scalar U> requires detail::mixable<T, U> && field_scalar<detail::mixed_scalar_t<T, U>>
HAMILTON_INLINE constexpr quaternion<detail::mixed_scalar_t<T, U>> operator/(const quaternion<T>& p, const quaternion<U>& q) {
  using C = detail::mixed_scalar_t<T, U>;
  return detail::widen<C>(p) / detail::widen<C>(q);
}

// Compound assignment keeps the left operand's type, so it takes only what mixes into that
// type (`quaternion<int> q; q *= 0.5;` does not compile).
template<ring_scalar T> HAMILTON_INLINE constexpr quaternion<T>& operator+=(quaternion<T>& p, const quaternion<T>& q) { return p = p + q; }
template<ring_scalar T> HAMILTON_INLINE constexpr quaternion<T>& operator-=(quaternion<T>& p, const quaternion<T>& q) { return p = p - q; }
/** p *= q is p = p * q: q multiplies on the right. */
template<ring_scalar T> HAMILTON_INLINE constexpr quaternion<T>& operator*=(quaternion<T>& p, const quaternion<T>& q) { return p = p * q; }
template<field_scalar T> HAMILTON_INLINE constexpr quaternion<T>& operator/=(quaternion<T>& p, const quaternion<T>& q) { return p = p / q; }
template<ring_scalar T, detail::scalar_operand<T> U> requires std::same_as<detail::mixed_scalar_t<T, U>, T>
HAMILTON_INLINE constexpr quaternion<T>& operator*=(quaternion<T>& q, const U& s) { return q = q * s; }
template<field_scalar T, detail::scalar_operand<T> U> requires std::same_as<detail::mixed_scalar_t<T, U>, T>
HAMILTON_INLINE constexpr quaternion<T>& operator/=(quaternion<T>& q, const U& s) { return q = q / s; }

// Norm and normalization, over a real field
/** |q| = √(w² + x² + y² + z²), without overflow or underflow for huge or tiny q; +inf if a
 *  component is infinite (even with a NaN, as C's hypot), else NaN if one is NaN. */
template<real_field_scalar T> HAMILTON_INLINE constexpr T norm(const quaternion<T>& q) { return detail::norm_of(q.w, q.x, q.y, q.z); }

namespace detail {
// The rare inputs of normalize: inf or NaN. NaN anywhere gives NaN; else the direction of the
// infinite components (C's Annex G: an infinite value is a direction at infinity), d (1/|d|).
template<class T> constexpr quaternion<T> normalize_non_finite(const quaternion<T>& q) {
  if (has_nan(q)) return all_nan<T>();
  const quaternion<T> d = infinite_direction(q);
  const T r = T(1) / math::sqrt(squared_norm(d));
  return {d.w * r, d.x * r, d.y * r, d.z * r};
}
// normalize's scaling outside the plain range: k puts the largest magnitude m
// in [1, 2) (a subnormal m at 2 or above: bias + mantissa_bits; the exponent field f = 0 is also
// zero's), applied as two factors 2^⌊k/2⌋ and 2^(k − ⌊k/2⌋) that are each a normal power of two:
// s = (q 2^⌊k/2⌋) 2^(k − ⌊k/2⌋), exact but for components 2^1000 times below m. Then |s|² is in
// [1, 2^110).
template<class T> constexpr int unit_shift_of_field(int field) {
  namespace fp = math::detail;
  return field == 0 ? fp::ieee<T>::bias + fp::ieee<T>::mantissa_bits : fp::ieee<T>::bias - field;
}
template<class T> HAMILTON_INLINE constexpr quaternion<T> scaled_twice(const quaternion<T>& q, int k) {
  namespace fp = math::detail;
  const T f1 = fp::power_of_two<T>(k >> 1), f2 = fp::power_of_two<T>(k - (k >> 1));
  return {q.w * f1 * f2, q.x * f1 * f2, q.y * f1 * f2, q.z * f1 * f2};
}
// The uncommon inputs of normalize: s (1/|s|) for s = q scaled as above; inf and NaN apart.
template<class T> [[gnu::cold, gnu::noinline]] constexpr quaternion<T> normalize_uncommon(const quaternion<T>& q) {
  const T m = largest_magnitude(q.w, q.x, q.y, q.z);
  if (!math::detail::is_finite(m)) return normalize_non_finite(q);
  const quaternion<T> s = scaled_twice(q, unit_shift_of_field<T>(math::detail::exponent_field(m)));
  const T r = T(1) / math::sqrt(squared_norm(s));
  return {s.w * r, s.x * r, s.y * r, s.z * r};
}
#if defined(__clang__) && defined(__x86_64__) && defined(__AVX__) && !defined(HAMILTON_NO_SIMD)
// Clang with AVX, where it vectorizes a loop across elements (see detail/simd.hpp), but not one
// with a branch to a call: normalize's plain path, scaled path and infinite case in one form
// without branches, at run time (constant evaluation refuses its arithmetic on inf and NaN).
// The same bits as the plain formula in the plain range (k = 0, factors 1) and as
// normalize_uncommon outside it, for every input without a NaN (with one: NaN components, whose
// sign and payload may differ). (GCC 12 vectorizes neither this form, "no vectype" for its bit
// casts, nor the square root, which keeps its errno call: it keeps the branch, which it runs
// faster. The inverse in this form, vectorized, ran 1.4x slower than with its branch: its eight
// more multiplications by the factors.) Integer lanes of the float's width, so that they
// vectorize alongside.
inline constexpr bool branch_free_forms = true;
// q scaled as normalize_uncommon scales it (by 1 in the plain range), or the infinite direction
template<class T> HAMILTON_INLINE inline quaternion<T> scaling_without_branches(const quaternion<T>& q) {
  namespace fp = math::detail;
  using B = fp::bits_t<T>;
  using S = std::make_signed_t<B>;
  constexpr B magnitude = ~fp::sign_mask<T>;
  constexpr S bias = fp::ieee<T>::bias, mantissa = fp::ieee<T>::mantissa_bits;
  const B w = fp::to_bits(q.w) & magnitude, x = fp::to_bits(q.x) & magnitude, y = fp::to_bits(q.y) & magnitude,
          z = fp::to_bits(q.z) & magnitude;
  // The largest magnitude's bits (a NaN's are above inf's: m is inf exactly when a component is
  // infinite and none is NaN), its exponent field, and k as unit_shift_of_field, 0 in the plain range
  const B wx = w > x ? w : x, yz = y > z ? y : z, m = wx > yz ? wx : yz;
  const S field = S(m >> mantissa);
  const S k = is_plain_sum(squared_norm(q)) ? S(0) : field == 0 ? bias + mantissa : bias - field;
  const S k1 = k >> 1, k2 = k - k1;
  const T f1 = fp::from_bits<T>(B(k1 + bias) << mantissa), f2 = fp::from_bits<T>(B(k2 + bias) << mantissa);
  // The infinite direction: ±1 for an infinite component, ±0 for a finite one
  const B one = fp::to_bits(T(1));
  auto direction = [&](const T& c, B a) { return fp::from_bits<T>((fp::to_bits(c) & fp::sign_mask<T>) | (a == fp::exponent_mask<T> ? one : B(0))); };
  const bool infinite = m == fp::exponent_mask<T>;
  return {infinite ? direction(q.w, w) : q.w * f1 * f2, infinite ? direction(q.x, x) : q.x * f1 * f2,
           infinite ? direction(q.y, y) : q.y * f1 * f2, infinite ? direction(q.z, z) : q.z * f1 * f2};
}
template<class T> HAMILTON_INLINE inline quaternion<T> normalize_without_branches(const quaternion<T>& q) {
  const quaternion<T> s = scaling_without_branches(q);
  const T r = T(1) / math::detail::sqrt_instruction(squared_norm(s));
  return {s.w * r, s.x * r, s.y * r, s.z * r};
}
#else
inline constexpr bool branch_free_forms = false;
template<class T> quaternion<T> normalize_without_branches(const quaternion<T>& q);
#endif
// q (1/|q|): the plain formula where |q|² is in the plain range (one test; no square root for a
// unit q in constant evaluation); the rest apart (normalize_uncommon). One division and four multiplications
// (as GLM's), where four divisions would take half as long again on the divider, for one
// rounding more: within 2 ulps of the exact q/|q| (tests/rotations.cpp measures it).
template<class T> HAMILTON_INLINE constexpr quaternion<T> unchecked_normalize(const quaternion<T>& q) {
  if constexpr (branch_free_forms && is_ieee_scalar<T>) {
    if (!__builtin_is_constant_evaluated()) return normalize_without_branches(q);
  }
  const T s = plain_squared_norm(q);
  if (is_plain_sum(s)) [[likely]] {
    const T r = T(1) / root_of_plain_sum(s);
    if constexpr (simd_scalar<T>) {
      if (!__builtin_is_constant_evaluated()) return simd_multiplied(q, r);
    }
    return {q.w * r, q.x * r, q.y * r, q.z * r};
  }
  return normalize_uncommon(q);
}
}  // namespace detail

/** q / |q|, the unit quaternion of q's direction, also for q near overflow or subnormal; computed
 *  as q (1/|q|), within 2 ulps of the exact value a component, and exactly q for |q|² = 1.
 *  Precondition: q != 0; `try_normalize` is the checked form (if a handler returns: NaN
 *  components). An infinite q gives the direction of its infinite components
 *  (`normalize({inf, 1, 0, 0})` is 1; `{inf, -inf, 0, 0}` is (1, −1, 0, 0)/√2); a NaN component
 *  gives NaN components. */
template<real_field_scalar T> HAMILTON_INLINE constexpr quaternion<T> normalize(const quaternion<T>& q) {
  if (!HAMILTON_CHECK(!detail::is_zero(q), "normalize: the quaternion is zero")) return detail::all_nan<T>();
  return detail::unchecked_normalize(q);
}
/** q / |q|, or nullopt when q == 0. */
template<real_field_scalar T> constexpr std::optional<quaternion<T>> try_normalize(const quaternion<T>& q) {
  if (detail::is_zero(q)) return std::nullopt;
  return detail::unchecked_normalize(q);
}

/** q (3 − |q|²) / 2: one Newton step toward unit length, for a q that has drifted from unit by
 *  rounding (a long chain of products). No square root, no division, no check: for
 *  |q|² = 1 + δ the result has |q|² = 1 − 3δ²/4 + δ³/4 (plus a few ulps), so a step every few
 *  hundred float products (every few million in double) keeps `rotate`'s tolerance. */
template<real_field_scalar T> HAMILTON_INLINE constexpr quaternion<T> renormalize(const quaternion<T>& q) {
  return q * T((T(3) - squared_norm(q)) / T(2));
}

// The complex plane inside the quaternions, as the 1–i plane
/** re + im i as a quaternion: `to_quaternion(complex<int>::i()) == quaternion<int>::i()`. */
template<ring_scalar T> HAMILTON_INLINE constexpr quaternion<T> to_quaternion(const complex<T>& c) { return {c.re, c.im, T(0), T(0)}; }
/** w + xi, or nullopt when q has a j or k part. */
template<ring_scalar T> constexpr std::optional<complex<T>> try_to_complex(const quaternion<T>& q) {
  if (!(bool(q.y == T(0)) && bool(q.z == T(0)))) return std::nullopt;
  return complex<T>{q.w, q.x};
}
/** w + xi. Precondition: y == z == 0; `try_to_complex` is the checked form (if a handler
 *  returns: w + xi, the j and k parts dropped). */
template<ring_scalar T> constexpr complex<T> to_complex(const quaternion<T>& q) {
  HAMILTON_EXPECTS(bool(q.y == T(0)) && bool(q.z == T(0)), "to_complex: the quaternion has a j or k part");
  return {q.w, q.x};
}

/** Quaternion literals: `2_i` is `quaternion<long long>{0, 2, 0, 0}`, `0.5_j` is
 *  `quaternion<double>{0, 0, 0.5, 0}`; `1 + 2_i + 3_j + 4_k` reads as written. */
namespace literals {
constexpr quaternion<long long> operator""_i(unsigned long long n) { return {0, static_cast<long long>(n), 0, 0}; }
constexpr quaternion<long long> operator""_j(unsigned long long n) { return {0, 0, static_cast<long long>(n), 0}; }
constexpr quaternion<long long> operator""_k(unsigned long long n) { return {0, 0, 0, static_cast<long long>(n)}; }
constexpr quaternion<double> operator""_i(long double v) { return {0.0, static_cast<double>(v), 0.0, 0.0}; }
constexpr quaternion<double> operator""_j(long double v) { return {0.0, 0.0, static_cast<double>(v), 0.0}; }
constexpr quaternion<double> operator""_k(long double v) { return {0.0, 0.0, 0.0, static_cast<double>(v)}; }
}  // namespace literals

}  // namespace hamilton
