#pragma once
// `porebox run`: one scene from start to its outputs.
#include <iosfwd>
#include <string>

#include "scene/scene_load.h"
#include "sim/watch.h"

namespace porebox {

struct RunOptions {
  std::string scene_file;  // as given, for messages
  std::string out_dir;
  bool force = false;      // write into a non-empty out_dir
  bool progress = false;   // progress line on the terminal
  long long checkpoint_every = 0;  // steps between shear checkpoints; 0 = only on SIGINT/SIGTERM
  Watch* watch = nullptr;  // an onlooker of every stage's steps (sim/watch.h): the live Simulation
};

// Steps between the shear checkpoints of a study's or a reproduce's runs unless
// --checkpoint-every says otherwise, so that one killed (SIGKILL, a lost cluster job)
// continues from its last: about 30 s of a paper-scale test, a checkpoint of 0.3 MB
// (eleven of them in 11,708 steps cost nothing measurable beside none).
inline constexpr long long kBatchCheckpointEvery = 100000;

// Writes out_dir/scene.json first (the resolved scene, with versions), then runs
// the scene's stages, then out_dir/summary.json. Returns an ExitCode.
int run_scene(const LoadedScene& scene, const RunOptions& opt, std::ostream& out, std::ostream& err);

// `porebox resume DIR`: continues the run in DIR from DIR/checkpoint.pbox (with
// DIR/scene.json); its outputs equal those of the run had it not stopped.
int resume_run(const std::string& dir, RunOptions opt, std::ostream& out, std::ostream& err);

// "porebox 0.1.0, Box2D 2.4.1 (double, ...)": the build, recorded in checkpoints.
std::string written_by();

// The resolved scene as written to scene.json: the scene plus what produced it.
json scene_record(const LoadedScene& scene);

}  // namespace porebox
