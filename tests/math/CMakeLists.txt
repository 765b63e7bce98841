# hamilton::math and the rotations at run time equal them at compile time, bit for bit: one
# Catch2 test case a function and type (registered one by one with ctest as math.same_bits.*).
# tests/consumer/same_bits builds the same files as a user would (the installed package,
# -march=native) and cross-compiled for AArch64: every same_bits_*.cpp here is one of them.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(hamilton_math_same_bits
  same_bits_harness.cpp same_bits_sqrt_hypot.cpp same_bits_trig.cpp same_bits_inverse_trig.cpp same_bits_exp_log.cpp
  same_bits_rotation.cpp)
target_link_libraries(hamilton_math_same_bits PRIVATE hamilton::hamilton hamilton_project_options Catch2::Catch2WithMain)
catch_discover_tests(hamilton_math_same_bits TEST_PREFIX "math.same_bits.")
