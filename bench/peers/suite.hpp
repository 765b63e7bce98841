// bench/peers/suite.hpp: the suite of one library, generic over its kernels, included by each
// library's translation unit after that library's headers.
//
// K is the library's `kernels<T>`: its native types Q (quaternion), V (vector), M (matrix);
// `to_native` from the common quat<T> and vec<T>, `common` back from Q, V and M; and the
// kernels, static functions over arrays, each a plain loop over the library's own operation:
//   product(const Q* p, const Q* q, Q* r, n)           r_i = p_i q_i
//   product8(const Q* q, Q* r, n)                      r_i = q_i q_{i+1} ... q_{i+7}
//   rotate(const Q* q, const V* v, V* r, n)            r_i = q_i rotating v_i
//   rotate_many(Q q, const V* v, V* r, n)              r_i = q rotating v_i (q by value, a local,
//                                                      as a user's: no reload after each store)
//   to_matrix(const Q* q, M* r, n)
//   normalize(const Q* a, Q* r, n), inverse(const Q* a, Q* r, n)
//   divide(const Q* a, const Q* b, Q* r, n)            r_i = a_i / b_i
//   slerp(const Q* p, const Q* q, const T* t, Q* r, n), nlerp(the same)
//   from_axis_angle(const V* axis, const T* angle, Q* r, n), from_unit_axis_angle(the same)
//   to_axis_angle(const Q* q, V* axis, T* angle, n)
//   from_matrix(const M* m, Q* r, n)
//   to_euler(const Q* q, V* r, n)                      r_i = (yaw, pitch, roll), intrinsic ZYX
//   from_euler(const V* angles, Q* r, n)               angles_i = (yaw, pitch, roll), intrinsic ZYX
//   from_two_vectors(const V* from, const V* to, Q* r, n)
//   integrate(const Q* q, const V* omega, T dt, Q* r, n)
//   mean16(const Q* c, Q* r, n)                        r_i = the mean of c[16 i], ..., c[16 i + 15]
// A library without an operation leaves its kernel out (Boost has no rotation); has() sees
// which are there. K also has `to_native` from the common mat<T> (Boost's M is mat<T> itself).
#pragma once

#include <memory>
#include <vector>

#include "peers.hpp"

