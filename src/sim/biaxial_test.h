#pragma once
// The biaxial shear stage (the paper's procedure, step 4): monotonic, the top wall moves
// down at strain_rate x H0 to axial_strain_end; cyclic, the cyclic loading drives it
// (sim/cyclic_loading.h). The bottom wall stays, the membrane holds the cell (total
// lateral) stress at sigma3, or the constant-volume servo's. A composition of parts
// (sim/part.h; the list in biaxial_test.cpp). Writes series.csv rows and fills the test's
// results into the summary.
#include <chrono>
#include <iosfwd>

#include "specimen/assembly.h"
#include "sim/checkpoint.h"
#include "base/output_files.h"
#include "observe/summary.h"
#include "sim/watch.h"

namespace porebox {

struct ShearOptions {
  std::string checkpoint_path;      // "" = no checkpoints
  long long checkpoint_every = 0;   // steps between checkpoints; 0 = only when stopped by a signal
  const Checkpoint* resume = nullptr;  // continue from this checkpoint instead of the specimen
  std::string written_by;           // versions, recorded in checkpoints
  double wall_time_before = 0;      // s of the run before this process (resumed runs)
  std::chrono::steady_clock::time_point run_start = std::chrono::steady_clock::now();
  Watch* watch = nullptr;           // an onlooker of the steps (sim/watch.h), nullptr = none
};

// Runs the shear of `specimen` (or continues opt.resume) and writes its results into
// `summary`; fabric roses and frames go under `dir` (snapshots.h).
void run_biaxial_test(const Scene& scene, const SpecimenState& specimen, double dt, const std::string& dir,
                      SeriesWriter& series, std::ostream* progress, Summary& summary, const ShearOptions& opt = {});

}  // namespace porebox
