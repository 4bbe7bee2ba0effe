#pragma once
// `porebox reproduce`: Table 6 in one command.
//   1. load the nine scenes (scenes/paper/test<N>_*.json) and check them;
//   2. prepare each distinct specimen once (tests naming the same specimen file share
//      it), N at a time, into OUT/specimens/;
//   3. run the nine tests, N at a time, each as its own `porebox run` process into
//      OUT/<test name>/ (log in OUT/logs/);
//   4. write the comparison plots (OUT/plots/), OUT/report.json and OUT/report.md.
// --quick scales the specimens down (300 grains) and shears to 4%: a smoke test.
#include <iosfwd>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "sim/run.h"

namespace porebox {

inline constexpr int kMaxSeeds = 100;                           // realisations per test
inline constexpr int kMinGrains = 50, kMaxGrains = 1000000;     // test 1's grains with --grains

struct ReproduceOptions {
  std::string out_dir = "runs/reproduce";
  std::string scenes_dir = "scenes/paper";
  bool report_only = false;  // rebuild plots and report from the runs already in out_dir
  int jobs = 0;          // 0 = the number of cores
  int threads = 0;       // threads of each run (base/parallel.h); 0: the cores shared between the jobs
  bool quick = false;
  bool force = false;    // write into an existing non-empty out_dir (specimens there are reused)
  bool progress = false;
  // Realisations per test: 1 = the scenes' own seeds; N > 1 adds seeds s + 1 .. s + N - 1
  // (new specimens) in out_dir/seed<k>/, and the report counts each observation's
  // verdict over the N (verdicts near a threshold flip between realisations).
  int seeds = 1;
  long long checkpoint_every = kBatchCheckpointEvery;  // steps between each test's shear checkpoints
  // Grains of test 1 (0: the scenes' own); the others keep their counts' ratio to its,
  // the membrane's beads follow the perimeter and the pore grid keeps cells of the
  // scenes' size in grains (grain_scaling). Not with quick.
  int grains = 0;
  // Continue a reproduce stopped part way in out_dir: each test whose run completed of
  // its scene (scene.json, summary.json) is kept, one stopped by a signal resumes from
  // its checkpoint, the rest run.
  bool resume = false;
  // Beyond one machine: write out_dir/jobs.txt, one self-contained command per test
  // (its run prepares or loads its specimen), for GNU parallel or a Slurm array; then
  // `collect` builds the report from what they wrote, naming the tests still missing.
  bool emit_jobs = false;
  bool collect = false;
};

// What --grains N sets on a scene of test 1's `base_grains`: its own count scaled by
// N / base_grains, the beads by the square root (the perimeter), and the pore grid's
// cells in each direction by the square root too, so that a cell holds as many grains
// as in the scene (its porosity as well averaged, its drainage number the same:
// docs/results.md, Table 6 at four times the grains).
std::vector<std::string> grain_scaling(const Scene& s, int base_grains, int grains);

// Where reproduce writes without --out: runs/reproduce, runs/reproduce_quick with quick,
// runs/reproduce_g<grains> with grains.
std::string default_reproduce_dir(bool quick, int grains);

// Refuses options that do not go together (RunError).
void check_reproduce_options(const ReproduceOptions& opt);
// Runs Table 6 as the options say; returns the exit code of what ran. Throws SceneError
// for a scene refused, RunError for options, a scenes directory or an output directory
// refused, before anything is written.
int reproduce(const ReproduceOptions& opt, std::ostream& out, std::ostream& err);

}  // namespace porebox
