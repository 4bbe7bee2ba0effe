#include "sim/biaxial_test.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "sim/checkpoint.h"
#include "base/curve.h"
#include "observe/fabric.h"
#include "sim/fluid_coupling.h"
#include "observe/local_strain.h"
#include "specimen/measure.h"
#include "observe/snapshots.h"
#include "base/interrupt.h"
#include "sim/run_guard.h"
#include "specimen/servo.h"
#include "sim/step.h"
#include "observe/series_row.h"
#include "observe/vtk_output.h"
#include "observe/interior_void_ratio.h"
#include "sim/cyclic_loading.h"

namespace porebox {

namespace {

constexpr int kCheckEvery = 100;


// One series.csv row at this step's positions and forces, and what the summary keeps
// of it (the curve, the pore pressure's extremes).
// With cyclic loading the deviator includes the end caps' pull, and the row carries the
// cycles' columns; rows then come every 1 / rows_per_cycle of a cycle.
void record_row(const Assembly& a, const Scene& scene, const FluidCoupling& coupling, bool constant_volume, double sigma3,
                double strain, const CyclicLoading* cyclic, ShearLoopState& L, SeriesWriter& series) {
  const DemWorld& w = *a.world;
  const PoreFluid* fluid = coupling.fluid.get();
  const double A = specimen_area(a), H = specimen_height(a);
  const double s3 = sigma3, s1 = s3 + (cyclic ? cyclic->deviator(a) : wall_deviator(a));
  const double u = fluid ? fluid->mean_pressure() : sigma3 - L.cell_pressure;
  if (constant_volume) L.area_error_max = std::max(L.area_error_max, std::fabs(A - L.A0) / L.A0);
  L.drift_max = std::max(L.drift_max, std::fabs(lateral_drift(a)));
  SeriesRow r = series_layout(scene);
  r.step = double(a.steps);
  r.time_s = a.time;
  r.axial_strain = strain;
  r.sigma1 = s1;
  r.sigma3 = s3;
  r.deviator = s1 - s3;
  r.pore_pressure = u;
  r.sigma1_eff = s1 - u;
  r.sigma3_eff = s3 - u;
  r.sin_phi = (r.sigma1_eff - r.sigma3_eff) / (r.sigma1_eff + r.sigma3_eff);
  r.void_ratio = void_ratio(a);
  r.void_ratio_interior = interior_void_ratio(a, 0.5 * (scene.grains.diameter_min + scene.grains.diameter_max));
  r.volumetric_strain = (L.A0 - A) / L.A0;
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
    const FluidCoupling::Forces f = coupling.forces_on_solid(a);
    r.fluid_force_grains_x = f.grains_x;
    r.fluid_force_grains_y = f.grains_y;
    r.fluid_force_membrane_x = f.membrane_x;
    r.fluid_force_membrane_y = f.membrane_y;
    r.platens_lateral_force = w.force_x(a.top) + w.force_x(a.bottom);
  }
  if (cyclic) {
    r.cycles = cyclic->cycles(a.time);
    r.deviator_target = scene.shear->cyclic->control == CyclicControl::stress ? cyclic->deviator_target(a.time) : 0.0;
    r.mean_effective_stress = 0.5 * (r.sigma1_eff + r.sigma3_eff);
    r.ru = cyclic->ru(u);
    r.ru_filtered = cyclic->ru_filtered();
    r.double_amplitude_strain = cyclic->double_amplitude();
    r.end_cap_pressure = cyclic->end_cap_pressure();
    r.sigma3_eff0 = sigma3;
  }
  if (fluid || constant_volume) {
    L.u_max = std::max(L.u_max, u);
    L.u_min = std::min(L.u_min, u);
    if (std::isnan(L.strain_zero_u) && L.u_prev > 0 && u <= 0) L.strain_zero_u = strain;
    L.u_prev = u;
  }
  series.row(r.values());
  L.strain.push_back(strain);
  L.sin_phi.push_back(r.sin_phi);
  L.sin_phi_contacts.push_back(r.sin_phi_contacts);
  L.deviator.push_back(r.deviator);
  L.e.push_back(r.void_ratio);
  if (L.strain.size() == 1) L.e_interior0 = r.void_ratio_interior;
  L.last_row_step = a.steps;
  if (cyclic) {
    const double every = 1.0 / scene.shear->cyclic->rows_per_cycle;
    while (L.next_row <= cyclic->cycles(a.time)) L.next_row += every;
  } else {
    while (L.next_row <= strain) L.next_row += scene.output.series_strain_interval;
  }
}

// The mean pore pressure: the fluid's, or sigma3 - sigma3' of constant volume, Pa.
double mean_pore_pressure(const FluidCoupling& coupling, double sigma3, double cell_pressure) {
  return coupling.fluid ? coupling.fluid->mean_pressure() : sigma3 - cell_pressure;
}

}  // namespace

