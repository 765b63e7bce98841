// tests/multiprecision.cpp: a multiprecision floating type is treated as floating, not exact:
// is_exact_scalar comes from numeric_limits<T>::is_exact, which Boost.Multiprecision
// specializes. The oracle: the same operations in double, and the definitions (|q|² within the
// floating tolerance; q q⁻¹ = 1 within a few of the type's eps).
#include <boost/multiprecision/cpp_bin_float.hpp>

#include <catch2/catch.hpp>

#include <hamilton/quaternion.hpp>
#include <hamilton/rational.hpp>
#include <hamilton/rotation.hpp>

#include "support/precondition_counter.hpp"

namespace {
using quad = boost::multiprecision::cpp_bin_float_quad;
using hamilton::quaternion;
using hamilton::vec3;
static_assert(hamilton::field_scalar<quad>, "cpp_bin_float_quad is a field scalar");
static_assert(!hamilton::is_exact_scalar<quad>, "cpp_bin_float_quad is not exact: numeric_limits says so");
static_assert(hamilton::is_exact_scalar<hamilton::rational> && !hamilton::is_exact_scalar<double>, "and the others");
}  // namespace

TEST_CASE("rotate of a correctly rounded unit quaternion in cpp_bin_float_quad passes its precondition and matches double") {
  hamilton_test::precondition_counter counter;
  const quad h = boost::multiprecision::sqrt(quad(2)) / 2;  // cos 45°, rounded: |q|² is not exactly 1
  const quaternion<quad> q{h, quad(0), quad(0), h};       // 90° about z
  CHECK(squared_norm(q) != quad(1));
  const vec3<quad> v = hamilton::rotate(q, vec3<quad>{quad(1), quad(0), quad(0)});
  CHECK(counter.count() == 0);
  CHECK(boost::multiprecision::abs(v.x) < 1e-30);
  CHECK(boost::multiprecision::abs(v.y - 1) < 1e-30);
  const vec3<double> d = hamilton::rotate(quaternion<double>{0.7071067811865476, 0, 0, 0.7071067811865476}, vec3<double>{1, 0, 0});
  CHECK(std::abs(double(v.y) - d.y) < 1e-15);
}

TEST_CASE("inverse and division in cpp_bin_float_quad take the plain formula and are accurate") {
  const quaternion<quad> q{quad(1), quad(2), quad(3), quad(4)};
  const quaternion<quad> one = q * hamilton::inverse(q);
  const quad e = std::numeric_limits<quad>::epsilon();
  CHECK(boost::multiprecision::abs(one.w - 1) < 4 * e);
  CHECK(boost::multiprecision::abs(one.x) < 4 * e);
  const quaternion<quad> r = (q / quaternion<quad>{quad(5), quad(6), quad(0), quad(0)}) * quaternion<quad>{quad(5), quad(6), quad(0), quad(0)};
  CHECK(boost::multiprecision::abs(r.z - 4) < 16 * e);
}
