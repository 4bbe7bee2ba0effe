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
  r.mobilisation = scene.output.contact_mobilisation;
  return r;
}

std::vector<std::string> series_columns(const Scene& scene) {
  std::vector<std::string> names;
  series_layout(scene).fields([&](const std::string& name, double, const char*, const char*) { names.push_back(name); });
  return names;
}

std::vector<OutputKey> series_keys() {
  SeriesRow r;
  r.fluid = r.cyclic = r.mobilisation = true;
  r.cells_x = r.cells_y = 1;
  std::vector<OutputKey> keys;
  r.fields([&](std::string name, double, const char* unit, const char* meaning) {
    const auto cell = name.find("_r0_c0");
    if (cell != std::string::npos) name.replace(cell, 6, "_r{j}_c{i}");
    keys.push_back({name, "number", unit, meaning});
  });
  return keys;
}

}  // namespace porebox
