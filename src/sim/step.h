#pragma once
// The time step, written once. Every stage (generation, consolidation, shear), the
// verification scenes and the benchmarks advance an assembly through it; a stage is a
// list of parts (sim/part.h), each hooking the phases it acts in, and the step runs
// the phases in this order:
//      measure         height, area, width, the membrane's inner points, once
//   0. motion          parts: platen speeds from what the last step measured, radii
//   1. pairs           Box2D's broad phase: pairs whose fattened boxes overlap
//   2. contact forces  the spring law on this step's positions, every pair
//   3. fluid forces    cells <- grains, pressure solve, buoyancy, drag, the pore
//                      pressure at each bead (only when the stage has a pore fluid):
//                      computed beside the contact pass, on another thread (both only
//                      read the positions), and added to the grains after the contacts'
//                      forces, so each body's sum is made in this order
//   4. boundary loads  parts: the cell pressure (less u) on the membrane, the area
//                      servo, the end caps
//      observe         parts: read this step's forces at this step's positions
//   5. damping         local damping on each body's total force
//   6. integrate       the disks' rotation; Box2D's step (translation, membrane links)
//   7. guards          NaN, overlap, force range, energy: stop with a message
// Every force of the step exists before damping, which needs each body's total.
#include <vector>

#include "sim/fluid_coupling.h"
#include "sim/part.h"
#include "sim/run_guard.h"

namespace porebox {

// Wall time spent in each phase, s (filled when Stage::times is set). Damping and
// integration are one entry: the engine does both in one pass over the bodies. The
// fluid forces are the overlay's own time on its thread; the contact forces the rest
// of the pass they share (on one thread, the contact pass's own time).
struct StepTimes {
  double measure = 0, motion = 0, pairs = 0, contact_forces = 0, fluid_forces = 0, boundary_loads = 0,
         observe = 0, damping_and_integration = 0, guards = 0;

  // f(name, seconds) for every phase, in the step's order; Self is StepTimes or const.
  template <class Self, class F>
  static void fields(Self& t, F&& f) {
    f("measure", t.measure);
    f("motion", t.motion);
    f("pairs", t.pairs);
    f("contact_forces", t.contact_forces);
    f("fluid_forces", t.fluid_forces);
    f("boundary_loads", t.boundary_loads);
    f("observe", t.observe);
    f("damping_and_integration", t.damping_and_integration);
    f("guards", t.guards);
  }
};

// How a shear reads its progress off the measures: the axial strain from the height
// at the start of shear, and the axis its outputs are due at (the strain, or a cyclic
// test's cycles f t).
struct ShearClock {
  double H0 = 0;         // m
  double frequency = 0;  // Hz, a cyclic test's; 0: monotonic
  double strain(const SpecimenMeasures& m) const { return (H0 - m.height) / H0; }
  double cycles(double time) const { return frequency * time; }
};

struct Stage {
  const char* name = "";             // named in guard messages
  std::vector<Part*> parts;          // hooks run in this order
  FluidCoupling* fluid = nullptr;    // phase 3 (none when null)
  const ShearClock* clock = nullptr;  // the context's strain and axis (none before shear)
  double sigma3 = 0;                 // Pa, the stage's confining stress
  double cell_pressure = 0;          // Pa, the membrane's cell pressure unless a part sets it
  int check_every = 100;             // steps between guard checks; 0: none
  GuardLimits limits;
  EnergyGuard* energy = nullptr;  // the energy check too (shear)
  StepTimes* times = nullptr;     // per-phase wall time (benchmarks)
};

// One step of ctx.a (its dt, time and steps advance). The contact pass keeps this
// step's contact records when `record`, when a part needs them or when the guards
// check after this step. Returns false when a part ended the stage in observe.
// Throws UnstableRun from the guards or a diverged solve.
bool step(const Stage& stage, StepContext& ctx, bool record = false);

// Steps until a part ends the stage; after each step the parts hooked between steps,
// then a pending signal ends the run (base/interrupt.h).
void run_stage(const Stage& stage, StepContext& ctx);

}  // namespace porebox
