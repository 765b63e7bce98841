// hamilton/euler.hpp: Euler angles in all 24 sequences (SciPy's spelling: "xyz" extrinsic, "XYZ"
// intrinsic), to and from unit quaternions. Layer 7: includes quaternion.hpp, vector.hpp and math/.
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <optional>
#include <type_traits>

#include "concepts.hpp"
#include "detail/scalar.hpp"
#include "math/detail/fp.hpp"
#include "math/hypot.hpp"
#include "math/inverse_trig.hpp"
#include "math/sqrt.hpp"
#include "math/trig.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace hamilton {
namespace detail {
// Called only for a bad sequence string in euler_sequence's consteval constructor: not constexpr,
// so that "xxz" is a compile error that names it.
inline void invalid_euler_sequence_string() {}
}  // namespace detail

/** An Euler sequence: three rotation axes, the second different from the other two, about the
 *  fixed frame ("xyz": extrinsic, the first axis applied first) or about the rotating body's
 *  axes ("XYZ": intrinsic), SciPy's spelling. Six Tait–Bryan orders (three different axes) and six
 *  proper Euler ones (first = third) in each: `all()` lists the 24. Made from a string literal
 *  at compile time (`euler_sequence s = "ZYX";`), where a bad string ("xxz", "xYz", "abc") does
 *  not compile; `parse` reads a string known only at run time. */
class euler_sequence {
 public:
  /** "xyz". */
  constexpr euler_sequence() = default;
  /** The sequence the string names, or nullopt: three of x, y, z all lowercase or all uppercase,
   *  no two consecutive ones equal. s is a std::string_view, a std::string (anything with size()
   *  and operator[]) or a NUL-terminated C string; it is a template so that this header need not
   *  include <string_view> (which alone made it a third slower to compile under GCC 12). */
  template<class S>
    requires(std::is_convertible_v<const S&, const char*> || requires(const S& t) {
      { t.size() } -> std::convertible_to<std::size_t>;
      { t[0] } -> std::convertible_to<char>;
    })
  static constexpr std::optional<euler_sequence> parse(const S& s) {
    char c[3] = {};
    if constexpr (std::is_convertible_v<const S&, const char*>) {
      const char* p = s;
      for (std::size_t n = 0; n < 3; ++n)
        if ((c[n] = p[n]) == '\0') return std::nullopt;
      if (p[3] != '\0') return std::nullopt;
    } else {
      if (std::size_t(s.size()) != 3) return std::nullopt;
      for (std::size_t n = 0; n < 3; ++n) c[n] = char(s[n]);
    }
    const bool upper = c[0] >= 'X' && c[0] <= 'Z';
    const char base = upper ? 'X' : 'x';
    int axes[3] = {};
    for (std::size_t n = 0; n < 3; ++n) {
      if (!(c[n] >= base && c[n] <= base + 2)) return std::nullopt;
      axes[n] = c[n] - base;
    }
    if (axes[0] == axes[1] || axes[1] == axes[2]) return std::nullopt;
    return euler_sequence(axes[0], axes[1], axes[2], upper);
  }
  /** The sequence a string literal names (after parse), at compile time: a bad one is a compile
   *  error. (Declared after parse, whose definition Clang needs first in constant evaluation.) */
  consteval euler_sequence(const char* s) {  // NOLINT: implicit from a literal, as SciPy's seq
    const std::optional<euler_sequence> p = parse(s);
    if (!p) detail::invalid_euler_sequence_string();
    *this = *p;
  }
  /** The 24 sequences: extrinsic Tait–Bryan (xyz xzy yxz yzx zxy zyx), extrinsic proper (xyx xzx
   *  yxy yzy zxz zyz), then the same intrinsic (uppercase). */
  static constexpr std::array<euler_sequence, 24> all() {
    constexpr int orders[12][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0},
                                   {0, 1, 0}, {0, 2, 0}, {1, 0, 1}, {1, 2, 1}, {2, 0, 2}, {2, 1, 2}};
    std::array<euler_sequence, 24> r{};
    for (std::size_t n = 0; n < 24; ++n) {
      const int* o = orders[n % 12];
      r[n] = euler_sequence(o[0], o[1], o[2], n >= 12);
    }
    return r;
  }
  /** The n-th axis (n = 0, 1, 2): 0 for x, 1 for y, 2 for z. */
  constexpr int axis(std::size_t n) const { return axes_[n]; }
  constexpr bool intrinsic() const { return intrinsic_; }
  constexpr bool extrinsic() const { return !intrinsic_; }
  /** First axis = third (xyx, ZXZ...); otherwise Tait–Bryan (three different axes). */
  constexpr bool proper() const { return axes_[0] == axes_[2]; }
  /** The three letters, as parse reads them, NUL-terminated: `std::string_view(s.name())`. */
  constexpr const char* name() const { return name_; }
  friend constexpr bool operator==(const euler_sequence& a, const euler_sequence& b) {
    return a.intrinsic_ == b.intrinsic_ && a.axes_[0] == b.axes_[0] && a.axes_[1] == b.axes_[1] && a.axes_[2] == b.axes_[2];
  }

 private:
  constexpr euler_sequence(int a, int b, int c, bool intrinsic) : axes_{a, b, c}, intrinsic_(intrinsic) {
    const char base = intrinsic ? 'X' : 'x';
    name_[0] = char(base + a), name_[1] = char(base + b), name_[2] = char(base + c), name_[3] = '\0';
  }
  int axes_[3] = {0, 1, 2};
  bool intrinsic_ = false;
  char name_[4] = {'x', 'y', 'z', '\0'};
};

