// hamilton/attitude.hpp: attitude estimation: the mean of rotations (Markley et al.) and the
// rotation that best aligns two sets of vectors (Wahba's problem, Davenport's q-method), both the
// top eigenvector of a symmetric 4×4 matrix. Layer 7: includes quaternion.hpp, vector.hpp and
// detail/symmetric_eigen.hpp.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>

#include "concepts.hpp"
#include "detail/range.hpp"
#include "detail/scalar.hpp"
#include "detail/symmetric_eigen.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace hamilton {
namespace detail {
// The unit eigenvector of the largest eigenvalue, the sign making w >= 0
template<class T> constexpr quaternion<T> top_eigenvector(const symmetric4_eigen<T>& e, int k) {
  const quaternion<T> q = unchecked_normalize(quaternion<T>{e.vectors[0][k], e.vectors[1][k], e.vectors[2][k], e.vectors[3][k]});
  return q.w < T(0) ? -q : q;
}

// Weights: every one finite and >= 0 (comparisons only, so NaN and inf fail in constant evaluation
// too); the largest of them, or a negative value if one is not.
template<class T, class W> constexpr T largest_weight(const W& weights) {
  const T* w = range_data(weights);
  T largest = T(0);
  for (std::size_t i = 0, n = range_size(weights); i < n; ++i) {
    if (!(T(0) <= w[i] && w[i] <= std::numeric_limits<T>::max())) return T(-1);
    if (w[i] > largest) largest = w[i];
  }
  return largest;
}

// M = Σ wᵢ qᵢ qᵢᵀ / max w (weights == nullptr: all 1)
// (GCC 12 refuses, in constant evaluation, to compare a std::array's data() with nullptr: hence the
// flag `weighted` beside the pointer.)
template<class T>
constexpr symmetric4<T> mean_matrix(const quaternion<T>* q, std::size_t n, bool weighted, const T* weights, T largest) {
  symmetric4<T> m{};
  for (std::size_t i = 0; i < n; ++i) {
    HAMILTON_EXPECTS_VALUE(is_unit_squared_norm(squared_norm(q[i])), "mean: a rotation is not a unit quaternion", "|q|^2",
                           squared_norm(q[i]));
    const T w = weighted ? T(weights[i] / largest) : T(1);
    if (w == T(0)) continue;
    const T c[4] = {q[i].w, q[i].x, q[i].y, q[i].z};
    for (int a = 0; a < 4; ++a) {
      const T wc = T(w * c[a]);
      for (int b = a; b < 4; ++b) m.a[a][b] = T(m.a[a][b] + wc * c[b]);
    }
  }
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < a; ++b) m.a[a][b] = m.a[b][a];
  return m;
}

template<class T>
constexpr quaternion<T> mean_of(const quaternion<T>* q, std::size_t n, bool weighted, const T* weights, T largest) {
  const symmetric4_eigen<T> e = jacobi_eigen(mean_matrix(q, n, weighted, weights, largest));
  return top_eigenvector(e, top_of(e).index);
}

