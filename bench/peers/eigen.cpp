// bench/peers/eigen.cpp: Eigen 3.4's kernels, its own operations in plain loops. Eigen's
// Quaternion(w, x, y, z) stores x, y, z, w; its matrices are column-major (m(row, column)).
// GCC 12 warns, with -march= targets that have AVX-512, that __Y "may be used uninitialized" in
// its own avx512fintrin.h (_mm512_undefined_ps, `__m512 __Y = __Y;`, inlined into Eigen's
// stableNorm), and the system-header exemption does not reach that middle-end warning.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include "suite.hpp"

namespace peers::with_eigen {

template<class T> struct kernels {
  using Q = Eigen::Quaternion<T>;
  using V = Eigen::Matrix<T, 3, 1>;
  using M = Eigen::Matrix<T, 3, 3>;

  static Q to_native(const quat<T>& q) { return Q(q.w, q.x, q.y, q.z); }
  static V to_native(const vec<T>& v) { return V(v.x, v.y, v.z); }
  static M to_native(const mat<T>& m) {
    M r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = m.m[i][j];
    return r;
  }
  static quat<T> common(const Q& q) { return {q.w(), q.x(), q.y(), q.z()}; }
  static vec<T> common(const V& v) { return {v.x(), v.y(), v.z()}; }
  static mat<T> common(const M& m) {
    mat<T> r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = m(i, j);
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
    for (std::size_t i = 0; i < n; ++i) r[i] = q[i].toRotationMatrix();
  }
  static void normalize(const Q* a, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = a[i].normalized();
  }
  static void inverse(const Q* a, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = a[i].inverse();
  }
  // No quotient in Eigen: the product with the inverse.
  static void divide(const Q* a, const Q* b, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = a[i] * b[i].inverse();
  }
  static void slerp(const Q* p, const Q* q, const T* t, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = p[i].slerp(t[i], q[i]);
  }
  // No nlerp in Eigen: written with its dot, coefficient arithmetic and normalized().
  static void nlerp(const Q* p, const Q* q, const T* t, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const T s = p[i].dot(q[i]) < T(0) ? -t[i] : t[i];
      r[i] = Q(p[i].coeffs() * (T(1) - t[i]) + q[i].coeffs() * s).normalized();
    }
  }
  static void from_axis_angle(const V* axis, const T* angle, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = Q(Eigen::AngleAxis<T>(angle[i], axis[i]));
  }
  static void to_axis_angle(const Q* q, V* axis, T* angle, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::AngleAxis<T> a(q[i]);
      axis[i] = a.axis();
      angle[i] = a.angle();
    }
  }
  static void from_matrix(const M* m, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = Q(m[i]);
  }
  // Eigen's Euler angles are those of a matrix: (a0, a1, a2) with R = AngleAxis(a0, Z)
  // AngleAxis(a1, Y) AngleAxis(a2, X), the same rotation as intrinsic ZYX, but with a0 in [0, pi]
  // (hamilton's yaw is in [-pi, pi], pitch in [-pi/2, pi/2]): compared as rotations.
  static void to_euler(const Q* q, V* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = q[i].toRotationMatrix().eulerAngles(2, 1, 0);
  }
  static void from_euler(const V* angles, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
      r[i] = Eigen::AngleAxis<T>(angles[i].x(), V::UnitZ()) * Eigen::AngleAxis<T>(angles[i].y(), V::UnitY()) *
             Eigen::AngleAxis<T>(angles[i].z(), V::UnitX());
  }
  static void from_two_vectors(const V* from, const V* to, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = Q::FromTwoVectors(from[i], to[i]);
  }
  // No exponential map in Eigen: q AngleAxis(|omega| dt, omega / |omega|), q itself for omega = 0
  static void integrate(const Q* q, const V* omega, T dt, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const V rv = omega[i] * dt;
      const T theta = rv.norm();
      r[i] = theta > T(0) ? Q(q[i] * Q(Eigen::AngleAxis<T>(theta, rv / theta))) : q[i];
    }
  }
  // No mean in Eigen: the top eigenvector of M = sum of c c^T over the coefficient vectors (x, y,
  // z, w), by SelfAdjointEigenSolver (eigenvalues in increasing order: the last column)
  static void mean16(const Q* c, Q* r, std::size_t n) {
    using M4 = Eigen::Matrix<T, 4, 4>;
    for (std::size_t i = 0; i < n; ++i) {
      M4 sum = M4::Zero();
      for (std::size_t k = 0; k < mean_count; ++k) sum += c[mean_count * i + k].coeffs() * c[mean_count * i + k].coeffs().transpose();
      const Eigen::SelfAdjointEigenSolver<M4> solver(sum);
      r[i].coeffs() = solver.eigenvectors().col(3);
    }
  }
};

}  // namespace peers::with_eigen

namespace peers {
PEERS_FACTORY(eigen, with_eigen::kernels)
}  // namespace peers
