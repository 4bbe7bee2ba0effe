#pragma once
// summary.json: what a run reports, as one typed record. Summary::fields names every
// key once; summary_json writes it and read_summary reads it back, so a key read by the
// report or a study is the key the run wrote. A field left unset is not written (a
// preparation that failed has no shear results); a NaN is written as null (a test that
// stopped short of 10% has no sin phi' there).
#include <cstdint>
#include <optional>
#include <string>

#include "scene/scene_fields.h"

namespace porebox {

struct Summary {
  template <class T>
  using Opt = std::optional<T>;

  // The run.
  Opt<std::string> status;           // completed, unstable, interrupted, failed
  Opt<std::string> message;          // why it stopped, when it did not complete
  Opt<std::string> test;             // the scene's name
  Opt<std::int64_t> particles;       // inner grains
  Opt<double> wall_time_s;           // s, the whole run (resumed runs included)
  Opt<double> peak_memory_MB;        // MB, peak resident set of the last process
  Opt<std::int64_t> resumed_from_step;
  Opt<std::int64_t> checkpoint_step;  // the step a signal's checkpoint was taken at
  // Time steps, s.
  Opt<double> dt_s, dt_critical_contact_s, dt_stable_fluid_s, dt_stable_grains_fluid_s, dt_stable_fixed_point_s;
  Opt<std::string> dt_limited_by;
  Opt<double> dt_preparation_s, dt_generation_s;
  // The specimen.
  Opt<std::string> specimen_source;
  Opt<bool> specimen_prepared_with_other_settings;
  Opt<std::string> void_ratio_tuning;  // the generation friction's trials
  Opt<double> void_ratio_prepared, void_ratio_generation, generation_friction;  // -, -, -
  Opt<double> void_ratio_target;
  Opt<bool> void_ratio_target_reached;
  // The shear.
  Opt<std::string> method;
  Opt<double> void_ratio_initial, sigma3_Pa, friction;
  Opt<double> void_ratio_interior_initial;  // - (observe/interior_void_ratio.h)
  Opt<double> sin_phi_peak, sin_phi_peak_window, sin_phi_peak_raw, axial_strain_at_peak;
  Opt<double> sin_phi_at_1p6pct, sin_phi_at_10pct, sin_phi_final;  // NaN (null): not reached
  // From the grains' Love-Weber contact stress (the skeleton's own), and plateau means
  // over 5-10% axial strain (NaN: the test stopped short of 10%).
  Opt<double> sin_phi_contacts_peak, sin_phi_contacts_at_1p6pct, sin_phi_contacts_at_10pct;
  Opt<double> sin_phi_mean_5_10pct, sin_phi_contacts_mean_5_10pct;
  Opt<double> deviator_peak_Pa, void_ratio_min, void_ratio_final, axial_strain_final;
  Opt<double> loading_velocity_m_per_s;
  Opt<double> pore_pressure_max_Pa, pore_pressure_min_Pa;
  Opt<double> axial_strain_at_zero_pore_pressure;  // NaN (null): u never crossed zero
  Opt<double> fluid_balance_max_rel_error;
  Opt<std::int64_t> fluid_cells;
  Opt<double> permeability_m_per_s;  // k_initial used (scaled by fluid.laboratory_strain_rate)
  Opt<double> area_error_max;  // constant volume: largest relative area change
  Opt<double> shear_localisation_index, bulge_ratio, lateral_drift_max_m;
  Opt<std::int64_t> contacts_final;
  Opt<json> fabric, frames;    // the snapshots' records (observe/snapshots.h)
  Opt<std::int64_t> vtk_frames;  // VTK frames written (observe/vtk_output.h)
  // Cyclic loading (sim/cyclic_loading.h); cycles to liquefaction NaN (null): not reached.
  Opt<std::string> cyclic_control, stop_reason;
  Opt<double> cyclic_stress_ratio, cyclic_strain_amplitude, frequency_Hz, cycles_completed;
  Opt<double> cycles_to_liquefaction_ru, cycles_to_liquefaction_strain, pore_pressure_ratio_max;
  Opt<double> mean_effective_stress_min_Pa;
  Opt<json> state_at_liquefaction_ru, state_at_liquefaction_strain;  // contacts, fabric, stresses then
  Opt<json> per_cycle;  // per completed cycle: double-amplitude strain, ru max, p' min, contacts at its end
  Opt<double> shear_wall_time_s, ns_per_particle_step;
  Opt<std::int64_t> steps;

