// The Catch2 main of the same-bits tests as a user builds them: it says what the program was
// built for, and skips (exit 77) a program built for fused multiply-add on a processor without it.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <cstdio>

extern const char* const same_bits_target;  // target.cpp, compiled with the tests' flags
extern const bool same_bits_fma;

int main(int argc, char** argv) {
  std::printf("same bits, built for %s\n", same_bits_target);
#if defined(__x86_64__) || defined(__i386__)
  if (same_bits_fma && !__builtin_cpu_supports("fma")) {
    std::printf("SKIPPED: built for FMA, and this processor has none\n");
    return 77;
  }
#endif
  return Catch::Session().run(argc, argv);
}
