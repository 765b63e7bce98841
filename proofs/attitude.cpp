// Proofs for attitude.hpp: mean and align_vectors (Davenport's q-method) and the Jacobi
// eigensolver under them, evaluated by the compiler (Clang proves them constexpr). static_assert only.
#include <hamilton/attitude.hpp>
#include <hamilton/axis_angle.hpp>
#include <hamilton/rotation.hpp>

#include <array>
#include <limits>

namespace {
using namespace hamilton;
namespace fp = hamilton::math::detail;
using qd = quaternion<double>;
using qf = quaternion<float>;
using vd = vec3<double>;
using vf = vec3<float>;
constexpr double eps = 0x1p-52;
constexpr float epsf = 0x1p-23f;

template<class T> constexpr bool close(T a, T b, T tolerance) { return fp::abs(T(a - b)) <= tolerance; }
template<class T> constexpr bool close(const quaternion<T>& a, const quaternion<T>& b, T tolerance) {
  return close(a.w, b.w, tolerance) && close(a.x, b.x, tolerance) && close(a.y, b.y, tolerance) && close(a.z, b.z, tolerance);
}
template<class T> constexpr bool same_rotation(const quaternion<T>& a, const quaternion<T>& b, T tolerance) {
  return close(a, b, tolerance) || close(a, -b, tolerance);
}

// The eigensolver: A = V diag(λ) Vᵀ with V orthogonal, on a matrix with a known spectrum
constexpr detail::symmetric4<double> sample{{{4, 1, -2, 0.5}, {1, 3, 0, -1}, {-2, 0, 2, 0.25}, {0.5, -1, 0.25, -1}}};
constexpr detail::symmetric4_eigen<double> sample_eigen = detail::jacobi_eigen(sample);
static_assert([] {
  const auto& v = sample_eigen.vectors;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double a = 0, orthogonality = 0;
      for (int k = 0; k < 4; ++k) {
        a += v[i][k] * sample_eigen.values[k] * v[j][k];
        orthogonality += v[k][i] * v[k][j];
      }
      if (!close(a, sample.a[i][j], 16 * eps) || !close(orthogonality, i == j ? 1.0 : 0.0, 8 * eps)) return false;
    }
  return sample_eigen.values[0] + sample_eigen.values[1] + sample_eigen.values[2] + sample_eigen.values[3] - 8 < 16 * eps;
}(), "Jacobi: V diag(λ) Vᵀ is A within 16 eps, V orthogonal within 8 eps, the trace kept");
static_assert(sample_eigen.sweeps >= 2 && sample_eigen.sweeps <= 6, "quadratic convergence: a few sweeps for a dense 4×4");
static_assert(detail::jacobi_eigen(detail::symmetric4<double>{{{2, 0, 0, 0}, {0, -1, 0, 0}, {0, 0, 5, 0}, {0, 0, 0, 0}}}).sweeps == 0,
              "a diagonal matrix takes no rotation");

// mean
constexpr vd z{0, 0, 1};
constexpr qd turn(double angle) { return from_axis_angle(z, angle); }
static_assert(close(mean(std::array<qd, 1>{turn(0.4)}), turn(0.4), eps) && close(mean(std::array<qd, 1>{-turn(0.4)}), turn(0.4), eps),
              "the mean of one rotation is it (within the normalization's eps), with w >= 0 whatever its sign");
static_assert(close(mean(std::array<qd, 2>{turn(0.3), turn(0.5)}), turn(0.4), 2 * eps) &&
                  close(mean(std::array<qd, 2>{turn(0.3), -turn(0.5)}), turn(0.4), 2 * eps),
              "the mean of turns by 0.3 and 0.5 about z is the turn by 0.4, whatever the signs (the chordal mean bisects)");
static_assert(mean(std::array<qd, 3>{turn(0.1), -turn(0.7), turn(1.2)}) == mean(std::array<qd, 3>{-turn(0.1), turn(0.7), -turn(1.2)}),
              "negating inputs changes no bit: Σ qᵢqᵢᵀ is the same");
static_assert(close(mean(std::array<qd, 2>{turn(0.3), turn(0.9)}, std::array<double, 2>{3, 1}),
                    turn(math::atan2(3 * math::sin(0.3) + math::sin(0.9), 3 * math::cos(0.3) + math::cos(0.9))), 4 * eps),
              "weights 3 and 1 on turns by 0.3 and 0.9 about one axis: the turn by 2φ, φ maximizing "
              "3 cos²(φ − 0.15) + cos²(φ − 0.45), so tan 2φ = (3 sin 0.3 + sin 0.9) / (3 cos 0.3 + cos 0.9) (0.447, not 0.45)");
