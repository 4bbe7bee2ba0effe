#pragma once
// The membrane's load, phase 4: the cell pressure less the pore pressure next to each
// bead (none without a fluid), as follower forces on the beads (membrane.h). One part
// for every stage with a membrane, drained or not, so the cell pressure goes on in one
// phase whatever else the stage has.
#include <vector>

#include "sim/part.h"

namespace porebox {

class MembraneLoad : public Part {
 public:
  const char* name() const override { return "membrane load"; }
  unsigned hooks() const override { return boundary; }
  void on_boundary(StepContext& ctx) override;
  // What each bead carried this step, Pa (the fluid's audit reads it).
  const std::vector<double>& bead_load() const { return load_; }

 private:
  std::vector<double> load_;
};

}  // namespace porebox