namespace peers {

template<class T, class K> class native_suite final : public suite<T> {
  using Q = typename K::Q;
  using V = typename K::V;
  using M = typename K::M;

 public:
  explicit native_suite(const inputs<T>& in)
      : p_(native(in.p)), q_(native(in.q)), a_(native(in.a)), b_(native(in.b)), v_(native(in.v)),
        axis_(native(in.axis)), angle_(in.angle), t_(in.t), m_(native(in.m)), euler_(native(in.euler)),
        v2_(native(in.v2)), cluster_(native(in.cluster)), dt_(in.dt), one_(K::to_native(in.p[0])), rq_(n), rv_(n),
        rm_(n), raxis_(n), rangle_(n) {}

  // apply(o, false) only asks (the kernels take non-const arrays, hence the cast)
  bool has(op o) const override { return const_cast<native_suite*>(this)->apply(o, false); }
  void run(op o) override { apply(o, true); }

  std::vector<long double> result(op o) const override {
    std::vector<long double> out;
    out.reserve(n * std::size_t(width(o)));
    for (std::size_t i = 0; i < n; ++i) {
      switch (o) {
        case op::rotate:
        case op::rotate_many:
        case op::rotate_batch:
        case op::to_euler: put(out, K::common(rv_[i])); break;
        case op::to_matrix: put(out, K::common(rm_[i])); break;
        case op::to_axis_angle:
          put(out, K::common(raxis_[i]));
          out.push_back(rangle_[i]);
          break;
        default: put(out, K::common(rq_[i])); break;
      }
    }
    return out;
  }

 private:
  template<class C> static auto native(const std::vector<C>& c) {
    std::vector<decltype(K::to_native(c[0]))> r;
    r.reserve(c.size());
    for (const C& x : c) r.push_back(K::to_native(x));
    return r;
  }
  static void put(std::vector<long double>& out, const quat<T>& q) { out.insert(out.end(), {q.w, q.x, q.y, q.z}); }
  static void put(std::vector<long double>& out, const vec<T>& v) { out.insert(out.end(), {v.x, v.y, v.z}); }
  static void put(std::vector<long double>& out, const mat<T>& m) {
    for (const auto& row : m.m) out.insert(out.end(), {row[0], row[1], row[2]});
  }

  // Whether K has the kernel of o; with go, runs it over the arrays.
#define PEERS_KERNEL(name, ...)                                 \
  case op::name:                                                \
    if constexpr (requires { K::name(__VA_ARGS__); }) {         \
      if (go) K::name(__VA_ARGS__);                             \
      return true;                                              \
    } else {                                                    \
      return false;                                             \
    }
  bool apply(op o, bool go) {
    switch (o) {
      PEERS_KERNEL(product, p_.data(), q_.data(), rq_.data(), n)
      PEERS_KERNEL(product8, q_.data(), rq_.data(), n)
      PEERS_KERNEL(rotate, p_.data(), v_.data(), rv_.data(), n)
      PEERS_KERNEL(rotate_many, one_, v_.data(), rv_.data(), n)
      PEERS_KERNEL(rotate_batch, one_, v_.data(), rv_.data(), n)
      PEERS_KERNEL(to_matrix, p_.data(), rm_.data(), n)
      PEERS_KERNEL(normalize, a_.data(), rq_.data(), n)
      PEERS_KERNEL(inverse, a_.data(), rq_.data(), n)
      PEERS_KERNEL(divide, a_.data(), b_.data(), rq_.data(), n)
      PEERS_KERNEL(slerp, p_.data(), q_.data(), t_.data(), rq_.data(), n)
      PEERS_KERNEL(nlerp, p_.data(), q_.data(), t_.data(), rq_.data(), n)
      PEERS_KERNEL(from_axis_angle, axis_.data(), angle_.data(), rq_.data(), n)
      PEERS_KERNEL(from_unit_axis_angle, axis_.data(), angle_.data(), rq_.data(), n)
      PEERS_KERNEL(to_axis_angle, p_.data(), raxis_.data(), rangle_.data(), n)
      PEERS_KERNEL(from_matrix, m_.data(), rq_.data(), n)
      PEERS_KERNEL(to_euler, p_.data(), rv_.data(), n)
      PEERS_KERNEL(from_euler, euler_.data(), rq_.data(), n)
      PEERS_KERNEL(from_two_vectors, v_.data(), v2_.data(), rq_.data(), n)
      PEERS_KERNEL(integrate, p_.data(), v_.data(), dt_, rq_.data(), n)
      PEERS_KERNEL(mean16, cluster_.data(), rq_.data(), n)
    }
    return false;
  }
#undef PEERS_KERNEL

  // The inputs, native
  std::vector<Q> p_, q_, a_, b_;
  std::vector<V> v_, axis_;
  std::vector<T> angle_, t_;
  std::vector<M> m_;
  std::vector<V> euler_, v2_;
  std::vector<Q> cluster_;
  T dt_;
  Q one_;  // rotate_many's rotation: p_0
  // The outputs
  std::vector<Q> rq_;
  std::vector<V> rv_;
  std::vector<M> rm_;
  std::vector<V> raxis_;
  std::vector<T> rangle_;
};

// The factory of a library's translation unit: make_<library> for float and double.
#define PEERS_FACTORY(name, kernels)                                                                             \
  template<class T> std::unique_ptr<suite<T>> make_##name(const inputs<T>& in) {                                 \
    return std::make_unique<native_suite<T, kernels<T>>>(in);                                                     \
  }                                                                                                              \
  template std::unique_ptr<suite<float>> make_##name(const inputs<float>&);                                      \
  template std::unique_ptr<suite<double>> make_##name(const inputs<double>&);

}  // namespace peers
