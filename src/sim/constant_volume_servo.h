#pragma once
// Constant volume (test 8), phase 4: the membrane's cell pressure set by the area
// servo (specimen/servo.h) so the specimen keeps its area; it comes before the
// membrane's load in the stage, which applies what it set.
#include "sim/part.h"
#include "specimen/servo.h"

namespace porebox {

class ConstantVolumeServo : public Part {
 public:
  ConstantVolumeServo(const AreaServo& servo, double area0, double sigma3)
      : servo_(servo), area0_(area0) {
    s_.cell_pressure = sigma3;
  }
  const char* name() const override { return "constant-volume servo"; }
  unsigned hooks() const override { return boundary; }
  void on_boundary(StepContext& ctx) override;
  bool has_state() const override { return true; }
  std::string state() const override;
  void restore(const std::string& bytes, const std::string& file) override;

 private:
  struct State {
    double cell_pressure = 0;     // Pa, the membrane's pressure the servo keeps
    double area_strain_prev = 0;  // -, its last area strain
    template <class V>
    void fields(V& v) {
      v("cell_pressure", cell_pressure);
      v("area_strain_prev", area_strain_prev);
    }
  };
  AreaServo servo_;
  double area0_;  // m^2, the area it keeps
  State s_;
};

}  // namespace porebox
