#include "sim/run_guard.h"

#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace porebox {

void EnergyGuard::check(DemWorld& w, const std::string& when) {
  const double ke = w.kinetic_energy();
  if (checks_ >= 0) {
    const double budget = start_energy_ + (w.work_in() - start_work_);
    if (ke > 2.0 * budget + 1e-9) {
      std::ostringstream s;
      s << "unstable: kinetic energy " << ke << " J/m beyond twice what could have fed it (" << budget
        << " J/m: kinetic + elastic energy " << checks_ << " checks ago + the work of the walls, pressures, fluid "
        << "and damping since): energy is being created, the time step is too large for a stiffness" << when;
      throw UnstableRun(s.str());
    }
  }
  if (checks_ < 0 || ++checks_ >= window_) {
    checks_ = 0;
    start_energy_ = ke + w.elastic_energy();
    start_work_ = w.work_in();
  }
}

void check_stability(const Assembly& a, const std::string& stage, const GuardLimits& limits, EnergyGuard* energy) {
  const DemWorld& w = *a.world;
  auto where = [&](int id) {
    std::ostringstream s;
    s << kind_name(w.kind(id)) << " " << id;
    return s.str();
  };
  auto when = [&]() {
    std::ostringstream s;
    s << " (stage " << stage << ", step " << a.steps << ", t = " << a.time << " s)";
    return s.str();
  };
  for (int id = 0; id < w.size(); ++id) {
    if (!w.alive(id)) continue;
    const Vec2 p = w.position(id), v = w.velocity(id);
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(v.x) || !std::isfinite(v.y) ||
        !std::isfinite(w.spin(id)))
      throw UnstableRun("unstable: non-finite position or velocity of " + where(id) + when());
  }
  if (w.force_overflow())
    throw UnstableRun("unstable: a contact force beyond 1e9 N (the range of the force sums): the stiffness or "
                      "loading is far beyond what the time step resolves" + when());
  // The deepest overlap of every step since the last check, not only this one's.
  const DeepestOverlap d = w.deepest_overlap();
  a.world->reset_max_overlap();
  if (d.ratio > limits.max_overlap_ratio) {
    std::ostringstream s;
    s << "unstable: the overlap of " << where(d.a) << " and " << where(d.b) << " at (" << std::to_string(d.x) << ", "
      << std::to_string(d.y) << ") m reached " << d.ratio << " of the smaller radius (bound " << limits.max_overlap_ratio
      << ", " << w.steps() - d.step << " steps before this check): the time step or loading is too large for the "
      << "stiffness" << when();
    throw UnstableRun(s.str());
  }
  if (energy) energy->check(*a.world, when());
}

Progress::Progress(std::ostream* out, std::string label)
    : out_(out), label_(std::move(label)), start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::update(long long steps, double fraction, const std::string& detail) {
  if (!out_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < 0.5) return;
  const double rate = double(steps - last_steps_) / since;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  last_ = now;
  last_steps_ = steps;
  std::ostringstream s;
  s << "\r[" << label_ << "] " << detail << " | " << std::fixed << std::setprecision(0) << rate << " steps/s";
  if (fraction > 1e-3 && fraction < 1) s << " | ETA " << std::setprecision(0) << elapsed * (1 - fraction) / fraction << " s";
  s << "   ";
  *out_ << s.str() << std::flush;
}

void Progress::done(const std::string& detail) {
  if (!out_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  *out_ << "\r[" << label_ << "] " << detail << " (" << std::fixed << std::setprecision(1) << elapsed
        << " s)                              \n"
        << std::flush;
}

}  // namespace porebox

