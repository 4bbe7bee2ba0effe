#include "observe/series_row.h"

namespace porebox {

SeriesRow series_layout(const Scene& scene) {
  SeriesRow r;
  if (scene.fluid) {
    r.fluid = true;
    r.cells_x = scene.fluid->cells_x;
    r.cells_y = scene.fluid->cells_y;
  }
  r.cyclic = scene.shear && scene.shear->cyclic;
  return r;
}

std::vector<std::string> series_columns(const Scene& scene) {
  std::vector<std::string> names;
  series_layout(scene).fields([&](const std::string& name, double) { names.push_back(name); });
  return names;
}

}  // namespace porebox
