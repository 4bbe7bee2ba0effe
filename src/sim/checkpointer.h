#pragma once
// Checkpoints during shear (sim/checkpoint.h), between steps, where the state is whole:
// every checkpoint_every steps, and when a signal arrived (the run then stops, its
// summary naming the step). It gathers the bodies, Box2D's solver state, the shear's
// clock, each stateful part's state by name and the pore fluid's.
#include <chrono>
#include <string>
#include <vector>

#include "base/output_files.h"
#include "observe/summary.h"
#include "sim/checkpoint.h"
#include "sim/part.h"

namespace porebox {

struct FluidCoupling;

class Checkpointer : public Part {
 public:
  struct Setup {
    std::string path;                 // "" = no checkpoints
    std::int64_t every = 0;           // steps between checkpoints; 0 = only when stopped by a signal
    std::string scene_hash, written_by;
    double dt = 0, sigma3 = 0;        // s, Pa
    ShearStart start;
    double shear_wall_time_before = 0;  // s, shearing before this process
    double wall_time_before = 0;        // s, the run before this process
    std::chrono::steady_clock::time_point run_start, shear_start;  // of this process
  };
  // `parts`: the stage's, whose states it keeps; `summary`: the summary as the shear
  // found it (the checkpoint's) and the one it marks when a signal stops the run.
  Checkpointer(Setup setup, const std::vector<Part*>& parts, const FluidCoupling* fluid, const SeriesWriter& series,
               Summary summary_before, Summary& summary)
      : setup_(std::move(setup)), parts_(parts), fluid_(fluid), series_(series),
        summary_before_(std::move(summary_before)), summary_(summary) {}
  const char* name() const override { return "checkpoints"; }
  unsigned hooks() const override { return between_steps; }
  void on_between_steps(StepContext& ctx) override;
  // Seconds spent shearing, this process and before.
  double shear_wall_time() const;

 private:
  void save(const StepContext& ctx) const;
  Setup setup_;
  const std::vector<Part*>& parts_;
  const FluidCoupling* fluid_;
  const SeriesWriter& series_;
  Summary summary_before_;
  Summary& summary_;
};

}  // namespace porebox
