// tests/contracts/throwing_handler.cpp: built in ENFORCE mode with exceptions on, a handler that
// throws turns each violated precondition into an exception a test can catch: once per call,
// with the function's message and the offending value; valid calls throw nothing.
#include <stdexcept>
#include <string>

#include <catch2/catch.hpp>

#include <hamilton.hpp>

static_assert(HAMILTON_CONTRACT_MODE == HAMILTON_CONTRACT_ENFORCE, "this test is built in ENFORCE mode");

namespace {
using hamilton::quaternion;
using hamilton::vec3;

int calls = 0;
struct violation : std::runtime_error {
  std::string value_name;
  double value;
  violation(const hamilton::precondition_violation& v)
      : std::runtime_error(v.message), value_name(v.value_name ? v.value_name : ""), value(v.value) {}
};
void throwing_handler(const hamilton::precondition_violation& v) {
  ++calls;
  throw violation(v);
}
struct install_throwing_handler {
  hamilton::precondition_handler previous = hamilton::set_precondition_handler(&throwing_handler);
  install_throwing_handler() { calls = 0; }
  ~install_throwing_handler() { hamilton::set_precondition_handler(previous); }
};
}  // namespace

TEST_CASE("a throwing handler: rotate of a non-unit quaternion throws once, naming the function and |q|^2") {
  install_throwing_handler guard;
  try {
    (void)hamilton::rotate(quaternion<double>{1.5, 0, 0, 0}, vec3<double>{1, 0, 0});
    FAIL("rotate returned");
  } catch (const violation& v) {
    CHECK(std::string(v.what()) == "rotate: q is not a unit quaternion");
    CHECK(v.value_name == "|q|^2");
    CHECK(v.value == 2.25);
  }
  CHECK(calls == 1);
}

TEST_CASE("a throwing handler: inverse, division and normalize of zero, and pow(int quaternion, -1), throw once each") {
  install_throwing_handler guard;
  CHECK_THROWS_WITH(hamilton::inverse(quaternion<double>{}), "inverse: the quaternion is zero");
  CHECK_THROWS_WITH(quaternion<double>::one() / quaternion<double>{}, "operator/: the quaternion divisor is zero");
  CHECK_THROWS_WITH(hamilton::normalize(quaternion<float>{}), "normalize: the quaternion is zero");
  CHECK_THROWS_WITH(hamilton::pow(quaternion<int>{1, 1, 0, 0}, -1), Catch::Contains("pow: a negative exponent"));
  CHECK_THROWS_WITH(hamilton::rational(1) / hamilton::rational(0), "rational: division by zero");
  CHECK(calls == 5);
}

TEST_CASE("a throwing handler: valid calls throw nothing") {
  install_throwing_handler guard;
  const quaternion<double> q = hamilton::normalize(quaternion<double>{1, 2, 3, 4});
  CHECK_NOTHROW(hamilton::rotate(q, vec3<double>{1, 0, 0}));
  CHECK_NOTHROW(hamilton::inverse(q));
  CHECK_NOTHROW(hamilton::slerp(q, quaternion<double>::one(), 0.5));
  CHECK_NOTHROW(hamilton::pow(q, -3));
  CHECK(calls == 0);
}
