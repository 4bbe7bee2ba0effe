#pragma once
// Checkpoints of a shear test: everything the step loop carries from one step to
// the next, so `porebox resume DIR` continues a stopped run and its outputs equal an
// uninterrupted run's bit for bit. The state-file container (binary_file.h) with
// magic "PBOXCKPT": the bodies and contact histories (a SpecimenState, as in specimen
// files), then every field of Checkpoint by its field list (base/state_fields.h):
//   the scene it belongs to (hash of the resolved scene) and the porebox that wrote it
//   Box2D's solver state (links' impulses, previous 1/dt, links' reactions)
//   the shear's start and clock, each stateful part's state by its name (servo, cyclic
//   loading, series, snapshots, VTK), the pore fluid's state
//   the summary so far (by its own field list) and the length of series.csv then
// Written atomically (temp file, fsync, rename) to DIR/checkpoint.pbox. Only the
// shear stage is checkpointed; a run stopped while preparing starts again.
#include <cstdint>
#include <string>
#include <vector>

#include "fluid/pore_fluid.h"
#include "observe/summary.h"
#include "specimen/assembly.h"

namespace porebox {

constexpr std::uint32_t kCheckpointFormatVersion = 6;  // 6: the bodies, contacts and summary by their field lists too

// What a shear measured when it began.
struct ShearStart {
  double H0 = 0, A0 = 0, e0 = 0;  // m, m^2, -: height, area, void ratio
  double v = 0;                   // m/s, the top platen's speed (0: a cyclic drive moves it)
  template <class V>
  void fields(V& v_) {
    v_("H0", H0);
    v_("A0", A0);
    v_("e0", e0);
    v_("v", v);
  }
};

// One part's state (Part::state()), by the part's name.
struct PartState {
  std::string name, bytes;
  template <class V>
  void fields(V& v) {
    v("name", name);
    v("bytes", bytes);
  }
};

// The summary so far, through its own field list (observe/summary.h), into a checkpoint.
struct SummaryFields {
  Summary& summary;
  template <class V>
  void fields(V& v) {
    auto each = [&v](const char* key, auto& field, const char*, const char*) { v(key, field); };
    Summary::fields(summary, each);
  }
};

struct Checkpoint {
  SpecimenState bodies;      // sigma3 included
  std::string scene_hash;    // scene_hash() of the scene it belongs to
  std::string written_by;    // porebox and Box2D versions
  double dt = 0;             // s
  DemWorld::SolverState solver;
  ShearStart start;
  std::int64_t steps = 0;        // steps of shear taken
  double time = 0;               // s of shear simulated
  double axial_strain = 0;       // -, at the last step
  double shear_wall_time = 0;    // s spent shearing before this checkpoint
  std::vector<PartState> parts;  // the stateful parts', in the stage's order
  FluidState fluid;
  Summary summary;               // summary.json so far
  std::int64_t series_bytes = 0;  // length of series.csv when it was written
  double wall_time = 0;          // s of wall time of the run so far
  template <class V>
  void fields(V& v) {
    v("scene_hash", scene_hash);
    v("written_by", written_by);
    v("dt", dt);
    v("solver", solver);
    v("start", start);
    v("steps", steps);
    v("time", time);
    v("axial_strain", axial_strain);
    v("shear_wall_time", shear_wall_time);
    v("parts", parts);
    v("fluid", fluid);
    SummaryFields so_far{summary};
    v("summary", so_far);
    v("series_bytes", series_bytes);
    v("wall_time", wall_time);
  }
  // The state kept for the part named `name` (throws StateFileError naming `file`).
  const std::string& part(const std::string& name, const std::string& file) const;
};

std::string encode_checkpoint(const Checkpoint& c);
Checkpoint decode_checkpoint(const std::string& bytes, const std::string& name);
void save_checkpoint(const std::string& path, const Checkpoint& c);
Checkpoint load_checkpoint(const std::string& path);

// Hash of the resolved scene without its provenance (scene.json as a run writes it).
std::string scene_hash(const Scene& scene);

}  // namespace porebox
