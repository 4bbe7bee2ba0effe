#include "sim/checkpointer.h"

#include "base/interrupt.h"
#include "sim/fluid_coupling.h"

namespace porebox {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

double Checkpointer::shear_wall_time() const { return setup_.shear_wall_time_before + seconds_since(setup_.shear_start); }

void Checkpointer::on_between_steps(StepContext& ctx) {
  const bool stopping = pending_signal() != 0;
  if (stopping || (setup_.every > 0 && ctx.a.steps % setup_.every == 0)) save(ctx);
  if (stopping) summary_.checkpoint_step = ctx.a.steps;
}

void Checkpointer::save(const StepContext& ctx) const {
  if (setup_.path.empty()) return;
  const Assembly& a = ctx.a;
  Checkpoint c;
  c.bodies = capture(a);
  c.bodies.sigma3 = setup_.sigma3;
  c.scene_hash = setup_.scene_hash;
  c.written_by = setup_.written_by;
  c.dt = setup_.dt;
  c.solver = a.world->solver_state();
  c.start = setup_.start;
  c.steps = a.steps;
  c.time = a.time;
  c.axial_strain = ctx.strain;
  c.shear_wall_time = shear_wall_time();
  for (const Part* p : parts_)
    if (p->has_state()) c.parts.push_back({p->name(), p->state()});
  if (fluid_) c.fluid = fluid_->fluid->state();
  c.summary = summary_before_;
  c.series_bytes = std::int64_t(series_.bytes());
  c.wall_time = setup_.wall_time_before + seconds_since(setup_.run_start);
  save_checkpoint(setup_.path, c);
}

}  // namespace porebox
