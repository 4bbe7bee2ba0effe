#include "sim/live_run.h"

#include <csignal>
#include <sstream>

#include "base/exit_code.h"
#include "base/interrupt.h"

namespace porebox {

LiveRun::LiveRun(LoadedScene scene, RunOptions opt) : scene_(std::move(scene)), opt_(std::move(opt)) {
  opt_.watch = this;
}

LiveRun::~LiveRun() { close(); }

void LiveRun::set_callback(std::vector<long long> every, Callback callback) {
  every_ = std::move(every);
  callback_ = std::move(callback);
}

int LiveRun::begin_stage(const char*) { return stages_++; }

bool LiveRun::callback_due(long long stage_step) const {
  if (!callback_) return false;
  for (long long e : every_)
    if (stage_step % e == 0) return true;
  return false;
}

bool LiveRun::pause_due(const StepId& id) const {
  switch (until_) {
    case Until::steps: return id.run_step == target_;
    case Until::next_stage: return id.stage_index > stage_at_request_;
    case Until::end: return false;
  }
  return false;
}

bool LiveRun::due(const StepId& id) const { return !closing_ && (callback_due(id.stage_step) || pause_due(id)); }

bool LiveRun::look(const StepView& v) {
  struct Shown {  // the view is the caller's to read until the look returns or throws
    const StepView*& slot;
    ~Shown() { slot = nullptr; }
  } shown{view_ = &v};
  const bool go_on = callback_due(v.id.stage_step) ? callback_(v) : true;
  if (pause_due(v.id)) {
    std::unique_lock<std::mutex> lock(mutex_);
    waiting_ = true;
    changed_.notify_all();
    changed_.wait(lock, [this] { return !waiting_; });
    if (closing_) request_interrupt(SIGINT);  // the step ends, then the run, as on Ctrl-C
  }
  return go_on;
}

void LiveRun::work() {
  std::ostringstream out, err;
  int code = kExitFailed;
  try {
    code = run_scene(scene_, opt_, out, err);
  } catch (const std::exception& e) {  // run_scene reports its own; this is what escaped it
    err << "porebox: " << e.what() << "\n";
  }
  std::lock_guard<std::mutex> lock(mutex_);
  code_ = code;
  said_ = out.str();
  errors_ = err.str();
  finished_ = true;
  changed_.notify_all();
}

bool LiveRun::advance(Until until, long long n) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (finished_) return false;
  until_ = until;
  target_ = steps_observed() + n;
  stage_at_request_ = view_ ? view_->id.stage_index : -1;
  if (!started_) {
    stage_at_request_ = 0;  // the first stage is under way at its first step
    started_ = true;
    thread_ = std::thread([this] { work(); });
  } else {
    install_interrupt_handlers();  // the caller's own were back while the run waited
    waiting_ = false;
    changed_.notify_all();
  }
  changed_.wait(lock, [this] { return waiting_ || finished_; });
  return !finished_;
}

void LiveRun::close() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (started_ && !finished_) {
      closing_ = true;
      waiting_ = false;
      changed_.notify_all();
      changed_.wait(lock, [this] { return finished_; });
    }
  }
  if (thread_.joinable()) thread_.join();
}

}  // namespace porebox
