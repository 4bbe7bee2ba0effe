#include "paper/study.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <thread>

#include "base/exit_code.h"
#include "base/curve.h"
#include "base/interrupt.h"
#include "base/job_pool.h"
#include "base/output_files.h"
#include "observe/plot_scripts.h"
#include "paper/report.h"
#include "observe/summary.h"
#include "sim/run.h"
#include "scene/scene_load.h"
#include "base/subprocess.h"
#include "paper/verification_cases.h"

namespace porebox {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void bad(const std::string& file, const std::string& path, const std::string& expected,
                      const json* found = nullptr) {
  throw SceneError(file, path, expected, found ? describe_json(*found) : "");
}

std::string quoted(const std::string& s) {  // for a POSIX shell
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// One error measure of a kind: its name (a column of study.csv) and what it is.
struct Measure {
  const char* name;
  const char* meaning;
};

const std::vector<Measure>& measures_of(const std::string& kind) {
  static const std::vector<Measure> terzaghi = {
      {"pressure_rms_error", "RMS over the cells of (u - u_exact) / u0 at Tv (closed form: Terzaghi's series)"},
      {"pressure_max_error", "max over the cells of |u - u_exact| / u0 at Tv"},
      {"degree_error", "|U - U_exact|, degree of consolidation at Tv"}};
  static const std::vector<Measure> two_disk = {
      {"duration_error", "|t_c - t_c,ref| / t_c,ref, contact duration against the reference run"},
      {"restitution_error", "|e - e_ref|, restitution against the reference run"},
      {"duration_error_exact", "|t_c - t_c,exact| / t_c,exact against pi sqrt(m_eff / kn) (damped: two quarter periods)"}};
  static const std::vector<Measure> scene = {
      {"sin_phi_peak_error", "|sin phi'_peak - reference|, peaks of the curves smoothed over 0.5% strain"},
      {"deviator_curve_error", "max over strain of |q - q_ref| / max |q_ref| (curves smoothed over 0.5%)"},
      {"pore_pressure_curve_error", "max over strain of |u - u_ref| / max |u_ref| (curves smoothed over 0.5%)"}};
  static const std::vector<Measure> none;  // cyclic: a curve of outcomes, not of errors
  return kind == "terzaghi" ? terzaghi : kind == "two_disk" ? two_disk : kind == "cyclic" ? none : scene;
}

// A kind that runs porebox scenes (scene, cyclic).
bool runs_scenes(const std::string& kind) { return kind == "scene" || kind == "cyclic"; }

// Raw numbers of each variant also written to study.csv.
std::vector<const char*> extras_of(const std::string& kind) {
  if (kind == "terzaghi") return {"fixed_point_bound"};
  if (kind == "two_disk") return {"steps", "duration_s", "restitution", "max_overlap_m"};
  if (kind == "cyclic")
    return {"steps", "void_ratio_initial", "cyclic_stress_ratio", "cycles_completed", "cycles_to_liquefaction_ru",
            "cycles_to_liquefaction_strain", "pore_pressure_ratio_max"};
  return {"steps", "sin_phi_peak"};
}

bool closed_form(const std::string& kind) { return kind == "terzaghi"; }

// The parameters of variant (curve c, index i) as one JSON object: base, then the
// curve's `with`, then its values.
json variant_parameters(const Study& s, int c, int i) {
  json p = runs_scenes(s.kind) ? s.base.value("set", json::object()) : s.base;
  const StudyCurve& curve = s.curves[std::size_t(c)];
  for (auto it = curve.with.begin(); it != curve.with.end(); ++it) p[it.key()] = it.value();
  for (std::size_t k = 0; k < curve.keys.size(); ++k) p[curve.keys[k]] = curve.values[std::size_t(i)][k];
  return p;
}

template <class Case>
Case read_case(const Study& s, const json& p, const std::string& path) {
  Case c;
  JsonReader r(p, path, s.file);
  c.fields(r);
  r.finish();
  return c;
}

std::vector<std::string> scene_overrides(const json& p) {
  std::vector<std::string> o;
  for (auto it = p.begin(); it != p.end(); ++it) o.push_back(it.key() + "=" + it.value().dump());
  return o;
}

std::string scene_path(const Study& s) { return s.base.at("scene").get<std::string>(); }

LoadedScene variant_scene(const Study& s, const json& p, const std::string& specimen) {
  std::vector<std::string> o = scene_overrides(p);
  if (!specimen.empty()) {
    o.push_back("specimen.file=" + json(specimen).dump());
    o.push_back("specimen.same_preparation=false");
  }
  o.push_back("frames=null");
  o.push_back("output.plots=false");
  o.push_back("output.fabric_strains=[]");
  return load_scene_file(scene_path(s), o);
}

void check_variant(const Study& s, int c, int i) {
  const std::string path = "/curves/" + std::to_string(c) + " (value " + std::to_string(i) + ")";
  const json p = variant_parameters(s, c, i);
  if (s.kind == "terzaghi") read_case<TerzaghiCase>(s, p, path);
  else if (s.kind == "two_disk") read_case<CollisionCase>(s, p, path);
  else {
    try {
      variant_scene(s, p, "");
    } catch (const SceneError& e) {
      bad(s.file, path, "settings the scene accepts (" + std::string(e.what()) + ")");
    }
  }
}

// Wall time of fn: the fastest of as many repetitions as fit in 0.1 s (at least one),
// so that millisecond runs are timed above the clock's and the machine's noise.
template <class F>
double timed(F fn) {
  double best = INFINITY, total = 0;
  do {
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, t);
    total += t;
  } while (total < 0.1);
  return best;
}

std::string variant_dir(const std::string& out, const std::string& id) { return out + "/variants/" + id; }
// A scene study's variants share one specimen; a cyclic study's curves have one each
// (a curve is a specimen: its `with` may prepare another density).
std::string specimen_path(const Study& s, const std::string& out, int curve) {
  return s.kind == "cyclic" ? out + "/specimen_c" + std::to_string(curve) + ".bin" : out + "/specimen.bin";
}

// The specimen the variants of a curve shear: prepared once from the base scene with
// its own `set` (and, in a cyclic study, the curve's `with`), atomically, so concurrent
// variants that both find it missing write the same bytes.
int ensure_specimen(const Study& s, const std::string& out, int curve, std::ostream& log) {
  const std::string file = specimen_path(s, out, curve);
  if (fs::exists(file)) return kExitOk;
  json set = s.base.value("set", json::object());
  if (s.kind == "cyclic")
    for (auto it = s.curves[std::size_t(curve)].with.begin(); it != s.curves[std::size_t(curve)].with.end(); ++it)
      set[it.key()] = it.value();
  std::vector<std::string> o = scene_overrides(set);
  for (const char* k : {"shear=null", "fluid=null", "frames=null", "output.plots=false"}) o.push_back(k);
  o.push_back("specimen.file=" + json(file).dump());
  const LoadedScene base = load_scene_file(scene_path(s), o);
  RunOptions ro;
  ro.scene_file = scene_path(s);
  ro.out_dir = out + "/prepare_" + std::to_string(::getpid());
  ro.force = true;
  const int code = run_scene(base, ro, log, log);
  std::error_code ec;
  fs::remove_all(ro.out_dir, ec);
  return code;
}

json run_variant(const Study& s, const StudyVariant& v, const std::string& out, std::ostream& log) {
  json r;
  r["id"] = v.id;
  r["curve"] = v.curve;
  r["index"] = v.index;
  r["label"] = v.label;
  const json p = variant_parameters(s, v.curve, v.index);
  r["parameters"] = p;
  r["status"] = "completed";
  if (s.kind == "terzaghi") {
    const TerzaghiCase c = read_case<TerzaghiCase>(s, p, "/");
    TerzaghiResult t;
    r["wall_time_s"] = timed([&] { t = terzaghi_consolidation(c); });
    r["dt_s"] = t.dt;
    r["fixed_point_bound"] = t.fixed_point_bound;
    if (t.diverged) {
      r["status"] = "diverged";
      r["message"] = t.message;
    } else {
      r["pressure_rms_error"] = t.rms_error;
      r["pressure_max_error"] = t.max_error;
      r["degree_error"] = t.degree_error;
    }
  } else if (s.kind == "two_disk") {
    const CollisionCase c = read_case<CollisionCase>(s, p, "/");
    CollisionResult t;
    r["wall_time_s"] = timed([&] { t = head_on_collision(c); });
    r["dt_s"] = t.dt;
    r["steps"] = t.steps;
    r["duration_s"] = t.duration;
    r["restitution"] = t.restitution;
    r["max_overlap_m"] = t.max_overlap;
    r["duration_exact_s"] = collision_duration_exact(c);
    r["restitution_exact"] = collision_restitution_exact(c);
  } else {
    int code = ensure_specimen(s, out, v.curve, log);
    if (code != kExitOk) {
      r["status"] = "failed";
      r["message"] = "preparing the shared specimen failed (exit " + std::to_string(code) + ")";
      return r;
    }
    const std::string dir = variant_dir(out, v.id);
    const LoadedScene scene = variant_scene(s, p, fs::absolute(specimen_path(s, out, v.curve)).string());
    RunOptions ro;
    ro.scene_file = scene_path(s);
    ro.out_dir = dir;
    ro.force = true;
    code = run_scene(scene, ro, log, log);
    std::ifstream in(dir + "/summary.json");
    Summary sum;
    try {
      if (in) sum = read_summary(json::parse(in));
    } catch (const std::exception&) {
    }
    r["status"] = code == kExitOk ? "completed" : code == kExitUnstable ? "unstable" : "failed";
    if (code != kExitOk) r["message"] = sum.message.value_or("exit " + std::to_string(code));
    r["wall_time_s"] = value_or_nan(sum.shear_wall_time_s);
    r["dt_s"] = value_or_nan(sum.dt_s);
    r["steps"] = sum.steps.value_or(0);
    r["sin_phi_peak"] = value_or_nan(sum.sin_phi_peak);
    if (s.kind == "cyclic") {
      r["void_ratio_initial"] = value_or_nan(sum.void_ratio_initial);
      r["cyclic_stress_ratio"] = value_or_nan(sum.cyclic_stress_ratio);
      r["cycles_completed"] = value_or_nan(sum.cycles_completed);
      r["cycles_to_liquefaction_ru"] = value_or_nan(sum.cycles_to_liquefaction_ru);
      r["cycles_to_liquefaction_strain"] = value_or_nan(sum.cycles_to_liquefaction_strain);
      r["pore_pressure_ratio_max"] = value_or_nan(sum.pore_pressure_ratio_max);
      r["stop_reason"] = sum.stop_reason.value_or("");
    }
  }
  return r;
}

// A variant's deviator and pore-pressure curves, smoothed as the peak is (empty where
// its series lacks them).
struct VariantCurves {
  Curve deviator, u;
};

VariantCurves smoothed_curves(const std::string& csv) {
  const Series s = read_series(csv);
  VariantCurves c;
  if (s.empty() || !s.col.count("axial_strain") || !s.col.count("deviator_Pa")) return c;
  c.deviator = Curve{s["axial_strain"], s["deviator_Pa"]}.smoothed(kPeakWindow);
  if (s.col.count("pore_pressure_Pa")) c.u = Curve{s["axial_strain"], s["pore_pressure_Pa"]}.smoothed(kPeakWindow);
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

// Errors of every variant from their results (and, for a scene study, their series).
void compute_errors(const Study& s, const std::string& out, std::vector<json>& results) {
  for (json& r : results) {
    if (r.value("status", "") != "completed" || closed_form(s.kind) || s.kind == "cyclic") continue;
    const StudyCurve& curve = s.curves[r["curve"].get<std::size_t>()];
    const json* ref = nullptr;
    for (const json& q : results)
      if (q["curve"] == r["curve"] && q["index"].get<int>() == curve.reference) ref = &q;
    const bool is_reference = curve.reference == r["index"].get<int>();
    r["reference"] = is_reference;
    if (!ref || ref->value("status", "") != "completed") {
      r["message"] = "its curve's reference variant did not complete";
      continue;
    }
    if (s.kind == "two_disk") {
      r["duration_error"] = std::fabs(r["duration_s"].get<double>() / (*ref)["duration_s"].get<double>() - 1);
      r["restitution_error"] = std::fabs(r["restitution"].get<double>() - (*ref)["restitution"].get<double>());
      r["duration_error_exact"] = std::fabs(r["duration_s"].get<double>() / r["duration_exact_s"].get<double>() - 1);
    } else {
      r["sin_phi_peak_error"] = std::fabs(r["sin_phi_peak"].get<double>() - (*ref)["sin_phi_peak"].get<double>());
      const VariantCurves a = smoothed_curves(variant_dir(out, r["id"]) + "/series.csv");
      const VariantCurves b = smoothed_curves(variant_dir(out, (*ref)["id"]) + "/series.csv");
      r["deviator_curve_error"] = curve_error(a.deviator, b.deviator);
      r["pore_pressure_curve_error"] = curve_error(a.u, b.u);
    }
    // The reference against itself is 0, not the rounding of interpolating a curve at
    // its own points; and so is a variant that reproduced the reference to 1e-12.
    for (const Measure& m : measures_of(s.kind))
      if (r.contains(m.name) && r[m.name].is_number() && (is_reference || std::fabs(r[m.name].get<double>()) < 1e-12))
        r[m.name] = 0.0;
  }
}

double number_or_nan(const json& r, const char* key) {
  return r.contains(key) && r[key].is_number() ? r[key].get<double>() : NAN;
}

std::string plot_script(const Study& s, const std::vector<json>& results) {
  const auto& ms = measures_of(s.kind);
  std::ostringstream g;
  g << "# porebox study " << s.name << ": error against wall time, one line per curve.\n"
    << "set terminal pngcairo noenhanced size " << 520 * ms.size() << ",720 font ',9'\nset output 'study.png'\n"
    << "set logscale xy\nset grid\nset key below left Left reverse maxcols 1 font ',8'\nset format y '%.0e'\n"
    << "set xlabel 'wall time of the variant (s)'\n"
    ;
  int not_drawn = 0;
  for (const json& r : results) not_drawn += r.value("status", "") != "completed";
  std::string title = "porebox study " + s.name;
  if (not_drawn) title += " (" + std::to_string(not_drawn) + " variants diverged, unstable or failed: not drawn, see study.csv)";
  g << "set multiplot layout 1," << ms.size() << " title " << json(title).dump() << "\n";
  std::size_t block = 0;
  for (const Measure& m : ms) {
    std::ostringstream plot;
    bool any = false;
    for (std::size_t c = 0; c < s.curves.size(); ++c) {
      std::ostringstream data;
      int points = 0;
      for (const json& r : results) {
        if (r["curve"].get<std::size_t>() != c) continue;
        const double t = number_or_nan(r, "wall_time_s"), e = number_or_nan(r, m.name);
        if (!(t > 0) || !(e > 0)) continue;  // the reference itself (0) and failed runs are not drawn
        std::string label;  // the values only: the curve's title names the settings
        for (const json& val : s.curves[c].values[r["index"].get<std::size_t>()])
          label += (label.empty() ? "" : ",") + (val.is_string() ? val.get<std::string>() : val.dump());
        data << std::setprecision(8) << t << " " << e << " " << json(label).dump() << "\n";
        ++points;
      }
      if (!points) continue;
      const std::string name = "$d" + std::to_string(block++);
      g << name << " << EOD\n" << data.str() << "EOD\n";
      std::string title = s.curves[c].label + " (";
      for (std::size_t k = 0; k < s.curves[c].keys.size(); ++k) title += (k ? "," : "") + s.curves[c].keys[k];
      plot << (any ? ", \\\n     " : "plot ") << name << " using 1:2 with linespoints lw 2 pt 7 lc " << c + 1 << " title "
           << json(title + ")").dump() << ", " << name
           << " using 1:2:3 with labels offset char 0.6,0.6 left font ',7' notitle";
      any = true;
    }
    g << "set ylabel " << json(std::string(m.name)).dump() << "\n";
    g << "set title " << json(std::string(m.meaning)).dump() << " font ',8'\n";
    if (any) g << plot.str() << "\n";
    else g << "set label 1 'nothing to draw' at graph 0.4,0.5\nunset logscale\nplot [0:1][0:1] NaN notitle\nunset label 1\nset logscale xy\n";
  }
  g << "unset multiplot\n";
  return g.str();
}

// Cycles to liquefaction by one criterion (summary key), or, when the variant did not
// liquefy, the cycles it ran with `censored` set: at least that many.
double cycles_to(const json& r, const char* key, bool& censored) {
  const double n = number_or_nan(r, key);
  censored = !std::isfinite(n);
  return censored ? number_or_nan(r, "cycles_completed") : n;
}

// The CSR-N figure of a cyclic study: CSR against cycles to liquefaction (log), a line
// per curve and criterion; variants that did not liquefy drawn open at the cycles they ran.
std::string cyclic_plot_script(const Study& s, const std::vector<json>& results) {
  std::ostringstream g;
  g << "# porebox study " << s.name << ": cyclic stress ratio against cycles to liquefaction.\n"
    << "set terminal pngcairo noenhanced size 1000,700 font ',10'\nset output 'study.png'\n"
    << "set logscale x\nset grid\nset key top right font ',9'\n"
    << "set xlabel 'cycles to liquefaction N'\nset ylabel 'cyclic stress ratio CSR = q_amplitude / (2 sigma3)'\n"
    << "set title " << json("porebox study " + s.name + " (open symbols: not liquefied within the cycles run)").dump() << "\n";
  std::ostringstream plot;
  int block = 0;
  const std::pair<const char*, const char*> criteria[] = {{"cycles_to_liquefaction_ru", "ru >= 0.95"},
                                                          {"cycles_to_liquefaction_strain", "DA strain >= 5%"}};
  for (std::size_t c = 0; c < s.curves.size(); ++c)
    for (int k = 0; k < 2; ++k) {
      std::ostringstream liquefied, not_liquefied;
      for (const json& r : results) {
        if (r["curve"].get<std::size_t>() != c || r.value("status", "") != "completed") continue;
        bool censored = false;
        const double n = cycles_to(r, criteria[k].first, censored), csr = number_or_nan(r, "cyclic_stress_ratio");
        if (!(n > 0) || !std::isfinite(csr)) continue;
        (censored ? not_liquefied : liquefied) << std::setprecision(8) << n << " " << csr << "\n";
      }
      const std::string a = "$l" + std::to_string(block), b = "$n" + std::to_string(block++);
      g << a << " << EOD\n" << liquefied.str() << "EOD\n" << b << " << EOD\n" << not_liquefied.str() << "EOD\n";
      const std::string title = s.curves[c].label + ", " + criteria[k].second;
      plot << (plot.tellp() > 0 ? ", \\\n     " : "plot ") << a << " using 1:2 with linespoints lw 2 pt " << (k ? 9 : 7)
           << " dt " << k + 1 << " lc " << c + 1 << " title " << json(title).dump();
      if (!not_liquefied.str().empty())
        plot << ", " << b << " using 1:2 with points pt " << (k ? 8 : 6) << " ps 1.5 lc " << c + 1 << " notitle";
    }
  g << plot.str() << "\n";
  return g.str();
}

// The study's own checks of a cyclic sweep: cycles to liquefaction fall as CSR rises
// (every pair of variants of a curve, a censored count standing for "at least"), and
// the denser curve (lower mean e0) needs at least as many cycles at each CSR both ran.
json cyclic_checks(const Study& s, const std::vector<json>& results) {
  json checks = json::array();
  auto done = [](const json& r) { return r.value("status", "") == "completed"; };
  for (const char* key : {"cycles_to_liquefaction_ru", "cycles_to_liquefaction_strain"}) {
    for (std::size_t c = 0; c < s.curves.size(); ++c) {
      int pairs = 0, violations = 0;
      for (const json& a : results)
        for (const json& b : results) {
          if (a["curve"].get<std::size_t>() != c || b["curve"].get<std::size_t>() != c || !done(a) || !done(b)) continue;
          if (!(number_or_nan(a, "cyclic_stress_ratio") < number_or_nan(b, "cyclic_stress_ratio"))) continue;
          bool ca = false, cb = false;
          const double na = cycles_to(a, key, ca), nb = cycles_to(b, key, cb);
          if (cb && !ca) {
            ++pairs, ++violations;  // the higher CSR outlasted a lower one that liquefied
            continue;
          }
          if (cb && ca) continue;  // neither liquefied: no order to check
          ++pairs;
          violations += !ca && na < nb;
        }
      checks.push_back({{"check", "cycles to liquefaction fall as CSR rises"}, {"criterion", key}, {"curve", s.curves[c].label},
                        {"pairs", pairs}, {"violations", violations}, {"holds", pairs > 0 && violations == 0}});
    }
    if (s.curves.size() < 2) continue;
    std::vector<double> e0(s.curves.size(), 0.0);
    std::vector<int> count(s.curves.size(), 0);
    for (const json& r : results)
      if (done(r) && std::isfinite(number_or_nan(r, "void_ratio_initial"))) {
        e0[r["curve"].get<std::size_t>()] += number_or_nan(r, "void_ratio_initial");
        ++count[r["curve"].get<std::size_t>()];
      }
    for (std::size_t c = 0; c < e0.size(); ++c) e0[c] = count[c] ? e0[c] / count[c] : NAN;
    for (std::size_t d = 0; d < s.curves.size(); ++d)
      for (std::size_t l = 0; l < s.curves.size(); ++l) {
        if (!(e0[d] < e0[l])) continue;
        int pairs = 0, violations = 0;
        for (const json& a : results)
          for (const json& b : results) {
            if (a["curve"].get<std::size_t>() != d || b["curve"].get<std::size_t>() != l || !done(a) || !done(b)) continue;
            if (std::fabs(number_or_nan(a, "cyclic_stress_ratio") - number_or_nan(b, "cyclic_stress_ratio")) > 1e-12) continue;
            bool ca = false, cb = false;
            const double na = cycles_to(a, key, ca), nb = cycles_to(b, key, cb);
            if (ca && cb) continue;
            ++pairs;
            violations += (cb && !ca) || (!ca && !cb && na < nb);
          }
        checks.push_back({{"check", "the denser specimen needs more cycles at the same CSR"}, {"criterion", key},
                          {"denser", s.curves[d].label}, {"looser", s.curves[l].label}, {"e0_denser", e0[d]},
                          {"e0_looser", e0[l]}, {"pairs", pairs}, {"violations", violations},
                          {"holds", pairs > 0 && violations == 0}});
      }
  }
  return checks;
}

int collect(const Study& s, const std::string& out, std::ostream& os, std::ostream& err) {
  const std::vector<StudyVariant> vs = study_variants(s);
  std::vector<json> results;
  int missing = 0;
  for (const StudyVariant& v : vs) {
    std::ifstream in(variant_dir(out, v.id) + "/result.json");
    json r;
    try {
      if (in) r = json::parse(in);
    } catch (const std::exception&) {
    }
    if (!r.is_object()) {
      r = json{{"id", v.id}, {"curve", v.curve}, {"index", v.index}, {"label", v.label}, {"status", "missing"}};
      ++missing;
    }
    results.push_back(r);
  }
  compute_errors(s, out, results);
  const auto& ms = measures_of(s.kind);
  std::ostringstream csv;
  csv << "curve,label,id,status,wall_time_s,dt_s";
  for (const char* x : extras_of(s.kind)) csv << "," << x;
  for (const Measure& m : ms) csv << "," << m.name;
  csv << ",message\n";
  csv << std::setprecision(10);
  auto cell = [](double v) { return std::isfinite(v) ? format_number(v) : std::string(""); };
  for (const json& r : results) {
    const StudyCurve& c = s.curves[r["curve"].get<std::size_t>()];
    csv << json(c.label).dump() << "," << json(r["label"].get<std::string>()).dump() << "," << r["id"].get<std::string>()
        << "," << r["status"].get<std::string>() << "," << cell(number_or_nan(r, "wall_time_s")) << ","
        << cell(number_or_nan(r, "dt_s"));
    for (const char* x : extras_of(s.kind)) csv << "," << cell(number_or_nan(r, x));
    for (const Measure& m : ms) csv << "," << cell(number_or_nan(r, m.name));
    csv << "," << json(r.value("message", "")).dump() << "\n";
  }
  json j;
  j["study"] = s.name;
  j["description"] = s.description;
  j["kind"] = s.kind;
  j["reference"] = closed_form(s.kind) ? "closed form" : "each curve's reference variant";
  json mj = json::object();
  for (const Measure& m : ms) mj[m.name] = m.meaning;
  j["measures"] = mj;
  j["variants"] = results;
  j["missing"] = missing;
  write_file_atomic(out + "/study.csv", csv.str());
  if (s.kind == "cyclic") j["checks"] = cyclic_checks(s, results);
  write_file_atomic(out + "/study.json", j.dump(2) + "\n");
  const std::string note =
      write_and_plot(out, "study.gp", s.kind == "cyclic" ? cyclic_plot_script(s, results) : plot_script(s, results));
  // A table on the terminal.
  os << "porebox study " << s.name << ": " << results.size() - missing << " of " << results.size() << " variants\n";
  for (const json& r : results) {
    os << "  " << std::left << std::setw(34) << (s.curves[r["curve"].get<std::size_t>()].label + ": " + r["label"].get<std::string>())
       << std::right << " " << std::setw(10) << r["status"].get<std::string>();
    const double t = number_or_nan(r, "wall_time_s");
    if (std::isfinite(t)) os << std::setw(11) << std::setprecision(3) << t << " s";
    for (const Measure& m : ms) {
      const double e = number_or_nan(r, m.name);
      if (std::isfinite(e)) os << "  " << m.name << " " << std::setprecision(3) << e;
    }
    if (s.kind == "terzaghi") os << "  fixed_point_bound " << std::setprecision(3) << number_or_nan(r, "fixed_point_bound");
    if (s.kind == "cyclic")
      for (const char* k : {"cycles_to_liquefaction_ru", "cycles_to_liquefaction_strain"}) {
        const double n = number_or_nan(r, k);
        os << "  " << k << " " << (std::isfinite(n) ? format_number(std::round(n * 100) / 100) : std::string("not reached"));
      }
    if (r.contains("message")) os << "  (" << r["message"].get<std::string>() << ")";
    os << "\n";
  }
  if (s.kind == "cyclic")
    for (const json& c : j["checks"])
      os << "  check: " << c["check"].get<std::string>() << " ("
         << (c.contains("curve") ? c["curve"].get<std::string>() : c["denser"].get<std::string>() + " vs " + c["looser"].get<std::string>())
         << ", " << c["criterion"].get<std::string>() << "): "
         << (c["holds"].get<bool>() ? "holds" : "does not hold") << ", " << c["violations"].get<int>() << " of "
         << c["pairs"].get<int>() << " pairs against it\n";
  os << "porebox study: " << out << "/study.csv, study.json" << (note.empty() ? ", study.png" : "") << "\n";
  if (!note.empty()) os << "porebox study: " << note << "\n";
  if (missing) {
    err << "porebox study: " << missing << " variant(s) wrote no result.json in " << out
        << "/variants (not run yet, or failed before their result)\n";
    return kExitFailed;
  }
  return kExitOk;
}

}  // namespace

Study load_study(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) bad(file, "", "a readable study file");
  std::stringstream text;
  text << in.rdbuf();
  const json j = parse_json_file_text(text.str(), file);
  if (!j.is_object()) bad(file, "", "a JSON object at the top (a study)", &j);
  Study s;
  s.file = file;
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "name" && it.key() != "description" && it.key() != "kind" && it.key() != "base" &&
        it.key() != "curves")
      bad(file, "/" + it.key(), "one of the keys name, description, kind, base, curves (unknown key)");
  auto text_at = [&](const char* key, bool required) {
    if (!j.contains(key)) {
      if (required) bad(file, std::string("/") + key, "a string (required)");
      return std::string();
    }
    if (!j[key].is_string()) bad(file, std::string("/") + key, "a string", &j[key]);
    return j[key].get<std::string>();
  };
  s.name = text_at("name", true);
  if (s.name.empty() || s.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") !=
                            std::string::npos)
    bad(file, "/name", "a name of letters, digits, _ and - (it names the output directory)", &j["name"]);
  s.description = text_at("description", false);
  s.kind = text_at("kind", true);
  if (s.kind != "terzaghi" && s.kind != "two_disk" && s.kind != "scene" && s.kind != "cyclic")
    bad(file, "/kind", "one of \"terzaghi\", \"two_disk\", \"scene\", \"cyclic\"", &j["kind"]);
  if (j.contains("base")) {
    if (!j["base"].is_object()) bad(file, "/base", "an object", &j["base"]);
    s.base = j["base"];
  }
  if (runs_scenes(s.kind)) {
    for (auto it = s.base.begin(); it != s.base.end(); ++it)
      if (it.key() != "scene" && it.key() != "set") bad(file, "/base/" + it.key(), "scene or set (unknown key)");
    if (!s.base.contains("scene") || !s.base["scene"].is_string())
      bad(file, "/base/scene", "the path of the scene file to study (a string)", s.base.contains("scene") ? &s.base["scene"] : nullptr);
    if (s.base.contains("set") && !s.base["set"].is_object())
      bad(file, "/base/set", "an object of scene settings (\"shear.strain_rate\": 0.5)", &s.base["set"]);
  }
  if (!j.contains("curves") || !j["curves"].is_array() || j["curves"].empty())
    bad(file, "/curves", "a non-empty array of curves", j.contains("curves") ? &j["curves"] : nullptr);
  for (std::size_t c = 0; c < j["curves"].size(); ++c) {
    const json& cj = j["curves"][c];
    const std::string path = "/curves/" + std::to_string(c);
    if (!cj.is_object()) bad(file, path, "an object {label, vary, with, reference}", &cj);
    StudyCurve curve;
    for (auto it = cj.begin(); it != cj.end(); ++it)
      if (it.key() != "label" && it.key() != "vary" && it.key() != "with" && it.key() != "reference")
        bad(file, path + "/" + it.key(), "one of label, vary, with, reference (unknown key)");
    if (!cj.contains("label") || !cj["label"].is_string())
      bad(file, path + "/label", "a string", cj.contains("label") ? &cj["label"] : nullptr);
    curve.label = cj["label"];
    if (!cj.contains("vary") || !cj["vary"].is_object() || cj["vary"].empty())
      bad(file, path + "/vary", "an object of setting -> list of values (lists of one length, zipped)",
          cj.contains("vary") ? &cj["vary"] : nullptr);
    std::size_t n = 0;
    for (auto it = cj["vary"].begin(); it != cj["vary"].end(); ++it) {
      if (!it.value().is_array() || it.value().empty())
        bad(file, path + "/vary/" + it.key(), "a non-empty list of values", &it.value());
      if (n && it.value().size() != n)
        bad(file, path + "/vary/" + it.key(), "a list of " + std::to_string(n) + " values (as the others)", &it.value());
      n = it.value().size();
      curve.keys.push_back(it.key());
    }
    curve.values.assign(n, {});
    for (std::size_t i = 0; i < n; ++i)
      for (const std::string& k : curve.keys) curve.values[i].push_back(cj["vary"][k][i]);
    if (cj.contains("with")) {
      if (!cj["with"].is_object()) bad(file, path + "/with", "an object of settings", &cj["with"]);
      curve.with = cj["with"];
    }
    if (cj.contains("reference")) {
      const json& r = cj["reference"];
      if (!r.is_number_integer() || r.get<long long>() < 0 || r.get<long long>() >= (long long)n)
        bad(file, path + "/reference", "the index of the reference value, 0 to " + std::to_string(n - 1), &r);
      curve.reference = r.get<int>();
    }
    s.curves.push_back(curve);
  }
  for (const StudyVariant& v : study_variants(s)) check_variant(s, v.curve, v.index);
  return s;
}

