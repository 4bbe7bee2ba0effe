#include "sim/vtk_part.h"

#include "base/state_fields.h"
#include "observe/summary.h"
#include "sim/fluid_coupling.h"
#include "sim/snapshot_part.h"

namespace porebox {

void VtkPart::on_observe(StepContext& ctx) {
  // One frame for the moments, whichever criteria they were, on that step's contact records.
  if (at_moments_ && ctx.moment_count > 0)
    vtk_.take_now(ctx.a, pore_fluid(ctx), snapshots_.snapshots().reference(), ctx.strain, ctx.sigma3);
  vtk_.take(ctx.a, pore_fluid(ctx), snapshots_.snapshots().reference(), ctx.axis,
            ctx.strain, ctx.sigma3, ctx.last);
}

void VtkPart::summarise(const StepContext&, Summary& s) const { s.vtk_frames = vtk_.frames(); }

std::string VtkPart::state() const { return encode_fields(vtk_.state()); }

void VtkPart::restore(const std::string& bytes, const std::string& file) {
  VtkState s;
  decode_fields(bytes, s, file, "checkpoint (vtk)");
  vtk_.restore(s);
}

}  // namespace porebox