// Davenport's q-method for Wahba's problem. With B = Σ eᵢ tᵢ fᵢᵀ over the directions fᵢ = fromᵢ/|fromᵢ|,
// tᵢ = toᵢ/|toᵢ| and the weights eᵢ = wᵢ |fromᵢ| |toᵢ| (the same objective: Σ wᵢ toᵢ·R fromᵢ),
// Σ eᵢ tᵢ·R(q) fᵢ = ⟨R(q), B⟩ = qᵀ K q, with, for q = (w, x, y, z) and R the matrix of `to_matrix`,
//   K = | tr B       B₂₁ − B₁₂         B₀₂ − B₂₀          B₁₀ − B₀₁        |
//       |            B₀₀ − B₁₁ − B₂₂   B₀₁ + B₁₀          B₀₂ + B₂₀        |
//       |                              −B₀₀ + B₁₁ − B₂₂   B₁₂ + B₂₁        |
//       | (symmetric)                                     −B₀₀ − B₁₁ + B₂₂ |
// (Davenport 1968; Markley and Crassidis, "Fundamentals of Spacecraft Attitude Determination and
// Control", 2014, §5.5), maximized over unit q by K's top eigenvector. Working from directions,
// with each eᵢ as a mantissa and an exponent, makes tiny and huge vectors safe; B is kept scaled
// by the largest eᵢ so far, so its entries are at most the number of pairs.
template<class T> struct wahba_solution {
  quaternion<T> q;
  bool well_posed;  // the arguments were valid and the top eigenvalue is well separated
};
// A positive value as m 2^e with m in [1, 2) (binary floating point; other types: m = x, e = 0),
// and back; so that products of lengths and weights neither overflow nor underflow.
template<class T> struct binary_scaled {
  T m;
  int e;
};
template<class T> constexpr binary_scaled<T> split_binary(const T& x) {
  if constexpr (is_ieee_scalar<T>) {
    namespace fp = math::detail;
    int k = unit_scale_shift(x);
    T y = fp::scale_by_power_of_two(x, k);
    if (y >= T(2)) {  // x was subnormal
      const int more = unit_scale_shift(y);
      y = fp::scale_by_power_of_two(y, more);
      k += more;
    }
    return {y, -k};
  } else {
    return {x, 0};
  }
}
template<class T> constexpr T times_power_of_two(const T& x, int e) {
  if constexpr (is_ieee_scalar<T>) return math::detail::scale_by_power_of_two(x, e);
  else return x;
}
// v's direction and length, the length as m 2^e (m in [1, 2√3)), for a finite non-zero v: v is
// scaled by a power of two (exactly) to a largest component in [1, 2) first.
template<class T> struct direction_and_length {
  vec3<T> direction;
  binary_scaled<T> length;
};
template<class T> constexpr direction_and_length<T> split_vector(const vec3<T>& v) {
  const binary_scaled<T> largest = split_binary(largest_magnitude(v.x, v.y, v.z));
  const vec3<T> s{times_power_of_two(v.x, -largest.e), times_power_of_two(v.y, -largest.e), times_power_of_two(v.z, -largest.e)};
  const T n = math::sqrt(dot(s, s));
  return {{T(s.x / n), T(s.y / n), T(s.z / n)}, {n, largest.e}};
}
template<class T, class F, class V>
constexpr wahba_solution<T> wahba(const F& from, const V& to, bool weighted, const T* weights, std::size_t weight_count) {
  constexpr T top = std::numeric_limits<T>::max();
  constexpr T root_eps = std::numeric_limits<T>::digits > 24 ? T(0x1p-26) : T(0x1p-12);
  const std::size_t n = range_size(from);
  const vec3<T>* f = range_data(from);
  const vec3<T>* t = range_data(to);
  bool valid = range_size(to) == n && (!weighted || weight_count == n);
  const std::size_t count = valid ? n : 0;
  T b[3][3] = {};
  binary_scaled<T> scale{T(0), 0};  // the largest weight eᵢ so far
  T total = T(0);                   // Σ eᵢ / scale
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const T w = weighted ? weights[i] : T(1);
    if (!(T(0) <= w && w <= top && is_finite(f[i]) && is_finite(t[i]))) {
      valid = false;
      break;
    }
    if (w == T(0) || is_zero(f[i]) || is_zero(t[i])) continue;
    const direction_and_length<T> u = split_vector(f[i]), v = split_vector(t[i]);
    const binary_scaled<T> weight = split_binary(w);
    binary_scaled<T> e = split_binary(T(weight.m * T(u.length.m * v.length.m)));  // eᵢ = wᵢ |fromᵢ| |toᵢ|
    e.e += weight.e + u.length.e + v.length.e;
    if (scale.m == T(0) || e.e > scale.e || (e.e == scale.e && e.m > scale.m)) {
      // rescale what is summed so far to the new largest weight
      const T shrink = scale.m == T(0) ? T(0) : times_power_of_two(T(scale.m / e.m), scale.e - e.e);
      for (auto& row : b)
        for (T& entry : row) entry = T(entry * shrink);
      total = T(total * shrink);
      scale = e;
    }
    const T relative = times_power_of_two(T(e.m / scale.m), e.e - scale.e);
    const T fu[3] = {u.direction.x, u.direction.y, u.direction.z};
    const T tv[3] = {T(relative * v.direction.x), T(relative * v.direction.y), T(relative * v.direction.z)};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) b[r][c] = T(b[r][c] + tv[r] * fu[c]);
    total = T(total + relative);
    ++pairs;
  }
  const T tr = T(b[0][0] + b[1][1] + b[2][2]);
  symmetric4<T> k{{{tr, T(b[2][1] - b[1][2]), T(b[0][2] - b[2][0]), T(b[1][0] - b[0][1])},
                   {T(b[2][1] - b[1][2]), T(b[0][0] - b[1][1] - b[2][2]), T(b[0][1] + b[1][0]), T(b[0][2] + b[2][0])},
                   {T(b[0][2] - b[2][0]), T(b[0][1] + b[1][0]), T(b[1][1] - b[0][0] - b[2][2]), T(b[1][2] + b[2][1])},
                   {T(b[1][0] - b[0][1]), T(b[0][2] + b[2][0]), T(b[1][2] + b[2][1]), T(b[2][2] - b[0][0] - b[1][1])}}};
  if (!valid) k = symmetric4<T>{};
  const symmetric4_eigen<T> eigen = jacobi_eigen(k);
  const top_eigenpair<T> best = top_of(eigen);
  const bool separated = pairs >= 2 && T(best.largest - best.second) > root_eps * total;
  return {top_eigenvector(eigen, best.index), valid && separated};
}
}  // namespace detail

