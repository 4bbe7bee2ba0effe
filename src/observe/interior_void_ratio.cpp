#include "observe/interior_void_ratio.h"

#include <cmath>

#include "fluid/geometry_areas.h"
#include "specimen/measure.h"
#include "specimen/membrane.h"

namespace porebox {

double interior_void_ratio(const Assembly& a, double mean_diameter) {
  const DemWorld& w = *a.world;
  if (a.ring.empty() || a.bottom < 0 || a.top < 0) return NAN;
  double x_min = 0, x_max = 0;
  lateral_extent(w, a.ring, x_min, x_max);
  const double inset = kInteriorInsetDiameters * mean_diameter;
  const double y0 = w.position(a.bottom).y + 2.0 * a.ring.bead_radius + inset;  // the platens' inner faces, as
  const double y1 = w.position(a.top).y - 2.0 * a.ring.bead_radius - inset;     // specimen_height counts them
  const double x0 = x_min + inset, x1 = x_max - inset;
  if (!(x1 > x0 && y1 > y0)) return NAN;
  double solid = 0;
  for (int id : a.grains) {
    const Vec2 p = w.position(id);
    solid += disk_rectangle_area(p.x, p.y, w.radius(id), x0, y0, x1, y1);
  }
  const double area = (x1 - x0) * (y1 - y0);
  return solid > 0 ? (area - solid) / solid : NAN;
}

}  // namespace porebox
