#include "sim/watch.h"

#include "observe/summary.h"

namespace porebox {

void Watch::record_end(const std::string& stage, long long step) {
  ended_.push_back(stage + " at step " + std::to_string(step));
  if (stage != "shear") ended_preparation_ = true;
}

WatchPart::WatchPart(Watch& watch, const char* stage, MeasureFn measures)
    : watch_(watch), stage_(stage), index_(watch.begin_stage(stage)), measures_(std::move(measures)) {}

void WatchPart::on_observe(StepContext& ctx) {
  ++steps_;
  watch_.count_step();
  const StepId id{index_, steps_, watch_.steps_observed()};
  if (!watch_.due(id)) return;
  StepView view;
  view.stage = stage_;
  view.id = id;
  view.ctx = &ctx;
  view.measures = [this, &ctx] { return measures_(ctx); };
  if (watch_.look(view)) return;
  ctx.last = ctx.stop = true;
  ended_ = true;
  watch_.record_end(stage_, steps_);
}

void WatchPart::summarise(const StepContext&, Summary& s) const {
  if (ended_) s.stop_reason = "callback";
}

}  // namespace porebox
