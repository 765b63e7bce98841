// hamilton/detail/simd.hpp: the four components of a float or double quaternion as one of GCC's
// and Clang's generic vectors, for the run-time forms of the product, the inverse, the division
// and normalize. Not public API. Layer 3 detail: includes detail/scalar.hpp.
//
// Each vector form does the IEEE operations of the scalar formula, lane by lane and in the same
// order (a − b c as a + (−b) c, which is the same bits), so it gives the bits the scalar code and
// constant evaluation give; it only needs fewer instructions (Eigen's SSE product is this
// shape). The scalar code is the definition; the vector form is taken only at run time
// (`!std::is_constant_evaluated()`), and only on targets with 128-bit vector units: x86 SSE2
// without AVX (the default x86-64 target) and AArch64 NEON. With AVX (-march=native) the scalar
// code is used: there the compilers vectorize a loop of products across elements, four or eight
// at a time, which a vector form within each product would prevent (a loop of 8-fold products
// ran 4x slower that way at -O3 -march=native). Elsewhere (Cortex-M, or -DHAMILTON_NO_SIMD) the
// compiler would lower the vectors to scalars, and the scalar code is used. Vectors stay local to these functions: a 32-byte vector as an argument or a result
// changes the ABI without AVX, which GCC warns of.
#pragma once

#include <type_traits>

#include "../config.hpp"
#include "scalar.hpp"

