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
  // The loads, and with a fluid what each bead carries in ctx.bead_load.
  void on_boundary(StepContext& ctx) override;

 private:
  std::vector<double> load_;
};

}  // namespace porebox
