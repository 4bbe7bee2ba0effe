#pragma once
// An onlooker a run shows its steps to (the Python module's live Simulation,
// sim/live_run.h). Given one (RunOptions::watch), every stage of the run carries a
// WatchPart in its observe hook, after the end conditions and before the recorders: a
// stage it ends writes its last outputs there, as at its own end. The onlooker is asked
// `due` before each step (cheap: no look is taken); `look` only on the steps it is due.
// A run without one is the same run, step for step.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "sim/part.h"

namespace porebox {

// A stage's measures of a step, by name and value (units in the names).
using Measures = std::vector<std::pair<std::string, double>>;

// Which step: of which stage, its place in the stage and in the run.
struct StepId {
  int stage_index = 0;       // stages begun in the run, from 0 (a tuned preparation repeats them)
  long long stage_step = 0;  // this stage's steps so far, this one included (from 1)
  long long run_step = 0;    // the run's steps so far, this one included (from 1)
};

// What the onlooker is shown: a step at its observe phase (the positions at the step's
// start, every force of the step on them) and the stage's measures of it.
struct StepView {
  const char* stage = "";  // "generation", "consolidation" or "shear"
  StepId id;
  const StepContext* ctx = nullptr;
  std::function<Measures()> measures;  // computed when asked
};

class Watch {
 public:
  virtual ~Watch() = default;
  // A stage begins; returns its index.
  virtual int begin_stage(const char* name) = 0;
  // Whether it looks at the step; asked before the step too (a look reads the step's
  // contact records).
  virtual bool due(const StepId& id) const = 0;
  // Looks at the step; false ends the stage there. An exception fails the run with its message.
  virtual bool look(const StepView& view) = 0;

  // The stages it ended, "consolidation at step 1200" (summary: stages_ended_by_callback).
  const std::vector<std::string>& ended() const { return ended_; }
  bool ended_a_preparation() const { return ended_preparation_; }
  void record_end(const std::string& stage, long long step);
  long long steps_observed() const { return steps_; }  // the run's steps so far
  void count_step() { ++steps_; }

 private:
  long long steps_ = 0;
  std::vector<std::string> ended_;
  bool ended_preparation_ = false;
};

// A stage's onlooker as a part: counts the stage's steps, looks when due, ends the stage
// when the look says so.
class WatchPart : public Part {
 public:
  using MeasureFn = std::function<Measures(const StepContext&)>;
  WatchPart(Watch& watch, const char* stage, MeasureFn measures);
  const char* name() const override { return "watch"; }
  unsigned hooks() const override { return observe; }
  bool needs_records(const StepContext&) const override {
    return watch_.due({index_, steps_ + 1, watch_.steps_observed() + 1});
  }
  void on_observe(StepContext& ctx) override;
  // A stage ended by a look: its stop_reason "callback".
  void summarise(const StepContext&, Summary& s) const override;
  bool ended() const { return ended_; }  // this stage was ended by a look

 private:
  Watch& watch_;
  const char* stage_;
  int index_;
  long long steps_ = 0;
  MeasureFn measures_;
  bool ended_ = false;
};

}  // namespace porebox
