#pragma once
// What each kind of study runs and measures, one file each:
//   terzaghi   1D consolidation on the pore grid vs the series solution (study_terzaghi.cpp)
//   two_disk   head-on collision of two disks, vs the curve's reference run (study_two_disk.cpp)
//   scene      a porebox scene sheared from one shared specimen, vs the reference run
//              (study_scene.cpp)
//   cyclic     a cyclic scene, a specimen per curve: cycles to liquefaction against CSR,
//              and the sweep's own checks (study_cyclic.cpp)
//   critical_state  monotonic shears across states, a specimen per preparation: the
//              critical state line and its checks (study_critical_state.cpp)
//   threshold_strain  a strain-controlled cyclic scene over amplitudes, a specimen per
//              curve: the excess pore pressure after its cycles (study_threshold_strain.cpp)
// The study (study.cpp) loads the file, runs the variants, and asks the kind what to
// run, what to measure, what to draw and what to check.
#include <iosfwd>
#include <string>
#include <vector>

#include "scene/scene_load.h"
#include "studies/study.h"
#include "studies/variant_result.h"

namespace porebox {

// One error measure of a kind: its name (a column of study.csv) and what it is.
struct Measure {
  const char* name;
  const char* meaning;
};

class StudyKind {
 public:
  virtual ~StudyKind() = default;
  // The error measures of each variant (empty: outcomes, not errors).
  virtual const std::vector<Measure>& measures() const = 0;
  // Raw numbers of each variant also written to study.csv.
  virtual std::vector<std::string> extras() const = 0;
  virtual bool runs_scenes() const { return false; }
  virtual bool closed_form() const { return false; }  // errors against a closed form, not a reference
  // The specimens the study prepares before its variants: none, one the variants share,
  // or one per curve (a curve's `with` may prepare another density).
  virtual bool shares_specimen() const { return false; }
  virtual bool specimen_per_curve() const { return false; }
  // Refuses parameters the variant cannot run with (SceneError at `path`).
  virtual void check(const Study& s, const json& p, const std::string& path) const = 0;
  // Runs a variant with parameters p; fills r's status, wall_time_s, dt_s and its values.
  virtual void run(const Study& s, const StudyVariant& v, const json& p, const std::string& out, std::ostream& log,
                   VariantResult& r) const = 0;
  // The scene a scene kind's variant runs, as its run's scene.json holds it: what a
  // resumed study compares a run it finds with (default: the variant's settings on its
  // shared or its curve's specimen).
  virtual LoadedScene run_scene(const Study& s, const StudyVariant& v, const json& p, const std::string& out) const;
  // A completed variant's errors against its curve's completed reference.
  virtual void errors(const std::string& /*out*/, const VariantResult& /*ref*/, VariantResult& /*r*/) const {}
  // study.gp: error against wall time, one line per curve (a kind may draw its own).
  virtual std::string plot(const Study& s, const std::vector<VariantResult>& results) const;
  // The kind's own checks in study.json (null: none), and their lines on the terminal.
  virtual json checks(const Study&, const std::vector<VariantResult>&) const { return nullptr; }
  virtual void print_checks(const json& /*checks*/, std::ostream& /*os*/) const {}
  // What else the kind puts in study.json (a fit over the variants, means over seeds).
  virtual void add_to_study(const Study&, const std::vector<VariantResult>& /*results*/, json& /*study*/) const {}
  // A variant's further figures on the terminal's line.
  virtual void describe(const VariantResult& /*r*/, std::ostream& /*os*/) const {}
  // Whether a running variant's progress is its series' axial strain (a monotonic shear).
  virtual bool progress_by_strain() const { return false; }
};

const StudyKind& study_kind(StudyKindName kind);

// The kinds, each in its file.
const StudyKind& terzaghi_study();
const StudyKind& two_disk_study();
const StudyKind& scene_study();
const StudyKind& cyclic_study();
const StudyKind& critical_state_study();
const StudyKind& threshold_strain_study();

}  // namespace porebox
