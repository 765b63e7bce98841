// hamilton.hpp: the umbrella header for the core (layers 1-8); adapters are included apart.
#pragma once

#include "hamilton/axis_angle.hpp"
#include "hamilton/complex.hpp"
#include "hamilton/concepts.hpp"
#include "hamilton/config.hpp"
#include "hamilton/constructions.hpp"
#include "hamilton/euler.hpp"
#include "hamilton/from_matrix.hpp"
#include "hamilton/functions.hpp"
#include "hamilton/interpolation.hpp"
#include "hamilton/math.hpp"
#include "hamilton/matrix.hpp"
#include "hamilton/quaternion.hpp"
#include "hamilton/rational.hpp"
#include "hamilton/rotation.hpp"
#include "hamilton/rotation_vector.hpp"
#include "hamilton/vector.hpp"
