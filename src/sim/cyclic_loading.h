#pragma once
// Cyclic undrained loading (shear.cyclic), two-way from the consolidated state: what
// moves the top platen and pulls the end caps each step, and what the cycles are
// measured by: the excess pore-pressure ratio ru = du / sigma3', the double-amplitude
// axial strain of each cycle, the mean effective stress, and liquefaction by both
// usual criteria (first ru >= ru_liquefaction, first double amplitude >=
// strain_liquefaction) and by three more, for how well each is conditioned: ru >= 0.90,
// double amplitude >= 2.5%, p' <= 5% of sigma3' (kOtherCriteria). A part of the shear stage: its drive in phase 0, the end caps'
// pull in phase 4 (after the membrane's load), its criteria and its end in observe
// (before the recorders).
//
// The platens push only. Compression goes through the top platen; extension (q < 0)
// through a pull on the end caps (membrane.h, apply_end_cap_pressure), as a triaxial
// piston pulls on the top cap; the platen keeps a seating load so the specimen's
// height stays measured. The deviator is then q = (platen load + end caps' push) / W.
// With deviator_feedback > 0 a loop on the measured q's peak of each half cycle adds to
// that side's load what its open loop missed (the bottom platen's share, the caps' reach).
//   stress control: q follows 2 csr sigma3' sin(2 pi f t): the platen's servo on the
//                   stiffness of its contacts, capped at max_strain_rate, while q > 0;
//                   the end caps' pull while q < 0;
//   strain control: the axial strain follows strain_amplitude sin(2 pi f t); the end
//                   caps' pull keeps the seating load while the specimen extends.
#include <cstdint>
#include <string>
#include <vector>

#include "observe/shear_records.h"
#include "observe/summary.h"
#include "sim/part.h"

namespace porebox {

// The criteria reported beside the scene's two: thresholds fixed so that every test is
// read at the same ones (the scene's own stay the field's 0.95 and 5%).
struct OtherCriteria {
  double ru = 0.90;                  // -, ru_filtered at least this
  double double_amplitude = 0.025;   // -, a cycle's double-amplitude axial strain at least this
  double mean_effective_stress = 0.05;  // -, p' (averaged as ru is) at most this x sigma3'
};
inline constexpr OtherCriteria kOtherCriteria{};

class CyclicLoading : public Part {
 public:
  // `d50` (m) and `density` (kg/m^3): the grains', for the inertial number.
  CyclicLoading(const Cyclic& c, double sigma3, double H0, double kn_wall, double d50, double density);
  const char* name() const override { return "cyclic loading"; }
  unsigned hooks() const override { return motion | boundary | observe; }
  // A criterion met last step asks for this step's contacts (its moment's state), and
  // the last step for its own.
  bool needs_records(const StepContext& ctx) const override { return capture_due() || end_reason(ctx) != nullptr; }
  // Phase 0: the top platen's speed for this step, from the last step's loads.
  void on_motion(StepContext& ctx) override;
  // Phase 4: the end caps' pull (<= 0 Pa) on the beads between grains and platens,
  // updated from the platen's load (strain control) or the target (stress control).
  void on_boundary(StepContext& ctx) override;
  // The captures of a criterion met last step (their records here, their moments in
  // ctx.moments for the snapshots and VTK), the cycle count, ru, the cycle's strain
  // extremes, the criteria (ru and p' averaged over 1% of a period), the end, and what
  // the recorders read in ctx.cycle.
  void on_observe(StepContext& ctx) override;
  bool has_state() const override { return true; }
  std::string state() const override;
  void restore(const std::string& bytes, const std::string& file) override;

  double cycles(double t) const { return c_.frequency * t; }
  double amplitude() const { return 2.0 * c_.csr * sigma3_eff0_; }  // Pa, the target's (stress control)
  double deviator_target(double t) const;  // Pa (stress control)
  // The deviator the specimen carries this step, Pa: platen load and end caps over W.
  double deviator(const StepContext& ctx) const;
  double end_cap_pressure() const { return s_.end_pull; }  // Pa
  double ru(double u) const { return u / sigma3_eff0_; }
  double ru_filtered() const { return s_.ru_filtered; }  // what the criterion reads
  double double_amplitude() const { return s_.strain_max - s_.strain_min; }  // this cycle so far
  const std::string& stop_reason() const { return s_.stop_reason; }
  bool liquefied() const { return s_.n_ru == s_.n_ru && s_.n_strain == s_.n_strain; }  // both met (not NaN)

