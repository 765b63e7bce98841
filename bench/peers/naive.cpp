// bench/peers/naive.cpp: what a user writes by hand: a struct of four scalars and the textbook
// formulas, with no care for overflow, non-unit inputs or nearly equal quaternions. Built also
// for long double, where its results are the reference of the agreement check (main.cpp).
#include <cmath>
#include <limits>

#include "suite.hpp"

namespace peers::naive {

// The functions inline, as those of a user's header are (or members defined in the class):
// g++ -O2 leaves a product of 8 as calls where they are plain templates.
template<class T> struct quaternion { T w, x, y, z; };
template<class T> struct vector { T x, y, z; };
template<class T> struct matrix { T m[3][3]; };

template<class T> inline quaternion<T> operator*(const quaternion<T>& p, const quaternion<T>& q) {
  return {p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z, p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
          p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x, p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w};
}
template<class T> inline T dot(const quaternion<T>& p, const quaternion<T>& q) { return p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z; }
template<class T> inline vector<T> cross(const vector<T>& a, const vector<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template<class T> inline quaternion<T> normalized(const quaternion<T>& q) {
  const T s = std::sqrt(dot(q, q));
  return {q.w / s, q.x / s, q.y / s, q.z / s};
}
template<class T> inline quaternion<T> inverse(const quaternion<T>& q) {
  const T d = dot(q, q);
  return {q.w / d, -q.x / d, -q.y / d, -q.z / d};
}
// v + 2w (u x v) + 2 u x (u x v), u the vector part of the unit q
template<class T> inline vector<T> rotated(const quaternion<T>& q, const vector<T>& v) {
  const vector<T> u{q.x, q.y, q.z};
  const vector<T> c = cross(u, v);
  const vector<T> t{T(2) * c.x, T(2) * c.y, T(2) * c.z};
  const vector<T> d = cross(u, t);
  return {v.x + q.w * t.x + d.x, v.y + q.w * t.y + d.y, v.z + q.w * t.z + d.z};
}

// The eigenvector of the largest eigenvalue of the symmetric 4x4 a, by cyclic Jacobi rotations
// (each zeroes one off-diagonal pair) until the off-diagonal part is below eps of the diagonal's
template<class T> inline quaternion<T> top_eigenvector(T a[4][4]) {
  T v[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  constexpr T eps = std::numeric_limits<T>::epsilon();
  for (int sweep = 0; sweep < 32; ++sweep) {
    T off = 0, diagonal = 0;
    for (int p = 0; p < 4; ++p) {
      diagonal += a[p][p] * a[p][p];
      for (int q = p + 1; q < 4; ++q) off += a[p][q] * a[p][q];
    }
    if (off <= eps * eps * diagonal) break;
    for (int p = 0; p < 4; ++p)
      for (int q = p + 1; q < 4; ++q) {
        if (a[p][q] == 0) continue;
        // the rotation J (J_pp = J_qq = c, J_pq = s, J_qp = -s) with (J^T a J)_pq = 0
        const T theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const T t = (theta < 0 ? T(-1) : T(1)) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
        const T c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < 4; ++k) {
          const T kp = a[k][p], kq = a[k][q];
          a[k][p] = c * kp - s * kq;
          a[k][q] = s * kp + c * kq;
        }
        for (int k = 0; k < 4; ++k) {
          const T pk = a[p][k], qk = a[q][k];
          a[p][k] = c * pk - s * qk;
          a[q][k] = s * pk + c * qk;
        }
        for (int k = 0; k < 4; ++k) {
          const T kp = v[k][p], kq = v[k][q];
          v[k][p] = c * kp - s * kq;
          v[k][q] = s * kp + c * kq;
        }
      }
  }
  int top = 0;
  for (int k = 1; k < 4; ++k)
    if (a[k][k] > a[top][top]) top = k;
  return normalized(quaternion<T>{v[0][top], v[1][top], v[2][top], v[3][top]});
}

template<class T> struct kernels {
  using Q = quaternion<T>;
  using V = vector<T>;
  using M = matrix<T>;

  static Q to_native(const quat<T>& q) { return {q.w, q.x, q.y, q.z}; }
  static V to_native(const vec<T>& v) { return {v.x, v.y, v.z}; }
  static M to_native(const mat<T>& m) {
    M r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = m.m[i][j];
    return r;
  }
  static quat<T> common(const Q& q) { return {q.w, q.x, q.y, q.z}; }
  static vec<T> common(const V& v) { return {v.x, v.y, v.z}; }
  static mat<T> common(const M& m) {
    mat<T> r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = m.m[i][j];
    return r;
  }

  static void product(const Q* p, const Q* q, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = p[i] * q[i];
  }
  static void product8(const Q* q, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = q[i] * q[i + 1] * q[i + 2] * q[i + 3] * q[i + 4] * q[i + 5] * q[i + 6] * q[i + 7];
  }
  static void rotate(const Q* q, const V* v, V* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = rotated(q[i], v[i]);
  }
  static void rotate_many(Q q, const V* v, V* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = rotated(q, v[i]);
  }
  static void to_matrix(const Q* q, M* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const T w = q[i].w, x = q[i].x, y = q[i].y, z = q[i].z;
      r[i] = {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
               {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
               {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
    }
  }
  static void normalize(const Q* a, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = normalized(a[i]);
  }
  static void inverse(const Q* a, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = naive::inverse(a[i]);
  }
  // a b̄ / |b|²
  static void divide(const Q* a, const Q* b, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const Q c = a[i] * Q{b[i].w, -b[i].x, -b[i].y, -b[i].z};
      const T d = dot(b[i], b[i]);
      r[i] = {c.w / d, c.x / d, c.y / d, c.z / d};
    }
  }
  // (sin((1 - t) θ) p + sin(t θ) q') / sin θ, θ = acos(p · q'), q' = ±q on the shorter arc;
  // the linear blend where θ is within rounding of 0
  static void slerp(const Q* p, const Q* q, const T* t, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      T d = dot(p[i], q[i]);
      const T sign = d < 0 ? T(-1) : T(1);
      d *= sign;
      T a, b;
      if (d > 1 - std::numeric_limits<T>::epsilon()) {
        a = 1 - t[i];
        b = t[i];
      } else {
        const T theta = std::acos(d), s = std::sin(theta);
        a = std::sin((1 - t[i]) * theta) / s;
        b = std::sin(t[i] * theta) / s;
      }
      b *= sign;
      r[i] = {a * p[i].w + b * q[i].w, a * p[i].x + b * q[i].x, a * p[i].y + b * q[i].y, a * p[i].z + b * q[i].z};
    }
  }
  static void nlerp(const Q* p, const Q* q, const T* t, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const T a = 1 - t[i], b = dot(p[i], q[i]) < 0 ? -t[i] : t[i];
      r[i] = normalized(Q{a * p[i].w + b * q[i].w, a * p[i].x + b * q[i].x, a * p[i].y + b * q[i].y, a * p[i].z + b * q[i].z});
    }
  }
  // cos(θ/2) + axis sin(θ/2), the axis unit
  static void from_axis_angle(const V* axis, const T* angle, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const T c = std::cos(angle[i] / 2), s = std::sin(angle[i] / 2);
      r[i] = {c, axis[i].x * s, axis[i].y * s, axis[i].z * s};
    }
  }
  // angle = 2 atan2(|v|, w) in [0, 2π], axis = v / |v| (x for the identity)
  static void to_axis_angle(const Q* q, V* axis, T* angle, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const T s = std::sqrt(q[i].x * q[i].x + q[i].y * q[i].y + q[i].z * q[i].z);
      angle[i] = 2 * std::atan2(s, q[i].w);
      axis[i] = s > 0 ? V{q[i].x / s, q[i].y / s, q[i].z / s} : V{1, 0, 0};
    }
  }
  // Shepperd's method: from the largest of 4w^2 = 1 + tr, 4x^2 = 1 + m00 - m11 - m22, 4y^2, 4z^2
  static void from_matrix(const M* m, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const T(&a)[3][3] = m[i].m;
      const T tr = a[0][0] + a[1][1] + a[2][2];
      if (tr >= a[0][0] && tr >= a[1][1] && tr >= a[2][2]) {
        const T w = std::sqrt(1 + tr) / 2, f = 1 / (4 * w);
        r[i] = {w, (a[2][1] - a[1][2]) * f, (a[0][2] - a[2][0]) * f, (a[1][0] - a[0][1]) * f};
      } else if (a[0][0] >= a[1][1] && a[0][0] >= a[2][2]) {
        const T x = std::sqrt(1 + a[0][0] - a[1][1] - a[2][2]) / 2, f = 1 / (4 * x);
        r[i] = {(a[2][1] - a[1][2]) * f, x, (a[0][1] + a[1][0]) * f, (a[0][2] + a[2][0]) * f};
      } else if (a[1][1] >= a[2][2]) {
        const T y = std::sqrt(1 - a[0][0] + a[1][1] - a[2][2]) / 2, f = 1 / (4 * y);
        r[i] = {(a[0][2] - a[2][0]) * f, (a[0][1] + a[1][0]) * f, y, (a[1][2] + a[2][1]) * f};
      } else {
        const T z = std::sqrt(1 - a[0][0] - a[1][1] + a[2][2]) / 2, f = 1 / (4 * z);
        r[i] = {(a[1][0] - a[0][1]) * f, (a[0][2] + a[2][0]) * f, (a[1][2] + a[2][1]) * f, z};
      }
    }
  }
  // yaw = atan2(2(wz + xy), w^2 + x^2 - y^2 - z^2), pitch = asin(2(wy - xz) / |q|^2), roll = atan2(2(wx
  // + yz), w^2 - x^2 - y^2 + z^2): the entries of the matrix of q (/ |q|^2: scale-free)
  static void to_euler(const Q* q, V* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const T w = q[i].w, x = q[i].x, y = q[i].y, z = q[i].z;
      const T s = 2 * (w * y - x * z) / dot(q[i], q[i]);
      r[i] = {std::atan2(2 * (w * z + x * y), w * w + x * x - y * y - z * z), std::asin(s > 1 ? T(1) : s < -1 ? T(-1) : s),
              std::atan2(2 * (w * x + y * z), w * w - x * x - y * y + z * z)};
    }
  }
  // qz(yaw) qy(pitch) qx(roll), multiplied out
  static void from_euler(const V* angles, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const T cy = std::cos(angles[i].x / 2), sy = std::sin(angles[i].x / 2), cp = std::cos(angles[i].y / 2),
              sp = std::sin(angles[i].y / 2), cr = std::cos(angles[i].z / 2), sr = std::sin(angles[i].z / 2);
      r[i] = {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy};
    }
  }
  // normalize(1 + a . b, a x b) for the unit a and b: the half-way quaternion
  static void from_two_vectors(const V* from, const V* to, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const T la = std::sqrt(from[i].x * from[i].x + from[i].y * from[i].y + from[i].z * from[i].z),
              lb = std::sqrt(to[i].x * to[i].x + to[i].y * to[i].y + to[i].z * to[i].z);
      const V a{from[i].x / la, from[i].y / la, from[i].z / la}, b{to[i].x / lb, to[i].y / lb, to[i].z / lb};
      const V c = cross(a, b);
      r[i] = normalized(Q{1 + a.x * b.x + a.y * b.y + a.z * b.z, c.x, c.y, c.z});
    }
  }
  // q (cos(theta/2), r sin(theta/2) / theta), r = omega dt, theta = |r|
  static void integrate(const Q* q, const V* omega, T dt, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const V v{omega[i].x * dt, omega[i].y * dt, omega[i].z * dt};
      const T theta = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
      if (theta > 0) {
        const T f = std::sin(theta / 2) / theta;
        r[i] = q[i] * Q{std::cos(theta / 2), v.x * f, v.y * f, v.z * f};
      } else {
        r[i] = q[i];
      }
    }
  }
  // The top eigenvector of M = sum of c c^T (Jacobi, above)
  static void mean16(const Q* c, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      T a[4][4] = {};
      for (std::size_t k = 0; k < mean_count; ++k) {
        const Q& e = c[mean_count * i + k];
        const T x[4] = {e.w, e.x, e.y, e.z};
        for (int p = 0; p < 4; ++p)
          for (int s = 0; s < 4; ++s) a[p][s] += x[p] * x[s];
      }
      r[i] = top_eigenvector(a);
    }
  }
};

}  // namespace peers::naive

namespace peers {
PEERS_FACTORY(naive, naive::kernels)
template std::unique_ptr<suite<long double>> make_naive(const inputs<long double>&);
}  // namespace peers
