// bench/peers/glm.cpp: GLM 0.9.9.8's kernels, its own operations in plain loops, in its default
// configuration (no GLM_FORCE_INTRINSICS: scalar code). GLM's quat(w, x, y, z) stores x, y, z,
// w; its matrices are column-major (m[column][row]).
#include <glm/gtc/quaternion.hpp>
// glm::rotation (from two vectors) is in the "experimental" extensions
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/quaternion.hpp>

#include "suite.hpp"

namespace peers::with_glm {

template<class T> struct kernels {
  using Q = glm::qua<T, glm::defaultp>;
  using V = glm::vec<3, T, glm::defaultp>;
  using M = glm::mat<3, 3, T, glm::defaultp>;

  static Q to_native(const quat<T>& q) { return Q(q.w, q.x, q.y, q.z); }
  static V to_native(const vec<T>& v) { return V(v.x, v.y, v.z); }
  static M to_native(const mat<T>& m) {
    M r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r[j][i] = m.m[i][j];
    return r;
  }
  static quat<T> common(const Q& q) { return {q.w, q.x, q.y, q.z}; }
  static vec<T> common(const V& v) { return {v.x, v.y, v.z}; }
  static mat<T> common(const M& m) {
    mat<T> r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = m[j][i];
    return r;
  }

  static void product(const Q* p, const Q* q, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = p[i] * q[i];
  }
  static void product8(const Q* q, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = q[i] * q[i + 1] * q[i + 2] * q[i + 3] * q[i + 4] * q[i + 5] * q[i + 6] * q[i + 7];
  }
  static void rotate(const Q* q, const V* v, V* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = q[i] * v[i];
  }
  static void rotate_many(Q q, const V* v, V* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = q * v[i];
  }
  static void to_matrix(const Q* q, M* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = glm::mat3_cast(q[i]);
  }
  static void normalize(const Q* a, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = glm::normalize(a[i]);
  }
  static void inverse(const Q* a, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = glm::inverse(a[i]);
  }
  // No quotient in GLM: the product with the inverse.
  static void divide(const Q* a, const Q* b, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = a[i] * glm::inverse(b[i]);
  }
  static void slerp(const Q* p, const Q* q, const T* t, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = glm::slerp(p[i], q[i], t[i]);
  }
  // No nlerp in GLM (its lerp does not normalize, nor take the shorter arc): written with its
  // dot, lerp and normalize.
  static void nlerp(const Q* p, const Q* q, const T* t, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = glm::normalize(glm::lerp(p[i], glm::dot(p[i], q[i]) < T(0) ? -q[i] : q[i], t[i]));
  }
  static void from_axis_angle(const V* axis, const T* angle, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = glm::angleAxis(angle[i], axis[i]);
  }
  static void to_axis_angle(const Q* q, V* axis, T* angle, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      axis[i] = glm::axis(q[i]);
      angle[i] = glm::angle(q[i]);
    }
  }
  static void from_matrix(const M* m, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = glm::quat_cast(m[i]);
  }
  // GLM's Euler angles are intrinsic ZYX too, stored the other way round: glm::eulerAngles(q) is
  // (pitch(q), yaw(q), roll(q)) in GLM's names, the angles about x, y and z, with
  // q = qz(e.z) qy(e.y) qx(e.x); our (yaw, pitch, roll) is (e.z, e.y, e.x). The same for quat(e).
  static void to_euler(const Q* q, V* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const V e = glm::eulerAngles(q[i]);
      r[i] = V(e.z, e.y, e.x);
    }
  }
  static void from_euler(const V* angles, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = Q(V(angles[i].z, angles[i].y, angles[i].x));
  }
  // glm::rotation takes unit vectors (it does not normalize): a user with any vectors normalizes
  // them first, as Eigen's FromTwoVectors and hamilton do inside
  static void from_two_vectors(const V* from, const V* to, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = glm::rotation(glm::normalize(from[i]), glm::normalize(to[i]));
  }
  // No exponential map of a rotation vector in GLM (glm::exp(quat(0, omega dt / 2)) returns a
  // default-constructed, uninitialized quaternion below an angle of epsilon): q angleAxis(|omega| dt,
  // omega / |omega|), q itself for omega = 0
  static void integrate(const Q* q, const V* omega, T dt, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const V rv = omega[i] * dt;
      const T theta = glm::length(rv);
      r[i] = theta > T(0) ? q[i] * glm::angleAxis(theta, rv / theta) : q[i];
    }
  }
};

}  // namespace peers::with_glm

namespace peers {
PEERS_FACTORY(glm, with_glm::kernels)
}  // namespace peers
