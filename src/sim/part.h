#pragma once
// A part of a stage, as LAMMPS's fixes and computes or YADE's engines: one thing that
// acts in a step or reads it (a servo, the cyclic drive, a recorder, the checkpoints).
// A part says which phases of the step (sim/step.h) it hooks; a stage is the list of
// its parts, each hook run in list order, so a part that sets what another reads comes
// before it. Before each step the step asks every part whether it needs that step's
// contact records. What parts hand each other travels in the StepContext, in the open.
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "specimen/measure.h"

namespace porebox {

struct FluidCoupling;
struct Summary;

// What a step hands its parts. The step fills the first block at its start; the parts
// fill the rest as they run.
struct StepContext {
  explicit StepContext(Assembly& assembly) : a(assembly) {}
  Assembly& a;
  SpecimenMeasures m;            // measured at the step's start (nothing moves until it integrates)
  FluidCoupling* fluid = nullptr;  // the pore fluid's phase (null: none)
  double sigma3 = 0;             // Pa, the stage's confining stress
  double strain = 0;             // -, axial strain from the shear's initial height (0 before shear)
  double axis = 0;               // -, what outputs are due at: the axial strain, or a cyclic test's cycles
  double cell_pressure = 0;      // Pa, the cell pressure on the membrane this step (a servo may set it)
  double lateral_stress = NAN;   // Pa, sigma3' the lateral walls carry this step (NaN: no lateral walls)
  bool last = false;             // this is the stage's last step (set in observe by its end condition)
  bool stop = false;             // a part ends the stage here, before damping (nothing integrated)
  // Pa, what each membrane bead carries this step (set in phase 4 by the membrane's load;
  // null: no membrane load): the fluid's audit reads it.
  const std::vector<double>* bead_load = nullptr;
  // A cyclic test's state this step, set in observe by the cyclic loading before the
  // recorders, the snapshots and the progress read it (absent: a monotonic test).
  struct Cycle {
    double cycles = 0;            // -, cycles so far
    double deviator = 0;          // Pa, q the specimen carries (platen load and end caps over W)
    double deviator_target = 0;   // Pa, stress control's target (0 under strain control)
    double ru = 0;                // -, du / sigma3' this step
    double ru_filtered = 0;       // -, over 1% of a period: what the criterion reads
    double double_amplitude = 0;  // -, this cycle's axial strain range so far
    double end_cap_pressure = 0;  // Pa, the end caps' pull (<= 0)
    const char* end_reason = nullptr;  // why the test ends at this step (null: it goes on)
  };
  std::optional<Cycle> cycle;
  // Moments met this step that the snapshot and VTK parts capture by name (a cyclic
  // test's liquefaction by ru and by strain), at `cycle->cycles`.
  std::array<const char*, 2> moments{};
  int moment_count = 0;
};

class Part {
 public:
  enum Hook : unsigned {
    motion = 1u << 0,         // phase 0: platen speeds, grain radii
    boundary = 1u << 1,       // phase 4: loads on the membrane and the end caps
    observe = 1u << 2,        // after phase 4: reads this step's forces at its positions
    between_steps = 1u << 3,  // after the step, the state whole: progress, checkpoints
  };
  virtual ~Part() = default;
  virtual const char* name() const = 0;
  virtual unsigned hooks() const = 0;
  // Before the step (the first block of the context filled): whether this part reads
  // this step's contact records (writing them costs a pass over memory).
  virtual bool needs_records(const StepContext&) const { return false; }
  virtual void on_motion(StepContext&) {}
  virtual void on_boundary(StepContext&) {}
  virtual void on_observe(StepContext&) {}
  virtual void on_between_steps(StepContext&) {}
  // The summary fields this part reports, its own (after the stage, on its last step's
  // context): as a LAMMPS compute adds its own output, no other part writes them.
  virtual void summarise(const StepContext&, Summary&) const {}
  // The state a checkpoint keeps of this part (base/state_fields.h: its field list
  // encoded), and the same put back into a part built afresh when a run resumes.
  virtual bool has_state() const { return false; }
  virtual std::string state() const { return {}; }
  virtual void restore(const std::string& /*bytes*/, const std::string& /*file*/) {}
};

class PoreFluid;
// The step's pore fluid, or null without one.
const PoreFluid* pore_fluid(const StepContext& ctx);

// The mean pore pressure this step, Pa: the fluid's, or under constant volume
// sigma3 - sigma3', the cell pressure the servo took off.
double mean_pore_pressure(const StepContext& ctx);

}  // namespace porebox
