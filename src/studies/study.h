#pragma once
// `porebox study STUDY.json`: what accuracy a time step, a grid, a loading rate or a
// solver setting costs. A study names a kind of problem, its base parameters and the
// curves to draw: each curve varies one setting (or several together, zipped) over a
// list of values. porebox runs every variant (its own process, N at a time), measures
// each one's error (against the closed form where there is one, else against the
// curve's reference variant, its finest or slowest) and its wall time, and writes
// study.csv, study.json and study.png (error against run time, log-log, one line per
// curve, points labelled with their values).
//
// The kinds (terzaghi, two_disk, scene, cyclic, critical_state, threshold_strain), each in a file of its own, say what a
// variant runs, measures, draws and checks: studies/study_kind.h.
//
// Beyond one machine: --emit-jobs writes one self-contained shell command per variant
// (OUT/jobs.txt, for GNU parallel or a Slurm array), --collect builds the same outputs
// from what they wrote. The study file format is in docs/studies.md.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "scene/scene_fields.h"
#include "sim/run.h"

namespace porebox {

struct StudyCurve {
  std::string label;
  std::vector<std::string> keys;          // varied settings (zipped)
  std::vector<std::vector<json>> values;  // values[i][k]: variant i's value of keys[k]
  json with = json::object();             // settings fixed for this curve
  int reference = 0;                      // index of the reference variant (kinds without a closed form)
  // An earlier curve whose outcome this one should equal (another frequency at a kept
  // drainage number, constant volume against coupled): a cyclic study compares their
  // mean N at each CSR both ran. -1: none.
  int same_as = -1;
};

// What a study's variants are (studies/study_kind.h: one file per kind).
enum class StudyKindName { terzaghi, two_disk, scene, cyclic, critical_state, threshold_strain };
inline constexpr Named<StudyKindName> kStudyKindNames[] = {{StudyKindName::terzaghi, "terzaghi"},
                                                          {StudyKindName::two_disk, "two_disk"},
                                                          {StudyKindName::scene, "scene"},
                                                          {StudyKindName::cyclic, "cyclic"},
                                                          {StudyKindName::critical_state, "critical_state"},
                                                          {StudyKindName::threshold_strain, "threshold_strain"}};

struct Study {
  std::string file, name, description;
  StudyKindName kind = StudyKindName::terzaghi;
  json base = json::object();
  std::vector<StudyCurve> curves;
  // The realisations each variant runs at (the scene's `seed`, its specimen's packing);
  // empty: once, at the scene's own seed. Kinds that run scenes only.
  std::vector<std::int64_t> seeds;
  // Steps between a scene variant's shear checkpoints: the command line's, not the file's.
  long long checkpoint_every = kBatchCheckpointEvery;
};

struct StudyVariant {
  std::string id;     // "c<curve>v<index>", with seeds "c<curve>v<index>s<seed>"
  int curve = 0, index = 0;
  std::int64_t seed = 0;  // 0: the scene's own
  std::string label;  // "cells_x=12 cells_y=24", with seeds " seed=2" after
};

// Reads and checks a study (every variant's parameters included). Throws SceneError.
Study load_study(const std::string& file);
std::vector<StudyVariant> study_variants(const Study& s);

struct StudyOptions {
  std::string file;
  std::string out_dir;       // "" = runs/study_<name>
  std::string variant;       // run this one variant only (what the emitted commands do)
  std::string collect_dir;   // build the outputs from the variants in this directory
  bool emit_jobs = false;
  bool force = false;
  // Continue a study stopped part way in out_dir: keep each variant whose result stands
  // (its result.json names this variant, its parameters and a finished outcome; a scene
  // variant's run is there, of the variant's scene, ended as the result says), run the
  // rest (interrupted scene variants from their checkpoints); with emit_jobs, emit only
  // the commands still needed.
  bool resume = false;
  int jobs = 0;              // 0 = the number of cores
  // Threads of each run (base/parallel.h); 0: the cores shared between the jobs (all of
  // them for the specimens prepared here and for a --variant run).
  int threads = 0;
  long long checkpoint_every = kBatchCheckpointEvery;  // steps between a scene variant's shear checkpoints
  bool progress = false;
};

// Where a study writes without --out: runs/study_<name>.
std::string default_study_dir(const Study& s);

// Refuses options that do not go together (RunError).
void check_study_options(const StudyOptions& opt);
// Runs the study as the options say; returns the exit code of what ran (base/exit_code.h).
// Throws SceneError for a study file or a variant's scene refused, RunError for options,
// an output directory or a variant refused, before anything is written for them.
int run_study(const StudyOptions& opt, std::ostream& out, std::ostream& err);

}  // namespace porebox