static_assert(mean(std::array<qd, 2>{turn(0.3), turn(0.9)}, std::array<double, 2>{1, 0}) == mean(std::array<qd, 1>{turn(0.3)}) &&
                  mean(std::array<qd, 2>{turn(0.3), turn(0.9)}, std::array<double, 2>{1e-300, 1e-300}) ==
                      mean(std::array<qd, 2>{turn(0.3), turn(0.9)}),
              "a zero weight drops a rotation; the weights' scale does not matter (also 1e-300)");
static_assert([] {
  // a subnormal weight: the Jacobi rotation of a tiny off-diagonal entry beside a large gap (t = e/(2d),
  // no d/e, which overflows: GCC refuses that in constant evaluation)
  const std::array<qd, 3> r{qd{1, 0, 0, 0}, qd{0.6, 0.8, 0, 0}, qd{0.6, 0, 0.8, 0}};
  return same_rotation(mean(r, std::array<double, 3>{1, 1, 1e-320}), mean(std::array<qd, 2>{r[0], r[1]}), 2 * eps) &&
         try_align_vectors(std::array<vd, 3>{vd{1, 0, 0}, vd{0, 1, 0}, vd{0, 0, 1e-300}},
                           std::array<vd, 3>{vd{0.6, 0.8, 0}, vd{-0.8, 0.6, 0}, vd{0, 0.6e-20, 0.8e-20}})
             .has_value();
}(), "subnormal weights and nearly vanishing pairs evaluate at compile time too");
constexpr qd center = from_axis_angle(vd{1, -2, 0.5}, 2.5);
static_assert([] {
  // six rotations at ±δ about the three axes around a center: the mean is the center
  const double d = 0.2;
  const std::array<qd, 6> r{center * from_axis_angle(vd{1, 0, 0}, d), center * from_axis_angle(vd{1, 0, 0}, -d),
                            center * from_axis_angle(vd{0, 1, 0}, d), -(center * from_axis_angle(vd{0, 1, 0}, -d)),
                            center * from_axis_angle(vd{0, 0, 1}, d), center * from_axis_angle(vd{0, 0, 1}, -d)};
  return same_rotation(mean(r), center, 8 * eps) && mean(r).w >= 0;
}(), "rotations symmetric about a center (signs mixed) average to it within 8 eps");
constexpr vf zf{0, 0, 1};
static_assert(close(mean(std::array<qf, 2>{from_axis_angle(zf, 0.3f), from_axis_angle(zf, 0.5f)}), from_axis_angle(zf, 0.4f), 2 * epsf),
              "float too");

// align_vectors
constexpr qd attitude = from_axis_angle(vd{1, 2, 3}, 2.0);
constexpr vd reference[3] = {{1, 0, 0}, {0, 2, 0}, {0, 0, 1e-3}};
constexpr vd measured[3] = {rotate(attitude, reference[0]), rotate(attitude, reference[1]), rotate(attitude, reference[2])};
static_assert(close(align_vectors(reference, measured), attitude, 4 * eps) && attitude.w > 0,
              "exact observations give the attitude within 4 eps, with w >= 0");
static_assert(close(align_vectors(measured, reference), conjugate(attitude), 4 * eps), "swapping the sets inverts the rotation");
static_assert([] {
  // gravity and the magnetic field: world frame (from) and body frame (to), any lengths
  constexpr vd g{0, 0, -9.81}, b{0.21, 0, -0.43};
  const std::array<vd, 2> world{g, b}, body{rotate(attitude, g), rotate(attitude, b)};
  const std::array<vd, 2> huge{g * 1e300, b * 1e-300}, body_huge{rotate(attitude, g) * 1e-300, rotate(attitude, b) * 1e300};
  return close(align_vectors(world, body, std::array<double, 2>{1, 0.1}), attitude, 1e-10) &&
         close(align_vectors(huge, body_huge), attitude, 1e-12);
}(), "the accelerometer-magnetometer fix (within the q-method's eps Σeᵢ / gap: the magnetometer's weight eᵢ = wᵢ|fᵢ||tᵢ| is 2.4e-4 "
     "of gravity's, the gap about 5e-5 of Σeᵢ, so 5e-12; 1.2e-12 observed); also with lengths 1e±300 (7e-14 observed)");
