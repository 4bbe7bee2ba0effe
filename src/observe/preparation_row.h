#pragma once
// One row of preparation.csv, a row every few hundred steps of generation and
// consolidation: each column's name and value side by side, once
// (PreparationRow::fields), for the header, the rows, the live measures and
// docs/outputs.md. Stresses compression positive, Pa.
#include <string>
#include <vector>

#include "observe/summary.h"

namespace porebox {

struct PreparationRow {
  double stage = 0;            // 0 generation, 1 consolidation
  double step = 0;             // steps of the stage
  double time_s = 0;           // s of the stage
  double void_ratio = 0;       // -
  double sigma_x = 0, sigma_y = 0;   // Pa
  double unbalanced_force_ratio = 0;  // -
  double contacts = 0;         // touching pairs
  double grain_friction = 0;   // -, the stage's grain-grain mu

  template <class F>
  void fields(F&& f) const {
    f("stage", stage, "-", "0 generation (the box's walls close in), 1 consolidation (the membrane at sigma3)");
    f("step", step, "-", "steps of this stage so far");
    f("time_s", time_s, "s", "simulated time of this stage");
    f("void_ratio", void_ratio, "-", "of the box (generation) or the specimen inside the membrane (consolidation)");
    f("sigma_x_Pa", sigma_x, "Pa", "lateral stress: the side walls' (generation, or consolidation between four walls) or the cell pressure (consolidation in a membrane)");
    f("sigma_y_Pa", sigma_y, "Pa", "axial stress: the top and bottom walls' mean load over the width");
    f("unbalanced_force_ratio", unbalanced_force_ratio, "-", "mean unbalanced force over mean contact force");
    f("contacts", contacts, "-", "touching pairs");
    f("grain_friction", grain_friction, "-", "the stage's grain-grain friction mu (generation.friction, consolidation.friction)");
  }
  std::vector<double> values() const {
    std::vector<double> v;
    fields([&](const char*, double x, const char*, const char*) { v.push_back(x); });
    return v;
  }
  static std::vector<std::string> columns() {
    std::vector<std::string> names;
    PreparationRow().fields([&](const char* n, double, const char*, const char*) { names.push_back(n); });
    return names;
  }
  static std::vector<OutputKey> keys() { return row_keys<PreparationRow>("number"); }
};

}  // namespace porebox
