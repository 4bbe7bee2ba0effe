#pragma once
// What the studies and reproduce share when they decide a claim over realisations and
// write its numbers: the significance, a number or null (and degrees from sin phi, base/angles.h).
#include <algorithm>
#include <cmath>

#include "base/angles.h"
#include "scene/scene_fields.h"

namespace porebox {

// A margin counts as holding (or failing) when it is this many of its standard errors
// above (below) zero; between, the realisations cannot tell.
constexpr double kSignificance = 2.0;  // standard errors

// A JSON number, or null where the value is not finite (NaN: not reached, not measured).
inline json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace porebox
