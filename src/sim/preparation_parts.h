#pragma once
// The parts that move things while a specimen is prepared, phase 0 each:
//   RadiusGrowth     the grains' radii from r / shrink to r, step by step
//   BoxServo         the generation box's four walls close toward a pressure
//   PlatenTouch      the platens keep touching the membrane while it consolidates
// (the cell pressure itself is the membrane's load, sim/membrane_load.h).
#include <vector>

#include "sim/part.h"
#include "specimen/servo.h"

namespace porebox {

// A wall moves along its normal at the speed its servo asks for the stress it carried
// last step (its load over `length`) against `target`, Pa.
void drive_wall(DemWorld& w, int wall, const WallServo& servo, double target, double length, double dt);

class RadiusGrowth : public Part {
 public:
  // radii: the full ones (index = position in a.grains); over `steps` steps.
  RadiusGrowth(const std::vector<double>& radii, double shrink, long long steps)
      : radii_(radii), shrink_(shrink), steps_(steps) {}
  const char* name() const override { return "radius growth"; }
  unsigned hooks() const override { return motion; }
  // The growth's last step keeps its records: the stability check after it reads them.
  bool needs_records(const StepContext&) const override { return k_ + 1 == steps_; }
  void on_motion(StepContext& ctx) override;
  void advance() { ++k_; }       // the step is done
  bool done() const { return k_ >= steps_; }
  long long step() const { return k_; }
  long long steps() const { return steps_; }
  double fraction() const { return f_; }  // of the full radii, this step

 private:
  const std::vector<double>& radii_;
  double shrink_;
  long long steps_, k_ = 0;
  double f_ = 0;
};

class BoxServo : public Part {
 public:
  BoxServo(const WallServo& servo, double pressure) : servo_(servo), pressure_(pressure) {}
  const char* name() const override { return "box servo"; }
  unsigned hooks() const override { return motion; }
  void on_motion(StepContext& ctx) override;

 private:
  WallServo servo_;
  double pressure_;  // Pa
};

class PlatenTouch : public Part {
 public:
  // touch: the deviator the platens keep, Pa.
  PlatenTouch(const WallServo& servo, double touch) : servo_(servo), touch_(touch) {}
  const char* name() const override { return "platen touch"; }
  unsigned hooks() const override { return motion; }
  void on_motion(StepContext& ctx) override;

 private:
  WallServo servo_;
  double touch_;
};

}  // namespace porebox
