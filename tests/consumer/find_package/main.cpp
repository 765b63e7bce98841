// A program that uses the installed hamilton: returns 0 if i * j == k, in Hamilton's convention.
#include <hamilton.hpp>

int main() {
  using quaternion = hamilton::quaternion<int>;
  constexpr quaternion i = quaternion::i(), j = quaternion::j(), k = quaternion::k();
  static_assert(i * j == k, "Hamilton's product, at compile time");
  volatile int one = 1;  // keeps the check below a run-time one
  const quaternion i_at_run_time{0, one, 0, 0};
  return i_at_run_time * j == k && j * i_at_run_time == -k ? 0 : 1;
}
