#pragma once
// Friction angles from the sines the measures give.
#include <algorithm>
#include <cmath>

#include "base/constants.h"

namespace porebox {

// deg, the angle of a mobilised sin phi (clamped to [-1, 1]).
inline double degrees_of_sin(double sin_phi) { return std::asin(std::clamp(sin_phi, -1.0, 1.0)) * 180.0 / kPi; }

}  // namespace porebox
