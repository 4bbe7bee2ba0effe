#include "sim/series_recorder.h"

#include <algorithm>
#include <cmath>

#include "base/curve.h"
#include "base/state_fields.h"
#include "observe/fabric.h"
#include "observe/interior_void_ratio.h"
#include "sim/cyclic_loading.h"
#include "sim/fluid_coupling.h"
#include "sim/membrane_load.h"
#include "specimen/measure.h"

namespace porebox {

SeriesRecorder::SeriesRecorder(const Scene& scene, SeriesWriter& series, const CyclicLoading* cyclic,
                               const MembraneLoad& membrane, double A0)
    : scene_(scene),
      series_(series),
      cyclic_(cyclic),
      membrane_(membrane),
      constant_volume_(scene.shear->method == ShearMethod::constant_volume),
      pore_pressure_(scene.fluid.has_value() || constant_volume_),
      A0_(A0) {}

bool SeriesRecorder::due(const StepContext& ctx) const {
  return ctx.axis >= s_.next_row || ctx.a.steps - s_.last_row_step >= scene_.output.series_every_steps;
}

void SeriesRecorder::on_observe(StepContext& ctx) {
  if (!due(ctx) && !ctx.last) return;
  const SeriesRow r = row(ctx);
  series_.row(r.values());
  keep(ctx, r);
}

// With cyclic loading the deviator includes the end caps' pull, and the row carries
// the cycles' columns.
SeriesRow SeriesRecorder::row(const StepContext& ctx) const {
  const Assembly& a = ctx.a;
  const DemWorld& w = *a.world;
  const PoreFluid* fluid = pore_fluid(ctx);
  const double A = ctx.m.area, H = ctx.m.height;
  const double s3 = ctx.sigma3, s1 = s3 + (cyclic_ ? cyclic_->deviator(ctx) : wall_deviator(a));
  const double u = mean_pore_pressure(ctx);
  SeriesRow r = series_layout(scene_);
  r.step = double(a.steps);
  r.time_s = a.time;
  r.axial_strain = ctx.strain;
  r.sigma1 = s1;
  r.sigma3 = s3;
  r.deviator = s1 - s3;
  r.pore_pressure = u;
  r.sigma1_eff = s1 - u;
  r.sigma3_eff = s3 - u;
  r.sin_phi = (r.sigma1_eff - r.sigma3_eff) / (r.sigma1_eff + r.sigma3_eff);
  r.void_ratio = void_ratio(a);
  r.void_ratio_interior = interior_void_ratio(a, 0.5 * (scene_.grains.diameter_min + scene_.grains.diameter_max));
  r.volumetric_strain = (A0_ - A) / A0_;
  r.contacts = double(w.contacts().size());
  r.coordination_number = coordination_number(a);
  r.unbalanced_force_ratio = w.unbalanced_ratio();
  r.width = A / H;
  r.height = H;
  r.top_wall_load = wall_load(w, a.top);
  r.bottom_wall_load = wall_load(w, a.bottom);
  const Fabric fabric = measure_fabric(w);
  r.fabric_anisotropy = fabric.orientation.a;
  r.fabric_direction = fabric.orientation.direction_deg;
  r.force_anisotropy = fabric.force.a;
  r.force_direction = fabric.force.direction_deg;
  // The grains' own stress (Love-Weber, compression positive): against the walls'
  // sigma1 and the cell's sigma3 it shows what the boundary adds (inertia, beads).
  double lw_xy = 0;
  love_weber_stress(a, r.sigma_xx_grains, r.sigma_yy_grains, lw_xy);
  r.sin_phi_contacts = (r.sigma_yy_grains - r.sigma_xx_grains) / (r.sigma_yy_grains + r.sigma_xx_grains);
  if (fluid) {
    r.fluid_balance_error = fluid->balance_error();
    r.cell_pressure = fluid->pressure();
    const FluidCoupling::Forces f = ctx.fluid->forces_on_solid(a, ctx.m.boundary, membrane_.bead_load(), ctx.cell_pressure);
    r.fluid_force_grains_x = f.grains_x;
    r.fluid_force_grains_y = f.grains_y;
    r.fluid_force_membrane_x = f.membrane_x;
    r.fluid_force_membrane_y = f.membrane_y;
    r.platens_lateral_force = w.force_x(a.top) + w.force_x(a.bottom);
  }
  if (cyclic_) {
    r.cycles = cyclic_->cycles(a.time);
    r.deviator_target = scene_.shear->cyclic->control == CyclicControl::stress ? cyclic_->deviator_target(a.time) : 0.0;
    r.mean_effective_stress = 0.5 * (r.sigma1_eff + r.sigma3_eff);
    r.ru = cyclic_->ru(u);
    r.ru_filtered = cyclic_->ru_filtered();
    r.double_amplitude_strain = cyclic_->double_amplitude();
    r.end_cap_pressure = cyclic_->end_cap_pressure();
    r.sigma3_eff0 = s3;
  }
  return r;
}

// What the summary keeps of a row, and the next row's place on the axis.
void SeriesRecorder::keep(const StepContext& ctx, const SeriesRow& r) {
  const double u = r.pore_pressure, strain = ctx.strain;
  if (constant_volume_) s_.area_error_max = std::max(s_.area_error_max, std::fabs(ctx.m.area - A0_) / A0_);
  s_.drift_max = std::max(s_.drift_max, std::fabs(lateral_drift(ctx.a)));
  if (pore_pressure_) {
    s_.u_max = std::max(s_.u_max, u);
    s_.u_min = std::min(s_.u_min, u);
    if (std::isnan(s_.strain_zero_u) && s_.u_prev > 0 && u <= 0) s_.strain_zero_u = strain;
    s_.u_prev = u;
  }
  s_.strain.push_back(strain);
  s_.sin_phi.push_back(r.sin_phi);
  s_.sin_phi_contacts.push_back(r.sin_phi_contacts);
  s_.deviator.push_back(r.deviator);
  s_.e.push_back(r.void_ratio);
  if (s_.strain.size() == 1) s_.e_interior0 = r.void_ratio_interior;
  s_.last_row_step = ctx.a.steps;
  if (cyclic_) {
    const double every = 1.0 / scene_.shear->cyclic->rows_per_cycle;
    while (s_.next_row <= cyclic_->cycles(ctx.a.time)) s_.next_row += every;
  } else {
    while (s_.next_row <= strain) s_.next_row += scene_.output.series_strain_interval;
  }
}

void SeriesRecorder::summarise(Summary& summary, double strain) const {
  if (!cyclic_) {
    // Peak of the curve smoothed over a centred window of kPeakWindow axial strain: the
    // wall force carries dynamic noise of a few percent, and a raw maximum would
    // measure the noise (the raw one is reported too).
    const Curve sin_phi{s_.strain, s_.sin_phi};
    const std::vector<double> smooth = sin_phi.smoothed(kPeakWindow).y;
    const auto peak = std::max_element(smooth.begin(), smooth.end()) - smooth.begin();
    summary.sin_phi_peak = smooth[peak];
    summary.sin_phi_peak_window = kPeakWindow;
    summary.sin_phi_peak_raw = sin_phi.max();
    summary.axial_strain_at_peak = s_.strain[peak];
    summary.sin_phi_at_1p6pct = sin_phi.at(0.016);
    // null when the test stops short of 10% (a shorter scene): not the end value in disguise.
    const bool reached_10pct = strain >= 0.10 - 1e-9;
    summary.sin_phi_at_10pct = reached_10pct ? sin_phi.at(0.10) : NAN;
    summary.sin_phi_final = s_.sin_phi.back();
    // The same from the skeleton's own contact stress, and both as plateau means over
    // 5-10% axial strain (a single strain's value is noise at 0.02-0.05).
    const Curve contacts{s_.strain, s_.sin_phi_contacts};
    summary.sin_phi_contacts_peak = contacts.smoothed(kPeakWindow).max();
    summary.sin_phi_contacts_at_1p6pct = contacts.at(0.016);
    summary.sin_phi_contacts_at_10pct = reached_10pct ? contacts.at(0.10) : NAN;
    summary.sin_phi_mean_5_10pct = reached_10pct ? sin_phi.mean(0.05, 0.10) : NAN;
    summary.sin_phi_contacts_mean_5_10pct = reached_10pct ? contacts.mean(0.05, 0.10) : NAN;
  }
  summary.deviator_peak_Pa = Curve{s_.strain, s_.deviator}.max();
  summary.void_ratio_min = Curve{s_.strain, s_.e}.min();
  summary.void_ratio_final = s_.e.back();
  summary.void_ratio_interior_initial = s_.e_interior0;
  if (pore_pressure_) {
    summary.pore_pressure_max_Pa = s_.u_max;
    summary.pore_pressure_min_Pa = s_.u_min;
    summary.axial_strain_at_zero_pore_pressure = s_.strain_zero_u;  // NaN: written as null
  }
  if (constant_volume_) summary.area_error_max = s_.area_error_max;
  summary.lateral_drift_max_m = s_.drift_max;
}

std::string SeriesRecorder::state() const { return encode_fields(s_); }

void SeriesRecorder::restore(const std::string& bytes, const std::string& file) {
  decode_fields(bytes, s_, file, "checkpoint (series)");
  const std::size_t n = s_.strain.size();
  if (s_.sin_phi.size() != n || s_.sin_phi_contacts.size() != n || s_.deviator.size() != n || s_.e.size() != n)
    throw StateFileError(file + ": corrupted checkpoint (series: curve columns of different lengths)");
}

}  // namespace porebox
