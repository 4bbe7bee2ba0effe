#pragma once
// ParaView output of a shear (observe/vtk_output.h), observe: at its triggers (axial
// strains, or a cyclic test's cycles), the last step, and with vtk.at_liquefaction one
// frame at a step where another part names moments in ctx.moments.
#include "observe/vtk_output.h"
#include "sim/part.h"

namespace porebox {

class SnapshotPart;

class VtkPart : public Part {
 public:
  // `snapshots`: the reference positions the displacements are measured from.
  VtkPart(const Scene& scene, const std::string& dir, const SnapshotPart& snapshots)
      : vtk_(scene, dir), snapshots_(snapshots), at_moments_(scene.vtk && scene.vtk->at_liquefaction) {}
  const char* name() const override { return "vtk"; }
  unsigned hooks() const override { return observe; }
  bool needs_records(const StepContext& ctx) const override { return vtk_.due(ctx.axis, ctx.a.steps, ctx.last); }
  void on_observe(StepContext& ctx) override;
  void summarise(const StepContext&, Summary& s) const override;  // the frames written
  bool has_state() const override { return true; }
  std::string state() const override;
  void restore(const std::string& bytes, const std::string& file) override;

 private:
  VtkOutput vtk_;
  const SnapshotPart& snapshots_;
  bool at_moments_;
};

}  // namespace porebox
