// The energy guard: kinetic energy may not outgrow what could have fed it.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "engine/dem_world.h"
#include "sim/run_guard.h"
#include "sim/step.h"

using namespace porebox;

namespace {

// Two disks approaching head-on, each at `speed`; steps `steps` times, checking the
// guard every 100 steps; `kick` multiplies both velocities after every step (an
// instability's growth, energy from nowhere). Returns the guard's message or "".
std::string collide(double speed, double alpha, double kick, int steps) {
  DemWorld w(0, 0);
  w.set_law(Kind::grain, Kind::grain, PairLaw{1e8, 1e8, 0.5, 0.0});
  w.set_local_damping(alpha);
  const double r = 2.3e-3;
  const int a = w.add_disk(Kind::grain, -r - 1e-5, 0, r, 2500);
  const int b = w.add_disk(Kind::grain, r + 1e-5, 0, r, 2500);
  w.set_velocity(a, speed, 0, 0);
  w.set_velocity(b, -speed, 0, 0);
  w.refresh_pairs();
  EnergyGuard guard;
  const double dt = 0.1 * critical_time_step(w.mass(a), 1e8, 0.0);
  try {
    for (int s = 1; s <= steps; ++s) {
      w.begin_step();
      w.find_pairs();
      w.compute_contact_forces(dt);
      w.integrate(dt);
      if (kick != 1.0)
        for (int id : {a, b}) w.set_velocity(id, kick * w.velocity(id).x, kick * w.velocity(id).y, 0);
      if (s % 100 == 0) guard.check(w, " (step " + std::to_string(s) + ")");
    }
  } catch (const UnstableRun& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("energy guard: quiet on a collision (undamped and damped), trips on energy from nowhere") {
  CHECK(collide(0.1, 0.0, 1.0, 5000) == "");
  CHECK(collide(0.1, 0.7, 1.0, 5000) == "");
  const std::string m = collide(0.1, 0.0, 1.01, 5000);  // +2% kinetic energy per step
  CHECK(m.find("unstable: kinetic energy") == 0);
  CHECK(m.find("(step ") != std::string::npos);
}

TEST_CASE("energy guard: work done by outside forces is allowed to feed the kinetic energy") {
  // A disk pushed by a steady force gains exactly the work done: no trip.
  DemWorld w(0, 0);
  w.set_local_damping(0.0);
  const int a = w.add_disk(Kind::grain, 0, 0, 2.3e-3, 2500);
  w.refresh_pairs();
  EnergyGuard guard;
  const double dt = 1e-6;
  for (int s = 1; s <= 20000; ++s) {
    w.begin_step();
    w.find_pairs();
    w.compute_contact_forces(dt);
    w.add_force(a, 1.0, 0.0);
    w.integrate(dt);
    if (s % 100 == 0) CHECK_NOTHROW(guard.check(w, ""));
  }
  // Work-energy: the kinetic energy equals the work (F v summed), to integration error.
  CHECK(w.kinetic_energy() == doctest::Approx(w.work_in()).epsilon(0.01));
  CHECK(w.kinetic_energy() > 0);
}

TEST_CASE("overlap guard: an overlap deeper than the bound between two checks is caught, with where and when") {
  Assembly a;
  a.world = std::make_unique<DemWorld>(0, 0);
  DemWorld& w = *a.world;
  w.set_law(Kind::grain, Kind::grain, PairLaw{1e8, 1e8, 0.5, 0.0});
  const double r = 2e-3;
  const int p = w.add_disk(Kind::grain, -0.5 * r, 0, r, 2500);
  const int q = w.add_disk(Kind::grain, 0.5 * r, 0, r, 2500);  // overlap r: beyond the bound 0.5
  w.refresh_pairs();
  a.dt = 1e-7;
  Stage stage;  // no parts; the guards checked by hand below
  stage.name = "test";
  stage.check_every = 0;
  StepContext ctx(a);
  auto one_step = [&]() { step(stage, ctx, true); };  // the test reads the contact records
  one_step();
  // Apart again before the guard looks: 99 steps without contact.
  w.set_position(p, -2 * r, 0, 0);
  w.set_position(q, 2 * r, 0, 0);
  w.set_velocity(p, 0, 0, 0);
  w.set_velocity(q, 0, 0, 0);
  for (int s = 0; s < 99; ++s) one_step();
  CHECK(w.contacts().empty());
  std::string message;
  try {
    check_stability(a, "test", {});
  } catch (const UnstableRun& e) {
    message = e.what();
  }
  CHECK(message.find("the overlap of grain 0 and grain 1 at (0.000000, 0.000000) m reached 1 of the smaller radius") !=
        std::string::npos);
  CHECK(message.find("100 steps before this check") != std::string::npos);
  // The check resets the running maximum: the next interval is judged on its own.
  for (int s = 0; s < 100; ++s) one_step();
  CHECK_NOTHROW(check_stability(a, "test", {}));
}
