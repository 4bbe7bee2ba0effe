#pragma once
// Fabric roses and frames at chosen strains or cycles (observe/snapshots.h), observe:
// taken at the stage's axis, the last step included, and at the moments another part
// names in ctx.moments (a cyclic test's liquefaction).
#include "observe/snapshots.h"
#include "sim/part.h"

namespace porebox {

class SnapshotPart : public Part {
 public:
  SnapshotPart(const Scene& scene, const std::string& dir, std::vector<BodyPose> reference)
      : snapshots_(scene, dir, std::move(reference)) {}
  const char* name() const override { return "snapshots"; }
  unsigned hooks() const override { return observe; }
  bool needs_records(const StepContext& ctx) const override { return snapshots_.due(ctx.axis, ctx.last); }
  // The named moments first, then the due ones.
  void on_observe(StepContext& ctx) override;
  void summarise(const StepContext& ctx, Summary& s) const override;  // the roses' and frames' lists
  bool has_state() const override { return true; }
  std::string state() const override;
  void restore(const std::string& bytes, const std::string& file) override;
  Snapshots& snapshots() { return snapshots_; }
  const Snapshots& snapshots() const { return snapshots_; }

 private:
  Snapshots snapshots_;
};

}  // namespace porebox
