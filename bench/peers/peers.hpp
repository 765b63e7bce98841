// bench/peers/peers.hpp: what the peer benchmark's translation units share, and nothing of any
// library's: the operations, the inputs in a common form (plain structs), and the interface of
// a suite (one library's kernels over arrays of its own native types, prepared from the common
// inputs before timing). Each library's suite is built in a translation unit of its own
// (hamilton.cpp, eigen.cpp, glm.cpp, boost.cpp, naive.cpp); main.cpp times and checks them.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace peers {

// Elements an input array holds: the timed unit is one loop over them. 1024 by default;
// hamilton_peers --elements=N sets it before the inputs are made. With 1024 inputs replayed loop
// after loop, the processor's branch predictor learns the branches a library takes for each of
// them (glibc's sinf, cosf and acosf branch on the argument's range); with 65536 it cannot, and
// branchy code pays its mispredictions, as it does on inputs it has not seen.
inline std::size_t n = 1024;
// product of 8 reads q[i], ..., q[i + 7]: its input array is longer by this.
inline constexpr std::size_t product8_extra = 7;
// mean of 16 averages 16 rotations an element: its input array is this many times longer.
inline constexpr std::size_t mean_count = 16;

// The operations, in the table's order.
enum class op {
  product,               // p_i q_i, unit quaternions
  product8,              // q_i q_{i+1} ... q_{i+7}
  rotate,                // q_i rotating v_i
  rotate_many,           // one q rotating v_0 ... v_1023 (ns a vector)
  rotate_batch,          // the same, hamilton's batch form rotate(q, in, out)
  to_matrix,             // the rotation matrix of q_i
  normalize,             // a_i / |a_i|, non-unit a_i
  inverse,               // a_i^-1
  divide,                // a_i / b_i = a_i b_i^-1
  slerp,                 // slerp(p_i, q_i, t_i), shorter arc
  nlerp,                 // normalize((1 - t_i) p_i + t_i (+-q_i)), shorter arc
  from_axis_angle,       // the rotation by angle_i about the unit axis_i
  from_unit_axis_angle,  // the same, hamilton's form that takes the axis as unit
  to_axis_angle,         // the axis and angle of q_i
  from_matrix,           // the unit quaternion of the rotation matrix m_i (orthogonal to T's rounding)
  to_euler,              // the intrinsic ZYX angles (yaw, pitch, roll) of q_i
  from_euler,            // the rotation of the intrinsic ZYX angles euler_i = (yaw, pitch, roll)
  from_two_vectors,      // the shortest arc from the direction of v_i to that of v2_i
  integrate,             // q_i exp(omega_i dt / 2): one step of the body rate omega_i = v_i over dt
  mean16,                // the chordal mean of the 16 rotations cluster[16 i], ..., cluster[16 i + 15]
};
inline constexpr op all_ops[] = {op::product,       op::product8,         op::rotate,          op::rotate_many,
                                 op::rotate_batch,
                                 op::to_matrix,     op::normalize,        op::inverse,         op::divide,
                                 op::slerp,         op::nlerp,            op::from_axis_angle, op::from_unit_axis_angle,
                                 op::to_axis_angle, op::from_matrix,      op::to_euler,        op::from_euler,
                                 op::from_two_vectors, op::integrate,     op::mean16};
// The row label ("rotate 1024 vectors") and a short name for benchmark names ("rotate_many").
const char* label(op o);
const char* short_name(op o);
// Numbers per element of an op's output in the common form: a quaternion (w, x, y, z) 4, a
// vector 3, a matrix 9 (row-major), an axis and angle 4 (x, y, z, angle), Euler angles 3 (yaw,
// pitch, roll).
int width(op o);

// The common form: plain structs, the quaternion scalar first
template<class T> struct quat { T w, x, y, z; };
template<class T> struct vec { T x, y, z; };
template<class T> struct mat { T m[3][3]; };  // row-major, acting on column vectors

// The inputs, the same for every library (main.cpp makes them from a fixed seed)
template<class T> struct inputs {
  std::vector<quat<T>> p, q;     // unit quaternions; q has n + product8_extra elements
  std::vector<quat<T>> a, b;     // non-unit quaternions (norms between about 1/16 and 16)
  std::vector<vec<T>> v;         // vectors (normal components)
  std::vector<vec<T>> axis;      // unit axes
  std::vector<T> angle;          // angles in [-pi, pi]
  std::vector<T> t;              // interpolation parameters in [0, 1]
  // The inputs of the rows added with issue 8 (drawn after the others, which they leave as they were)
  std::vector<mat<T>> m;         // the rotation matrices of p (made in long double, rounded once)
  std::vector<vec<T>> euler;     // (yaw, pitch, roll): yaw and roll in [-pi, pi], pitch in [-pi/2, pi/2]
  std::vector<vec<T>> v2;        // vectors (normal components): from_two_vectors goes from v_i to v2_i
  std::vector<quat<T>> cluster;  // mean_count n unit quaternions: n groups, each scattered about a
                                 // center by rotations of about 0.3 rad, with random signs
  T dt = T(0.01);                // integrate's time step (s); the rates are v (rad/s)
};

// One library's kernels over its native arrays. run(o) is the timed unit: one loop over the n
// elements (outputs into arrays the suite owns); result(o) the outputs of the last run, in the
// common form, n * width(o) numbers.
template<class T> class suite {
 public:
  virtual ~suite() = default;
  virtual bool has(op o) const = 0;
  virtual void run(op o) = 0;
  virtual std::vector<long double> result(op o) const = 0;
};

// The factories, one a translation unit. naive is also built for long double: the reference
// of the agreement check.
template<class T> std::unique_ptr<suite<T>> make_hamilton(const inputs<T>& in);
template<class T> std::unique_ptr<suite<T>> make_eigen(const inputs<T>& in);
template<class T> std::unique_ptr<suite<T>> make_glm(const inputs<T>& in);
template<class T> std::unique_ptr<suite<T>> make_boost(const inputs<T>& in);
template<class T> std::unique_ptr<suite<T>> make_naive(const inputs<T>& in);

}  // namespace peers
