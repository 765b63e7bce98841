// bench/peers/hamilton.cpp: hamilton's kernels, its public functions in plain loops, in the
// default check mode of a release build (NDEBUG: IGNORE).
#include <hamilton.hpp>

#include <concepts>
#include <span>

#include "suite.hpp"

namespace peers::with_hamilton {

// hamilton::from_unit_axis_angle (a unit axis taken on trust, the peers' contract), where the
// headers have it: an unqualified call, found by argument-dependent lookup at instantiation, so
// that this file compiles with and without it.
template<class T>
concept has_unit_axis_form = requires(const hamilton::vec3<T>& axis, const T& angle) {
  { from_unit_axis_angle(axis, angle) } -> std::same_as<hamilton::quaternion<T>>;
};
// The call itself, out of the class (whose member of that name would hide hamilton's).
template<class T> hamilton::quaternion<T> unit_axis_angle(const hamilton::vec3<T>& axis, const T& angle) {
  return from_unit_axis_angle(axis, angle);
}

// hamilton::mean of a contiguous range (found by argument-dependent lookup, as above)
template<class T>
concept has_mean = requires(std::span<const hamilton::quaternion<T>, mean_count> r) {
  { mean(r) } -> std::same_as<hamilton::quaternion<T>>;
};
template<class T> hamilton::quaternion<T> mean_of(std::span<const hamilton::quaternion<T>, mean_count> r) { return mean(r); }

// The Euler sequence of the Euler rows: intrinsic ZYX, (yaw, pitch, roll)
inline constexpr hamilton::euler_sequence yaw_pitch_roll = "ZYX";

template<class T> struct kernels {
  using Q = hamilton::quaternion<T>;
  using V = hamilton::vec3<T>;
  using M = hamilton::mat3<T>;

  static Q to_native(const quat<T>& q) { return {q.w, q.x, q.y, q.z}; }
  static V to_native(const vec<T>& v) { return {v.x, v.y, v.z}; }
  static M to_native(const mat<T>& m) {
    M r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(std::size_t(i), std::size_t(j)) = m.m[i][j];
    return r;
  }
  static quat<T> common(const Q& q) { return {q.w, q.x, q.y, q.z}; }
  static vec<T> common(const V& v) { return {v.x, v.y, v.z}; }
  static mat<T> common(const M& m) {
    mat<T> r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = m(std::size_t(i), std::size_t(j));
    return r;
  }

  static void product(const Q* p, const Q* q, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = p[i] * q[i];
  }
  static void product8(const Q* q, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = q[i] * q[i + 1] * q[i + 2] * q[i + 3] * q[i + 4] * q[i + 5] * q[i + 6] * q[i + 7];
  }
  static void rotate(const Q* q, const V* v, V* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = hamilton::rotate(q[i], v[i]);
  }
  static void rotate_many(Q q, const V* v, V* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = hamilton::rotate(q, v[i]);
  }
  static void rotate_batch(Q q, const V* v, V* r, std::size_t n) {
    hamilton::rotate(q, std::span<const V>(v, n), std::span<V>(r, n));
  }
  static void to_matrix(const Q* q, M* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = hamilton::to_matrix(q[i]);
  }
  static void normalize(const Q* a, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = hamilton::normalize(a[i]);
  }
  static void inverse(const Q* a, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = hamilton::inverse(a[i]);
  }
  static void divide(const Q* a, const Q* b, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = a[i] / b[i];
  }
  static void slerp(const Q* p, const Q* q, const T* t, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = hamilton::slerp(p[i], q[i], t[i]);
  }
  static void nlerp(const Q* p, const Q* q, const T* t, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = hamilton::nlerp(p[i], q[i], t[i]);
  }
  static void from_axis_angle(const V* axis, const T* angle, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = hamilton::from_axis_angle(axis[i], angle[i]);
  }
  static void from_unit_axis_angle(const V* axis, const T* angle, Q* r, std::size_t n)
    requires has_unit_axis_form<T>
  {
    for (std::size_t i = 0; i < n; ++i) r[i] = unit_axis_angle(axis[i], angle[i]);
  }
  static void to_axis_angle(const Q* q, V* axis, T* angle, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const hamilton::axis_angle<T> a = hamilton::to_axis_angle(q[i]);
      axis[i] = a.axis;
      angle[i] = a.angle;
    }
  }
  static void from_matrix(const M* m, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = hamilton::from_matrix(m[i]);
  }
  static void to_euler(const Q* q, V* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = hamilton::to_euler(yaw_pitch_roll, q[i]).angles;
  }
  static void from_euler(const V* angles, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = hamilton::from_euler(yaw_pitch_roll, angles[i]);
  }
  static void from_two_vectors(const V* from, const V* to, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = hamilton::from_two_vectors(from[i], to[i]);
  }
  static void integrate(const Q* q, const V* omega, T dt, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = hamilton::integrate(q[i], omega[i], dt);
  }
  static void mean16(const Q* c, Q* r, std::size_t n)
    requires has_mean<T>
  {
    for (std::size_t i = 0; i < n; ++i) r[i] = mean_of(std::span<const Q, mean_count>(c + mean_count * i, mean_count));
  }
};

}  // namespace peers::with_hamilton

namespace peers {
PEERS_FACTORY(hamilton, with_hamilton::kernels)
}  // namespace peers
