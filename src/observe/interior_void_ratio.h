#pragma once
// The void ratio of an interior measurement region, as PFC's measurement circles give
// it: a rectangle kInteriorInsetDiameters mean grain diameters inside the beads' inner
// edges and the platens, e = (A - A_solid) / A_solid with the grains' exact areas in
// it. The specimen-wide e (measure.h) counts the water between the membrane's beads
// and the looser packing next to the boundary; the paper's Table 6 does not say which
// it reports.
#include "specimen/assembly.h"

namespace porebox {

constexpr double kInteriorInsetDiameters = 3.0;  // -, mean grain diameters

// NaN when the specimen is too small for the inset (no region left).
double interior_void_ratio(const Assembly& a, double mean_diameter);

}  // namespace porebox
