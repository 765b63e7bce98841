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

template<class T> struct kernels {
  using Q = quaternion<T>;
  using V = vector<T>;
  using M = matrix<T>;

  static Q to_native(const quat<T>& q) { return {q.w, q.x, q.y, q.z}; }
  static V to_native(const vec<T>& v) { return {v.x, v.y, v.z}; }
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
};

}  // namespace peers::naive

namespace peers {
PEERS_FACTORY(naive, naive::kernels)
template std::unique_ptr<suite<long double>> make_naive(const inputs<long double>&);
}  // namespace peers
