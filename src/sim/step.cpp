#include "sim/step.h"

#include <chrono>
#include <functional>
#include <sstream>

#include "base/interrupt.h"
#include "fluid/pressure_solver.h"

namespace porebox {

namespace {

using Clock = std::chrono::steady_clock;

// Adds the time since `t` to `slot` and restarts `t` (no clock read without times).
class PhaseTimer {
 public:
  explicit PhaseTimer(StepTimes* times) : times_(times), t_(times ? Clock::now() : Clock::time_point()) {}
  void lap(double StepTimes::*slot) {
    if (!times_) return;
    const Clock::time_point now = Clock::now();
    times_->*slot += std::chrono::duration<double>(now - t_).count();
    t_ = now;
  }
  // A lap two phases shared: `part` seconds of it to `part_slot`, the rest to `slot`.
  void lap_shared(double StepTimes::*slot, double StepTimes::*part_slot, double part) {
    if (!times_) return;
    times_->*part_slot += part;
    times_->*slot -= part;
    lap(slot);
  }
  bool timing() const { return times_ != nullptr; }

 private:
  StepTimes* times_;
  Clock::time_point t_;
};

void run_hook(const Stage& s, StepContext& ctx, Part::Hook hook, void (Part::*call)(StepContext&)) {
  for (Part* p : s.parts)
    if (p->hooks() & hook) (p->*call)(ctx);
}

// Phase 3 (beside the contact pass): a pressure solve that diverged is an unstable
// run, named like a guard trip.
void fluid_forces(const Stage& s, StepContext& ctx) {
  try {
    s.fluid->step(ctx.a, ctx.m.boundary);
  } catch (const SolverDiverged& e) {
    std::ostringstream m;
    m << "unstable: " << e.what() << " (stage " << s.name << ", step " << ctx.a.steps << ", t = " << ctx.a.time
      << " s)";
    throw UnstableRun(m.str());
  }
}

// The step's first block of the context: what every part reads.
void begin(const Stage& s, StepContext& ctx) {
  measure_specimen(ctx.a, ctx.m);
  ctx.fluid = s.fluid;
  ctx.sigma3 = s.sigma3;
  ctx.cell_pressure = s.cell_pressure;
  ctx.lateral_stress = NAN;
  ctx.strain = s.clock ? s.clock->strain(ctx.m) : 0.0;
  ctx.axis = s.clock && s.clock->frequency > 0 ? s.clock->cycles(ctx.a.time) : ctx.strain;
  ctx.last = ctx.stop = false;
  ctx.bead_load = nullptr;
  ctx.cycle.reset();
  ctx.moment_count = 0;
}

bool needs_records(const Stage& s, const StepContext& ctx, bool record) {
  if (record || (s.check_every > 0 && (ctx.a.steps + 1) % s.check_every == 0)) return true;
  for (const Part* p : s.parts)
    if (p->needs_records(ctx)) return true;
  return false;
}

}  // namespace

bool step(const Stage& s, StepContext& ctx, bool record) {
  Assembly& a = ctx.a;
  DemWorld& w = *a.world;
  PhaseTimer timer(s.times);
  begin(s, ctx);                                                      //    measure
  w.set_recording(needs_records(s, ctx, record));
  timer.lap(&StepTimes::measure);
  run_hook(s, ctx, Part::motion, &Part::on_motion);                   // 0. motion
  timer.lap(&StepTimes::motion);
  w.begin_step();
  w.find_pairs();                                                     // 1. pairs
  timer.lap(&StepTimes::pairs);
  double fluid_seconds = 0;  // the overlay's own time, on its thread
  auto fluid_beside = [&] {
    const Clock::time_point t0 = timer.timing() ? Clock::now() : Clock::time_point();
    fluid_forces(s, ctx);
    if (timer.timing()) fluid_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  };
  const std::function<void()> beside = s.fluid ? std::function<void()>(std::ref(fluid_beside)) : nullptr;
  w.compute_contact_forces(a.dt, beside);  // 2. contact forces, 3. fluid
  if (s.fluid) s.fluid->add_to_grains(a);  //    forces beside them
  timer.lap_shared(&StepTimes::contact_forces, &StepTimes::fluid_forces, fluid_seconds);
  run_hook(s, ctx, Part::boundary, &Part::on_boundary);               // 4. boundary loads
  timer.lap(&StepTimes::boundary_loads);
  run_hook(s, ctx, Part::observe, &Part::on_observe);                 //    observe
  timer.lap(&StepTimes::observe);
  if (ctx.stop) return false;
  w.integrate(a.dt);                                                  // 5. damping, 6. integrate
  a.time += a.dt;
  ++a.steps;
  timer.lap(&StepTimes::damping_and_integration);
  if (s.check_every > 0 && a.steps % s.check_every == 0)              // 7. guards
    check_stability(a, s.name, s.limits, s.energy);
  timer.lap(&StepTimes::guards);
  return true;
}

void run_stage(const Stage& s, StepContext& ctx) {
  while (step(s, ctx)) {
    run_hook(s, ctx, Part::between_steps, &Part::on_between_steps);
    check_interrupt(s.name, ctx.a.steps, ctx.a.time);
  }
}

}  // namespace porebox
