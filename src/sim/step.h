#pragma once
// The time step, written once. Every stage (generation, consolidation, shear), the
// verification scenes and the benchmarks advance an assembly through it; a stage says
// what moves its platens, what loads its boundary and what it reads, and the step runs
// the phases in this order:
//   0. motion          platen speeds from what the last step measured (servos, cycles)
//   1. pairs           Box2D's broad phase: pairs whose fattened boxes overlap
//   2. contact forces  the spring law on this step's positions, every pair
//   3. fluid forces    cells <- grains, pressure solve, buoyancy, drag, the membrane's
//                      pore push (only when the stage has a pore fluid)
//   4. boundary loads  the cell pressure on the membrane, the area servo, the end caps
//      observe         the stage reads this step's forces at this step's positions
//   5. damping         local damping on each body's total force
//   6. integrate       the disks' rotation; Box2D's step (translation, membrane links)
//   7. guards          NaN, overlap, force range, energy: stop with a message
// Every force of the step exists before damping, which needs each body's total.
#include <chrono>
#include <functional>

#include "sim/fluid_coupling.h"
#include "sim/run_guard.h"
#include "specimen/assembly.h"

namespace porebox {

// Wall time spent in the phases, s (filled when StepPhases::times is set).
struct StepTimes {
  double motion_and_forces = 0;  // phases 0-2
  double loads = 0;              // phases 3-4
  double integrate = 0;          // phases 5-6
};

struct StepPhases {
  const char* stage = "";  // named in guard messages
  std::function<void(Assembly&)> motion;    // phase 0 (none when empty)
  FluidCoupling* fluid = nullptr;           // phase 3 (none when null)
  double cell_pressure = 0;                 // Pa, the cell pressure phase 3 puts on the membrane
  std::function<void(Assembly&)> boundary;  // phase 4 (none when empty)
  // After phase 4; returns true to end the stage before damping (nothing integrated).
  std::function<bool(Assembly&)> observe;
  int check_every = 100;  // steps between guard checks; 0: none
  GuardLimits limits;
  EnergyGuard* energy = nullptr;  // the energy check too (shear)
  StepTimes* times = nullptr;     // per-phase wall time (benchmarks)
};

// One step of `a` (a.dt, a.time, a.steps advance). `record`: the contact pass keeps
// this step's contact records (what observe and the guards read). Returns false when
// observe ended the stage. Throws UnstableRun from the guards or a diverged solve.
bool step(Assembly& a, const StepPhases& phases, bool record);

}  // namespace porebox