  // v(key, field) for every field, in order; Self is Summary or const Summary.
  template <class Self, class V>
  static void fields(Self& s, V& v) {
    v("status", s.status);
    v("message", s.message);
    v("test", s.test);
    v("particles", s.particles);
    v("wall_time_s", s.wall_time_s);
    v("peak_memory_MB", s.peak_memory_MB);
    v("resumed_from_step", s.resumed_from_step);
    v("checkpoint_step", s.checkpoint_step);
    v("dt_s", s.dt_s);
    v("dt_critical_contact_s", s.dt_critical_contact_s);
    v("dt_stable_fluid_s", s.dt_stable_fluid_s);
    v("dt_stable_grains_fluid_s", s.dt_stable_grains_fluid_s);
    v("dt_stable_fixed_point_s", s.dt_stable_fixed_point_s);
    v("dt_limited_by", s.dt_limited_by);
    v("dt_preparation_s", s.dt_preparation_s);
    v("dt_generation_s", s.dt_generation_s);
    v("specimen_source", s.specimen_source);
    v("specimen_prepared_with_other_settings", s.specimen_prepared_with_other_settings);
    v("void_ratio_tuning", s.void_ratio_tuning);
    v("void_ratio_prepared", s.void_ratio_prepared);
    v("void_ratio_generation", s.void_ratio_generation);
    v("generation_friction", s.generation_friction);
    v("void_ratio_target", s.void_ratio_target);
    v("void_ratio_target_reached", s.void_ratio_target_reached);
    v("method", s.method);
    v("void_ratio_initial", s.void_ratio_initial);
    v("void_ratio_interior_initial", s.void_ratio_interior_initial);
    v("sigma3_Pa", s.sigma3_Pa);
    v("friction", s.friction);
    v("sin_phi_peak", s.sin_phi_peak);
    v("sin_phi_peak_window", s.sin_phi_peak_window);
    v("sin_phi_peak_raw", s.sin_phi_peak_raw);
    v("axial_strain_at_peak", s.axial_strain_at_peak);
    v("sin_phi_at_1p6pct", s.sin_phi_at_1p6pct);
    v("sin_phi_at_10pct", s.sin_phi_at_10pct);
    v("sin_phi_final", s.sin_phi_final);
    v("sin_phi_contacts_peak", s.sin_phi_contacts_peak);
    v("sin_phi_contacts_at_1p6pct", s.sin_phi_contacts_at_1p6pct);
    v("sin_phi_contacts_at_10pct", s.sin_phi_contacts_at_10pct);
    v("sin_phi_mean_5_10pct", s.sin_phi_mean_5_10pct);
    v("sin_phi_contacts_mean_5_10pct", s.sin_phi_contacts_mean_5_10pct);
    v("deviator_peak_Pa", s.deviator_peak_Pa);
    v("void_ratio_min", s.void_ratio_min);
    v("void_ratio_final", s.void_ratio_final);
    v("axial_strain_final", s.axial_strain_final);
    v("loading_velocity_m_per_s", s.loading_velocity_m_per_s);
    v("pore_pressure_max_Pa", s.pore_pressure_max_Pa);
    v("pore_pressure_min_Pa", s.pore_pressure_min_Pa);
    v("axial_strain_at_zero_pore_pressure", s.axial_strain_at_zero_pore_pressure);
    v("fluid_balance_max_rel_error", s.fluid_balance_max_rel_error);
    v("fluid_cells", s.fluid_cells);
    v("permeability_m_per_s", s.permeability_m_per_s);
    v("area_error_max", s.area_error_max);
    v("shear_localisation_index", s.shear_localisation_index);
    v("bulge_ratio", s.bulge_ratio);
    v("lateral_drift_max_m", s.lateral_drift_max_m);
    v("contacts_final", s.contacts_final);
    v("fabric", s.fabric);
    v("frames", s.frames);
    v("vtk_frames", s.vtk_frames);
    v("cyclic_control", s.cyclic_control);
    v("stop_reason", s.stop_reason);
    v("cyclic_stress_ratio", s.cyclic_stress_ratio);
    v("cyclic_strain_amplitude", s.cyclic_strain_amplitude);
    v("frequency_Hz", s.frequency_Hz);
    v("cycles_completed", s.cycles_completed);
    v("cycles_to_liquefaction_ru", s.cycles_to_liquefaction_ru);
    v("cycles_to_liquefaction_strain", s.cycles_to_liquefaction_strain);
    v("pore_pressure_ratio_max", s.pore_pressure_ratio_max);
    v("mean_effective_stress_min_Pa", s.mean_effective_stress_min_Pa);
    v("state_at_liquefaction_ru", s.state_at_liquefaction_ru);
    v("state_at_liquefaction_strain", s.state_at_liquefaction_strain);
    v("per_cycle", s.per_cycle);
    v("shear_wall_time_s", s.shear_wall_time_s);
    v("ns_per_particle_step", s.ns_per_particle_step);
    v("steps", s.steps);
  }
};

json summary_json(const Summary& s);
// Keys it does not know are left aside; a value of the wrong type leaves its field unset.
Summary read_summary(const json& j);

// A number of the summary, NaN when unset (or null).
inline double value_or_nan(const std::optional<double>& v) { return v ? *v : NAN; }

}  // namespace porebox