  // The cycles to each criterion, the per-cycle records, the state at liquefaction, why it ended.
  void summarise(const StepContext& ctx, Summary& s) const override;

 private:
  struct State {
    double end_pull = 0;                    // Pa, the end caps' extra pressure (<= 0)
    double top_force = 0;                   // N/m, its vertical resultant on the top end (> 0: up)
    double top_extent = 0;                  // m, the length of the upper end it acts on (0: not yet)
    double platen_stress = 0;               // Pa, the top platen's load over W at the last step
    // Pa, the deviator loop's addition to the compression's peak (the platen's load
    // target scaled by 1 + this / amplitude) and to the extension's (< 0: more pull).
    double push_correction = 0;
    double pull_correction = 0;
    int platen_contacts = 0;                // its contacts then
    double ru_filtered = 0, p_filtered = 0;  // -, Pa: ru and p' averaged over 1% of a period
    double q_filtered = 0;                  // Pa: the deviator, likewise
    double cycle_q_min = INFINITY, cycle_q_max = -INFINITY;  // Pa, this cycle's filtered deviator extremes
    bool compression_fed_back = false;      // this cycle's compression half has moved push_correction
    double last_time = -1;                  // s, the last step's time
    int cycle = 0;                          // current cycle, from 0
    double strain_min = INFINITY, strain_max = -INFINITY;  // -, this cycle's axial strain extremes
    double cycle_ru_max = -INFINITY, cycle_p_min = INFINITY;  // -, Pa
    double ru_max = -INFINITY, p_min = INFINITY;              // -, Pa
    double cycle_inertial_max = 0, inertial_max = 0;          // -, this cycle's and the test's largest I
    double n_ru = NAN, n_strain = NAN;      // cycles at liquefaction by each criterion
    double n_ru_90 = NAN, n_strain_2p5 = NAN, n_p_5pct = NAN;  // the same by kOtherCriteria
    bool pending_ru = false, pending_strain = false;  // met last step: captured this step
    MomentRecord state_ru, state_strain;
    std::vector<CycleRecord> per_cycle;
    std::string stop_reason;
    template <class V>
    void fields(V& v) {
      v("end_pull", end_pull);
      v("top_force", top_force);
      v("top_extent", top_extent);
      v("platen_stress", platen_stress);
      v("push_correction", push_correction);
      v("pull_correction", pull_correction);
      v("platen_contacts", platen_contacts);
      v("ru_filtered", ru_filtered);
      v("p_filtered", p_filtered);
      v("q_filtered", q_filtered);
      v("cycle_q_min", cycle_q_min);
      v("cycle_q_max", cycle_q_max);
      v("compression_fed_back", compression_fed_back);
      v("last_time", last_time);
      v("cycle", cycle);
      v("strain_min", strain_min);
      v("strain_max", strain_max);
      v("cycle_ru_max", cycle_ru_max);
      v("cycle_p_min", cycle_p_min);
      v("ru_max", ru_max);
      v("p_min", p_min);
      v("cycle_inertial_max", cycle_inertial_max);
      v("inertial_max", inertial_max);
      v("n_ru", n_ru);
      v("n_strain", n_strain);
      v("n_ru_90", n_ru_90);
      v("n_strain_2p5", n_strain_2p5);
      v("n_p_5pct", n_p_5pct);
      v("pending_ru", pending_ru);
      v("pending_strain", pending_strain);
      v("state_ru", state_ru);
      v("state_strain", state_strain);
      v("per_cycle", per_cycle);
      v("stop_reason", stop_reason);
    }
  };
  bool capture_due() const { return s_.pending_ru || s_.pending_strain; }
  void capture(StepContext& ctx, double u, double p_eff);
  // The deviator loop (shear.cyclic.deviator_feedback): at the end of each half cycle,
  // the side's correction moves by the gain times the shortfall of its filtered peak;
  // it scales that side's target, so the load keeps the sine's shape and the other side
  // is left alone.
  void feed_back(double n);
  // Why the test ends at this step ("cycles", "axial_strain_limit", "liquefaction" when
  // asked to stop there), or nullptr.
  const char* end_reason(const StepContext& ctx) const;

  // The inertial number of this step (GDR MiDi 2004), from the platen's strain rate and
  // the filtered p' (at least kOtherCriteria's 5% of sigma3', so that it stays finite
  // as a liquefying specimen's p' falls to nothing).
  double inertial_number(const StepContext& ctx) const;

  Cyclic c_;
  double sigma3_eff0_, H0_, kn_wall_, d50_, density_;
  double seating_;  // Pa, the platen's least load (over W)
  State s_;
};

}  // namespace porebox