/** The chordal L2 mean of unit quaternions (Markley, Cheng, Crassidis and Oshman, "Averaging
 *  quaternions", J. Guidance, Control, and Dynamics 30(4), 2007): the rotation R minimizing
 *  Σ ‖R − Rᵢ‖²_F, which is the unit eigenvector of the largest eigenvalue of M = Σ qᵢ qᵢᵀ, so it
 *  does not depend on the signs of the inputs; returned with w >= 0. `rotations` is a contiguous
 *  range of quaternion<T> (a built-in array, a std::array, std::vector or std::span); no heap.
 *  The eigenproblem is solved by cyclic Jacobi rotations (detail/symmetric_eigen.hpp: until
 *  the off-diagonal part is below eps/4 of ‖M‖_F, at most 16 sweeps). Where M's largest eigenvalue
 *  is repeated (e.g. the mean of 1 and i, a half turn apart) the mean is not unique, and one of
 *  them is returned. SciPy's `Rotation.mean` computes the same mean.
 *  Preconditions: the range is not empty and its elements are unit (if a handler returns: the
 *  identity for an empty range; a non-unit qᵢ counts |qᵢ|² times). */
template<detail::range_of_template<quaternion> R>
  requires real_field_scalar<detail::range_element_scalar_t<R, quaternion>>
constexpr quaternion<detail::range_element_scalar_t<R, quaternion>> mean(const R& rotations) {
  using T = detail::range_element_scalar_t<R, quaternion>;
  HAMILTON_EXPECTS(detail::range_size(rotations) > 0, "mean: there are no rotations");
  return detail::mean_of<T>(detail::range_data(rotations), detail::range_size(rotations), false, nullptr, T(1));
}

/** The weighted chordal L2 mean: the rotation minimizing Σ wᵢ ‖R − Rᵢ‖²_F, the top eigenvector
 *  of Σ wᵢ qᵢ qᵢᵀ (as `mean(rotations)`; the weights are divided by the largest first, so their
 *  scale does not matter). `weights` is a contiguous range of T, one a rotation.
 *  Preconditions: as for `mean(rotations)`; weights.size() == rotations.size(); every weight
 *  finite and >= 0, and one > 0 (if a handler returns: the identity where no weight is valid and
 *  positive; the first min of the two sizes). */
template<detail::range_of_template<quaternion> R, class W>
  requires real_field_scalar<detail::range_element_scalar_t<R, quaternion>> &&
           detail::contiguous_range_of<const W, const detail::range_element_scalar_t<R, quaternion>>
constexpr quaternion<detail::range_element_scalar_t<R, quaternion>> mean(const R& rotations, const W& weights) {
  using T = detail::range_element_scalar_t<R, quaternion>;
  const std::size_t n = detail::range_size(rotations), m = detail::range_size(weights);
  HAMILTON_EXPECTS(n == m, "mean: the weights and the rotations differ in number");
  const T largest = detail::largest_weight<T>(weights);
  if (!HAMILTON_CHECK(largest > T(0), "mean: a weight is negative, NaN or infinite, or none is positive")) return quaternion<T>{T(1), T(0), T(0), T(0)};
  return detail::mean_of<T>(detail::range_data(rotations), n < m ? n : m, true, detail::range_data(weights), largest);
}

/** The rotation q minimizing Σ |toᵢ − rotate(q, fromᵢ)|² (Wahba's problem, "A least squares
 *  estimate of satellite attitude", SIAM Review 7(3), 1965): the attitude that best takes the
 *  reference directions `from` (gravity and north in the world frame, say) to the measured `to`
 *  (an accelerometer's and a magnetometer's readings in the body frame), solved by Davenport's
 *  q-method: the top eigenvector of a symmetric 4×4 matrix (cyclic Jacobi, as `mean`), w >= 0.
 *  from and to are contiguous ranges of vec3<T> of the same size; lengths of any size (each pair
 *  weighs |fromᵢ| |toᵢ|, as in the sum; zero vectors weigh nothing). SciPy's
 *  `Rotation.align_vectors(to, from)` solves the same problem (its first argument is the target).
 *  Preconditions: from.size() == to.size(); finite components; the problem is not degenerate, as
 *  try_align_vectors tests (if a handler returns: a rotation that minimizes the sum, one of many
 *  where it is degenerate; the identity for invalid arguments). */
