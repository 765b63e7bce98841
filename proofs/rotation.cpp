// Proofs for rotation.hpp, matrix.hpp and vector.hpp: rotations exact over the rationals.
// static_assert only. A linear map is fixed by its matrix, so a property proven of matrices
// holds for every vector, not just for the samples.
#include <hamilton/matrix.hpp>
#include <hamilton/rational.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/vector.hpp>

#include <array>

namespace {
using namespace hamilton;
using qr = quaternion<rational>;
using vr = vec3<rational>;
using mr = mat3<rational>;
using vi = vec3<long long>;

// vec3 and mat3
constexpr vi ex{1, 0, 0}, ey{0, 1, 0}, ez{0, 0, 1};
static_assert(cross(ex, ey) == ez && cross(ey, ez) == ex && cross(ez, ex) == ey, "right-handed: x × y = z");
static_assert(dot(vi{1, 2, 3}, vi{4, -5, 6}) == 12 && squared_norm(vi{2, 3, 6}) == 49, "dot and squared norm");
constexpr mat3<long long> m{{{1, 2, 3}, {0, 1, 4}, {5, 6, 0}}};
static_assert(m * ex == vi{1, 0, 5} && m(2, 1) == 6, "row-major, acting on column vectors: M e_x is the first column");
static_assert(determinant(m) == 1 && trace(m) == 2, "det and trace, by hand");
static_assert(transpose(transpose(m)) == m && determinant(transpose(m)) == determinant(m), "transpose");
static_assert((m * m) * vi{1, -1, 2} == m * (m * vi{1, -1, 2}), "(AB) v = A (B v)");
static_assert(m * mat3<long long>::identity() == m && mat3<long long>::identity() * m == m, "the identity matrix");
static_assert(determinant(m * transpose(m)) == determinant(m) * determinant(m), "det(AB) = det A det B");

// Rational unit quaternions, and non-unit ones
constexpr qr a{rational(3, 5), rational(4, 5), 0, 0};          // about x, cos(θ/2) = 3/5
constexpr qr b{rational(5, 13), 0, rational(12, 13), 0};       // about y
constexpr qr c{rational(1, 2), rational(1, 2), rational(1, 2), rational(1, 2)};  // 120° about (1,1,1)
constexpr qr g{1, 2, -2, rational(1, 3)};                       // not unit
constexpr std::array<qr, 5> units{{a, b, c, a * b, c * b * a}};
constexpr std::array<vr, 4> vectors{{{1, 0, 0}, {0, rational(-2, 7), 3}, {rational(1, 2), 5, -1}, {-4, 9, rational(11, 3)}}};

template<class F> constexpr bool for_all_units(F property) {
  for (const qr& p : units)
    for (const qr& q : units)
      if (!property(p, q)) return false;
  return true;
}

static_assert(rotate(c, vr{1, 0, 0}) == vr{0, 1, 0} && rotate(c, vr{0, 1, 0}) == vr{0, 0, 1},
              "120° about (1,1,1) takes x to y and y to z: an active, right-handed rotation");
static_assert(rotate(a, vr{0, 1, 0}) == vr{0, rational(-7, 25), rational(24, 25)}, "cos θ = 2(3/5)² − 1 = −7/25");

static_assert(for_all_units([](qr p, qr) { return to_matrix(p) == to_matrix(-p); }),
              "q and −q rotate every vector alike (their matrices are equal)");
static_assert(for_all_units([](qr p, qr) {
                const mr r = to_matrix(p);
                return r * vr{1, 0, 0} == rotate(p, vr{1, 0, 0}) && r * vr{0, 1, 0} == rotate(p, vr{0, 1, 0}) &&
                       r * vr{0, 0, 1} == rotate(p, vr{0, 0, 1});
              }),
              "to_matrix(q) agrees with rotate(q, v) on a basis, so on every vector (rotate is linear)");
static_assert(for_all_units([](qr p, qr q) { return to_matrix(p * q) == to_matrix(p) * to_matrix(q); }),
              "rotate(p q, v) = rotate(p, rotate(q, v)) for every v: the right factor acts first");
static_assert(for_all_units([](qr p, qr q) {
                for (const vr& v : vectors)
                  if (!(rotate(p * q, v) == rotate(p, rotate(q, v)))) return false;
                return true;
              }),
              "rotate(p q, v) = rotate(p, rotate(q, v)) on sample vectors, directly");
static_assert(for_all_units([](qr p, qr) {
                const mr r = to_matrix(p);
                return r * transpose(r) == mr::identity() && determinant(r) == 1;
              }),
              "to_matrix of a rational unit quaternion is orthogonal with determinant 1");
static_assert(for_all_units([](qr p, qr) { return sandwich_matrix(p) == to_matrix(p); }),
              "for a unit quaternion the sandwich q v q̄ is the rotation");
static_assert(for_all_units([](qr p, qr) {
                for (const vr& v : vectors)
                  if (!(squared_norm(rotate(p, v)) == squared_norm(v) && sandwich(p, v) == rotate(p, v))) return false;
                return true;
              }),
              "rotation preserves length exactly and equals the sandwich");
static_assert(for_all_units([](qr p, qr) {
                std::array<vr, 4> out{}, in_place = vectors;
                rotate(p, vectors, out);
                rotate(p, in_place, in_place);
                for (std::size_t i = 0; i < vectors.size(); ++i)
                  if (!(out[i] == rotate(p, vectors[i]) && in_place[i] == out[i])) return false;
                return true;
              }),
              "the batch rotate(q, in, out) is the rotations one at a time, also in place");

// Any non-zero quaternion, over a field
static_assert(sandwich_matrix(g) == to_matrix_exact(g) * squared_norm(g), "q v q̄ is |q|² times the rotation");
static_assert(vec(g * pure(vectors[2]) * conjugate(g)) == sandwich(g, vectors[2]), "sandwich is the vector part of q v q̄");
static_assert(rotate_exact(g, vectors[3]) == vec(g * pure(vectors[3]) * inverse(g)), "rotate_exact(q, v) = q v q⁻¹");
static_assert(to_matrix_exact(g) * vectors[1] == rotate_exact(g, vectors[1]), "the exact matrix agrees with the exact rotation");
static_assert(to_matrix_exact(g * 7) == to_matrix_exact(g) && to_matrix_exact(-g) == to_matrix_exact(g), "only q's direction matters");
static_assert(determinant(to_matrix_exact(g)) == 1 && to_matrix_exact(g) * transpose(to_matrix_exact(g)) == mr::identity(),
              "the exact matrix of a non-unit quaternion is a rotation");
static_assert(squared_norm(rotate_exact(g, vectors[3])) == squared_norm(vectors[3]), "and preserves length exactly");
static_assert(sandwich_matrix(quaternion<long long>{1, 2, 3, 4}) * vi{1, 1, 1} == sandwich(quaternion<long long>{1, 2, 3, 4}, vi{1, 1, 1}),
              "the sandwich is exact over the integers, a ring");

template<class T> concept exact_rotatable = requires(quaternion<T> q, vec3<T> v) { rotate_exact(q, v); to_matrix_exact(q); };
static_assert(!exact_rotatable<long long> && exact_rotatable<rational>, "q v q⁻¹ needs a field; q v q̄ only a ring");
}  // namespace
