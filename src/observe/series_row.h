#pragma once
// One row of series.csv: each column's name and value written side by side, once
// (SeriesRow::fields), so the header and the rows cannot drift apart. Stresses are
// per unit thickness, compression positive, Pa.
#include <string>
#include <vector>

#include "scene/scene.h"

namespace porebox {

struct SeriesRow {
  double step = 0, time_s = 0, axial_strain = 0;
  double sigma1 = 0, sigma3 = 0, deviator = 0, pore_pressure = 0;  // Pa (boundary, u)
  double sigma1_eff = 0, sigma3_eff = 0, sin_phi = 0;              // Pa, Pa, -
  double void_ratio = 0, volumetric_strain = 0;                    // -
  double void_ratio_interior = 0;  // - (observe/interior_void_ratio.h)
  double contacts = 0, coordination_number = 0, unbalanced_force_ratio = 0;
  double width = 0, height = 0;                                    // m
  double top_wall_load = 0, bottom_wall_load = 0;                  // N per metre
  double fabric_anisotropy = 0, fabric_direction = 0;              // -, deg
  double force_anisotropy = 0, force_direction = 0;                // -, deg
  double sigma_xx_grains = 0, sigma_yy_grains = 0;                 // Pa (Love-Weber)
  double sin_phi_contacts = 0;  // (syy - sxx) / (syy + sxx) of the grains' contact stress, -
  // With a pore fluid:
  bool fluid = false;
  double fluid_balance_error = 0;   // -
  // The fluid's forces on the solid, N per metre: on the grains, the pore push on the
  // membrane, their sum, and the platens' lateral load (what holds the solid sideways).
  double fluid_force_grains_x = 0, fluid_force_grains_y = 0;
  double fluid_force_membrane_x = 0, fluid_force_membrane_y = 0;
  double platens_lateral_force = 0;
  int cells_x = 0, cells_y = 0;
  std::vector<double> cell_pressure;  // Pa, row-major from the bottom
  // With cyclic loading (after the cells, so their columns keep their places):
  bool cyclic = false;
  double cycles = 0;                  // -, f t
  double deviator_target = 0;         // Pa (stress control; 0 under strain control)
  double mean_effective_stress = 0;   // p' = (sigma1' + sigma3') / 2, Pa
  double ru = 0;                      // - du / sigma3' (mean pore pressure)
  double ru_filtered = 0;             // -, averaged over 1% of a period (the criterion's)
  double double_amplitude_strain = 0;  // -, max - min axial strain in this cycle so far
  double end_cap_pressure = 0;        // Pa, the end caps' pull (<= 0)
  double sigma3_eff0 = 0;             // Pa, for the cells' ru

  // f(column name, value) for every column, in order.
  template <class F>
  void fields(F&& f) const {
    f("step", step);
    f("time_s", time_s);
    f("axial_strain", axial_strain);
    f("sigma1_Pa", sigma1);
    f("sigma3_Pa", sigma3);
    f("deviator_Pa", deviator);
    f("pore_pressure_Pa", pore_pressure);
    f("sigma1_eff_Pa", sigma1_eff);
    f("sigma3_eff_Pa", sigma3_eff);
    f("sin_phi", sin_phi);
    f("void_ratio", void_ratio);
    f("volumetric_strain", volumetric_strain);
    f("void_ratio_interior", void_ratio_interior);
    f("contacts", contacts);
    f("coordination_number", coordination_number);
    f("unbalanced_force_ratio", unbalanced_force_ratio);
    f("width_m", width);
    f("height_m", height);
    f("top_wall_load_N", top_wall_load);
    f("bottom_wall_load_N", bottom_wall_load);
    f("fabric_anisotropy", fabric_anisotropy);
    f("fabric_direction_deg", fabric_direction);
    f("force_anisotropy", force_anisotropy);
    f("force_direction_deg", force_direction);
    f("sigma_xx_grains_Pa", sigma_xx_grains);
    f("sigma_yy_grains_Pa", sigma_yy_grains);
    f("sin_phi_contacts", sin_phi_contacts);
    if (fluid) fluid_fields(f);
    if (cyclic) cyclic_fields(f);
  }
  template <class F>
  void fluid_fields(F&& f) const {
    f("fluid_balance_rel_error", fluid_balance_error);
    f("fluid_force_grains_x_N", fluid_force_grains_x);
    f("fluid_force_grains_y_N", fluid_force_grains_y);
    f("fluid_force_membrane_x_N", fluid_force_membrane_x);
    f("fluid_force_membrane_y_N", fluid_force_membrane_y);
    f("fluid_force_net_x_N", fluid_force_grains_x + fluid_force_membrane_x);
    f("fluid_force_net_y_N", fluid_force_grains_y + fluid_force_membrane_y);
    f("platens_lateral_force_N", platens_lateral_force);
    for (int j = 0; j < cells_y; ++j)
      for (int i = 0; i < cells_x; ++i) {
        const std::size_t c = std::size_t(j) * std::size_t(cells_x) + std::size_t(i);
        f("u_r" + std::to_string(j) + "_c" + std::to_string(i) + "_Pa", c < cell_pressure.size() ? cell_pressure[c] : 0.0);
      }
  }
  template <class F>
  void cyclic_fields(F&& f) const {
    f("cycles", cycles);
    f("deviator_target_Pa", deviator_target);
    f("mean_effective_stress_Pa", mean_effective_stress);
    f("ru", ru);
    f("ru_filtered", ru_filtered);
    f("double_amplitude_strain", double_amplitude_strain);
    f("end_cap_pressure_Pa", end_cap_pressure);
    for (int j = 0; j < cells_y; ++j)
      for (int i = 0; i < cells_x; ++i) {
        const std::size_t c = std::size_t(j) * std::size_t(cells_x) + std::size_t(i);
        f("ru_r" + std::to_string(j) + "_c" + std::to_string(i),
          c < cell_pressure.size() && sigma3_eff0 > 0 ? cell_pressure[c] / sigma3_eff0 : 0.0);
      }
  }
  std::vector<double> values() const {
    std::vector<double> v;
    fields([&](const std::string&, double x) { v.push_back(x); });
    return v;
  }
};

// The rows a scene's shear writes, without values: for the header.
SeriesRow series_layout(const Scene& scene);
std::vector<std::string> series_columns(const Scene& scene);

}  // namespace porebox
