#pragma once
// series.csv during shear, observe: a row every output.series_strain_interval of axial
// strain (a cyclic test: every 1 / rows_per_cycle of a cycle), every
// output.series_every_steps steps and at the last step, at this step's positions and
// forces; and what the summary keeps of the rows: the curves' peaks, plateaus and
// extremes, the critical state, the pore pressure's extremes, the drift and the area
// error.
#include <cstdint>
#include <vector>

#include "base/output_files.h"
#include "observe/series_row.h"
#include "observe/summary.h"
#include "sim/part.h"

namespace porebox {

class SeriesRecorder : public Part {
 public:
  // A0: the area at the start of shear, m^2. A cyclic test's rows carry the deviator
  // and the columns of ctx.cycle.
  SeriesRecorder(const Scene& scene, SeriesWriter& series, double A0);
  const char* name() const override { return "series"; }
  unsigned hooks() const override { return observe; }
  bool needs_records(const StepContext& ctx) const override { return due(ctx); }
  void on_observe(StepContext& ctx) override;
  bool has_state() const override { return true; }
  std::string state() const override;
  void restore(const std::string& bytes, const std::string& file) override;

  // The curves' results: peaks, values at 1.6% and 10%, plateaus, extremes; monotonic,
  // the critical state, the undrained response and the dilatancy (at the context's
  // final strain, against its sigma3', the consolidation's).
  void summarise(const StepContext& ctx, Summary& s) const override;
  double void_ratio_interior_initial() const { return s_.e_interior0; }
  // The row this step's state makes (what on_observe writes when a row is due).
  SeriesRow row(const StepContext& ctx) const;

 private:
  struct State {
    double next_row = 0;           // -, the axis value of the next row
    std::int64_t last_row_step = -1;
    double u_max = -INFINITY, u_min = INFINITY;  // Pa, at the rows
    double strain_zero_u = NAN;    // -, where u first fell through zero
    double u_prev = 0;             // Pa, at the last row
    double area_error_max = 0;     // -, constant volume: largest |A - A0| / A0 at a row
    double drift_max = 0;          // m, largest |grains' centroid x - bottom wall x| at a row
    double e_interior0 = NAN;      // -, the interior region's void ratio at the first row
    std::vector<double> strain, sin_phi, sin_phi_contacts, deviator, e;  // the curves so far
    std::vector<double> p, p_contacts, e_interior;  // Pa: p', the grains' mean stress; -
    std::vector<double> sliding, rolling_cap;       // -, with output.contact_mobilisation
    template <class V>
    void fields(V& v) {
      v("next_row", next_row);
      v("last_row_step", last_row_step);
      v("u_max", u_max);
      v("u_min", u_min);
      v("strain_zero_u", strain_zero_u);
      v("u_prev", u_prev);
      v("area_error_max", area_error_max);
      v("drift_max", drift_max);
      v("e_interior0", e_interior0);
      v("strain", strain);
      v("sin_phi", sin_phi);
      v("sin_phi_contacts", sin_phi_contacts);
      v("deviator", deviator);
      v("e", e);
      v("p", p);
      v("p_contacts", p_contacts);
      v("e_interior", e_interior);
      v("sliding", sliding);
      v("rolling_cap", rolling_cap);
    }
  };
  bool due(const StepContext& ctx) const;
  void summarise_sin_phi(Summary& s, double strain_final, double sigma3) const;
  void summarise_state(Summary& s, double sigma3) const;
  void keep(const StepContext& ctx, const SeriesRow& r);

  const Scene& scene_;
  SeriesWriter& series_;
  bool cyclic_;
  bool constant_volume_, pore_pressure_;  // u from the servo; u recorded (fluid or constant volume)
  double A0_;
  State s_;
};

}  // namespace porebox