namespace hamilton::detail {

#if (defined(__GNUC__) || defined(__clang__)) && !defined(HAMILTON_NO_SIMD) && \
    ((defined(__SSE2__) && !defined(__AVX__)) || defined(__aarch64__))
#define HAMILTON_SIMD 1
#else
#define HAMILTON_SIMD 0
#endif

/** float and double on a target with vector forms (HAMILTON_SIMD). */
template<class T> inline constexpr bool simd_scalar = HAMILTON_SIMD && is_ieee_scalar<T>;
/** The types whose product (and division) takes its vector form: float, and double under g++.
 *  Clang vectorizes a loop of scalar double products across elements, two at a time, which the
 *  two-halves form would prevent (a loop of 8-fold products: 14 ns an element against 63). */
#if defined(__clang__)
template<class T> inline constexpr bool simd_product_scalar = simd_scalar<T> && std::is_same_v<T, float>;
#else
template<class T> inline constexpr bool simd_product_scalar = simd_scalar<T>;
#endif

#if HAMILTON_SIMD
template<class T> struct simd4 {};
template<> struct simd4<float> { typedef float type __attribute__((vector_size(16))); };
template<> struct simd4<double> { typedef double type __attribute__((vector_size(32))); };
// The integer lanes of the same width, and the sign bit of one lane.
template<class T> struct simd4_mask {};
template<> struct simd4_mask<float> {
  typedef unsigned type __attribute__((vector_size(16)));
  static constexpr unsigned sign = 0x80000000u;
};
template<> struct simd4_mask<double> {
  typedef unsigned long long type __attribute__((vector_size(32)));
  static constexpr unsigned long long sign = 0x8000000000000000ull;
};

// Q is a struct of four T (quaternion<T>), stored w, x, y, z. A float quaternion is bit-cast to
// its vector (one register either way); a double one is built from its components, which the
// compiler loads directly from memory or assembles from the registers of a result just computed
// (a bit cast of the struct to the four-lane vector, which SSE2 holds as two, went through a
// store and reloads). simd4_of writes the vector of a quaternion into a variable (a function
// returning a 32-byte vector would change the ABI without AVX).
template<class V, class Q> HAMILTON_INLINE inline void simd4_of(const Q& q, V& v) {
  if constexpr (std::is_same_v<decltype(q.w), float>) v = __builtin_bit_cast(V, q);
  else v = V{q.w, q.x, q.y, q.z};
}
// The Hamilton product as quaternion.hpp's scalar formula sums it, in pairs, lanes (w, x, y, z):
// (p.w q + p.y (−q.y, q.z, q.w, −q.x)) + (p.x (−q.x, q.w, −q.z, q.y) + p.z (−q.z, −q.y, q.x, q.w)),
// which is w = (p.w q.w − p.y q.y) − (p.x q.x + p.z q.z), and so on. The signs are flipped after
// the products (exact: (−b) c is −(b c)).
// With conjugate_q, the product p q̄ (the signs of q's vector part flipped first, exactly); each
// vector of the result goes through finish (the division of p / q) before it is stored.
// v with the sign bits of mask m flipped: negation of chosen lanes, exactly (16-byte vectors).
template<class V, class M> HAMILTON_INLINE inline V flip(const V& v, const M& m) {
  return __builtin_bit_cast(V, __builtin_bit_cast(M, v) ^ m);
}
// The four lanes i of m's integer vector, as the floating vector V.
template<class V, int i0, int i1, int i2, int i3, class M> HAMILTON_INLINE inline V lanes(const M& m) {
  return __builtin_bit_cast(V, __builtin_shufflevector(m, m, i0, i1, i2, i3));
}
struct no_finish {
  template<class V> HAMILTON_INLINE const V& operator()(const V& v) const { return v; }
};
// A double quaternion as two halves (w, x) and (y, z) of two lanes each,
// which the vector unit holds (four lanes would be split in two, with shuffles across them):
// (r.w, r.x) = (p.w (q.w, q.x) + p.y (−q.y, q.z)) + swap(p.x (q.w, −q.x) − p.z (q.y, q.z)),
// (r.y, r.z) = (p.w (q.y, q.z) + p.y (q.w, −q.x)) + swap(p.x (q.y, −q.z) + p.z (q.w, q.x)).
typedef double simd2_double __attribute__((vector_size(16)));
typedef unsigned long long simd2_mask __attribute__((vector_size(16)));
template<bool conjugate_q, class Q, class F> HAMILTON_INLINE inline Q simd_product_halves(const Q& p, const Q& q, const F& finish) {
  using V = simd2_double;
  using M = simd2_mask;
  constexpr unsigned long long s = 0x8000000000000000ull;
  auto swap = [](const V& v) { return __builtin_shufflevector(v, v, 1, 0); };
  // The halves and the broadcasts built from the components, which the compiler then loads
  // directly, or takes from the registers of a product just computed
  V a_lo{q.w, q.x}, a_hi{q.y, q.z};
  if constexpr (conjugate_q) {
    a_lo = flip(a_lo, M{0, s});
    a_hi = flip(a_hi, M{s, s});
  }
  const V pw{p.w, p.w}, px{p.x, p.x}, py{p.y, p.y}, pz{p.z, p.z};
  const V lo = (pw * a_lo + flip(py * a_hi, M{s, 0})) + swap(flip(px * a_lo, M{0, s}) - pz * a_hi);
  const V hi = (pw * a_hi + flip(py * a_lo, M{0, s})) + swap(flip(px * a_hi, M{0, s}) + pz * a_lo);
  struct halves { V lo, hi; };
  return __builtin_bit_cast(Q, halves{finish(lo), finish(hi)});
}
template<bool conjugate_q = false, class Q, class F = no_finish>
HAMILTON_INLINE inline Q simd_product(const Q& p, const Q& q, const F& finish = F{}) {
  using T = decltype(p.w);
  if constexpr (std::is_same_v<T, double>) {
    return simd_product_halves<conjugate_q>(p, q, finish);
  } else {
    using V = typename simd4<T>::type;
    using M = typename simd4_mask<T>::type;
    constexpr auto s = simd4_mask<T>::sign;
    // The lanes are shuffled as integers: g++ then copies and shuffles in one instruction
    // (pshufd) where a float shuffle needs a copy first (shufps overwrites its operand); 22
    // instructions a product instead of 27, as Eigen's SSE product (Clang emits the same either way)
    M a = __builtin_bit_cast(M, q);
    if constexpr (conjugate_q) a = a ^ M{0, s, s, s};
    const M b = __builtin_bit_cast(M, p);
    const V first = lanes<V, 0, 0, 0, 0>(b) * __builtin_bit_cast(V, a) +
                    flip(lanes<V, 2, 2, 2, 2>(b) * lanes<V, 2, 3, 0, 1>(a), M{s, 0, 0, s});
    const V second = flip(lanes<V, 1, 1, 1, 1>(b) * lanes<V, 1, 0, 3, 2>(a), M{s, 0, s, 0}) +
                     flip(lanes<V, 3, 3, 3, 3>(b) * lanes<V, 3, 2, 1, 0>(a), M{s, s, 0, 0});
    return __builtin_bit_cast(Q, finish(V(first + second)));
  }
}
// The inner product in pairs, (p.w q.w + p.y q.y) + (p.x q.x + p.z q.z): the lanes' products,
// then the halves added, then the two lanes of the sum.
template<class Q> HAMILTON_INLINE inline auto simd_dot(const Q& p, const Q& q) {
  using T = decltype(p.w);
  if constexpr (std::is_same_v<T, double>) {
    typedef double V __attribute__((vector_size(16)));
    const V t = V{p.w, p.x} * V{q.w, q.x} + V{p.y, p.z} * V{q.y, q.z};
    return T(t[0] + t[1]);
  } else {
    using V = typename simd4<T>::type;
    const V m = __builtin_bit_cast(V, p) * __builtin_bit_cast(V, q);
    const V t = m + __builtin_shufflevector(m, m, 2, 3, 0, 1);
    return T(t[0] + t[1]);
  }
}
// (q.w, −q.x, −q.y, −q.z) / n: the inverse q̄ / |q|² for n = |q|².
template<class Q, class T> HAMILTON_INLINE inline Q simd_conjugate_divided(const Q& q, const T& n) {
  using V = typename simd4<T>::type;
  using M = typename simd4_mask<T>::type;
  constexpr M m{0, simd4_mask<T>::sign, simd4_mask<T>::sign, simd4_mask<T>::sign};
  V a;
  simd4_of(q, a);
  return __builtin_bit_cast(Q, __builtin_bit_cast(V, __builtin_bit_cast(M, a) ^ m) / n);
}

// q r, each component: normalize's q (1/|q|).
template<class Q, class T> HAMILTON_INLINE inline Q simd_multiplied(const Q& q, const T& r) {
  using V = typename simd4<T>::type;
  V a;
  simd4_of(q, a);
  return __builtin_bit_cast(Q, a * r);
}
// p s + q t, each component: lerp's blend.
template<class Q, class T> HAMILTON_INLINE inline Q simd_blend(const Q& p, const T& s, const Q& q, const T& t) {
  using V = typename simd4<T>::type;
  V a, b;
  simd4_of(p, a);
  simd4_of(q, b);
  return __builtin_bit_cast(Q, a * s + b * t);
}
// p q̄ / n, each component: the common path of the division p / q, for n = |q|².
template<class Q, class T> HAMILTON_INLINE inline Q simd_divide(const Q& p, const Q& q, const T& n) {
  return simd_product<true>(p, q, [&n](const auto& v) { return v / n; });
}

#else
// No vector forms: declared for the `if constexpr (simd_scalar<T>)` branches, never instantiated.
template<bool conjugate_q = false, class Q> Q simd_product(const Q& p, const Q& q);
template<class Q, class T> Q simd_conjugate_divided(const Q& q, const T& n);
template<class Q, class T> Q simd_divide(const Q& p, const Q& q, const T& n);
template<class Q> decltype(Q::w) simd_dot(const Q& p, const Q& q);
template<class Q, class T> Q simd_multiplied(const Q& q, const T& r);
template<class Q, class T> Q simd_blend(const Q& p, const T& s, const Q& q, const T& t);
#endif

}  // namespace hamilton::detail
