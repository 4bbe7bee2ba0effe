#pragma once
// Cyclic undrained loading (shear.cyclic), two-way from the consolidated state: what
// moves the top platen and pulls the end caps each step, and what the cycles are
// measured by: the excess pore-pressure ratio ru = du / sigma3', the double-amplitude
// axial strain of each cycle, the mean effective stress, and liquefaction by both
// usual criteria (first ru >= ru_liquefaction, first double amplitude >=
// strain_liquefaction).
//
// The platens push only. Compression goes through the top platen; extension (q < 0)
// through a pull on the end caps (membrane.h, apply_end_cap_pressure), as a triaxial
// piston pulls on the top cap; the platen keeps a seating load so the specimen's
// height stays measured. The deviator is then q = (platen load + end caps' push) / W.
//   stress control: q follows 2 csr sigma3' sin(2 pi f t): the platen's servo on the
//                   stiffness of its contacts, capped at max_strain_rate, while q > 0;
//                   the end caps' pull while q < 0;
//   strain control: the axial strain follows strain_amplitude sin(2 pi f t); the end
//                   caps' pull keeps the seating load while the specimen extends.
#include <string>
#include <vector>

#include "observe/summary.h"
#include "specimen/assembly.h"

namespace porebox {

class CyclicLoading {
 public:
  CyclicLoading(const Cyclic& c, double sigma3, double H0, double kn_wall);
  // A resumed run: the state a checkpoint kept (state()).
  CyclicLoading(const Cyclic& c, double sigma3, double H0, double kn_wall, const std::string& saved);
  std::string state() const;

  double cycles(double t) const { return c_.frequency * t; }
  double deviator_target(double t) const;  // Pa (stress control)

  // Phase 0: the top platen's speed for this step, from the last step's loads (as
  // observe() kept them).
  void drive(Assembly& a, double dt);
  // Phase 4: the end caps' pull (<= 0 Pa) on the beads between grains and platens,
  // updated from the platen's load (strain control) or the target (stress control).
  void pull_end_caps(Assembly& a, double dt);
  // The deviator the specimen carries this step, Pa: platen load and end caps over W.
  double deviator(const Assembly& a) const;
  double end_cap_pressure() const { return s_.end_pull; }  // Pa

  // After a step's forces: cycle count, ru, strain extremes of the cycle, criteria.
  // u: mean pore pressure (Pa), p_eff: mean effective stress (Pa); ru and p' enter the
  // extremes and the criterion averaged over 1% of a period.
  void observe(const Assembly& a, double strain, double u, double p_eff);
  double ru(double u) const { return u / sigma3_eff0_; }
  double ru_filtered() const { return s_.ru_filtered; }  // what the criterion reads
  double double_amplitude() const { return s_.strain_max - s_.strain_min; }  // this cycle so far
  // A criterion was met this step: the next step keeps its contact records so that
  // capture() reads this moment's contacts and fabric (one step later).
  bool capture_due() const { return s_.pending_ru || s_.pending_strain; }
  // Returns the moments captured: "liquefaction_ru", "liquefaction_strain".
  std::vector<std::string> capture(const Assembly& a, double strain, double u, double p_eff);
  // Why the test ends at this step ("cycles", "axial_strain_limit", "liquefaction" when
  // asked to stop there), or nullptr; stop() records it as stop_reason().
  const char* end_reason(const Assembly& a, double strain) const;
  void stop(const char* reason) { s_.stop_reason = reason; }
  const std::string& stop_reason() const { return s_.stop_reason; }
  bool liquefied() const { return s_.n_ru == s_.n_ru && s_.n_strain == s_.n_strain; }  // both met (not NaN)

  void summarise(Summary& s, double time) const;

 private:
  struct State {
    double end_pull = 0;                    // Pa, the end caps' extra pressure (<= 0)
    double top_force = 0;                   // N/m, its vertical resultant on the top end (> 0: up)
    double top_extent = 0;                  // m, the length of the upper end it acts on (0: not yet)
    double platen_stress = 0;               // Pa, the top platen's load over W at the last step
    int platen_contacts = 0;                // its contacts then
    double ru_filtered = 0, p_filtered = 0;  // ru and p' (Pa) averaged over 1% of a period
    double last_time = -1;                   // s, the last step's time
    int cycle = 0;                          // current cycle, from 0
    double strain_min = INFINITY, strain_max = -INFINITY;  // this cycle's axial strain extremes
    double cycle_ru_max = -INFINITY, cycle_p_min = INFINITY;
    double ru_max = -INFINITY, p_min = INFINITY;
    double n_ru = NAN, n_strain = NAN;      // cycles at liquefaction by each criterion
    bool pending_ru = false, pending_strain = false;
    json state_ru, state_strain, per_cycle = json::array();
    std::string stop_reason;
  };
  Cyclic c_;
  double sigma3_eff0_, H0_, kn_wall_;
  double seating_;  // Pa, the platen's least load (over W)
  double height_ = 0, area_ = 0;  // m, m^2: this step's specimen, measured by drive()
  State s_;
};

}  // namespace porebox
