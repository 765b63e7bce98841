// bench/peers/boost.cpp: Boost.Math's quaternion (Boost 1.74), where it has the operation: the
// algebra (products, 1 / q, p / q) and its norm abs(q), scaled by the largest component. It has
// no rotation, matrix, interpolation or axis-angle form, so those kernels are left out.
#include <boost/math/quaternion.hpp>

#include "suite.hpp"

namespace peers::with_boost {

template<class T> struct kernels {
  using Q = boost::math::quaternion<T>;
  using V = vec<T>;  // no vector type in Boost: unused
  using M = mat<T>;

  static Q to_native(const quat<T>& q) { return Q(q.w, q.x, q.y, q.z); }
  static V to_native(const vec<T>& v) { return v; }
  static M to_native(const mat<T>& m) { return m; }
  static quat<T> common(const Q& q) { return {q.R_component_1(), q.R_component_2(), q.R_component_3(), q.R_component_4()}; }
  static vec<T> common(const V& v) { return v; }
  static mat<T> common(const M& m) { return m; }

  static void product(const Q* p, const Q* q, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = p[i] * q[i];
  }
  static void product8(const Q* q, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = q[i] * q[i + 1] * q[i + 2] * q[i + 3] * q[i + 4] * q[i + 5] * q[i + 6] * q[i + 7];
  }
  // No normalize in Boost: q / abs(q), abs being its (overflow-safe) Euclidean norm.
  static void normalize(const Q* a, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = a[i] / boost::math::abs(a[i]);
  }
  // No inverse in Boost: 1 / q, its scalar-by-quaternion division.
  static void inverse(const Q* a, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = T(1) / a[i];
  }
  static void divide(const Q* a, const Q* b, Q* r, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) r[i] = a[i] / b[i];
  }
};

}  // namespace peers::with_boost

namespace peers {
PEERS_FACTORY(boost, with_boost::kernels)
}  // namespace peers
