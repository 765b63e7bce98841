// firmware/tests/dadd_hook.hpp: the same-bits programs link with -Wl,--wrap=__aeabi_dadd (and
// dsub, drsub), so every software double addition they make goes through dadd_hook.cpp, which
// counts the additions that fall where libgcc's ARMv7-M __aeabi_dadd rounds toward −∞
// (soft_double::libgcc_v7m_rounds_down) and, when asked, adds differently: `platform` calls
// libgcc (the default), `correct` returns the correctly rounded sum, `model` what
// soft_double::libgcc_v7m_sum says this target's libgcc returns (the correct sum where the
// target does not link the ARMv7-M code). Double additions on the M7's FPU do not come here.
#pragma once

namespace dadd_hook {
enum class mode : unsigned char { platform, correct, model };
// volatile: GCC takes the __aeabi_* helpers for functions that touch no memory
extern volatile mode current;
extern volatile unsigned hits;  // additions where the ARMv7-M libgcc rounds toward −∞, since the last reset
}  // namespace dadd_hook
