// A program built with hamilton added by add_subdirectory: i * j == k, and rotating by the unit
// quaternion i turns the y axis to −y, exactly.
#include <hamilton.hpp>

int main() {
  using quaternion = hamilton::quaternion<int>;
  using vector = hamilton::vec3<int>;
  volatile int one = 1;  // keeps the checks run-time ones
  const quaternion i{0, one, 0, 0};
  const bool product = i * quaternion::j() == quaternion::k();
  const bool rotation = hamilton::rotate(i, vector{0, 1, 0}) == vector{0, -1, 0};
  return product && rotation ? 0 : 1;
}
