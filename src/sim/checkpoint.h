#pragma once
// Checkpoints of a shear test: everything the step loop carries from one step to
// the next, so `porebox resume DIR` continues a stopped run and its outputs equal an
// uninterrupted run's bit for bit. The state-file container (binary_file.h) with
// magic "PBOXCKPT":
//   the scene it belongs to (hash of the resolved scene) and the porebox that wrote it
//   the bodies and contact histories (a SpecimenState, as in specimen files)
//   Box2D's solver state (links' impulses, previous 1/dt, links' reactions)
//   the loop's own state (curve so far, servo, extremes, output cursors)
//   the snapshots still to take and those taken, the pore fluid's state
//   summary.json so far and the length of series.csv at the checkpoint
// Written atomically (temp file, fsync, rename) to DIR/checkpoint.pbox. Only the
// shear stage is checkpointed; a run stopped while preparing starts again.
#include <cstdint>
#include <string>
#include <vector>

#include "fluid/pore_fluid.h"
#include "observe/snapshots.h"
#include "specimen/assembly.h"

namespace porebox {

constexpr std::uint32_t kCheckpointFormatVersion = 4;  // 4: the cyclic loading's state

// The shear loop's state besides the world (biaxial_test.cpp).
struct ShearLoopState {
  double H0 = 0, A0 = 0, e0 = 0, v = 0;  // initial height, area, void ratio; top wall speed
  double cell_pressure = 0, area_error_max = 0;
  double u_max = -INFINITY, u_min = INFINITY, strain_zero_u = NAN, u_prev = 0;
  double next_row = 0;
  double area_strain_prev = 0;  // -, the constant-volume servo's last area strain
  double e_interior0 = NAN;  // -, the interior region's void ratio at the first row
  double drift_max = 0;  // m, largest |grains' centroid x - bottom wall x| at a series row
  long long last_row_step = -1;
  long long steps = 0;
  double time = 0;
  std::vector<double> strain, sin_phi, deviator, e;  // the curve so far (series rows)
  std::vector<double> sin_phi_contacts;              // the same from the grains' contact stress
  double shear_wall_time = 0;                        // s spent shearing before this process
};

struct Checkpoint {
  std::string scene_hash;    // scene_hash() of the scene it belongs to
  std::string written_by;    // porebox and Box2D versions
  double dt = 0;             // s
  SpecimenState bodies;
  DemWorld::SolverState solver;
  ShearLoopState loop;
  SnapshotState snapshots;
  std::string vtk;           // VtkOutput::state() (JSON; empty: no VTK output)
  std::string cyclic;        // CyclicLoading::state() (JSON; empty: monotonic loading)
  FluidState fluid;
  std::string summary;       // summary.json so far (JSON text)
  std::uint64_t series_bytes = 0;  // length of series.csv when it was written
  double wall_time = 0;      // s of wall time of the run so far
};

std::string encode_checkpoint(const Checkpoint& c);
Checkpoint decode_checkpoint(const std::string& bytes, const std::string& name);
void save_checkpoint(const std::string& path, const Checkpoint& c);
Checkpoint load_checkpoint(const std::string& path);

// Hash of the resolved scene without its provenance (scene.json as a run writes it).
std::string scene_hash(const Scene& scene);

}  // namespace porebox