static_assert([] {
  // noisy observations: the q-method's answer is the least-squares optimum, so a small turn of it
  // about any axis does not lower the loss Σ wᵢ |tᵢ − R fᵢ|²
  const std::array<vd, 4> from{vd{1, 0.2, -0.3}, vd{-0.5, 1, 0.1}, vd{0.2, -0.4, 1}, vd{1, 1, 1}};
  const std::array<vd, 4> to{rotate(attitude, from[0]) + vd{0.01, -0.02, 0}, rotate(attitude, from[1]) + vd{0, 0.03, 0.01},
                             rotate(attitude, from[2]) + vd{-0.02, 0, 0.02}, rotate(attitude, from[3]) + vd{0.01, 0.01, -0.03}};
  const std::array<double, 4> w{1, 2, 0.5, 1};
  const qd q = align_vectors(from, to, w);
  const auto loss = [&](const qd& r) {
    double s = 0;
    for (int i = 0; i < 4; ++i) s += w[i] * squared_norm(to[i] - rotate(r, from[i]));
    return s;
  };
  const vd axes[6] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, -1, 1}, {1, 1, 1}};
  for (const vd& a : axes)
    for (double angle : {1e-4, -1e-4})
      if (!(loss(q * from_axis_angle(a, angle)) > loss(q))) return false;
  return same_rotation(q, attitude, 0.03);
}(), "with noise: a stationary minimum of the weighted loss (a 1e-4 turn about any of six axes raises it), near the attitude");
static_assert(close(align_vectors(std::array<vf, 2>{vf{1, 0, 0}, vf{0, 1, 0}}, std::array<vf, 2>{vf{0, 1, 0}, vf{-1, 0, 0}}),
                    qf{0.70710678f, 0, 0, 0.70710678f}, 2 * epsf),
              "float: x to y and y to −x is the quarter turn about z");

// try_align_vectors: degenerate and invalid problems
constexpr double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
constexpr std::array<vd, 2> two{vd{1, 0, 0}, vd{0, 1, 0}};
static_assert(try_align_vectors(two, two).has_value() && *try_align_vectors(two, two) == qd::identity(), "two directions suffice");
static_assert(!try_align_vectors(std::array<vd, 0>{}, std::array<vd, 0>{}) && !try_align_vectors(std::array<vd, 1>{two[0]}, std::array<vd, 1>{two[1]}),
              "no pair, or one pair (the turn about the direction is free): nullopt");
static_assert(!try_align_vectors(std::array<vd, 3>{vd{1, 0, 0}, vd{-2, 0, 0}, vd{3e5, 0, 0}}, std::array<vd, 3>{vd{0, 1, 0}, vd{0, -1, 0}, vd{0, 1, 0}}),
              "all parallel: nullopt");
static_assert(!try_align_vectors(std::array<vd, 2>{vd{1, 0, 0}, vd{1, 1e-6, 0}}, std::array<vd, 2>{vd{1, 0, 0}, vd{1, 1e-6, 0}}) &&
                  try_align_vectors(std::array<vd, 2>{vd{1, 0, 0}, vd{1, 1e-3, 0}}, std::array<vd, 2>{vd{1, 0, 0}, vd{1, 1e-3, 0}}).has_value(),
              "nearly parallel: 1e-6 rad apart is degenerate in double (gap about 1e-12 < 2^-26), 1e-3 rad is not");
static_assert(!try_align_vectors(std::array<vd, 3>{vd{1, 0, 0}, vd{0, 0, 0}, vd{0, 1, 0}}, std::array<vd, 3>{vd{1, 0, 0}, vd{0, 1, 0}, vd{0, 0, 0}}),
              "zero vectors weigh nothing: what is left is one pair");
static_assert(!try_align_vectors(two, std::array<vd, 3>{}) && !try_align_vectors(two, two, std::array<double, 1>{1}),
              "sizes that differ: nullopt");
static_assert(!try_align_vectors(two, two, std::array<double, 2>{1, -1}) && !try_align_vectors(two, two, std::array<double, 2>{1, nan}) &&
                  !try_align_vectors(two, two, std::array<double, 2>{1, 0}) && !try_align_vectors(two, two, std::array<double, 2>{1, 1e-12}) &&
                  *try_align_vectors(two, two, std::array<double, 2>{1e-300, 1e-300}) == *try_align_vectors(two, two),
              "a negative or NaN weight, a zero one leaving a single pair, or one too small beside the other (gap 1e-12 of Σeᵢ): "
              "nullopt; the weights' scale does not matter (1e-300 each)");
static_assert(!try_align_vectors(std::array<vd, 2>{vd{nan, 0, 0}, vd{0, 1, 0}}, two) && !try_align_vectors(two, std::array<vd, 2>{vd{1, 0, 0}, vd{0, inf, 0}}),
              "NaN or infinite components: nullopt (comparisons only, so in constant evaluation too)");
}  // namespace
