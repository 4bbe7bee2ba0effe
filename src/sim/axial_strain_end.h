#pragma once
// A monotonic shear's end: the step the axial strain reaches shear.axial_strain_end is
// its last (observe; before the recorders, which write the last step too).
#include "sim/part.h"

namespace porebox {

class AxialStrainEnd : public Part {
 public:
  explicit AxialStrainEnd(double strain_end) : end_(strain_end) {}
  const char* name() const override { return "axial strain end"; }
  unsigned hooks() const override { return observe; }
  bool needs_records(const StepContext& ctx) const override { return ctx.strain >= end_; }
  void on_observe(StepContext& ctx) override { ctx.last = ctx.stop = ctx.strain >= end_; }

 private:
  double end_;  // -
};

}  // namespace porebox
