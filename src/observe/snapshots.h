#pragma once
// What a shear test records at chosen axial strains, besides the series rows:
//   fabric/fabric_<strain>.csv and fabric/rose_<strain>.png  at output.fabric_strains
//   frames/frame_<strain>.png                                 at frames.at_strains and
//                                                             every frames.interval_strain
// Each is taken the first step the strain reaches its target. The frame renderer
// exists only when the scene declares frames.
#include <string>
#include <vector>

#include "specimen/assembly.h"
#include "observe/local_strain.h"
#include "observe/shear_records.h"
#include "fluid/pore_fluid.h"
#include "scene/scene_fields.h"

namespace porebox {

// What a checkpoint keeps of the snapshots.
struct SnapshotState {
  std::vector<BodyPose> reference;
  std::vector<double> fabric_left, frames_left;  // targets still to take
  std::vector<FabricRecord> fabric;              // the roses taken
  std::vector<std::string> frames;               // the frames' files
  template <class V>
  void fields(V& v) {
    v("reference", reference);
    v("fabric_left", fabric_left);
    v("frames_left", frames_left);
    v("fabric", fabric);
    v("frames", frames);
  }
};

// Axial strains at which something is taken: `t` up to `end`, sorted, without repeats.
std::vector<double> strain_targets(std::vector<double> t, double end);

class Snapshots {
 public:
  Snapshots(const Scene& scene, std::string dir, std::vector<BodyPose> reference);
  SnapshotState state() const;
  void restore(const SnapshotState& saved);  // a resumed run's
  // At this step's positions and forces; `at`: the axial strain, or the cycles of a
  // cyclic test (shear.cyclic.frames_at_cycles; `strain` is then its axial strain);
  // `last`: the final step of the test.
  void take(const Assembly& a, const PoreFluid* fluid, double at, bool last, double strain = 0);
  // A rose (and a frame, with frames declared) now, named by `label` ("liquefaction").
  void take_named(const Assembly& a, const PoreFluid* fluid, const std::string& label, double at, double strain);
  // Whether take() at this point would write anything (it reads the contact records).
  bool due(double at, bool last) const { return due(fabric_at_, at, last) || due(frame_at_, at, last); }
  // Written into summary.json: the fabric at each target and the files made.
  const std::vector<FabricRecord>& fabric() const { return fabric_; }
  const std::vector<std::string>& frames() const { return frames_; }
  const std::vector<BodyPose>& reference() const { return reference_; }

 private:
  const Scene& scene_;
  std::string dir_;
  std::vector<BodyPose> reference_;
  std::vector<double> fabric_at_, frame_at_;  // sorted targets still to take
  // The first target of t is reached (the end strain counts as reached on the last
  // step: it may stop a hair short).
  bool due(const std::vector<double>& t, double at, bool last) const;
  double axis_end() const;  // the end of the test on its axis
  // `cycles`: the target is a cyclic test's cycles, not an axial strain.
  void rose(const Assembly& a, const std::string& label, bool cycles, double target, double strain);
  void frame(const Assembly& a, const PoreFluid* fluid, const std::string& label, double strain);
  std::vector<FabricRecord> fabric_;  // taken
  std::vector<std::string> frames_;
};

// "06.10pct": an axial strain as it appears in file names; "cycle0003.00": cycles.
std::string strain_label(double strain);
std::string cycle_label(double cycles);

}  // namespace porebox
