// hamilton/functions.hpp: the elementary functions of complex numbers and quaternions:
// abs, arg, polar; exp, log, pow, sqrt. Layer 7: includes complex.hpp, quaternion.hpp, math/.
#pragma once

#include <concepts>
#include <limits>
#include <type_traits>

#include "complex.hpp"
#include "concepts.hpp"
#include "detail/norm.hpp"
#include "detail/sinc.hpp"
#include "math/exp_log.hpp"
#include "math/hypot.hpp"
#include "math/inverse_trig.hpp"
#include "math/sqrt.hpp"
#include "math/trig.hpp"
#include "quaternion.hpp"

namespace hamilton {

namespace detail {
// a^n for an integer n by repeated squaring, squaring no further than the top bit of |n| (so an
// integer power overflows only when the result does). n < 0 inverts a first, over a field.
template<class T, class A, class I> constexpr A integer_power(A a, I n) {
  using U = std::make_unsigned_t<I>;
  U m = static_cast<U>(n);
  if (n < 0) {
    m = static_cast<U>(U(0) - m);
    if constexpr (field_scalar<T>) {
      a = inverse(a);
    } else {
      HAMILTON_EXPECTS(n >= 0, "pow: a negative exponent over a ring (integers have no inverse)");
      return A::zero();
    }
  }
  A r = A::one();
  while (m != 0) {
    if (m & 1U) r = r * a;
    m = static_cast<U>(m >> 1);
    if (m != 0) a = a * a;
  }
  return r;
}
// (a + b)/2 for a, b ≥ 0, halving first where the sum could overflow.
template<class T> constexpr T half_sum(const T& a, const T& b) {
  return b > std::numeric_limits<T>::max() / T(4) ? a / T(2) + b / T(2) : (a + b) / T(2);
}
}  // namespace detail

// Complex numbers
/** |z| = hypot(re, im), without overflow or underflow; +inf if a part is infinite (even with a
 *  NaN), else NaN if one is NaN. */
template<real_field_scalar T> constexpr T abs(const complex<T>& z) { return math::hypot(z.re, z.im); }
/** arg z = atan2(im, re), in [−π, π], with atan2's signed zeros (arg(−0 − 0i) = −π). */
template<real_field_scalar T> constexpr T arg(const complex<T>& z) { return math::atan2(z.im, z.re); }
/** r (cos θ + i sin θ). `polar(1.0, pi / 6)` is the article's 30° turn. An infinite or NaN θ
 *  gives NaN parts; an infinite r gives inf·cos θ, inf·sin θ (NaN where that is inf·0). */
template<real_field_scalar T> constexpr complex<T> polar(const T& r, const std::type_identity_t<T>& theta) {
  const math::sincos_result<T> sc = math::sincos(theta);
  return {r * sc.cos, r * sc.sin};
}
/** e^z = e^re (cos im + i sin im): `exp(complex<double>{0, pi}) + 1` is within an ulp of 0.
 *  A NaN part gives NaN parts. */
template<real_field_scalar T> constexpr complex<T> exp(const complex<T>& z) { return polar(math::exp(z.re), z.im); }
/** The principal log z = log|z| + i arg z. log 0 is −inf + 0i (log(−0) is −inf + πi, after
 *  atan2); an infinite part gives a real part +inf; NaN gives NaN. */
template<real_field_scalar T> constexpr complex<T> log(const complex<T>& z) { return {math::log(abs(z)), arg(z)}; }
/** The principal √z, with re ≥ 0, by the cancellation-free form: t = √((|re| + |z|)/2), then
 *  t + i im/(2t) for re ≥ 0, or |im|/(2t) ± i t (the sign of im) for re < 0 (Kahan, "Branch cuts
 *  for complex elementary functions", 1987). √0 is 0 with im's sign; √(−inf + yi) is 0 + inf i;
 *  √(inf + NaN i) is inf + NaN i. */
template<real_field_scalar T> constexpr complex<T> sqrt(const complex<T>& z) {
  if (z.re == T(0) && z.im == T(0)) return {T(0), z.im};
  const T t = math::sqrt(detail::half_sum(math::detail::abs(z.re), abs(z)));
  if (!(z.re < T(0))) return {t, z.im / (T(2) * t)};
  return {math::detail::abs(z.im) / (T(2) * t), math::detail::copy_sign(t, z.im)};
}
/** z^n for an integer n, by repeated squaring: exact over an exact ring
 *  (`pow(complex<int>{0, 1}, 4) == 1`). A negative n is (z⁻¹)^|n| over a field
 *  (`pow(complex<double>{0, 2}, -1)` is −0.5i); over a ring (integers), where there is no inverse,
 *  n ≥ 0 is a precondition (if a handler returns: zero). Precondition over a field for n < 0:
 *  z != 0, as for `inverse`. */
template<ring_scalar T, std::integral I> requires(!std::same_as<I, bool>)
constexpr complex<T> pow(const complex<T>& z, I n) {
  return detail::integer_power<T>(z, n);
}
/** The principal z^w = e^(w log z); 0^w is 0. */
template<real_field_scalar T> constexpr complex<T> pow(const complex<T>& z, const complex<T>& w) {
  if (z.re == T(0) && z.im == T(0)) return complex<T>::zero();
  return exp(w * log(z));
}
/** The principal z^t for a real t, |z|^t (cos tθ + i sin tθ); 0^t is 0. */
template<real_field_scalar T> constexpr complex<T> pow(const complex<T>& z, const std::type_identity_t<T>& t) {
  if (z.re == T(0) && z.im == T(0)) return complex<T>::zero();
  return polar(math::exp(t * math::log(abs(z))), t * arg(z));
}

// Quaternions: q = w + v, with |v| the length of the vector part and v̂ = v/|v|
/** e^q = e^w (cos|v| + v̂ sin|v|), with sin|v|/|v| taken as a limit at |v| = 0. e^(−inf) is 0;
 *  e^(+inf) is inf in w and NaN in the vector part (inf·0); an infinite or NaN vector part or a NaN
 *  w gives NaN components. */
template<real_field_scalar T> constexpr quaternion<T> exp(const quaternion<T>& q) {
  const T a = detail::norm_of(q.x, q.y, q.z, T(0));
  const T e = math::exp(q.w);
  const T s = e * detail::sinc(a);
  return {e * math::cos(a), q.x * s, q.y * s, q.z * s};
}
/** The principal log q = log|q| + v̂ atan2(|v|, w); for a negative real q, v̂ is i (as for complex
 *  numbers: log(−1) = iπ). log 0 (either sign) is −inf; log(+inf) is +inf; a NaN component gives
 *  a NaN real part (and NaN in the vector part if the NaN is there). */
template<real_field_scalar T> constexpr quaternion<T> log(const quaternion<T>& q) {
  const T a = detail::norm_of(q.x, q.y, q.z, T(0));
  const T l = math::log(norm(q));
  const T theta = math::atan2(a, q.w);
  if (!(a > T(0))) return {l, q.w < T(0) ? theta : T(0), T(0), T(0)};
  const T s = theta / a;
  return {l, q.x * s, q.y * s, q.z * s};
}
/** q^t = e^(t log q), the principal power for a real t: for a unit q the rotation by t times
 *  the angle, about the same axis; 0^t is 0. */
template<real_field_scalar T> constexpr quaternion<T> pow(const quaternion<T>& q, const std::type_identity_t<T>& t) {
  if (detail::is_zero(q)) return quaternion<T>::zero();
  return exp(log(q) * t);
}
/** q^n for an integer n, by repeated squaring: exact over an exact ring. A negative n is
 *  (q⁻¹)^|n| over a field (`pow(q, -1) == inverse(q)`); over a ring (integers), where there is no
 *  inverse, n ≥ 0 is a precondition (if a handler returns: zero). Precondition over a field for
 *  n < 0: q != 0, as for `inverse`. */
template<ring_scalar T, std::integral I> requires(!std::same_as<I, bool>)
constexpr quaternion<T> pow(const quaternion<T>& q, I n) {
  return detail::integer_power<T>(q, n);
}
/** The principal √q, with w ≥ 0, as for complex numbers in the plane of 1 and v̂:
 *  t = √((|w| + |q|)/2), then t + v/(2t) for w ≥ 0, or |v|/(2t) + v̂ t for w < 0; the square
 *  root of a negative real −a is √a i. √(±0) is ±0 (q itself), √(+inf) is +inf, √(−inf) is
 *  inf i; a NaN component gives NaN components. */
template<real_field_scalar T> constexpr quaternion<T> sqrt(const quaternion<T>& q) {
  if (detail::is_zero(q)) return q;
  const T a = detail::norm_of(q.x, q.y, q.z, T(0));
  const T t = math::sqrt(detail::half_sum(math::detail::abs(q.w), norm(q)));
  if (!(q.w < T(0))) {
    const T d = T(2) * t;
    return {t, q.x / d, q.y / d, q.z / d};
  }
  if (!(a > T(0))) return {T(0), t, T(0), T(0)};
  const T s = t / a;
  return {a / (T(2) * t), q.x * s, q.y * s, q.z * s};
}

}  // namespace hamilton