/** to_euler's result: the three angles (about the sequence's first, second and third axes, in
 *  radians) and whether the rotation is at gimbal lock, where the first and third axes line up
 *  and the third angle is set to 0. */
template<class T>
struct euler_angles {
  vec3<T> angles;
  bool gimbal_lock;
};

namespace detail {
// The rotation by θ about coordinate axis n: cos(θ/2) + sin(θ/2) e_n (in line, so that for a
// sequence known at compile time the choice of component folds away)
template<class T> HAMILTON_INLINE constexpr quaternion<T> about_axis(int n, const T& theta) {
  const math::sincos_result<T> h = math::sincos(theta / T(2));
  return {h.cos, n == 0 ? h.sin : T(0), n == 1 ? h.sin : T(0), n == 2 ? h.sin : T(0)};
}
// θ wrapped into [−π, π] for θ in [−2π, 2π], with 2π in two parts so that the wrap is exact but for
// one rounding
template<class T> constexpr T wrapped(T theta) {
  constexpr T two_pi_hi = T(2 * math::detail::pi_hi), two_pi_lo = T(2 * math::detail::pi_lo);
  constexpr T pi = T(math::detail::pi_hi);
  if (theta > pi) return T(T(theta - two_pi_hi) - two_pi_lo);
  if (theta < -pi) return T(T(theta + two_pi_hi) + two_pi_lo);
  return theta;
}
// The component of q along coordinate axis n
template<class T> constexpr T component(const quaternion<T>& q, int n) { return n == 0 ? q.x : n == 1 ? q.y : q.z; }
}  // namespace detail

/** The unit quaternion of Euler angles (angles.x, angles.y, angles.z) about the sequence's first,
 *  second and third axes: extrinsic ("xyz") q₃ q₂ q₁, the first rotation applied first about the
 *  fixed axes; intrinsic ("XYZ") q₁ q₂ q₃, each about the axes the earlier ones turned, the same
 *  rotation as the extrinsic sequence reversed with the angles reversed. Any angles (no range).
 *  `from_euler("ZYX", vec3<double>{yaw, pitch, roll})` is the aerospace heading. */
template<real_field_scalar T> constexpr quaternion<T> from_euler(euler_sequence seq, const vec3<T>& angles) {
  const quaternion<T> q1 = detail::about_axis(seq.axis(0), angles.x), q2 = detail::about_axis(seq.axis(1), angles.y),
                      q3 = detail::about_axis(seq.axis(2), angles.z);
  return seq.intrinsic() ? q1 * q2 * q3 : q3 * q2 * q1;
}

