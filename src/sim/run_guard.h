#pragma once
// Watching a run: the stability guard (NaN, overlap beyond a bound) and the
// progress line on a terminal. A guard trip throws UnstableRun, which the CLI turns
// into exit code 3 after the outputs so far are flushed.
#include <chrono>
#include <iosfwd>
#include <stdexcept>
#include <string>

#include "specimen/assembly.h"

namespace porebox {

class UnstableRun : public std::runtime_error {
 public:
  explicit UnstableRun(const std::string& what) : std::runtime_error(what) {}
};

// A stage that cannot finish (no equilibrium within its time budget): exit code 1.
class StageFailed : public std::runtime_error {
 public:
  explicit StageFailed(const std::string& what) : std::runtime_error(what) {}
};

struct GuardLimits {
  double max_overlap_ratio = 0.5;  // overlap / smaller radius beyond which a run stops, -
};

// Energy blow-up: over a window of checks, the kinetic energy may not exceed twice what
// could have fed it, (kinetic + elastic energy at the window's start) + the work of the
// non-contact forces since (DemWorld::work_in), plus a floor of 1e-9 J/m. A stable run
// stays far below (damping and friction dissipate); an instability grows
// exponentially and crosses it within a few checks, often before any overlap bound.
class EnergyGuard {
 public:
  explicit EnergyGuard(int window_checks = 10) : window_(window_checks) {}
  // Throws UnstableRun (with `when` appended) when the kinetic energy is beyond the budget.
  void check(DemWorld& w, const std::string& when);

 private:
  int window_, checks_ = -1;
  double start_energy_ = 0, start_work_ = 0;
};

// Throws UnstableRun naming what, where, the stage, step and time.
void check_stability(const Assembly& a, const std::string& stage, const GuardLimits& limits = {},
                     EnergyGuard* energy = nullptr);

class Progress {
 public:
  Progress(std::ostream* out, std::string label);  // out == nullptr: quiet
  // fraction in [0, 1] of the stage; `detail` e.g. "strain 3.20%".
  void update(long long steps, double fraction, const std::string& detail);
  void done(const std::string& detail);

 private:
  std::ostream* out_;
  std::string label_;
  std::chrono::steady_clock::time_point start_, last_;
  long long last_steps_ = 0;
};

}  // namespace porebox
