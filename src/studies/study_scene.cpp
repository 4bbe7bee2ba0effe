// A porebox scene (base.scene, base.set) sheared from one specimen the study prepares
// first, so the variants differ only in what is varied; each against its curve's
// reference run: the sin phi' peak and the deviator and pore-pressure curves.
#include <algorithm>
#include <cmath>

#include "base/curve.h"
#include "observe/series_row.h"
#include "observe/series_table.h"
#include "studies/study_kind.h"
#include "studies/study_variants.h"

namespace porebox {

namespace {

// A variant's deviator and pore-pressure curves, smoothed as the peak is (empty where
// its series lacks them).
struct VariantCurves {
  Curve deviator, u;
};

VariantCurves smoothed_curves(const std::string& csv) {
  const Series s = read_series(csv);
  const std::string strain = series_column(&SeriesRow::axial_strain), q = series_column(&SeriesRow::deviator);
  const std::string u = series_column(&SeriesRow::pore_pressure);
  VariantCurves c;
  if (s.empty() || !s.col.count(strain) || !s.col.count(q)) return c;
  c.deviator = Curve{s[strain], s[q]}.smoothed(kPeakWindow);
  if (s.col.count(u)) c.u = Curve{s[strain], s[u]}.smoothed(kPeakWindow);
  return c;
}

// max over the reference's strains (up to the shorter curve's end) of |y - y_ref| / max |y_ref|.
double curve_error(const Curve& v, const Curve& ref) {
  if (v.empty() || ref.empty() || v.y.empty() || ref.y.empty()) return NAN;
  double scale = 0;
  for (double q : ref.y) scale = std::max(scale, std::fabs(q));
  if (!(scale > 0)) return NAN;  // nothing to compare (a drained test's pore pressure)
  const double end = std::min(v.x.back(), ref.x.back());
  double e = 0;
  for (std::size_t i = 0; i < ref.x.size() && ref.x[i] <= end; ++i) e = std::max(e, std::fabs(v.at(ref.x[i]) - ref.y[i]));
  return e / scale;
}

class SceneStudy : public StudyKind {
 public:
  const std::vector<Measure>& measures() const override {
    static const std::vector<Measure> m = {
        {"sin_phi_peak_error", "|sin phi'_peak - reference|, peaks of the curves smoothed over 0.5% strain"},
        {"deviator_curve_error", "max over strain of |q - q_ref| / max |q_ref| (curves smoothed over 0.5%)"},
        {"pore_pressure_curve_error", "max over strain of |u - u_ref| / max |u_ref| (curves smoothed over 0.5%)"}};
    return m;
  }
  std::vector<std::string> extras() const override {
    return {summary_key(&Summary::steps), summary_key(&Summary::sin_phi_peak)};
  }
  bool runs_scenes() const override { return true; }
  bool shares_specimen() const override { return true; }
  bool progress_by_strain() const override { return true; }
  void check(const Study& s, const json& p, const std::string& path) const override {
    try {
      variant_scene(s, p, "");
    } catch (const SceneError& e) {
      study_error(s.file, path, "settings the scene accepts (" + std::string(e.what()) + ")");
    }
  }
  void run(const Study& s, const StudyVariant& v, const json& p, const std::string& out, std::ostream& log,
           VariantResult& r) const override {
    run_scene_variant(s, v, p, out, false, log, r);
  }
  void errors(const std::string& out, const VariantResult& ref, VariantResult& r) const override {
    const char* peak = summary_key(&Summary::sin_phi_peak);
    r["sin_phi_peak_error"] = std::fabs(r.number(peak) - ref.number(peak));
    const VariantCurves a = smoothed_curves(variant_dir(out, r.id) + "/series.csv");
    const VariantCurves b = smoothed_curves(variant_dir(out, ref.id) + "/series.csv");
    r["deviator_curve_error"] = curve_error(a.deviator, b.deviator);
    r["pore_pressure_curve_error"] = curve_error(a.u, b.u);
  }
};

}  // namespace

const StudyKind& scene_study() {
  static const SceneStudy k;
  return k;
}

}  // namespace porebox
