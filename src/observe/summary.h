#pragma once
// summary.json: what a run reports, as one typed record. Summary::fields names every
// key once; summary_json writes it and read_summary reads it back, so a key read by the
// report or a study is the key the run wrote. A field left unset is not written (a
// preparation that failed has no shear results); a NaN is written as null (a test that
// stopped short of 10% has no sin phi' there).
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "observe/shear_records.h"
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
  Opt<std::vector<std::string>> stages_ended_by_callback;  // "consolidation at step 1200"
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
  // Rows where p' < sin_phi_min_mean_stress_Pa are left out of the sin phi' results.
  Opt<double> sin_phi_min_mean_stress_Pa;
  Opt<std::int64_t> sin_phi_rows_below;
  // The critical state (observe/critical_state.h): means over its window.
  Opt<bool> critical_state_reached;
  Opt<std::vector<double>> critical_state_window;  // [from, to] axial strain
  Opt<double> sin_phi_critical, sin_phi_contacts_critical, mean_effective_stress_critical_Pa, deviator_critical_Pa;
  Opt<double> void_ratio_critical, void_ratio_interior_critical;
  Opt<double> sliding_fraction_critical, rolling_cap_fraction_critical;  // -, with output.contact_mobilisation
  Opt<double> void_ratio_band_final, void_ratio_outside_band_final, band_area_fraction_final;  // observe/shear_band.h
  // Undrained (observe/undrained_response.h) and dilatancy (observe/dilatancy.h).
  Opt<double> brittleness_index, phase_transformation_strain, deviator_min_after_peak_Pa;
  Opt<double> dilatancy_rate_max, dilatancy_angle_max_deg, axial_strain_at_dilatancy_max;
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
  Opt<std::vector<FabricRecord>> fabric;  // the snapshots' roses (observe/snapshots.h)
  Opt<std::vector<std::string>> frames;   // the frames' files
  Opt<std::int64_t> vtk_frames;  // VTK frames written (observe/vtk_output.h)
  // Cyclic loading (sim/cyclic_loading.h); cycles to liquefaction NaN (null): not reached.
  Opt<std::string> cyclic_control, stop_reason;
  Opt<double> cyclic_stress_ratio, cyclic_strain_amplitude, frequency_Hz, cycles_completed;
  Opt<double> cycles_to_liquefaction_ru, cycles_to_liquefaction_strain, pore_pressure_ratio_max;
  Opt<double> cycles_to_ru_0p90, cycles_to_double_amplitude_2p5pct, cycles_to_mean_effective_stress_5pct;
  Opt<double> mean_effective_stress_min_Pa;
  Opt<MomentRecord> state_at_liquefaction_ru, state_at_liquefaction_strain;  // contacts, fabric, stresses then
  Opt<std::vector<CycleRecord>> per_cycle;  // per completed cycle
  Opt<double> inertial_number_max;          // -, the test's largest inertial number
  Opt<double> shear_wall_time_s, ns_per_particle_step;
  Opt<std::int64_t> steps;

  // v(key, field, unit, meaning) for every field, in order; Self is Summary or const
  // Summary. The same list writes summary.json, reads it back and documents it.
  template <class Self, class V>
  static void fields(Self& s, V& v) {
    run_fields(s, v);
    specimen_fields(s, v);
    shear_fields(s, v);
    state_fields(s, v);
    response_fields(s, v);
    cyclic_fields(s, v);
    cost_fields(s, v);
  }
  // The run and its time steps.
  template <class Self, class V>
  static void run_fields(Self& s, V& v) {
    v("status", s.status, "-", "how the run ended: completed, unstable, interrupted or failed");
    v("message", s.message, "-", "why it stopped, when it did not complete");
    v("test", s.test, "-", "the scene's name");
    v("particles", s.particles, "-", "inner grains");
    v("wall_time_s", s.wall_time_s, "s", "wall time of the whole run, resumed parts included");
    v("peak_memory_MB", s.peak_memory_MB, "MB", "peak resident memory of the last process");
    v("resumed_from_step", s.resumed_from_step, "-", "the shear step a resumed run continued from");
    v("checkpoint_step", s.checkpoint_step, "-", "the step a signal's checkpoint was taken at");
    v("stages_ended_by_callback", s.stages_ended_by_callback, "-", "the stages a Python callback ended (porebox.Simulation), each with its step: \"consolidation at step 1200\"");
    v("dt_s", s.dt_s, "s", "the time step of the shear");
    v("dt_critical_contact_s", s.dt_critical_contact_s, "s", "the contact springs' critical step on the lightest disk");
    v("dt_stable_fluid_s", s.dt_stable_fluid_s, "s", "a membrane bead's stable step on the pore fluid (with a fluid)");
    v("dt_stable_grains_fluid_s", s.dt_stable_grains_fluid_s, "s", "a grain's stable step on the pore fluid (with a fluid)");
    v("dt_stable_fixed_point_s", s.dt_stable_fixed_point_s, "s", "the step below which the paper's fixed-point iteration converges");
    v("dt_limited_by", s.dt_limited_by, "-", "which bound set the time step");
    v("dt_preparation_s", s.dt_preparation_s, "s", "the preparation's step, when it differs from the shear's");
    v("dt_generation_s", s.dt_generation_s, "s", "the generation's step (grains and box walls only)");
  }
  // The specimen it sheared.
  template <class Self, class V>
  static void specimen_fields(Self& s, V& v) {
    v("specimen_source", s.specimen_source, "-", "where the specimen came from: prepared in this run, or a specimen file");
    v("specimen_prepared_with_other_settings", s.specimen_prepared_with_other_settings, "-", "true when a specimen file made with other preparation settings was used");
    v("void_ratio_tuning", s.void_ratio_tuning, "-", "the generation friction's trials toward generation.target_void_ratio");
    v("void_ratio_prepared", s.void_ratio_prepared, "-", "void ratio of the prepared (consolidated) specimen");
    v("void_ratio_generation", s.void_ratio_generation, "-", "void ratio of the settled generation box");
    v("generation_friction", s.generation_friction, "-", "the grains' friction during generation");
    v("void_ratio_target", s.void_ratio_target, "-", "generation.target_void_ratio");
    v("void_ratio_target_reached", s.void_ratio_target_reached, "-", "whether the prepared void ratio is within generation.target_tolerance of it");
  }
  // The shear: its strength and the curves' values.
  template <class Self, class V>
  static void shear_fields(Self& s, V& v) {
    v("method", s.method, "-", "the shear: drained, constant_volume or undrained_coupled");
    v("void_ratio_initial", s.void_ratio_initial, "-", "void ratio when shear began");
    v("void_ratio_interior_initial", s.void_ratio_interior_initial, "-", "void ratio of the interior region at the first series row");
    v("sigma3_Pa", s.sigma3_Pa, "Pa", "the confining stress sigma3' the specimen was consolidated at");
    v("friction", s.friction, "-", "the grains' friction in shear");
    v("sin_phi_peak", s.sin_phi_peak, "-", "peak of sin phi' smoothed over sin_phi_peak_window axial strain");
    v("sin_phi_peak_window", s.sin_phi_peak_window, "-", "the smoothing window of the peak, axial strain");
    v("sin_phi_peak_raw", s.sin_phi_peak_raw, "-", "the unsmoothed maximum of sin phi'");
    v("axial_strain_at_peak", s.axial_strain_at_peak, "-", "axial strain at the smoothed peak");
    v("sin_phi_at_1p6pct", s.sin_phi_at_1p6pct, "-", "sin phi' at 1.6% axial strain");
    v("sin_phi_at_10pct", s.sin_phi_at_10pct, "-", "sin phi' at 10% axial strain (null: stopped short)");
    v("sin_phi_final", s.sin_phi_final, "-", "sin phi' at the last row");
    v("sin_phi_contacts_peak", s.sin_phi_contacts_peak, "-", "smoothed peak of the grains' contact-stress ratio sin_phi_contacts");
    v("sin_phi_contacts_at_1p6pct", s.sin_phi_contacts_at_1p6pct, "-", "sin_phi_contacts at 1.6% axial strain");
    v("sin_phi_contacts_at_10pct", s.sin_phi_contacts_at_10pct, "-", "sin_phi_contacts at 10% (null: stopped short)");
    v("sin_phi_mean_5_10pct", s.sin_phi_mean_5_10pct, "-", "mean sin phi' over 5-10% axial strain (null: stopped short)");
    v("sin_phi_contacts_mean_5_10pct", s.sin_phi_contacts_mean_5_10pct, "-", "mean sin_phi_contacts over 5-10% (null: stopped short)");
  }
  // The state it reached: the floor of sin phi', the critical state, the undrained response, the dilatancy.
  template <class Self, class V>
  static void state_fields(Self& s, V& v) {
    v("sin_phi_min_mean_stress_Pa", s.sin_phi_min_mean_stress_Pa, "Pa", "monotonic: the sin phi' results read only rows where p' = (sigma1' + sigma3') / 2 is at least this (shear.sin_phi_min_mean_stress x sigma3'); sin_phi_contacts only where the grains' mean stress is");
    v("sin_phi_rows_below", s.sin_phi_rows_below, "-", "monotonic: rows left out of the sin phi' results for p' below it");
    v("critical_state_reached", s.critical_state_reached, "-", "monotonic: whether the test's last window of shear.critical_state.window is steady (q, p', e by shear.critical_state)");
    v("critical_state_window", s.critical_state_window, "-", "monotonic: [from, to] axial strain of the steady run of windows reaching the end; not reached: the last window");
    v("sin_phi_critical", s.sin_phi_critical, "-", "mean sin phi' over critical_state_window (M = 2 sin phi' in plane strain)");
    v("sin_phi_contacts_critical", s.sin_phi_contacts_critical, "-", "mean sin_phi_contacts over critical_state_window");
    v("mean_effective_stress_critical_Pa", s.mean_effective_stress_critical_Pa, "Pa", "mean p' = (sigma1' + sigma3') / 2 over critical_state_window");
    v("deviator_critical_Pa", s.deviator_critical_Pa, "Pa", "mean q over critical_state_window");
    v("void_ratio_critical", s.void_ratio_critical, "-", "mean specimen void ratio over critical_state_window");
    v("void_ratio_interior_critical", s.void_ratio_interior_critical, "-", "mean void_ratio_interior over critical_state_window");
    v("sliding_fraction_critical", s.sliding_fraction_critical, "-", "with output.contact_mobilisation: mean sliding_fraction over critical_state_window");
    v("rolling_cap_fraction_critical", s.rolling_cap_fraction_critical, "-", "with output.contact_mobilisation: mean rolling_cap_fraction over critical_state_window");
    v("void_ratio_band_final", s.void_ratio_band_final, "-", "monotonic: void ratio in the shear band at the end (the interior's more strained cells, observe/shear_band.h)");
    v("void_ratio_outside_band_final", s.void_ratio_outside_band_final, "-", "monotonic: void ratio of the interior outside the band at the end");
    v("band_area_fraction_final", s.band_area_fraction_final, "-", "monotonic: the band's share of the interior's area at the end");
    v("brittleness_index", s.brittleness_index, "-", "undrained monotonic: I_B = (q_peak - q_min after it) / q_peak, q smoothed over sin_phi_peak_window");
    v("phase_transformation_strain", s.phase_transformation_strain, "-", "undrained monotonic: axial strain where p' stops falling (its minimum, when it then rises by 5% of sigma3'; null: it never turns)");
    v("deviator_min_after_peak_Pa", s.deviator_min_after_peak_Pa, "Pa", "undrained monotonic: least smoothed q after its peak");
    v("dilatancy_rate_max", s.dilatancy_rate_max, "-", "monotonic: largest -d(eps_v)/d(eps_1), fitted over 1% axial strain");
    v("dilatancy_angle_max_deg", s.dilatancy_angle_max_deg, "deg", "monotonic: psi at it, sin psi = d / (2 + d) in plane strain");
    v("axial_strain_at_dilatancy_max", s.axial_strain_at_dilatancy_max, "-", "monotonic: where the dilatancy rate is largest");
  }
  // Extremes, the fluid, the specimen's shape and the records of the shear.
  template <class Self, class V>
  static void response_fields(Self& s, V& v) {
    v("deviator_peak_Pa", s.deviator_peak_Pa, "Pa", "largest deviator q = sigma1 - sigma3 at a row");
    v("void_ratio_min", s.void_ratio_min, "-", "smallest void ratio at a row");
    v("void_ratio_final", s.void_ratio_final, "-", "void ratio at the last row");
    v("axial_strain_final", s.axial_strain_final, "-", "axial strain at the last step");
    v("loading_velocity_m_per_s", s.loading_velocity_m_per_s, "m/s", "the top platen's speed (0: a cyclic drive moves it)");
    v("pore_pressure_max_Pa", s.pore_pressure_max_Pa, "Pa", "largest mean pore pressure at a row (fluid or constant volume)");
    v("pore_pressure_min_Pa", s.pore_pressure_min_Pa, "Pa", "smallest mean pore pressure at a row");
    v("axial_strain_at_zero_pore_pressure", s.axial_strain_at_zero_pore_pressure, "-", "where the mean pore pressure first fell through zero (null: never)");
    v("fluid_balance_max_rel_error", s.fluid_balance_max_rel_error, "-", "largest relative error of the pore fluid's mass balance over a step");
    v("fluid_cells", s.fluid_cells, "-", "cells of the pore grid");
    v("permeability_m_per_s", s.permeability_m_per_s, "m/s", "k_initial used: fluid.permeability scaled by the loading's speed-up over the laboratory's");
    v("area_error_max", s.area_error_max, "-", "constant volume: largest |A - A0| / A0 at a row");
    v("shear_localisation_index", s.shear_localisation_index, "-", "mean local shear strain of the most strained tenth of the grains over the mean");
    v("bulge_ratio", s.bulge_ratio, "-", "membrane width at mid-height over the width near the ends");
    v("lateral_drift_max_m", s.lateral_drift_max_m, "m", "largest sideways offset of the grains' centroid from the bottom platen at a row");
    v("contacts_final", s.contacts_final, "-", "touching pairs at the end");
    v("fabric", s.fabric, "-", "per fabric strain (or cycle): contacts, anisotropies, directions and the files");
    v("frames", s.frames, "-", "the frames written: their files");
    v("vtk_frames", s.vtk_frames, "-", "VTK frames written");
  }
  // Cyclic loading.
  template <class Self, class V>
  static void cyclic_fields(Self& s, V& v) {
    v("cyclic_control", s.cyclic_control, "-", "cyclic: stress or strain");
    v("stop_reason", s.stop_reason, "-", "cyclic: why it ended: cycles, liquefaction or axial_strain_limit; callback: a Python callback ended the shear (monotonic too)");
    v("cyclic_stress_ratio", s.cyclic_stress_ratio, "-", "cyclic, stress control: CSR = q_amplitude / (2 sigma3')");
    v("cyclic_strain_amplitude", s.cyclic_strain_amplitude, "-", "cyclic, strain control: the axial strain's amplitude");
    v("frequency_Hz", s.frequency_Hz, "Hz", "cyclic: the loading's frequency");
    v("cycles_completed", s.cycles_completed, "-", "cyclic: f t at the end");
    v("cycles_to_liquefaction_ru", s.cycles_to_liquefaction_ru, "-", "cyclic: cycles at the first ru_filtered >= ru_liquefaction (null: not reached)");
    v("cycles_to_liquefaction_strain", s.cycles_to_liquefaction_strain, "-", "cyclic: cycles at the first double amplitude >= strain_liquefaction (null: not reached)");
    v("cycles_to_ru_0p90", s.cycles_to_ru_0p90, "-", "cyclic: cycles at the first ru_filtered >= 0.90 (null: not reached)");
    v("cycles_to_double_amplitude_2p5pct", s.cycles_to_double_amplitude_2p5pct, "-", "cyclic: cycles at the first double amplitude >= 2.5% (null: not reached)");
    v("cycles_to_mean_effective_stress_5pct", s.cycles_to_mean_effective_stress_5pct, "-", "cyclic: cycles at the first p' (averaged as ru_filtered) <= 5% of sigma3' (null: not reached)");
    v("pore_pressure_ratio_max", s.pore_pressure_ratio_max, "-", "cyclic: largest ru_filtered");
    v("mean_effective_stress_min_Pa", s.mean_effective_stress_min_Pa, "Pa", "smallest p': cyclic, averaged over 1% of a period; undrained monotonic, smoothed over sin_phi_peak_window");
    v("state_at_liquefaction_ru", s.state_at_liquefaction_ru, "-", "cyclic: cycles, time, strain, ru, p', q, contacts, coordination, anisotropies one step after the ru criterion (null: not reached)");
    v("state_at_liquefaction_strain", s.state_at_liquefaction_strain, "-", "cyclic: the same at the strain criterion");
    v("per_cycle", s.per_cycle, "-", "cyclic: per completed cycle its double-amplitude strain, ru max, p' min, contacts at its end, its largest inertial number and the deviator amplitude delivered (deviator_amplitude_delivered_Pa: half the range of q averaged over 1% of a period)");
    v("inertial_number_max", s.inertial_number_max, "-", "cyclic: the largest inertial number I = |d eps1/dt| d50 sqrt(rho_s / p') of the test (d50 by mass, p' averaged as ru is and at least 5% of sigma3')");
  }
  // What the shear cost.
  template <class Self, class V>
  static void cost_fields(Self& s, V& v) {
    v("shear_wall_time_s", s.shear_wall_time_s, "s", "wall time of the shear, resumed parts included");
    v("ns_per_particle_step", s.ns_per_particle_step, "ns", "shear wall time per body and step");
    v("steps", s.steps, "-", "steps of shear taken");
  }
};