namespace detail {
// to_euler's r = hypot(a, b), s = hypot(c, d) off the plain range (a q far from unit, huge or tiny,
// zero, infinite or NaN): the robust hypot
template<class T> struct half_middle_terms { T r, s; };
template<class T>
[[gnu::cold, gnu::noinline]] constexpr half_middle_terms<T> robust_half_middle_terms(T a, T b, T c, T d) {
  return {math::hypot(a, b), math::hypot(c, d)};
}
// r and s as √(a² + b²) and √(c² + d²) in double (for float: exact squares, the same bits as
// math::hypot), where their sum of squares (2 |q|², 2 for a unit q) is in [2^-900, 2^900]: then
// nothing overflows and the larger sum is normal; the smaller one may underflow only when it is
// below 2^-120 of the larger, far inside gimbal lock's 2 eps, where the first and third angles do
// not depend on it. (A proper sequence's middle angle, 2 atan2(s, r), then keeps its absolute
// accuracy but not its relative one: in double it loses digits below s = 2^-511 and is 0 below
// about 2^-537, where hypot kept them; an angle under 1e-154 rad.) Within 1–2 ulps of hypot
// otherwise (hypot's Newton step, and its branch, which random inputs mispredict, are not needed).
// Otherwise the robust hypot, out of line.
template<class T> HAMILTON_INLINE constexpr half_middle_terms<T> half_middle(T a, T b, T c, T d) {
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
    const double r2 = double(a) * double(a) + double(b) * double(b), s2 = double(c) * double(c) + double(d) * double(d);
    const double n2 = r2 + s2;
    if (n2 >= 0x1p-900 && n2 <= 0x1p900) [[likely]]
      return {T(math::detail::sqrt_of_positive(r2)), T(math::detail::sqrt_of_positive(s2))};
  }
  return robust_half_middle_terms(a, b, c, d);
}
// The angles of the extrinsic proper sequence i, j, i of the quaternion (a, b, c, d) (Bernardes
// and Viollet's frame; for Tait–Bryan, proper = false, the middle angle from the exact difference
// of products w q_j − q_i q_k), before the sign of an odd permutation and an intrinsic reversal
template<class T> struct raw_euler { T first, second, third; bool gimbal_lock; };
template<class T, bool proper>
HAMILTON_INLINE constexpr raw_euler<T> proper_frame_angles(T w, T qi, T qj, T qk, bool intrinsic) {
  namespace fp = math::detail;
  constexpr T eps = std::numeric_limits<T>::epsilon();
  const T a = proper ? w : T(w - qj), b = proper ? qi : T(qi + qk), c = proper ? qj : T(qj + w), d = proper ? qk : T(qk - qi);
  const half_middle_terms<T> h = half_middle(a, b, c, d);  // cos and sin of the half middle angle, times |q| (√2 |q|)
  const T r = h.r, s = h.s;
  T second;
  if constexpr (proper) {
    second = T(2) * math::atan2(s, r);
  } else {
    // 2 atan2(s, r) − π/2 = 2 atan2(s − r, s + r), and s² − r² = 4 (w q_j − q_i q_k), formed exactly
    const fp::two_term<T> p = fp::two_product(w, qj), m = fp::two_product(qi, qk);
    const T difference = T(T(p.hi - m.hi) + T(p.lo - m.lo));
    second = T(2) * math::atan2(T(4) * difference, T((s + r) * (s + r)));
    // within [−π/2, π/2] rounded (twice a rounded π/4 may pass it by an ulp)
    constexpr T half_pi = T(math::detail::half_pi_hi);
    second = second > half_pi ? half_pi : second < -half_pi ? -half_pi : second;
  }
  const bool at_zero = s <= T(2) * eps * r, at_pi = r <= T(2) * eps * s;
  T first, third;
  if (at_zero || at_pi) [[unlikely]] {
    // Only θ₁ + θ₃ (at zero) or θ₁ − θ₃ (at π) is defined: the third angle (after the reversal of an
    // intrinsic sequence) is 0
    const T whole = at_zero ? T(2) * math::atan2(b, a) : T(2) * math::atan2(T(-d), c);
    first = intrinsic ? T(0) : whole;
    third = intrinsic ? (at_zero ? whole : T(-whole)) : T(0);
  } else {
    const T half_sum = math::atan2(b, a), half_difference = math::atan2(T(-d), c);
    first = T(half_sum + half_difference);
    third = T(half_sum - half_difference);
  }
  return {wrapped(first), second, wrapped(third), at_zero || at_pi};
}
}  // namespace detail

