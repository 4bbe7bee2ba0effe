// Specimens across states sheared far: drained, constant-volume and coupled monotonic
// tests of loose to dense specimens at several sigma3', each over the study's seeds.
// Each variant's specimen is prepared once per preparation (density, sigma3', seed) and
// shared by the tests that shear it; the critical state line is fitted to the tests'
// end states, and the checks of docs/critical-state.md are decided on them, each a
// margin against its standard error (as `reproduce --seeds` decides).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

#include "base/constants.h"
#include "base/number_text.h"
#include "observe/critical_state_line.h"
#include "observe/series_row.h"
#include "base/jackknife.h"
#include "base/line_fit.h"
#include "studies/study_kind.h"
#include "studies/study_variants.h"
#include "batch/verdict.h"
#include "sim/preparation.h"
#include "base/run_status.h"

namespace porebox {

namespace fs = std::filesystem;

namespace {

constexpr double kMSpread = 0.02;      // -, the families' M within this of each other (issue 26)
constexpr double kFlowBrittleness = 0.5;  // -, I_B above which a specimen flows (static liquefaction)
constexpr double kFlowRu = 0.9;        // -, u_max / sigma3' a flowing specimen reaches (ru toward 1)

// The summary keys a variant keeps (its end state and response), in study.csv's order.
std::vector<const char*> kept_numbers() {
  return {summary_key(&Summary::sigma3_Pa),
          summary_key(&Summary::generation_friction),
          summary_key(&Summary::void_ratio_initial),
          summary_key(&Summary::sin_phi_critical),
          summary_key(&Summary::sin_phi_contacts_critical),
          summary_key(&Summary::mean_effective_stress_critical_Pa),
          summary_key(&Summary::deviator_critical_Pa),
          summary_key(&Summary::void_ratio_critical),
          summary_key(&Summary::void_ratio_interior_critical),
          summary_key(&Summary::void_ratio_band_final),
          summary_key(&Summary::void_ratio_outside_band_final),
          summary_key(&Summary::sin_phi_peak),
          summary_key(&Summary::deviator_peak_Pa),
          summary_key(&Summary::brittleness_index),
          summary_key(&Summary::phase_transformation_strain),
          summary_key(&Summary::deviator_min_after_peak_Pa),
          summary_key(&Summary::mean_effective_stress_min_Pa),
          summary_key(&Summary::pore_pressure_max_Pa),
          summary_key(&Summary::pore_pressure_min_Pa),
          summary_key(&Summary::dilatancy_rate_max),
          summary_key(&Summary::dilatancy_angle_max_deg),
          summary_key(&Summary::axial_strain_final)};
}
// The end state's keys (issue 26, item 2), given per test as mean and sd over seeds.
std::vector<const char*> end_state_keys() {
  return {summary_key(&Summary::sin_phi_critical), summary_key(&Summary::sin_phi_contacts_critical),
          summary_key(&Summary::mean_effective_stress_critical_Pa), summary_key(&Summary::deviator_critical_Pa),
          summary_key(&Summary::void_ratio_critical), summary_key(&Summary::void_ratio_interior_critical),
          summary_key(&Summary::void_ratio_initial), summary_key(&Summary::sin_phi_peak),
          summary_key(&Summary::brittleness_index), summary_key(&Summary::pore_pressure_max_Pa),
          summary_key(&Summary::pore_pressure_min_Pa), summary_key(&Summary::dilatancy_angle_max_deg)};
}

const char* kStrainRate = "strain_rate";  // the variant's shear.strain_rate, 1/s
const char* kReached = "critical_state_reached";

// One completed variant's end state.
struct State {
  const VariantResult* r = nullptr;
  int curve = 0, index = 0;
  std::int64_t seed = 0;
  std::string method;
  double sigma3 = NAN, friction = NAN, rate = NAN, e0 = NAN;
  double p = NAN, q = NAN, e = NAN;
  bool base_rate = true;  // sheared at the study's usual rate (not a rate variant)
  double num(const char* key) const { return r->number(key); }
};

std::vector<State> states_of(const std::vector<VariantResult>& results) {
  std::vector<State> out;
  std::map<double, int> rates;
  for (const VariantResult& r : results) {
    if (!r.completed()) continue;
    State s;
    s.r = &r;
    s.curve = r.curve;
    s.index = r.index;
    s.seed = r.seed;
    s.method = r.values.value(summary_key(&Summary::method), "");
    s.sigma3 = s.num(summary_key(&Summary::sigma3_Pa));
    s.friction = s.num(summary_key(&Summary::generation_friction));
    s.rate = s.num(kStrainRate);
    s.e0 = s.num(summary_key(&Summary::void_ratio_initial));
    s.p = s.num(summary_key(&Summary::mean_effective_stress_critical_Pa));
    s.q = s.num(summary_key(&Summary::deviator_critical_Pa));
    s.e = s.num(summary_key(&Summary::void_ratio_critical));
    if (!(s.p > 0) || !std::isfinite(s.q) || !std::isfinite(s.e)) continue;
    ++rates[s.rate];
    out.push_back(s);
  }
  // The usual rate: the one most variants shear at; the others are rate variants.
  double usual = NAN;
  int most = 0;
  for (const auto& [rate, n] : rates)
    if (n > most) most = n, usual = rate;
  for (State& s : out) s.base_rate = s.rate == usual;
  return out;
}

std::vector<State> at_base_rate(const std::vector<State>& all) {
  std::vector<State> out;
  for (const State& s : all)
    if (s.base_rate) out.push_back(s);
  return out;
}

CriticalStateLine fit_csl(const std::vector<State>& states) {
  std::vector<EndState> ends;
  for (const State& s : states) ends.push_back({s.p, s.q, s.e});
  return fit_critical_state_line(ends);
}

// A check's verdict from its margin (positive: holds) and the margin's standard error.
json verdict(const std::string& check, double margin, double se, const std::string& measured) {
  const bool holds = std::isfinite(margin) && std::isfinite(se) && margin > kSignificance * se;
  const bool fails = std::isfinite(margin) && std::isfinite(se) && margin < -kSignificance * se;
  return {{"check", check},
          {"margin", number_or_null(margin)},
          {"standard_error", number_or_null(se)},
          {"holds", holds},
          {"verdict", holds   ? "holds"
                      : fails ? "does not hold"
                              : "within noise"},
          {"measured", measured}};
}

// The jackknife standard error over the seeds of a margin computed from the states.
double jackknife(const std::vector<State>& states, const std::function<double(const std::vector<State>&)>& margin) {
  std::set<std::int64_t> seeds;
  for (const State& s : states) seeds.insert(s.seed);
  if (seeds.size() < 2) return NAN;
  std::vector<double> loo;
  for (std::int64_t left_out : seeds) {
    std::vector<State> rest;
    for (const State& s : states)
      if (s.seed != left_out) rest.push_back(s);
    loo.push_back(margin(rest));
  }
  return jackknife_se(loo);
}

std::string significant(double v, int digits = 3) {
  std::ostringstream o;
  o << std::setprecision(digits) << v;
  return o.str();
}

// Families: the methods the states were sheared by.
std::vector<std::string> families(const std::vector<State>& states) {
  std::vector<std::string> f;
  for (const State& s : states)
    if (std::find(f.begin(), f.end(), s.method) == f.end()) f.push_back(s.method);
  return f;
}

double family_m(const std::vector<State>& states, const std::string& family) {
  std::vector<double> p, q;
  for (const State& s : states)
    if (s.method == family) p.push_back(s.p), q.push_back(s.q);
  return fit_through_origin(p, q).b;
}

// Each family's M (by `m_of`) within kMSpread of the others: the margin kMSpread less
// the range, its standard error by the jackknife over seeds.
json family_m_check(const std::vector<State>& states, double (*m_of)(const std::vector<State>&, const std::string&),
                    const std::string& check, const std::string& measured_as) {
  auto margin = [m_of](const std::vector<State>& ss) {
    double lo = INFINITY, hi = -INFINITY;
    for (const std::string& f : families(ss)) {
      lo = std::min(lo, m_of(ss, f));
      hi = std::max(hi, m_of(ss, f));
    }
    return kMSpread - (hi - lo);
  };
  std::string measured;
  json per = json::object();
  for (const std::string& f : families(states)) {
    per[f] = number_or_null(m_of(states, f));
    measured += (measured.empty() ? "" : ", ") + f + " " + significant(m_of(states, f));
  }
  json c = verdict(check, margin(states), jackknife(states, margin), measured_as + measured);
  c["M_by_family"] = per;
  return c;
}

json one_line_checks(const std::vector<State>& states, const CriticalStateLine& csl) {
  json out = json::array();
  for (const std::string& f : families(states)) {
    std::vector<double> residual;
    for (const State& s : states)
      if (s.method == f) residual.push_back(csl.state_parameter(s.e, s.p));
    const Spread r = spread(residual);
    // Within its standard error: the margin is kSignificance se - |offset|, whose own
    // error is se (the offset's).
    json c = verdict(
        "the " + f + " end states lie on the one line: mean offset of e within its standard error",
        kSignificance * r.se - std::fabs(r.mean), r.se,
        "offset " + significant(r.mean) + " +- " + significant(r.se) + " over " + std::to_string(r.n) + " tests");
    c["family"] = f;
    c["offset"] = number_or_null(r.mean);
    c["offset_se"] = number_or_null(r.se);
    c["within_one_se"] = std::isfinite(r.se) && std::fabs(r.mean) <= r.se;
    out.push_back(c);
  }
  out.push_back(family_m_check(states, family_m, "M of each family within 0.02 of the others", "M: "));
  return out;
}

// The skeleton's own M: 2 sin phi' of the grains' contact stress (what no boundary
// effect reaches), per state.
double m_contacts(const State& s) { return 2.0 * s.num(summary_key(&Summary::sin_phi_contacts_critical)); }

double family_m_contacts(const std::vector<State>& states, const std::string& family) {
  std::vector<double> m;
  for (const State& s : states)
    if (s.method == family && std::isfinite(m_contacts(s))) m.push_back(m_contacts(s));
  return spread(m).mean;
}

// The same two checks on the grains' own M: within 0.02 across families, and against p'.
json contacts_checks(const std::vector<State>& states) {
  json out = json::array();
  out.push_back(family_m_check(states, family_m_contacts,
                               "M by the grains' contact stress (2 sin_phi_contacts_critical) of each family within 0.02 "
                               "of the others",
                               "M by the contacts: "));
  std::vector<double> lnp, m;
  for (const State& s : states)
    if (std::isfinite(m_contacts(s))) lnp.push_back(std::log(s.p / kCriticalStateReferenceStress)), m.push_back(m_contacts(s));
  const LineFit f = fit_line(lnp, m);
  json d = verdict("M by the grains' contact stress independent of p': its slope on ln p' within noise of zero",
                   kSignificance * f.b_se - std::fabs(f.b), f.b_se,
                   "dM/d ln p' = " + significant(f.b) + " +- " + significant(f.b_se));
  d["slope"] = number_or_null(f.b);
  d["slope_se"] = number_or_null(f.b_se);
  out.push_back(d);
  return out;
}

json m_pressure_check(const std::vector<State>& states) {
  std::vector<double> lnp, m;
  for (const State& s : states) lnp.push_back(std::log(s.p / kCriticalStateReferenceStress)), m.push_back(s.q / s.p);
  const LineFit f = fit_line(lnp, m);
  json c = verdict("M independent of p': the slope of q/p' on ln p' within noise of zero",
                   kSignificance * f.b_se - std::fabs(f.b), f.b_se,
                   "d(q/p')/d ln p' = " + significant(f.b) + " +- " + significant(f.b_se));
  c["slope"] = number_or_null(f.b);
  c["slope_se"] = number_or_null(f.b_se);
  return c;
}

// The states' mean of key over those that pass `keep`, with its standard error.
Spread mean_of(const std::vector<State>& states, const std::function<bool(const State&)>& keep,
               const std::function<double(const State&)>& value) {
  std::vector<double> v;
  for (const State& s : states)
    if (keep(s) && std::isfinite(value(s))) v.push_back(value(s));
  return spread(v);
}

json undrained_checks(const std::vector<State>& states, const CriticalStateLine& csl) {
  json out = json::array();
  const bool any_undrained = std::any_of(states.begin(), states.end(), [](const State& s) { return s.method != "drained"; });
  if (!any_undrained) return out;
  // Loosest and densest undrained specimens by their initial state parameter.
  double lo = INFINITY, hi = -INFINITY;
  auto psi0 = [&](const State& s) { return csl.state_parameter(s.e0, s.sigma3); };
  for (const State& s : states)
    if (s.method != "drained") lo = std::min(lo, s.friction), hi = std::max(hi, s.friction);
  auto loose = [&](const State& s) { return s.method != "drained" && s.friction == hi; };
  auto dense = [&](const State& s) { return s.method != "drained" && s.friction == lo; };
  const Spread ib = mean_of(states, loose, [](const State& s) { return s.num(summary_key(&Summary::brittleness_index)); });
  out.push_back(verdict(
      "loose undrained specimens flow: brittleness index above 0.5", ib.mean - kFlowBrittleness, ib.se,
      "I_B " + significant(ib.mean) + " +- " + significant(ib.se) + " (generation friction " + significant(hi) + ")"));
  const Spread ru = mean_of(states, loose, [](const State& s) {
    return s.num(summary_key(&Summary::pore_pressure_max_Pa)) / s.sigma3;
  });
  out.push_back(verdict("loose undrained specimens: u_max / sigma3' toward 1 (above 0.9)", ru.mean - kFlowRu, ru.se,
                        "u_max / sigma3' " + significant(ru.mean) + " +- " + significant(ru.se)));
  const Spread umin = mean_of(states, dense, [](const State& s) {
    return -s.num(summary_key(&Summary::pore_pressure_min_Pa)) / s.sigma3;
  });
  out.push_back(verdict("dense undrained specimens dilate: u turns negative", umin.mean, umin.se,
                        "-u_min / sigma3' " + significant(umin.mean) + " +- " + significant(umin.se) +
                            " (generation friction " + significant(lo) + ")"));
  const Spread climb = mean_of(states, dense, [](const State& s) { return s.p / s.sigma3 - 1.0; });
  out.push_back(verdict("dense undrained specimens: p' climbs above sigma3' toward the line", climb.mean, climb.se,
                        "p'_cs / sigma3' - 1 = " + significant(climb.mean) + " +- " + significant(climb.se)));
  std::vector<double> x, y;
  for (const State& s : states)
    if (s.method != "drained") x.push_back(psi0(s)), y.push_back(s.num(summary_key(&Summary::brittleness_index)));
  const LineFit t = fit_line(x, y);
  json c = verdict("the transition: brittleness rises with the initial state parameter psi_0", t.b, t.b_se,
                   "dI_B/dpsi_0 = " + significant(t.b) + " +- " + significant(t.b_se));
  c["slope"] = number_or_null(t.b);
  c["slope_se"] = number_or_null(t.b_se);
  out.push_back(c);
  return out;
}

json dilatancy_check(const std::vector<State>& states, const CriticalStateLine& csl) {
  const double phi_cs = critical_friction_angle_deg(csl.M());
  std::vector<double> psi, peak;
  for (const State& s : states)
    if (s.method == "drained")
      psi.push_back(s.num(summary_key(&Summary::dilatancy_angle_max_deg))),
          peak.push_back(s.num(summary_key(&Summary::sin_phi_peak)));
  const LineFit f = stress_dilatancy_fit(psi, peak, phi_cs);
  json c = verdict("stress-dilatancy: phi_peak - phi_cs grows with the peak dilatancy angle (drained)", f.b, f.b_se,
                   "slope " + significant(f.b) + " +- " + significant(f.b_se) +
                       " (Bolton 1986: 0.8 in plane strain), phi_cs " + significant(phi_cs) + " deg");
  c["slope"] = number_or_null(f.b);
  c["slope_se"] = number_or_null(f.b_se);
  c["intercept_deg"] = number_or_null(f.a);
  c["phi_cs_deg"] = number_or_null(phi_cs);
  return c;
}

// Each rate variant against the same test at the usual rate (same method, density,
// sigma3', seed): the change of sin phi'_cs and of e's offset from the line, against
// the usual tests' seed-to-seed spread.
json rate_checks(const std::vector<State>& all, const CriticalStateLine& csl) {
  json out = json::array();
  std::set<std::pair<int, int>> tests;
  for (const State& s : all)
    if (!s.base_rate) tests.insert({s.curve, s.index});
  for (const auto& [curve, index] : tests) {
    std::vector<double> d_sin, d_e, base_sin, base_e;
    std::string label;
    for (const State& slow : all) {
      if (slow.base_rate || slow.curve != curve || slow.index != index) continue;
      for (const State& s : all)
        if (s.base_rate && s.method == slow.method && s.friction == slow.friction && s.sigma3 == slow.sigma3 &&
            s.seed == slow.seed) {
          const char* k = summary_key(&Summary::sin_phi_critical);
          d_sin.push_back(slow.num(k) - s.num(k));
          d_e.push_back((csl.state_parameter(slow.e, slow.p)) - (csl.state_parameter(s.e, s.p)));
          base_sin.push_back(s.num(k));
          base_e.push_back(csl.state_parameter(s.e, s.p));
          label = slow.method + ", generation friction " + significant(slow.friction) + ", sigma3' " +
                  significant(slow.sigma3 / 1e3) + " kPa, rate " + significant(slow.rate) + "/s";
        }
    }
    if (d_sin.empty()) continue;
    const Spread ds = spread(d_sin), de = spread(d_e), bs = spread(base_sin), be = spread(base_e);
    out.push_back(verdict(
        "halving the rate moves sin phi'_cs by less than the seed spread (" + label + ")", bs.sd - std::fabs(ds.mean),
        ds.se, "change " + significant(ds.mean) + " +- " + significant(ds.se) + ", seed sd " + significant(bs.sd)));
    out.push_back(
        verdict("halving the rate moves e's offset from the line by less than the seed spread (" + label + ")",
                be.sd - std::fabs(de.mean), de.se,
                "change " + significant(de.mean) + " +- " + significant(de.se) + ", seed sd " + significant(be.sd)));
  }
  return out;
}

class CriticalStateStudy : public StudyKind {
 public:
  const std::vector<Measure>& measures() const override {
    static const std::vector<Measure> none;  // end states, not errors
    return none;
  }
  std::vector<std::string> extras() const override {
    std::vector<std::string> x = {summary_key(&Summary::steps), kStrainRate};
    for (const char* k : kept_numbers()) x.push_back(k);
    return x;
  }
  bool runs_scenes() const override { return true; }
  bool progress_by_strain() const override { return true; }
  void check(const Study& s, const json& p, const std::string& path) const override {
    LoadedScene scene;
    try {
      scene = variant_scene(s, p, "");
    } catch (const SceneError& e) {
      study_error(s.file, path, "settings the scene accepts (" + std::string(e.what()) + ")");
    }
    const Scene& sc = scene.scene;
    if (!sc.shear || sc.shear->cyclic)
      study_error(s.file, path, "a monotonic shear (a critical state study shears to shear.axial_strain_end)");
    if (sc.shear->axial_strain_end < sc.shear->critical_state.window)
      study_error(s.file, path, "shear.axial_strain_end at least shear.critical_state.window (" +
                                    format_number(sc.shear->critical_state.window) + ")");
  }
  // The variant's specimen: one file per preparation in OUT/specimens, named by a hash
  // of its preparation settings, so the tests of one density, sigma3' and seed share it.
  LoadedScene run_scene(const Study& s, const StudyVariant&, const json& p, const std::string& out) const override {
    const LoadedScene bare = variant_scene(s, p, "");
    json q = p;
    q["specimen.file"] = fs::absolute(out + "/specimens/" + preparation_hash(bare.scene) + ".specimen").string();
    q["specimen.same_preparation"] = true;
    return variant_scene(s, q, "");
  }
  void run(const Study& s, const StudyVariant& v, const json& p, const std::string& out, std::ostream& log,
           VariantResult& r) const override {
    const LoadedScene scene = run_scene(s, v, p, out);
    const Summary sum = run_variant_scene(scene, s, v, out, log, r);
    const json j = summary_json(sum);
    for (const char* k : kept_numbers()) r[k] = j.contains(k) ? j[k] : json(nullptr);
    r[summary_key(&Summary::method)] = sum.method.value_or("");
    r[kReached] = sum.critical_state_reached.value_or(false);
    r[summary_key(&Summary::critical_state_window)] = j.value(summary_key(&Summary::critical_state_window), json(nullptr));
    r[kStrainRate] = scene.scene.shear->strain_rate;
  }
  std::string plot(const Study& s, const std::vector<VariantResult>& results) const override;
  json checks(const Study& s, const std::vector<VariantResult>& results) const override;
  void add_to_study(const Study& s, const std::vector<VariantResult>& results, json& j) const override;
  void print_checks(const json& checks, std::ostream& os) const override {
    for (const json& c : checks)
      os << "  check: " << c["check"].get<std::string>() << ": " << c["verdict"].get<std::string>() << " ("
         << c["measured"].get<std::string>() << ")\n";
  }
  void describe(const VariantResult& r, std::ostream& os) const override {
    const double e = r.number(summary_key(&Summary::void_ratio_critical));
    const double p = r.number(summary_key(&Summary::mean_effective_stress_critical_Pa));
    const double sp = r.number(summary_key(&Summary::sin_phi_critical));
    if (std::isfinite(e))
      os << "  e_cs " << significant(e, 4) << " p'_cs " << significant(p / 1e3) << " kPa sin phi'_cs "
         << significant(sp) << (r.values.value(kReached, false) ? "" : " (not steady)");
  }

