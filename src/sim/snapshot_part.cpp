#include "sim/snapshot_part.h"

#include "base/state_fields.h"
#include "observe/summary.h"
#include "sim/fluid_coupling.h"

namespace porebox {

void SnapshotPart::on_observe(StepContext& ctx) {
  for (int k = 0; k < ctx.moment_count; ++k)
    snapshots_.take_named(ctx.a, pore_fluid(ctx), ctx.moments[std::size_t(k)], ctx.axis, ctx.strain);
  snapshots_.take(ctx.a, pore_fluid(ctx), ctx.axis, ctx.last, ctx.strain);
}

void SnapshotPart::summarise(const StepContext&, Summary& s) const {
  s.fabric = snapshots_.fabric();
  s.frames = snapshots_.frames();
}

std::string SnapshotPart::state() const { return encode_fields(snapshots_.state()); }

void SnapshotPart::restore(const std::string& bytes, const std::string& file) {
  SnapshotState s;
  decode_fields(bytes, s, file, "checkpoint (snapshots)");
  snapshots_.restore(s);
}

}  // namespace porebox
