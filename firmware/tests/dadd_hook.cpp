// firmware/tests/dadd_hook.cpp: see dadd_hook.hpp. The helpers take and return the doubles' bits
// in r0:r1 and r2:r3 (the __aeabi_* base-standard calling convention, on a hard-float target too)
#include "dadd_hook.hpp"

#include <cstdint>

#include "soft_double_add.hpp"

namespace dadd_hook {
volatile mode current = mode::platform;
volatile unsigned hits = 0;
}  // namespace dadd_hook

using bits = std::uint64_t;
extern "C" {
bits __real___aeabi_dadd(bits, bits);
bits __real___aeabi_dsub(bits, bits);
bits __real___aeabi_drsub(bits, bits);
bits __wrap___aeabi_dadd(bits, bits);
bits __wrap___aeabi_dsub(bits, bits);
bits __wrap___aeabi_drsub(bits, bits);
}

namespace {
// a + b, where `real` is the libgcc call for the same operation
template<class Real> bits hooked(bits a, bits b, Real real) {
  using namespace soft_double;
  if (!finite(a) || !finite(b)) return real();  // inf and NaN (and their payloads): libgcc's own
  if (libgcc_v7m_rounds_down(a, b)) dadd_hook::hits = dadd_hook::hits + 1;
  switch (dadd_hook::current) {
    case dadd_hook::mode::correct:
      return correct_sum(a, b);
    case dadd_hook::mode::model:
      return target_has_v7m_libgcc_dadd ? libgcc_v7m_sum(a, b) : correct_sum(a, b);
    default:
      return real();
  }
}
}  // namespace

bits __wrap___aeabi_dadd(bits a, bits b) {
  return hooked(a, b, [&] { return __real___aeabi_dadd(a, b); });
}
bits __wrap___aeabi_dsub(bits a, bits b) {  // a − b
  return hooked(a, b ^ soft_double::sign_bit, [&] { return __real___aeabi_dsub(a, b); });
}
bits __wrap___aeabi_drsub(bits a, bits b) {  // b − a
  return hooked(b, a ^ soft_double::sign_bit, [&] { return __real___aeabi_drsub(a, b); });
}