 private:
  static std::string preparation_hash(const Scene& scene) {
    std::uint64_t h = 1469598103934665603ULL;  // FNV-1a
    for (unsigned char c : preparation_key(scene)) h = (h ^ c) * 1099511628211ULL;
    std::ostringstream o;
    o << std::hex << std::setw(16) << std::setfill('0') << h;
    return o.str();
  }
};

json CriticalStateStudy::checks(const Study&, const std::vector<VariantResult>& results) const {
  const std::vector<State> all = states_of(results);
  const std::vector<State> base = at_base_rate(all);
  json out = json::array();
  if (base.size() < 3) return out;
  const CriticalStateLine csl = fit_csl(base);
  for (const json& c : one_line_checks(base, csl)) out.push_back(c);
  out.push_back(m_pressure_check(base));
  for (const json& c : contacts_checks(base)) out.push_back(c);
  for (const json& c : undrained_checks(base, csl)) out.push_back(c);
  out.push_back(dilatancy_check(base, csl));
  for (const json& c : rate_checks(all, csl)) out.push_back(c);
  return out;
}

// study.json's csl (the line and M with their standard errors) and each test's end
// state as mean and sd over its seeds.
void CriticalStateStudy::add_to_study(const Study& s, const std::vector<VariantResult>& results, json& j) const {
  const std::vector<State> all = states_of(results);
  const std::vector<State> base = at_base_rate(all);
  const CriticalStateLine csl = fit_csl(base);
  int reached = 0;
  std::vector<double> mcs;
  for (const State& st : base) {
    reached += st.r->values.value(kReached, false);
    if (std::isfinite(m_contacts(st))) mcs.push_back(m_contacts(st));
  }
  const Spread mc = spread(mcs);
  j["csl"] = {{"gamma", number_or_null(csl.gamma())},
              {"gamma_se", number_or_null(csl.line.a_se)},
              {"lambda", number_or_null(csl.lambda())},
              {"lambda_se", number_or_null(csl.line.b_se)},
              {"M", number_or_null(csl.M())},
              {"M_se", number_or_null(csl.m.b_se)},
              {"sin_phi_cs", number_or_null(0.5 * csl.M())},
              {"M_contacts", number_or_null(mc.mean)},
              {"M_contacts_se", number_or_null(mc.se)},
              {"scatter_e", number_or_null(csl.line.scatter)},
              {"tests", base.size()},
              {"tests_steady", reached},
              {"line",
               "e = gamma - lambda ln(p' / 1 kPa), q = M p' (plane strain: M = 2 sin phi'_cs); M_contacts: "
               "the mean over the tests of 2 sin_phi_contacts_critical, the grains' own"}};
  json tests = json::array();
  std::set<std::pair<int, int>> seen;
  for (const StudyVariant& v : study_variants(s)) {
    if (!seen.insert({v.curve, v.index}).second) continue;
    json t;
    t["curve"] = s.curves[std::size_t(v.curve)].label;
    t["test"] = "c" + std::to_string(v.curve) + "v" + std::to_string(v.index);
    std::string label = v.label;
    const std::size_t cut = label.find(" seed=");
    t["label"] = cut == std::string::npos ? label : label.substr(0, cut);
    int n = 0, steady = 0;
    std::vector<const State*> mine;
    for (const State& st : all)
      if (st.curve == v.curve && st.index == v.index) mine.push_back(&st), ++n, steady += st.r->values.value(kReached, false);
    t["seeds_completed"] = n;
    t["seeds_steady"] = steady;
    json mean = json::object(), sd = json::object();
    for (const char* k : end_state_keys()) {
      std::vector<double> x;
      for (const State* st : mine)
        if (std::isfinite(st->num(k))) x.push_back(st->num(k));
      const Spread sp = spread(x);
      mean[k] = number_or_null(sp.mean);
      sd[k] = number_or_null(sp.sd);
    }
    std::vector<double> psi;
    for (const State* st : mine) psi.push_back(csl.state_parameter(st->e0, st->sigma3));
    mean["state_parameter_initial"] = number_or_null(spread(psi).mean);
    sd["state_parameter_initial"] = number_or_null(spread(psi).sd);
    if (!mine.empty()) t["method"] = mine.front()->method;
    t["mean"] = mean;
    t["sd"] = sd;
    tests.push_back(t);
  }
  j["end_states"] = tests;
}

// The figure's script, a panel group per method: the states at the usual rate, their
// line, and a gnuplot colour per family.
struct CslFigure {
  std::vector<State> base;
  CriticalStateLine csl;
  std::vector<std::string> fams;
  std::ostringstream g;

