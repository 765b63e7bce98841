// tests/contracts/modes.cpp: one violated precondition, run in the mode this program was built
// with (tests/contracts.cmake builds it once a mode, and run_mode.cmake checks what each one
// does: message, exit, result). The default handler is installed; the program prints the result
// of the call when it returns.
#include <cstdio>
#include <cstring>

#include <hamilton.hpp>

int main(int argc, char** argv) {
  using hamilton::quaternion;
  using hamilton::vec3;
  const char* which = argc > 1 ? argv[1] : "rotate";
  volatile double scale = 1.5;  // not known at compile time
  if (std::strcmp(which, "rotate") == 0) {
    const vec3<double> v = hamilton::rotate(quaternion<double>{scale, 0, 0, 0}, vec3<double>{1, 0, 0});
    std::printf("returned %g %g %g\n", v.x, v.y, v.z);
  } else if (std::strcmp(which, "inverse") == 0) {
    const quaternion<double> r = hamilton::inverse(quaternion<double>{scale - 1.5, 0, 0, 0});
    std::printf("returned %g %g %g %g\n", r.w, r.x, r.y, r.z);
  } else if (std::strcmp(which, "rational") == 0) {
    const hamilton::rational r = hamilton::rational(INT64_MAX) + hamilton::rational(int(scale));
    std::printf("returned %lld/%lld\n", static_cast<long long>(r.numerator()), static_cast<long long>(r.denominator()));
  }
  return 0;
}
