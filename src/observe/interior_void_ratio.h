#pragma once
// The void ratio of an interior measurement region, as PFC's measurement circles give
// it: the part of the specimen kInteriorInsetDiameters mean grain diameters inside the
// membrane's inner polygon and the platens, e = (A - A_solid) / A_solid with the
// grains' exact areas in it. The specimen-wide e (measure.h) counts the water between
// the membrane's beads and the looser packing next to the boundary; the paper's Table 6
// does not say which it reports.
//
// The region follows the specimen's shape at every strain: a stack of strips one mean
// diameter high, each spanning the polygon's sides as they run within `inset` above and
// below it, less `inset` on each side, so every point of it lies inside the polygon and
// at least `inset` from its sides. A side is an edge of the polygon steeper than 45
// degrees; the ends, along the platens, are the strips' top and bottom limits.
#include <vector>

#include "engine/vec2.h"
#include "specimen/assembly.h"

namespace porebox {

constexpr double kInteriorInsetDiameters = 3.0;  // -, mean grain diameters

struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // m
  double area() const { return (x1 - x0) * (y1 - y0); }
};

// The region inside the polygon `boundary` (the membrane's inner points, either
// orientation) between heights y0 and y1, as strips of height about `strip` (empty
// strips left out), m.
std::vector<Rect> interior_region(const std::vector<Vec2>& boundary, double y0, double y1, double inset,
                                  double strip);

struct Disk {
  double x = 0, y = 0, r = 0;  // m
};
// Area of the disks inside a stack of strips of equal height from y0 (interior_region's),
// m^2: exact, each disk against the strips it reaches.
double solid_area_in(const std::vector<Rect>& strips, const std::vector<Disk>& disks);

// The region of an assembly: between the platens' inner faces less the bead layers (as
// specimen_height counts them), `inset` = kInteriorInsetDiameters mean diameters, strips
// one mean diameter high, inside this step's inner points q.
std::vector<Rect> interior_region(const Assembly& a, const std::vector<Vec2>& q, double mean_diameter);
std::vector<Disk> grain_disks(const Assembly& a);

// NaN when the specimen is too small for the inset (no region left).
double interior_void_ratio(const Assembly& a, const std::vector<Vec2>& q, double mean_diameter);

}  // namespace porebox