template<detail::range_of_template<vec3> F, detail::range_of_template<vec3> V>
  requires real_field_scalar<detail::range_element_scalar_t<F, vec3>> &&
           detail::contiguous_range_of<const V, const vec3<detail::range_element_scalar_t<F, vec3>>>
constexpr quaternion<detail::range_element_scalar_t<F, vec3>> align_vectors(const F& from, const V& to) {
  using T = detail::range_element_scalar_t<F, vec3>;
  const detail::wahba_solution<T> s = detail::wahba<T>(from, to, false, nullptr, 0);
  HAMILTON_EXPECTS(s.well_posed, "align_vectors: the problem is degenerate (vectors parallel or too few) or the arguments invalid");
  return s.q;
}

/** The weighted form: the rotation minimizing Σ wᵢ |toᵢ − rotate(q, fromᵢ)|², weights a contiguous
 *  range of T, finite and >= 0 (`align_vectors(from, to)` is this with every wᵢ = 1). The
 *  classic attitude fix weighs each sensor by the inverse of its noise variance.
 *  Preconditions: as for `align_vectors(from, to)`, and weights.size() == from.size(). */
template<detail::range_of_template<vec3> F, detail::range_of_template<vec3> V, class W>
  requires real_field_scalar<detail::range_element_scalar_t<F, vec3>> &&
           detail::contiguous_range_of<const V, const vec3<detail::range_element_scalar_t<F, vec3>>> &&
           detail::contiguous_range_of<const W, const detail::range_element_scalar_t<F, vec3>>
constexpr quaternion<detail::range_element_scalar_t<F, vec3>> align_vectors(const F& from, const V& to, const W& weights) {
  using T = detail::range_element_scalar_t<F, vec3>;
  const detail::wahba_solution<T> s = detail::wahba<T>(from, to, true, detail::range_data(weights), detail::range_size(weights));
  HAMILTON_EXPECTS(s.well_posed, "align_vectors: the problem is degenerate (vectors parallel or too few) or the arguments invalid");
  return s.q;
}

/** align_vectors(from, to), or nullopt when the problem is degenerate or the arguments invalid:
 *  fewer than two pairs of non-zero vectors; all of them parallel, or so nearly that the gap
 *  between the top two eigenvalues is at most √eps (2⁻²⁶ in double, 2⁻¹² in float) of Σ|fromᵢ||toᵢ|
 *  (its largest possible value; rounding alone would then turn the answer by more than about √eps
 *  rad: two equally weighted directions must be more than about 1e-4 rad apart in double, 0.02 rad
 *  in float); sizes that differ; a component infinite or NaN. (Lengths of any size: each pair's
 *  weight |fromᵢ||toᵢ| is formed as a mantissa and an exponent, relative to the largest.) */
template<detail::range_of_template<vec3> F, detail::range_of_template<vec3> V>
  requires real_field_scalar<detail::range_element_scalar_t<F, vec3>> &&
           detail::contiguous_range_of<const V, const vec3<detail::range_element_scalar_t<F, vec3>>>
constexpr std::optional<quaternion<detail::range_element_scalar_t<F, vec3>>> try_align_vectors(const F& from, const V& to) {
  using T = detail::range_element_scalar_t<F, vec3>;
  const detail::wahba_solution<T> s = detail::wahba<T>(from, to, false, nullptr, 0);
  if (!s.well_posed) return std::nullopt;
  return s.q;
}

/** The weighted align_vectors, or nullopt as `try_align_vectors(from, to)` says (the gap measured
 *  against Σ wᵢ|fromᵢ||toᵢ|), and also for a weight negative, infinite or NaN, or sizes that differ. */
template<detail::range_of_template<vec3> F, detail::range_of_template<vec3> V, class W>
  requires real_field_scalar<detail::range_element_scalar_t<F, vec3>> &&
           detail::contiguous_range_of<const V, const vec3<detail::range_element_scalar_t<F, vec3>>> &&
           detail::contiguous_range_of<const W, const detail::range_element_scalar_t<F, vec3>>
constexpr std::optional<quaternion<detail::range_element_scalar_t<F, vec3>>> try_align_vectors(const F& from, const V& to,
                                                                                                const W& weights) {
  using T = detail::range_element_scalar_t<F, vec3>;
  const detail::wahba_solution<T> s = detail::wahba<T>(from, to, true, detail::range_data(weights), detail::range_size(weights));
  if (!s.well_posed) return std::nullopt;
  return s.q;
}

}  // namespace hamilton