/** The Euler angles of a unit quaternion in the sequence seq, in SciPy's canonical ranges: first
 *  and third in [−π, π], second in [−π/2, π/2] (Tait–Bryan) or [0, π] (proper Euler); the same
 *  for q and −q. Method: Bernardes and Viollet 2022 ("Quaternion to Euler angles conversion: a
 *  direct, general and computationally efficient method", PLOS ONE 17(11)), with every angle an
 *  atan2 of well-conditioned terms (the second, 2 atan2(√(c² + d²), √(a² + b²)), and for
 *  Tait–Bryan sequences 2 atan2(4D, (s + r)²) with the difference of products D formed with the
 *  products' rounding errors kept (two_product), so that a small middle angle keeps its relative
 *  accuracy), not acos or asin of a rounded value; q with w < 0 is negated first, so q and −q
 *  give the same angles, bit for bit. Gimbal lock, where the second angle is within about 4 eps
 *  of its end of range (0 or π; ±π/2 for Tait–Bryan: √(c² + d²) <= 2 eps √(a² + b²) or the
 *  reverse) and only the sum or difference of the other two is defined: `gimbal_lock` is set,
 *  the third angle is 0 and the first takes the whole turn (SciPy's choice), and
 *  `from_euler(seq, to_euler(seq, q).angles) == ±q` still holds within a few ulps; no NaN.
 *  (SciPy flags gimbal lock up to 1e-7 from the end, where its arccos is that inaccurate; between
 *  4 eps and 1e-7 hamilton gives the three angles, which rebuild q to a few ulps.)
 *  Precondition: q is unit (as for rotate; if a handler returns, the formulas on q as it is,
 *  scale-free but for overflow and underflow in D).
 *  In line, so that a sequence known at compile time (a literal) folds its permutation away; the
 *  half-angle terms by plain square roots where |q| is in the plain range. */
template<real_field_scalar T> HAMILTON_INLINE constexpr euler_angles<T> to_euler(euler_sequence seq, const quaternion<T>& unit) {
  HAMILTON_EXPECTS_VALUE(detail::is_unit_squared_norm(squared_norm(unit)), "to_euler: q is not a unit quaternion", "|q|^2",
                         squared_norm(unit));
  const quaternion<T> q = math::detail::sign_bit(unit.w) ? -unit : unit;  // q and −q: the same angles (w = −0 too)
  // Intrinsic: the extrinsic angles of the reversed sequence, reversed
  const bool intrinsic = seq.intrinsic();
  const int i = seq.axis(intrinsic ? 2 : 0), j = seq.axis(1);
  const bool proper = seq.proper();
  const int k = proper ? 3 - i - j : seq.axis(intrinsic ? 0 : 2);
  const T sign = T((i - j) * (j - k) * (k - i) / 2);  // +1 for an even permutation of (x, y, z), −1 for odd
  const T qi = detail::component(q, i), qj = detail::component(q, j), qk = T(detail::component(q, k) * sign);
  // The angles in the frame where the sequence is the proper one i, j, i
  const detail::raw_euler<T> e = proper ? detail::proper_frame_angles<T, true>(q.w, qi, qj, qk, intrinsic)
                                        : detail::proper_frame_angles<T, false>(q.w, qi, qj, qk, intrinsic);
  const T third = proper ? e.third : T(T(e.third * sign) + T(0));  // + 0: a zero third angle is +0, not −0
  if (intrinsic) return {{third, e.second, e.first}, e.gimbal_lock};
  return {{e.first, e.second, third}, e.gimbal_lock};
}

}  // namespace hamilton
