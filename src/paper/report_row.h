#pragma once
// One test's row of report.json (`tests`), from its summary in the report's units: each
// key with its value, unit and meaning once (ReportRow::fields), for writing the row
// and for docs/outputs.md. NaN is written as null.
#include <cmath>
#include <vector>

#include "observe/summary.h"

namespace porebox {

struct ReportRow {
  double particles = NAN;           // -
  double sigma3 = NAN;              // kPa
  double friction = NAN;            // -
  double sin_phi_peak = NAN;        // -
  double sin_phi_at_1p6pct = NAN;   // -
  double sin_phi_at_10pct = NAN;    // -
  double phi_peak = NAN;            // deg
  double phi_at_1p6pct = NAN;       // deg
  double phi_at_10pct = NAN;        // deg
  double deviator_peak = NAN;       // kPa
  double pore_pressure_max = NAN;   // kPa
  double pore_pressure_min = NAN;   // kPa
  double void_ratio_initial = NAN;  // -
  double void_ratio_min = NAN;      // -
  double void_ratio_final = NAN;    // -
  double axial_strain_final = NAN;  // -
  double wall_time = NAN;           // s

  template <class F>
  void fields(F&& f) const {
    f("particles", particles, "-", "grains and membrane beads");
    f("sigma3_kPa", sigma3, "kPa", "the confining stress sigma3'");
    f("friction", friction, "-", "the grains' sliding friction mu in shear");
    f("sin_phi_peak", sin_phi_peak, "-", "sin phi' at the peak of the smoothed curve (by the boundary)");
    f("sin_phi_at_1p6pct", sin_phi_at_1p6pct, "-", "sin phi' at 1.6% axial strain");
    f("sin_phi_at_10pct", sin_phi_at_10pct, "-", "sin phi' at 10% axial strain, or at the end of a shorter (quick) test");
    f("phi_peak_deg", phi_peak, "deg", "phi' at the peak");
    f("phi_at_1p6pct_deg", phi_at_1p6pct, "deg", "phi' at 1.6%");
    f("phi_at_10pct_deg", phi_at_10pct, "deg", "phi' at 10% (or the end)");
    f("deviator_peak_kPa", deviator_peak, "kPa", "the largest deviator q = sigma1 - sigma3");
    f("pore_pressure_max_kPa", pore_pressure_max, "kPa", "the largest mean pore pressure u (test 8: sigma3 - sigma3')");
    f("pore_pressure_min_kPa", pore_pressure_min, "kPa", "the least mean pore pressure u");
    f("void_ratio_initial", void_ratio_initial, "-", "e at the start of shear");
    f("void_ratio_min", void_ratio_min, "-", "the least e in shear");
    f("void_ratio_final", void_ratio_final, "-", "e at the end");
    f("axial_strain_final", axial_strain_final, "-", "axial strain at the end");
    f("wall_time_s", wall_time, "s", "the run's wall time");
  }
  static std::vector<OutputKey> keys() { return row_keys<ReportRow>("number or null"); }
};

}  // namespace porebox
