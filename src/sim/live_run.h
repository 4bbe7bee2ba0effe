#pragma once
// A run shown step by step (the Python module's porebox.Simulation): `porebox run` on a
// thread of its own, which waits at the observe phase of the steps it is asked to stop
// at, so that the caller reads the assembly there and then lets it go on. It is the same
// run, writing the same files byte for byte (timings aside): looking only reads, and the
// run's thread and the caller's never act at once (each waits while the other does).
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "sim/run.h"
#include "sim/watch.h"

namespace porebox {

class LiveRun : public Watch {
 public:
  // Called on the run's thread at the steps its callbacks are due; false ends the stage.
  using Callback = std::function<bool(const StepView&)>;

  // opt.out_dir as `porebox run --out`; nothing starts until advance().
  LiveRun(LoadedScene scene, RunOptions opt);
  ~LiveRun();  // closes a run still going (close())
  LiveRun(const LiveRun&) = delete;
  LiveRun& operator=(const LiveRun&) = delete;

  // `callback` at every stage step that is a multiple of one of `every` (steps, > 0).
  // Set while the run waits or before it starts.
  void set_callback(std::vector<long long> every, Callback callback);

  enum class Until { steps, next_stage, end };
  // Lets the run go until `n` more steps were taken (it then waits at the observe phase
  // of the last), until the next stage's first step, or to its end. Returns true when
  // it waits, false when the run has ended. SIGINT and SIGTERM stop it meanwhile as
  // they stop `porebox run`.
  bool advance(Until until, long long n = 0);
  // Ends a run that waits as SIGINT would (its outputs so far, a checkpoint while
  // shearing) and waits for its end; nothing when it has ended or never started.
  void close();

  bool started() const { return started_; }
  bool finished() const { return finished_; }
  // Waiting, or in a callback: the step it is at; else null.
  const StepView* view() const { return view_; }
  int exit_code() const { return code_; }               // once finished: porebox run's
  const std::string& said() const { return said_; }     // its stdout
  const std::string& errors() const { return errors_; } // its stderr (progress aside)

  // Watch
  int begin_stage(const char* name) override;
  bool due(const StepId& id) const override;
  bool look(const StepView& view) override;

 private:
  void work();
  bool callback_due(long long stage_step) const;
  bool pause_due(const StepId& id) const;

  LoadedScene scene_;
  RunOptions opt_;
  std::vector<long long> every_;
  Callback callback_;
  Until until_ = Until::end;
  long long target_ = 0;      // Until::steps: the run step to wait at
  int stage_at_request_ = 0;  // Until::next_stage: the stage it was in
  int stages_ = 0;            // stages begun
  bool closing_ = false;

  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool started_ = false, waiting_ = false, finished_ = false;
  const StepView* view_ = nullptr;
  int code_ = 0;
  std::string said_, errors_;
};

}  // namespace porebox
