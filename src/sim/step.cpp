#include "sim/step.h"

#include <sstream>

#include "fluid/pressure_solver.h"

namespace porebox {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Phase 3: a pressure solve that diverged is an unstable run, named like a guard trip.
void fluid_forces(Assembly& a, const StepPhases& p) {
  try {
    p.fluid->step(a, p.cell_pressure);
  } catch (const SolverDiverged& e) {
    std::ostringstream m;
    m << "unstable: " << e.what() << " (stage " << p.stage << ", step " << a.steps << ", t = " << a.time << " s)";
    throw UnstableRun(m.str());
  }
}

}  // namespace

bool step(Assembly& a, const StepPhases& p, bool record) {
  DemWorld& w = *a.world;
  const Clock::time_point t0 = p.times ? Clock::now() : Clock::time_point();
  if (p.motion) p.motion(a);        // 0. motion
  w.set_recording(record);
  w.begin_step();
  w.find_pairs();                   // 1. pairs
  w.compute_contact_forces(a.dt);   // 2. contact forces
  const Clock::time_point t1 = p.times ? Clock::now() : Clock::time_point();
  if (p.fluid) fluid_forces(a, p);  // 3. fluid forces
  if (p.boundary) p.boundary(a);    // 4. boundary loads
  if (p.times) {
    p.times->motion_and_forces += std::chrono::duration<double>(t1 - t0).count();
    p.times->loads += seconds_since(t1);
  }
  if (p.observe && p.observe(a)) return false;
  const Clock::time_point t2 = p.times ? Clock::now() : Clock::time_point();
  w.integrate(a.dt);                // 5. damping, 6. integrate
  a.time += a.dt;
  ++a.steps;
  if (p.times) p.times->integrate += seconds_since(t2);
  if (p.check_every > 0 && a.steps % p.check_every == 0)  // 7. guards
    check_stability(a, p.stage, p.limits, p.energy);
  return true;
}

}  // namespace porebox