  int colour(const std::string& f) const { return int(std::find(fams.begin(), fams.end(), f) - fams.begin()) + 1; }
  // The end states by family, inline: p', e, q, psi_0, I_B, peak, dilatancy rate and
  // angle, sin phi'_cs.
  void end_states() {
    for (const std::string& f : fams) {
      g << "$end_" << colour(f) << " << EOD\n";
      for (const State& st : base)
        if (st.method == f)
          g << st.p / 1e3 << "," << st.e << "," << st.q / 1e3 << "," << csl.state_parameter(st.e0, st.sigma3) << ","
            << st.num(summary_key(&Summary::brittleness_index)) << "," << st.num(summary_key(&Summary::sin_phi_peak))
            << "," << st.num(summary_key(&Summary::dilatancy_rate_max)) << ","
            << st.num(summary_key(&Summary::dilatancy_angle_max_deg)) << ","
            << st.num(summary_key(&Summary::sin_phi_critical)) << "\n";
      g << "EOD\n";
    }
  }
  // Every test's path from its series.csv, columns by name.
  std::string paths(const std::string& x, const std::string& y) const {
    std::ostringstream o;
    for (const State& st : base)
      o << (o.tellp() > 0 ? ", \\\n     " : "plot ") << "'variants/" << st.r->id
        << "/series.csv' using " << x << ":" << y << " every 50 with lines lw 0.5 lc " << colour(st.method)
        << " notitle";
    return o.str();
  }
  // The end states of the families `keep` takes, as further plot items (", ..." each).
  std::string points(const std::string& columns, const std::function<bool(const std::string&)>& keep) const {
    std::ostringstream o;
    for (const std::string& f : fams)
      if (keep(f))
        o << ", $end_" << colour(f) << " using " << columns << " with points pt 7 ps 1.3 lc " << colour(f)
          << " title " << json(f).dump();
    return o.str();
  }
  void state_paths() {
    const std::string s1 = series_column(&SeriesRow::sigma1_eff), s3 = series_column(&SeriesRow::sigma3_eff);
    const std::string ev = series_column(&SeriesRow::void_ratio), qv = series_column(&SeriesRow::deviator);
    const std::string p = "(0.5*(column(\"" + s1 + "\")+column(\"" + s3 + "\"))/1000)";
    const double gamma = csl.gamma(), lambda = csl.lambda(), band = 2 * csl.line.scatter;
    auto all = [](const std::string&) { return true; };
    g << "set title 'e against ln p (paths, end states, the line +- 2 scatter)'\nset xlabel 'ln(p'' / 1 kPa)'\n"
      << "set ylabel 'void ratio e'\n"
      << paths("(log" + p + ")", "(column(\"" + ev + "\"))") << points("(log($1)):2", all) << ", " << gamma << " - "
      << lambda << "*x with lines lw 2 lc 'black' title 'CSL', " << gamma << " - " << lambda << "*x + " << band
      << " with lines dt 2 lc 'black' notitle, " << gamma << " - " << lambda << "*x - " << band
      << " with lines dt 2 lc 'black' notitle\n";
    g << "set title 'q against p (paths, end states, q = M p)'\nset xlabel 'p'' (kPa)'\nset ylabel 'q (kPa)'\n"
      << paths(p, "(column(\"" + qv + "\")/1000)") << points("1:3", all) << ", " << csl.m.b
      << "*x with lines lw 2 lc 'black' title 'M line'\n";
  }
  void dilatancy_panels() {
    if (std::find(fams.begin(), fams.end(), "drained") == fams.end()) {
      g << "set multiplot next\nset multiplot next\n";
      return;
    }
    const int c = colour("drained");
    g << "set title 'drained: peak sin phi against the largest dilatancy rate (open: sin phi_cs at d = 0)'\n"
      << "set xlabel '-d eps_v / d eps_1 (largest)'\nset ylabel 'sin phi'''\n"
      << "plot $end_" << c << " using 7:6 with points pt 7 ps 1.3 lc " << c << " title 'peak', $end_" << c
      << " using (0):9 with points pt 6 ps 1.3 lc " << c << " title 'critical'\n";
    const json d = dilatancy_check(base, csl);
    g << "set title 'drained: phi_peak - phi_cs against the peak dilatancy angle'\n"
      << "set xlabel 'psi_max (deg)'\nset ylabel 'phi_peak - phi_cs (deg)'\n"
      << "plot $end_" << c << " using 8:(asin($6)*180/pi - " << d["phi_cs_deg"].get<double>()
      << ") with points pt 7 ps 1.3 lc " << c << " title 'tests'";
    if (d["slope"].is_number())
      g << ", " << d["intercept_deg"].get<double>() << " + " << d["slope"].get<double>()
        << "*x with lines lw 2 lc 'black' title " << json("fit, slope " + significant(d["slope"].get<double>())).dump();
    g << ", 0.8*x with lines dt 2 lc 'gray' title 'Bolton 0.8'\n";
  }
  // A panel of points only; an empty one is drawn empty (gnuplot refuses to autoscale nothing).
  void points_panel(const std::string& columns, const std::function<bool(const std::string&)>& keep) {
    const std::string items = points(columns, keep);
    g << (items.empty() ? std::string("plot [0:1][0:1] NaN notitle") : "plot " + items.substr(2)) << "\n";
  }
  void state_parameter_panels() {
    g << "set title 'undrained: brittleness against the initial state parameter'\n"
      << "set xlabel 'psi_0 = e_0 - e_cs(sigma3)'\nset ylabel 'brittleness index I_B'\n";
    points_panel("4:5", [](const std::string& f) { return f != "drained"; });
    g << "set title 'peak sin phi against the initial state parameter'\nset xlabel 'psi_0'\nset ylabel 'sin phi'' peak'\n";
    points_panel("4:6", [](const std::string&) { return true; });
  }
};

// Figures (study.png, six panels): e against ln p' (the paths, their end states, the
// line with a band of twice its scatter); q against p' with the M line; drained peak
// sin phi' against the largest dilatancy rate; phi_peak - phi_cs against the peak
// dilatancy angle with its fitted line; brittleness and peak sin phi' against psi_0.
std::string CriticalStateStudy::plot(const Study& s, const std::vector<VariantResult>& results) const {
  CslFigure f;
  f.base = at_base_rate(states_of(results));
  f.csl = fit_csl(f.base);
  f.fams = families(f.base);
  f.g << std::setprecision(8) << "# porebox study " << s.name << ": the critical state across states.\n"
      << "set terminal pngcairo noenhanced size 1500,950 font ',9'\nset output 'study.png'\n"
      << "set datafile separator ','\nset grid\nset key top right font ',8'\n";
  f.end_states();
  f.g << "set multiplot layout 2,3 title "
      << json("porebox study " + s.name + ": CSL e = " + significant(f.csl.line.a, 4) + " - " +
              significant(-f.csl.line.b, 3) + " ln(p'/1 kPa), M = " + significant(f.csl.m.b, 3))
             .dump()
      << "\n";
  f.state_paths();
  f.dilatancy_panels();
  f.state_parameter_panels();
  f.g << "unset multiplot\n";
  return f.g.str();
}

}  // namespace

const StudyKind& critical_state_study() {
  static const CriticalStateStudy k;
  return k;
}

}  // namespace porebox