json summary_json(const Summary& s);

// One documented output: a summary key or a series column.
struct OutputKey {
  std::string name, type, unit, meaning;
};
// The keys of a row struct whose const fields(f) calls f(name, value, unit, meaning),
// each of `type` (a CSV row, a report row), for docs/outputs.md.
template <class Row>
std::vector<OutputKey> row_keys(const char* type) {
  std::vector<OutputKey> k;
  Row().fields([&](const char* n, double, const char* unit, const char* meaning) { k.push_back({n, type, unit, meaning}); });
  return k;
}
// Every summary key in the order written, for docs/outputs.md.
std::vector<OutputKey> summary_keys();
// Keys it does not know are left aside; a value of the wrong type leaves its field unset.
Summary read_summary(const json& j);

// The key a field is written under, from the field list:
// summary_key(&Summary::cycles_to_liquefaction_ru) is "cycles_to_liquefaction_ru".
template <class T>
const char* summary_key(std::optional<T> Summary::*field) {
  static const Summary s;
  const char* key = "";
  auto find = [&](const char* k, const auto& f, const char*, const char*) {
    if constexpr (std::is_same_v<std::decay_t<decltype(f)>, std::optional<T>>)
      if (&f == &(s.*field)) key = k;
  };
  Summary::fields(s, find);
  return key;
}

// A number of the summary, NaN when unset (or null).
inline double value_or_nan(const std::optional<double>& v) { return v ? *v : NAN; }

}  // namespace porebox
