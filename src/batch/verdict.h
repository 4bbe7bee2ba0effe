#pragma once
// What the studies and reproduce share when they decide a claim over realisations and
// write its numbers: the significance, degrees from sin phi, a number or null.
#include <algorithm>
#include <cmath>

#include "base/constants.h"
#include "scene/scene_fields.h"

namespace porebox {

// A margin counts as holding (or failing) when it is this many of its standard errors
// above (below) zero; between, the realisations cannot tell.
constexpr double kSignificance = 2.0;  // standard errors

// The friction angle of a mobilised sin phi.
inline double degrees_of_sin(double sin_phi) {  // deg
  return std::asin(std::clamp(sin_phi, -1.0, 1.0)) * 180.0 / kPi;
}

// A JSON number, or null where the value is not finite (NaN: not reached, not measured).
inline json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace porebox
