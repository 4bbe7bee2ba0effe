#pragma once
// The shear's progress line on a terminal (sim/run_guard.h: Progress), between steps,
// every 100 steps: the strain, or a cyclic test's cycle, ru and strain.
#include "sim/part.h"
#include "sim/run_guard.h"

namespace porebox {

class ShearProgress : public Part {
 public:
  // `end`: the axial strain or the cycles it runs to (a cyclic test's, from ctx.cycle).
  ShearProgress(std::ostream* out, const char* method, double end);
  const char* name() const override { return "progress"; }
  unsigned hooks() const override { return between_steps; }
  void on_between_steps(StepContext& ctx) override;
  // The stage's last line: where it ended.
  void done(const StepContext& ctx);

 private:
  static constexpr int kEvery = 100;  // steps between updates
  Progress bar_;
  double end_;
};

}  // namespace porebox
