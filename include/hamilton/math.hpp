// hamilton/math.hpp: hamilton::math, constexpr elementary functions for float and double that
// compute the same bits at compile time and at run time. Layer 3.
#pragma once

#include "math/sqrt.hpp"