void run_biaxial_test(const Scene& scene, const SpecimenState& specimen, double dt, const std::string& dir,
                      SeriesWriter& series, std::ostream* progress, Summary& summary, const ShearOptions& opt) {
  const Shear& shear = *scene.shear;
  const double sigma3 = specimen.sigma3;
  const Checkpoint* resumed = opt.resume;
  // A resumed run rebuilds the world from the checkpoint's bodies (same bodies, links
  // and order as the original) and puts back what Box2D carries between steps.
  Assembly a = build(resumed ? resumed->bodies : specimen, scene, scene.grains.contact.friction, dt);
  DemWorld& w = *a.world;
  ShearLoopState L;
  if (resumed) {
    L = resumed->loop;
    w.set_solver_state(resumed->solver);
    a.steps = L.steps;
    a.time = L.time;
  } else {
    L.H0 = specimen_height(a);
    L.A0 = specimen_area(a);
    L.e0 = void_ratio(a);
    L.v = shear.cyclic ? 0.0 : shear.strain_rate * L.H0;  // cyclic: the loading drives the platen
    L.cell_pressure = sigma3;
    w.set_wall_velocity(a.top, 0, -L.v);
    w.set_wall_velocity(a.bottom, 0, 0);
  }
  std::unique_ptr<CyclicLoading> cyclic;
  if (shear.cyclic) {
    const double kn_wall = scene.walls->contact.kn;
    cyclic = resumed ? std::make_unique<CyclicLoading>(*shear.cyclic, sigma3, L.H0, kn_wall, resumed->cyclic)
                     : std::make_unique<CyclicLoading>(*shear.cyclic, sigma3, L.H0, kn_wall);
  }
  FluidCoupling coupling;
  if (scene.fluid) {
    Fluid fluid = *scene.fluid;
    fluid.permeability = permeability_used(scene);
    coupling.fluid = std::make_unique<PoreFluid>(fluid, scene.grains.bulk_modulus, median_diameter(a), L.e0);
    if (resumed) coupling.fluid->set_state(resumed->fluid);
  }
  // Constant volume: the membrane pressure is the servo's; u = sigma3 - sigma3'.
  const bool constant_volume = shear.method == ShearMethod::constant_volume;
  const AreaServo area_servo{shear.servo_stiffness, shear.servo_time};
  const auto t_start = std::chrono::steady_clock::now();
  Snapshots snapshots = resumed ? Snapshots(scene, dir, resumed->snapshots) : Snapshots(scene, dir, poses(w));
  std::unique_ptr<VtkOutput> vtk;  // built only when the scene declares it
  if (scene.vtk) vtk = resumed ? std::make_unique<VtkOutput>(scene, dir, resumed->vtk) : std::make_unique<VtkOutput>(scene, dir);
  Progress bar(progress, std::string("shear ") + name_of(shear.method));
  double strain = 0.0;
  std::vector<double> row;
  const Summary summary_before = summary;
  auto checkpoint = [&]() {
    if (opt.checkpoint_path.empty()) return;
    Checkpoint c;
    c.scene_hash = scene_hash(scene);
    c.written_by = opt.written_by;
    c.dt = dt;
    c.bodies = capture(a);
    c.bodies.sigma3 = sigma3;
    c.solver = w.solver_state();
    c.loop = L;
    c.loop.steps = a.steps;
    c.loop.time = a.time;
    c.loop.shear_wall_time = L.shear_wall_time + std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    c.snapshots = snapshots.state();
    if (vtk) c.vtk = vtk->state();
    if (coupling.fluid) c.fluid = coupling.fluid->state();
    if (cyclic) c.cyclic = cyclic->state();
    c.summary = summary_json(summary_before).dump();
    c.series_bytes = series.bytes();
    c.wall_time = opt.wall_time_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - opt.run_start).count();
    save_checkpoint(opt.checkpoint_path, c);
  };
  w.set_damping_relative_to_neighbours(scene.damping.shear_frame == ShearFrame::neighbours);
  EnergyGuard energy;
  StepPhases phases;
  phases.stage = "shear";
  phases.check_every = kCheckEvery;
  phases.energy = &energy;
  if (cyclic) phases.motion = [&](Assembly& s) { cyclic->drive(s, dt); };
  if (coupling.fluid) {
    phases.fluid = &coupling;  // the membrane carries sigma3 - u
    phases.cell_pressure = sigma3;
    if (cyclic) phases.boundary = [&](Assembly& s) { cyclic->pull_end_caps(s, dt); };
  } else {
    phases.boundary = [&](Assembly& s) {
      if (constant_volume) L.cell_pressure = area_servo.update(L.cell_pressure, specimen_area(s), L.A0, dt, L.area_strain_prev);
      apply_confining_pressure(w, s.ring, L.cell_pressure);
      if (cyclic) cyclic->pull_end_caps(s, dt);
    };
  }
  // What snapshots and rows are taken at: the axial strain, or the cycles of a cyclic test.
  auto axis = [&](const Assembly& s, double e) { return cyclic ? cyclic->cycles(s.time) : e; };
  auto ends = [&](const Assembly& s, double e) { return cyclic ? cyclic->end_reason(s, e) != nullptr : e >= shear.axial_strain_end; };
  bool last = false;
  phases.observe = [&](Assembly& s) {
    // Measured on this step's forces, at this step's positions.
    const double H = specimen_height(s);
    strain = (L.H0 - H) / L.H0;
    if (cyclic) {
      const double u = mean_pore_pressure(coupling, sigma3, L.cell_pressure);
      const double p_eff = sigma3 + 0.5 * cyclic->deviator(s) - u;
      if (cyclic->capture_due())  // this step kept its contact records
        for (const std::string& moment : cyclic->capture(s, strain, u, p_eff))
          snapshots.take_named(s, coupling.fluid.get(), moment, cyclic->cycles(s.time), strain);
      cyclic->observe(s, strain, u, p_eff);
      if (const char* why = cyclic->end_reason(s, strain)) cyclic->stop(why);
    }
    last = ends(s, strain);
    snapshots.take(s, coupling.fluid.get(), axis(s, strain), last, strain);
    if (vtk) vtk->take(s, coupling.fluid.get(), snapshots.reference(), strain, sigma3, last);
    if (axis(s, strain) >= L.next_row || last || s.steps - L.last_row_step >= scene.output.series_every_steps)
      record_row(s, scene, coupling, constant_volume, sigma3, strain, cyclic.get(), L, series);
    return last;
  };
  while (true) {
    {
      // Contact records only on the steps that read them (a row, a snapshot, the
      // stability check after this step): writing them costs a pass over memory.
      const double strain_now = (L.H0 - specimen_height(a)) / L.H0;  // as observe: the forces move nothing
      const bool last_now = ends(a, strain_now);
      const double at = axis(a, strain_now);
      const bool record = last_now || at >= L.next_row || a.steps - L.last_row_step >= scene.output.series_every_steps ||
                          snapshots.due(at, last_now) || (vtk && vtk->due(strain_now, a.steps, last_now)) ||
                          (cyclic && cyclic->capture_due()) || (a.steps + 1) % kCheckEvery == 0;
      if (!step(a, phases, record)) break;
    }
    if (a.steps % kCheckEvery == 0) {
      std::ostringstream d;
      d.precision(2);
      if (cyclic) {
        d << std::fixed << "cycle " << cyclic->cycles(a.time) << ", ru " << cyclic->ru(mean_pore_pressure(coupling, sigma3, L.cell_pressure))
          << ", strain " << 100 * strain << "%";
        bar.update(a.steps, cyclic->cycles(a.time) / shear.cyclic->cycles, d.str());
      } else {
        d << std::fixed << "strain " << 100 * strain << "%";
        bar.update(a.steps, strain / shear.axial_strain_end, d.str());
      }
    }
    // Between steps: the state is whole here, so checkpoints are taken here.
    const bool stopping = pending_signal() != 0;
    if (stopping || (opt.checkpoint_every > 0 && a.steps % opt.checkpoint_every == 0)) checkpoint();
    if (stopping) summary.checkpoint_step = a.steps;
    check_interrupt("shear", a.steps, a.time);
  }
  w.set_damping_relative_to_neighbours(false);
  w.set_recording(true);
  std::ostringstream d;
  d.precision(2);
  if (cyclic) d << std::fixed << "cycle " << cyclic->cycles(a.time) << " (" << cyclic->stop_reason() << ")";
  else d << std::fixed << "reached " << 100 * strain << "% axial strain";
  bar.done(d.str());

  summary.method = name_of(shear.method);
  summary.void_ratio_initial = L.e0;
  summary.void_ratio_interior_initial = L.e_interior0;
  summary.sigma3_Pa = sigma3;
  summary.friction = scene.grains.contact.friction;
  if (cyclic) {
    cyclic->summarise(summary, a.time);
  } else {
    // Peak of the curve smoothed over a centred window of kPeakWindow axial strain: the
    // wall force carries dynamic noise of a few percent, and a raw maximum would
    // measure the noise (the raw one is reported too).
    const Curve sin_phi{L.strain, L.sin_phi};
    const std::vector<double> smooth = sin_phi.smoothed(kPeakWindow).y;
    const auto peak = std::max_element(smooth.begin(), smooth.end()) - smooth.begin();
    summary.sin_phi_peak = smooth[peak];
    summary.sin_phi_peak_window = kPeakWindow;
    summary.sin_phi_peak_raw = sin_phi.max();
    summary.axial_strain_at_peak = L.strain[peak];
    summary.sin_phi_at_1p6pct = sin_phi.at(0.016);
    // null when the test stops short of 10% (a shorter scene): not the end value in disguise.
    summary.sin_phi_at_10pct = strain >= 0.10 - 1e-9 ? sin_phi.at(0.10) : NAN;
    summary.sin_phi_final = L.sin_phi.back();
    // The same from the skeleton's own contact stress, and both as plateau means over
    // 5-10% axial strain (a single strain's value is noise at 0.02-0.05).
    const Curve contacts{L.strain, L.sin_phi_contacts};
    summary.sin_phi_contacts_peak = contacts.smoothed(kPeakWindow).max();
    summary.sin_phi_contacts_at_1p6pct = contacts.at(0.016);
    summary.sin_phi_contacts_at_10pct = strain >= 0.10 - 1e-9 ? contacts.at(0.10) : NAN;
    summary.sin_phi_mean_5_10pct = strain >= 0.10 - 1e-9 ? sin_phi.mean(0.05, 0.10) : NAN;
    summary.sin_phi_contacts_mean_5_10pct = strain >= 0.10 - 1e-9 ? contacts.mean(0.05, 0.10) : NAN;
  }
  summary.deviator_peak_Pa = Curve{L.strain, L.deviator}.max();
  summary.void_ratio_min = Curve{L.strain, L.e}.min();
  summary.void_ratio_final = L.e.back();
  summary.axial_strain_final = strain;
  summary.loading_velocity_m_per_s = L.v;
  if (coupling.fluid || constant_volume) {
    summary.pore_pressure_max_Pa = L.u_max;
    summary.pore_pressure_min_Pa = L.u_min;
    summary.axial_strain_at_zero_pore_pressure = L.strain_zero_u;  // NaN: written as null
  }
  if (coupling.fluid) {
    summary.fluid_balance_max_rel_error = coupling.fluid->max_balance_error();
    summary.fluid_cells = scene.fluid->cells_x * scene.fluid->cells_y;
    summary.permeability_m_per_s = permeability_used(scene);
  }
  if (constant_volume) summary.area_error_max = L.area_error_max;
  // How the specimen failed: a shear band concentrates the local shear strain, bulging
  // widens the middle.
  summary.shear_localisation_index = localisation_index(local_shear_strain(w, snapshots.reference()));
  summary.bulge_ratio = bulge_ratio(a);
  summary.lateral_drift_max_m = L.drift_max;
  summary.contacts_final = std::int64_t(w.contacts().size());
  const json snaps = snapshots.record();
  summary.fabric = snaps["fabric"];
  summary.frames = snaps["frames"];
  if (vtk) summary.vtk_frames = vtk->frames();
  const double shear_seconds =
      L.shear_wall_time + std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  int bodies = 0;
  for (int id = 0; id < w.size(); ++id) bodies += w.alive(id) && w.kind(id) != Kind::wall;
  summary.shear_wall_time_s = shear_seconds;
  summary.ns_per_particle_step = 1e9 * shear_seconds / (double(a.steps) * bodies);
  summary.steps = a.steps;
  summary.dt_s = dt;
}

}  // namespace porebox