std::vector<StudyVariant> study_variants(const Study& s) {
  std::vector<StudyVariant> out;
  for (std::size_t c = 0; c < s.curves.size(); ++c)
    for (std::size_t i = 0; i < s.curves[c].values.size(); ++i) {
      StudyVariant v;
      v.curve = int(c);
      v.index = int(i);
      v.id = "c" + std::to_string(c) + "v" + std::to_string(i);
      for (std::size_t k = 0; k < s.curves[c].keys.size(); ++k) {
        const json& val = s.curves[c].values[i][k];
        v.label += (k ? " " : "") + s.curves[c].keys[k] + "=" + (val.is_string() ? val.get<std::string>() : val.dump());
      }
      out.push_back(v);
    }
  return out;
}

int run_study(const StudyOptions& opt, std::ostream& out, std::ostream& err) {
  Study s;
  try {
    s = load_study(opt.file);
  } catch (const SceneError& e) {
    err << "porebox study: " << e.what() << "\n";
    return kExitBadInput;
  }
  const std::vector<StudyVariant> vs = study_variants(s);
  if (!opt.collect_dir.empty()) return collect(s, opt.collect_dir, out, err);
  const std::string dir = opt.out_dir.empty() ? "runs/study_" + s.name : opt.out_dir;

  if (!opt.variant.empty()) {  // one variant, as an emitted command runs it
    const auto it = std::find_if(vs.begin(), vs.end(), [&](const StudyVariant& v) { return v.id == opt.variant; });
    if (it == vs.end()) {
      err << "porebox study: " << opt.file << " has no variant " << opt.variant << " (c0v0 to c"
          << s.curves.size() - 1 << "v" << s.curves.back().values.size() - 1 << ")\n";
      return kExitBadInput;
    }
    fs::create_directories(variant_dir(dir, it->id));
    std::ofstream log(variant_dir(dir, it->id) + "/log.txt");
    json r;
    try {
      r = run_variant(s, *it, dir, log);
    } catch (const SceneError& e) {
      err << "porebox study: " << e.what() << "\n";
      return kExitBadInput;
    }
    write_file_atomic(variant_dir(dir, it->id) + "/result.json", r.dump(2) + "\n");
    out << "porebox study: " << s.name << " " << it->id << " (" << it->label << "): " << r["status"].get<std::string>()
        << "\n";
    return r["status"] == "completed" || r["status"] == "diverged" || r["status"] == "unstable" ? kExitOk : kExitFailed;
  }

  const std::string bad_dir = prepare_output_dir(dir, opt.force);
  if (!bad_dir.empty()) {
    err << "porebox study: --out " << bad_dir << "\n";
    return kExitBadInput;
  }
  fs::create_directories(dir + "/variants");
  const std::string self = self_executable();
  const std::string cwd = fs::current_path().string();
  const std::string abs_dir = fs::absolute(dir).string(), abs_file = fs::absolute(opt.file).string();
  auto argv_of = [&](const StudyVariant& v) {
    return std::vector<std::string>{self, "study", abs_file, "--variant", v.id, "--out", abs_dir, "--quiet"};
  };

  if (opt.emit_jobs) {
    std::ostringstream jobs;
    for (const StudyVariant& v : vs) {
      jobs << "cd " << quoted(cwd) << " &&";
      for (const std::string& a : argv_of(v)) jobs << " " << quoted(a);
      jobs << "\n";
    }
    write_file_atomic(dir + "/jobs.txt", jobs.str());
    out << "porebox study: " << vs.size() << " commands in " << dir << "/jobs.txt, one per variant. Run them with\n"
        << "  parallel --jobs " << std::max(1u, std::thread::hardware_concurrency()) << " < " << dir << "/jobs.txt\n"
        << "or as a Slurm array (sbatch --array=1-" << vs.size() << "), each task running\n"
        << "  sed -n \"${SLURM_ARRAY_TASK_ID}p\" " << abs_dir << "/jobs.txt | sh\n"
        << "then: porebox study " << opt.file << " --collect " << dir << "\n";
    if (runs_scenes(s.kind))
      out << "(the first variant to start prepares the shared specimen " << dir
          << "/specimen.bin; others starting before it is written prepare the same one)\n";
    return kExitOk;
  }

  install_interrupt_handlers();
  const int parallel = opt.jobs > 0 ? opt.jobs : std::max(1u, std::thread::hardware_concurrency());
  out << "porebox study " << s.name << ": " << vs.size() << " variants into " << dir << ", " << parallel
      << " at a time\n";
  fs::create_directories(dir + "/logs");
  if (runs_scenes(s.kind)) {
    const int specimens = s.kind == "cyclic" ? int(s.curves.size()) : 1;
    out << "porebox study: preparing " << (specimens > 1 ? "the curves' specimens" : "the shared specimen") << "\n" << std::flush;
    for (int c = 0; c < specimens; ++c) {
      std::ofstream log(dir + "/logs/prepare_c" + std::to_string(c) + ".log");
      const int code = ensure_specimen(s, dir, c, log);
      if (code != kExitOk) {
        err << "porebox study: preparing the specimen failed (exit " << code << "); see " << dir << "/logs/prepare_c" << c << ".log\n";
        return code;
      }
    }
  }
  std::vector<PoolJob> pool_jobs(vs.size());
  std::vector<PoolJob*> pool;
  for (std::size_t i = 0; i < vs.size(); ++i) {
    PoolJob& p = pool_jobs[i];
    p.name = vs[i].id;
    p.label = vs[i].id;
    p.argv = argv_of(vs[i]);
    if (s.kind == "scene") {  // progress by strain (a cyclic test's strain goes both ways)
      p.series_csv = variant_dir(dir, vs[i].id) + "/series.csv";
      const LoadedScene sc = variant_scene(s, variant_parameters(s, vs[i].curve, vs[i].index), "");
      p.end_strain = sc.scene.shear ? sc.scene.shear->axial_strain_end : 0;
    }
    pool.push_back(&p);
  }
  const bool finished = run_pool(pool, parallel, {"porebox study", "variant", dir + "/logs", opt.progress}, out, err);
  const int code = collect(s, dir, out, err);
  if (!finished) {
    err << "porebox study: interrupted; the outputs cover the variants that finished\n";
    return 128 + pending_signal();
  }
  return code;
}

}  // namespace porebox
