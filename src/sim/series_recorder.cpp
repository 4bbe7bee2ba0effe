#include "sim/series_recorder.h"

#include <algorithm>
#include <cmath>

#include "base/curve.h"
#include "base/state_fields.h"
#include "observe/critical_state.h"
#include "observe/dilatancy.h"
#include "observe/fabric.h"
#include "observe/interior_void_ratio.h"
#include "observe/undrained_response.h"
#include "sim/fluid_coupling.h"
#include "specimen/measure.h"

namespace porebox {

SeriesRecorder::SeriesRecorder(const Scene& scene, SeriesWriter& series, double A0)
    : scene_(scene),
      series_(series),
      cyclic_(scene.shear && scene.shear->cyclic),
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
  const double u = mean_pore_pressure(ctx);
  // Between four walls both stresses are the walls' (the platens' load over W is then
  // sigma1' itself, no cell pressure on them); with a membrane sigma3 is the cell's.
  const bool walls = !std::isnan(ctx.lateral_stress);
  const double s3 = walls ? ctx.lateral_stress + u : ctx.sigma3;
  const double s1 = walls ? wall_deviator(a) + u : s3 + (ctx.cycle ? ctx.cycle->deviator : wall_deviator(a));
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
  r.void_ratio_interior =
      interior_void_ratio(a, ctx.m.boundary, 0.5 * (scene_.grains.diameter_min + scene_.grains.diameter_max));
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
  if (r.mobilisation) {
    const ContactMobilisation m = contact_mobilisation(w);
    r.sliding_fraction = m.sliding;
    r.rolling_cap_fraction = m.rolling_cap;
  }
  if (fluid) {
    r.fluid_balance_error = fluid->balance_error();
    r.cell_pressure = fluid->pressure();
    static const std::vector<double> none;
    const FluidCoupling::Forces f =
        ctx.fluid->forces_on_solid(a, ctx.m.boundary, ctx.bead_load ? *ctx.bead_load : none, ctx.cell_pressure);
    r.fluid_force_grains_x = f.grains_x;
    r.fluid_force_grains_y = f.grains_y;
    r.fluid_force_membrane_x = f.membrane_x;
    r.fluid_force_membrane_y = f.membrane_y;
    r.platens_lateral_force = w.force_x(a.top) + w.force_x(a.bottom);
  }
  if (ctx.cycle) {
    const StepContext::Cycle& c = *ctx.cycle;
    r.cycles = c.cycles;
    r.deviator_target = c.deviator_target;
    r.mean_effective_stress = 0.5 * (r.sigma1_eff + r.sigma3_eff);
    r.ru = c.ru;
    r.ru_filtered = c.ru_filtered;
    r.double_amplitude_strain = c.double_amplitude;
    r.end_cap_pressure = c.end_cap_pressure;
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
  s_.p.push_back(0.5 * (r.sigma1_eff + r.sigma3_eff));
  s_.p_contacts.push_back(0.5 * (r.sigma_xx_grains + r.sigma_yy_grains));
  s_.e_interior.push_back(r.void_ratio_interior);
  if (r.mobilisation) {
    s_.sliding.push_back(r.sliding_fraction);
    s_.rolling_cap.push_back(r.rolling_cap_fraction);
  }
  if (s_.strain.size() == 1) s_.e_interior0 = r.void_ratio_interior;
  s_.last_row_step = ctx.a.steps;
  if (ctx.cycle) {
    const double every = 1.0 / scene_.shear->cyclic->rows_per_cycle;
    while (s_.next_row <= ctx.cycle->cycles) s_.next_row += every;
  } else {
    while (s_.next_row <= strain) s_.next_row += scene_.output.series_strain_interval;
  }
}

namespace {

// The curve of y read only where its mean stress m is at least m_min: a value at a
// strain is NaN where m there is below, the peak the smoothed curve's largest value at
// rows above, a plateau NaN when a row in it is below.
struct ReadAbove {
  Curve y, m;
  double m_min;
  bool ok(std::size_t i) const { return m.y[i] >= m_min; }
  double at(double s) const { return m.at(s) >= m_min ? y.at(s) : NAN; }
  double peak(double& strain) const {
    const std::vector<double> smooth = y.smoothed(kPeakWindow).y;
    double best = NAN;
    strain = NAN;
    for (std::size_t i = 0; i < smooth.size(); ++i)
      if (ok(i) && !(smooth[i] <= best)) {
        best = smooth[i];
        strain = y.x[i];
      }
    return best;
  }
  double raw_max() const {
    double best = NAN;
    for (std::size_t i = 0; i < y.y.size(); ++i)
      if (ok(i) && !(y.y[i] <= best)) best = y.y[i];
    return best;
  }
  double mean(double a, double b) const {
    for (std::size_t i = 0; i < y.x.size(); ++i)
      if (y.x[i] >= a && y.x[i] <= b && !ok(i)) return NAN;
    return y.mean(a, b);
  }
  std::int64_t below() const {
    std::int64_t n = 0;
    for (std::size_t i = 0; i < m.y.size(); ++i) n += !ok(i);
    return n;
  }
};

}  // namespace

void SeriesRecorder::summarise(const StepContext& ctx, Summary& summary) const {
  const double strain = ctx.strain, sigma3 = ctx.sigma3;
  if (!cyclic_) {
    summarise_sin_phi(summary, strain, sigma3);
    summarise_state(summary, sigma3);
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

// Peak of the curve smoothed over a centred window of kPeakWindow axial strain: the wall
// force carries dynamic noise of a few percent, and a raw maximum would measure the
// noise (the raw one is reported too). Only rows where p' is at least
// shear.sin_phi_min_mean_stress x sigma3': near p' = 0 the ratio is the noise over
// nothing (a flowing loose specimen reads sin phi' 0.58 at p' of a few kPa).
void SeriesRecorder::summarise_sin_phi(Summary& summary, double strain, double sigma3) const {
  const double p_min = scene_.shear->sin_phi_min_mean_stress * sigma3;
  const ReadAbove sin_phi{{s_.strain, s_.sin_phi}, {s_.strain, s_.p}, p_min};
  const ReadAbove contacts{{s_.strain, s_.sin_phi_contacts}, {s_.strain, s_.p_contacts}, p_min};
  double at_peak = NAN, unused = NAN;
  summary.sin_phi_peak = sin_phi.peak(at_peak);
  summary.sin_phi_peak_window = kPeakWindow;
  summary.sin_phi_peak_raw = sin_phi.raw_max();
  summary.axial_strain_at_peak = at_peak;
  summary.sin_phi_at_1p6pct = sin_phi.at(0.016);
  // null when the test stops short of 10% (a shorter scene): not the end value in disguise.
  const bool reached_10pct = strain >= 0.10 - 1e-9;
  summary.sin_phi_at_10pct = reached_10pct ? sin_phi.at(0.10) : NAN;
  summary.sin_phi_final = sin_phi.ok(s_.sin_phi.size() - 1) ? s_.sin_phi.back() : NAN;
  // The same from the skeleton's own contact stress, and both as plateau means over
  // 5-10% axial strain (a single strain's value is noise at 0.02-0.05).
  summary.sin_phi_contacts_peak = contacts.peak(unused);
  summary.sin_phi_contacts_at_1p6pct = contacts.at(0.016);
  summary.sin_phi_contacts_at_10pct = reached_10pct ? contacts.at(0.10) : NAN;
  summary.sin_phi_mean_5_10pct = reached_10pct ? sin_phi.mean(0.05, 0.10) : NAN;
  summary.sin_phi_contacts_mean_5_10pct = reached_10pct ? contacts.mean(0.05, 0.10) : NAN;
  summary.sin_phi_min_mean_stress_Pa = p_min;
  summary.sin_phi_rows_below = sin_phi.below();
}

// The critical state's window and the means over it, the undrained response, the
// dilatancy, and the void ratios inside the band (those at the end: biaxial_test).
void SeriesRecorder::summarise_state(Summary& summary, double sigma3) const {
  const StatePath path{s_.strain, s_.deviator, s_.p, s_.e};
  const CriticalStateWindow w = find_critical_state(path, scene_.shear->critical_state, scene_.shear->sin_phi_min_mean_stress * sigma3);
  summary.critical_state_reached = w.reached;
  summary.critical_state_window = std::vector<double>{w.from, w.to};
  auto mean = [&](const std::vector<double>& y) { return Curve{s_.strain, y}.mean(w.from, w.to); };
  summary.sin_phi_critical = mean(s_.sin_phi);
  summary.sin_phi_contacts_critical = mean(s_.sin_phi_contacts);
  summary.mean_effective_stress_critical_Pa = mean(s_.p);
  summary.deviator_critical_Pa = mean(s_.deviator);
  summary.void_ratio_critical = mean(s_.e);
  summary.void_ratio_interior_critical = mean(s_.e_interior);
  if (scene_.output.contact_mobilisation) {
    summary.sliding_fraction_critical = mean(s_.sliding);
    summary.rolling_cap_fraction_critical = mean(s_.rolling_cap);
  }
  if (pore_pressure_) {
    const UndrainedResponse u = undrained_response(path, sigma3);
    summary.brittleness_index = u.brittleness_index;
    summary.phase_transformation_strain = u.phase_transformation_strain;
    summary.deviator_min_after_peak_Pa = u.deviator_min_after_peak;
    summary.mean_effective_stress_min_Pa = u.mean_effective_stress_min;
  }
  const Dilatancy d = dilatancy(s_.strain, s_.e);
  summary.dilatancy_rate_max = d.rate_max;
  summary.dilatancy_angle_max_deg = d.angle_max_deg;
  summary.axial_strain_at_dilatancy_max = d.strain_at_max;
}

std::string SeriesRecorder::state() const { return encode_fields(s_); }

void SeriesRecorder::restore(const std::string& bytes, const std::string& file) {
  decode_fields(bytes, s_, file, "checkpoint (series)");
  const std::size_t n = s_.strain.size();
  if (s_.sin_phi.size() != n || s_.sin_phi_contacts.size() != n || s_.deviator.size() != n || s_.e.size() != n ||
      s_.p.size() != n || s_.p_contacts.size() != n || s_.e_interior.size() != n)
    throw StateFileError(file + ": corrupted checkpoint (series: curve columns of different lengths)");
}

}  // namespace porebox
