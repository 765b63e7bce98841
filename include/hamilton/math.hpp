// hamilton/math.hpp: hamilton::math, constexpr elementary functions for float and double that
// compute the same bits at compile time and at run time. Layer 3.
#pragma once

#include "math/exp_log.hpp"
#include "math/hypot.hpp"
#include "math/inverse_trig.hpp"
#include "math/sqrt.hpp"
#include "math/trig.hpp"
