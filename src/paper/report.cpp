#include "paper/report.h"
#include "paper/report_row.h"

#include "base/curve.h"
#include "observe/series_row.h"
#include "observe/summary.h"
#include "paper/realisations.h"
#include "batch/verdict.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include "base/constants.h"
#include "base/jackknife.h"
#include "base/number_text.h"
#include "base/run_status.h"

namespace porebox {

namespace {

// Axial strain window of the smoothed curves (as the peak in summary.json).
constexpr double kWindow = 0.005;

// The series' column, smoothed over kWindow of axial strain and scaled; empty when the
// test, the column or a second row is missing.
Curve curve(const TestResult* t, double SeriesRow::*field, double scale = 1.0) {
  const std::string column = series_column(field), strain = series_column(&SeriesRow::axial_strain);
  if (!t || t->series.empty() || !t->series.col.count(column) || t->series[strain].size() < 2) return {};
  Curve c = Curve{t->series[strain], t->series[column]}.smoothed(kWindow);
  for (double& v : c.y) v *= scale;
  return c;
}

// A number of a test's summary.json from its typed record; NaN when the test is
// missing or the run did not report it.
double num(const TestResult* t, std::optional<double> Summary::*field) {
  return t ? value_or_nan(t->record.*field) : NAN;
}
double num(const TestResult* t, std::optional<std::int64_t> Summary::*field) {
  const auto v = t ? t->record.*field : std::nullopt;
  return v ? double(*v) : NAN;
}

// sin phi' at 10%, or at the end of a test that stops short of it.
double sin_phi_late(const TestResult* t) {
  const double v = num(t, &Summary::sin_phi_at_10pct);
  return std::isfinite(v) ? v : num(t, &Summary::sin_phi_final);
}

// The fabric record at a target strain from summary.json, or null. Read as JSON, not
// as the run's FabricRecord: over several realisations it is their mean, whose counts
// are fractions.
json fabric_at(const TestResult* t, double target) {
  const char* key = summary_key(&Summary::fabric);
  if (!t || !t->summary.is_object() || !t->summary.contains(key) || !t->summary[key].is_array()) return nullptr;
  for (const auto& f : t->summary[key])
    if (f.contains("target_strain") && std::fabs(f["target_strain"].get<double>() - target) < 1e-9) return f;
  return nullptr;
}

std::string fixed(double v, int digits = 3) { return std::isfinite(v) ? fixed_digits(v, digits) : "n/a"; }

// One of the paper's observations and its criterion as margins: each a number that is
// positive when its part of the criterion holds (a "similar" is two: tol - d, tol + d).
struct Observation {
  std::string text, criterion, measured;
  bool evaluable = false;
  std::vector<double> margins;
  std::string verdict;  // "reproduced", "not reproduced", "within noise", "not evaluated"
};

bool all_finite(std::initializer_list<double> v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

Observation decide(std::string text, std::string criterion, std::string measured, bool evaluable,
                   std::vector<double> margins) {
  return {std::move(text), std::move(criterion), std::move(measured), evaluable, std::move(margins), ""};
}

// The completed tests by number (1-9); null where a test is missing or did not complete.
using ByTest = const TestResult* [10];

// The report's row of one test: its summary's figures in the report's units.
json test_row(const TestResult& t) {
  json row = json::object();
  row["test"] = t.number;
  row["name"] = t.name;
  row["status"] = t.status;
  const TestResult* p = &t;
  ReportRow r;
  r.particles = num(p, &Summary::particles);
  r.sigma3 = num(p, &Summary::sigma3_Pa) / 1e3;
  r.friction = num(p, &Summary::friction);
  r.sin_phi_peak = num(p, &Summary::sin_phi_peak);
  r.sin_phi_at_1p6pct = num(p, &Summary::sin_phi_at_1p6pct);
  // At 10%, or at the end of a shorter (quick) test.
  const double s10 = std::isfinite(num(p, &Summary::sin_phi_at_10pct)) ? num(p, &Summary::sin_phi_at_10pct) : num(p, &Summary::sin_phi_final);
  r.sin_phi_at_10pct = s10;
  r.phi_peak = degrees_of_sin(num(p, &Summary::sin_phi_peak));
  r.phi_at_1p6pct = degrees_of_sin(num(p, &Summary::sin_phi_at_1p6pct));
  r.phi_at_10pct = degrees_of_sin(s10);
  r.deviator_peak = num(p, &Summary::deviator_peak_Pa) / 1e3;
  r.pore_pressure_max = num(p, &Summary::pore_pressure_max_Pa) / 1e3;
  r.pore_pressure_min = num(p, &Summary::pore_pressure_min_Pa) / 1e3;
  r.void_ratio_initial = num(p, &Summary::void_ratio_initial);
  r.void_ratio_min = num(p, &Summary::void_ratio_min);
  r.void_ratio_final = num(p, &Summary::void_ratio_final);
  r.axial_strain_final = num(p, &Summary::axial_strain_final);
  r.wall_time = num(p, &Summary::wall_time_s);
  r.fields([&](const char* key, double v, const char*, const char*) { row[key] = number_or_null(v); });
  if (t.record.message) row["message"] = *t.record.message;
  return row;
}

// Observation 1: the drained dense specimen contracts, dilates, peaks and softens.
void drained_contraction_then_dilation(const ByTest& by, [[maybe_unused]] double end, std::vector<Observation>& obs) {
  const Curve e = curve(by[9], &SeriesRow::void_ratio), q = curve(by[9], &SeriesRow::deviator, 1e-3);
  const double e0 = !e.empty() ? e.y.front() : NAN, emin = e.min(), ef = !e.empty() ? e.y.back() : NAN;
  const double qp = q.max(), qf = !q.empty() ? q.y.back() : NAN, sp = q.argmax();
  obs.push_back(
      decide("Drained dense specimen (test 9): e first decreases, then increases (dilation); the deviator peaks, then "
             "falls to a residual value.",
             "e_min < e_0 - 1e-4 and e_final > e_min + 0.002; q_final < 0.9 q_peak with the peak before 80% of the "
             "strain range",
             "e_0 " + fixed(e0, 4) + ", e_min " + fixed(emin, 4) + ", e_final " + fixed(ef, 4) + "; q_peak " +
                 fixed(qp, 0) + " kPa at " + fixed(100 * sp, 2) + "%, q_final " + fixed(qf, 0) + " kPa",
             all_finite({e0, emin, ef, qp, qf}), {e0 - 1e-4 - emin, ef - emin - 0.002, 0.9 * qp - qf, 0.8 * end - sp}));
}

// Observation 2: the undrained void ratio stays constant.
void undrained_void_ratio_constant(const ByTest& by, [[maybe_unused]] double end, std::vector<Observation>& obs) {
  const Curve e1 = curve(by[1], &SeriesRow::void_ratio), e9 = curve(by[9], &SeriesRow::void_ratio);
  double r1 = NAN, r9 = NAN;
  if (!e1.empty() && !e9.empty()) {
    r1 = std::max(e1.max() - e1.y.front(), e1.y.front() - e1.min());
    r9 = std::max(e9.max() - e9.y.front(), e9.y.front() - e9.min());
  }
  obs.push_back(decide("Undrained (test 1): e nearly constant.",
                       "max |e - e_0| of test 1 < 0.2 x that of the drained test 9",
                       "test 1: " + fixed(r1, 5) + ", test 9: " + fixed(r9, 5), all_finite({r1, r9}), {0.2 * r9 - r1}));
}

// Observation 3: the undrained pore pressure is positive, then negative.
void undrained_pore_pressure_sign(const ByTest& by, [[maybe_unused]] double end, std::vector<Observation>& obs) {
  const Curve u = curve(by[1], &SeriesRow::pore_pressure, 1e-3);
  const double umax = u.max(), at = u.argmax(), uf = !u.empty() ? u.y.back() : NAN;
  obs.push_back(
      decide("Undrained (test 1): pore pressure positive at small strain, then negative.",
             "smoothed u has a positive maximum before 3% strain and is negative at the end",
             "u_max " + fixed(umax, 1) + " kPa at " + fixed(100 * at, 2) + "%, u_final " + fixed(uf, 1) + " kPa",
             all_finite({umax, uf}), {umax, 0.03 - at, -uf}));
}

// Observation 4: drained stronger below about 2% strain, undrained above.
void drained_stronger_at_small_strain(const ByTest& by, double end, std::vector<Observation>& obs) {
  const Curve q1 = curve(by[1], &SeriesRow::deviator, 1e-3), q9 = curve(by[9], &SeriesRow::deviator, 1e-3);
  double cross = NAN;
  if (!q1.empty() && !q9.empty())
    for (double s = 0.001; s <= end; s += 0.0005)
      if (q9.at(s) > q1.at(s) && q1.at(s + 0.0005) >= q9.at(s + 0.0005)) {
        bool stays = true;  // undrained above from here to 5%
        for (double t = s + 0.0005; t <= std::min(end, 0.05); t += 0.0005) stays = stays && q1.at(t) >= q9.at(t);
        if (stays) {
          cross = s + 0.0005;
          break;
        }
      }
  // Mean differences over a strain range before and after 2%, linear in the curves.
  const double small = q9.mean(0.0025, 0.01) - q1.mean(0.0025, 0.01);
  const double large = q1.mean(0.03, std::min(end, 0.05)) - q9.mean(0.03, std::min(end, 0.05));
  obs.push_back(
      decide("Below about 2% strain the drained specimen (test 9) is stronger, above it the undrained one (test 1).",
             "mean of q_9 - q_1 over 0.25-1% strain > 0 and mean of q_1 - q_9 over 3-5% > 0",
             "q_9 - q_1 over 0.25-1%: " + fixed(small, 0) + " kPa, q_1 - q_9 over 3-5%: " + fixed(large, 0) +
                 " kPa; crossing (q_1 above q_9 from there to 5%) at " +
                 (std::isfinite(cross) ? fixed(100 * cross, 2) + "%" : std::string("none")),
             all_finite({small, large}), {small, large}));
}

// sin phi' of the residual state: the mean over 5-10% strain (a single strain's value
// is noise at 0.02-0.05), else at 10% or the end of a shorter test.
double sin_phi_residual(const TestResult* t) {
  const double v = num(t, &Summary::sin_phi_mean_5_10pct);
  return std::isfinite(v) ? v : sin_phi_late(t);
}

// Observation 5: similar friction angles drained and undrained.
void similar_friction_angles(const ByTest& by, [[maybe_unused]] double end, std::vector<Observation>& obs) {
  const double p1 = degrees_of_sin(num(by[1], &Summary::sin_phi_peak)),
               p9 = degrees_of_sin(num(by[9], &Summary::sin_phi_peak));
  const double r1 = degrees_of_sin(sin_phi_residual(by[1])), r9 = degrees_of_sin(sin_phi_residual(by[9]));
  obs.push_back(
      decide("Drained and undrained give similar effective friction angles, with a peak and a lower residual value.",
             "|phi_peak(1) - phi_peak(9)| <= 2 deg and |phi_res(1) - phi_res(9)| <= 2 deg (phi_res: mean of sin phi' "
             "over 5-10% strain), and phi_res at least 0.5 deg below the peak in both",
             "phi_peak " + fixed(p1, 1) + " / " + fixed(p9, 1) + " deg, phi_res " + fixed(r1, 1) + " / " +
                 fixed(r9, 1) + " deg",
             all_finite({p1, p9, r1, r9}),
             {2 - (p1 - p9), 2 + (p1 - p9), 2 - (r1 - r9), 2 + (r1 - r9), p1 - r1 - 0.5, p9 - r9 - 0.5}));
}

// Observation 6: larger initial void ratio (tests 1, 2, 3).
void effect_of_void_ratio(const ByTest& by, [[maybe_unused]] double end, std::vector<Observation>& obs) {
  const double q1 = num(by[1], &Summary::deviator_peak_Pa), q2 = num(by[2], &Summary::deviator_peak_Pa), q3 = num(by[3], &Summary::deviator_peak_Pa);
  const double u1 = num(by[1], &Summary::pore_pressure_max_Pa), u2 = num(by[2], &Summary::pore_pressure_max_Pa),
               u3 = num(by[3], &Summary::pore_pressure_max_Pa);
  const double n2 = num(by[2], &Summary::pore_pressure_min_Pa), n3 = num(by[3], &Summary::pore_pressure_min_Pa);
  obs.push_back(decide(
      "Larger initial e (tests 1, 2, 3): lower deviator, higher positive pore pressure peak, negative pressure later.",
      "q_peak(1) > q_peak(2) > q_peak(3); u_max(1) < u_max(2) < u_max(3); u_min < 0 in tests 2 and 3",
      "q_peak " + fixed(q1 / 1e3, 0) + ", " + fixed(q2 / 1e3, 0) + ", " + fixed(q3 / 1e3, 0) + " kPa; u_max " +
          fixed(u1 / 1e3, 1) + ", " + fixed(u2 / 1e3, 1) + ", " + fixed(u3 / 1e3, 1) + " kPa; u_min(2, 3) " +
          fixed(n2 / 1e3, 1) + ", " + fixed(n3 / 1e3, 1) + " kPa",
      all_finite({q1, q2, q3, u1, u2, u3, n2, n3}), {q1 - q2, q2 - q3, u2 - u1, u3 - u2, -n2, -n3}));
}

// Observation 7: larger sigma3 (tests 1, 4, 5).
void effect_of_sigma3(const ByTest& by, double end, std::vector<Observation>& obs) {
  const double q1 = num(by[1], &Summary::deviator_peak_Pa), q4 = num(by[4], &Summary::deviator_peak_Pa), q5 = num(by[5], &Summary::deviator_peak_Pa);
  const double m1 = curve(by[1], &SeriesRow::pore_pressure, 1e-3).mean(0, end),
               m4 = curve(by[4], &SeriesRow::pore_pressure, 1e-3).mean(0, end),
               m5 = curve(by[5], &SeriesRow::pore_pressure, 1e-3).mean(0, end);
  const double p1 = degrees_of_sin(num(by[1], &Summary::sin_phi_peak)),
               p4 = degrees_of_sin(num(by[4], &Summary::sin_phi_peak)),
               p5 = degrees_of_sin(num(by[5], &Summary::sin_phi_peak));
  const double spread = std::max({p1, p4, p5}) - std::min({p1, p4, p5});
  obs.push_back(
      decide("Larger sigma3 (tests 1, 4, 5: 100, 200, 300 kPa): larger deviator, the whole pore pressure curve shifted "
             "upwards, effective friction angle almost independent of sigma3.",
             "q_peak(1) < q_peak(4) < q_peak(5); mean u over the test increasing 1 < 4 < 5; phi_peak spread <= 2 deg",
             "q_peak " + fixed(q1 / 1e3, 0) + ", " + fixed(q4 / 1e3, 0) + ", " + fixed(q5 / 1e3, 0) + " kPa; mean u " +
                 fixed(m1, 1) + ", " + fixed(m4, 1) + ", " + fixed(m5, 1) + " kPa; phi_peak " + fixed(p1, 1) + ", " +
                 fixed(p4, 1) + ", " + fixed(p5, 1) + " deg",
             all_finite({q1, q4, q5, m1, m4, m5, spread}), {q4 - q1, q5 - q4, m4 - m1, m5 - m4, 2 - spread}));
}

// Observation 8: larger friction (tests 6, 1, 7).
void effect_of_friction(const ByTest& by, [[maybe_unused]] double end, std::vector<Observation>& obs) {
  const double q6 = num(by[6], &Summary::deviator_peak_Pa), q1 = num(by[1], &Summary::deviator_peak_Pa), q7 = num(by[7], &Summary::deviator_peak_Pa);
  const double p6 = degrees_of_sin(num(by[6], &Summary::sin_phi_peak)),
               p1 = degrees_of_sin(num(by[1], &Summary::sin_phi_peak)),
               p7 = degrees_of_sin(num(by[7], &Summary::sin_phi_peak));
  const double r6 = degrees_of_sin(sin_phi_late(by[6])), r1 = degrees_of_sin(sin_phi_late(by[1])),
               r7 = degrees_of_sin(sin_phi_late(by[7]));
  const double sp = std::max({p6, p1, p7}) - std::min({p6, p1, p7}), sr = std::max({r6, r1, r7}) - std::min({r6, r1, r7});
  obs.push_back(decide(
      "Larger mu (tests 6, 1, 7: 0.4, 0.5, 0.6): larger deviator and peak friction angle; friction angles converge "
      "at 10%.",
      "q_peak and phi_peak increasing 6 < 1 < 7; spread of phi at 10% < spread of phi_peak",
      "q_peak " + fixed(q6 / 1e3, 0) + ", " + fixed(q1 / 1e3, 0) + ", " + fixed(q7 / 1e3, 0) + " kPa; phi_peak " +
          fixed(p6, 1) + ", " + fixed(p1, 1) + ", " + fixed(p7, 1) + " deg; at 10% " + fixed(r6, 1) + ", " +
          fixed(r1, 1) + ", " + fixed(r7, 1) + " deg",
      all_finite({q6, q1, q7, p6, p1, p7, sp, sr}), {q1 - q6, q7 - q1, p1 - p6, p7 - p1, sp - sr}));
}

// Observation 9: larger friction, and the pore pressures.
void friction_and_pore_pressure(const ByTest& by, [[maybe_unused]] double end, std::vector<Observation>& obs) {
  const double u6 = num(by[6], &Summary::pore_pressure_max_Pa), u1 = num(by[1], &Summary::pore_pressure_max_Pa),
               u7 = num(by[7], &Summary::pore_pressure_max_Pa);
  const double n6 = num(by[6], &Summary::pore_pressure_min_Pa), n1 = num(by[1], &Summary::pore_pressure_min_Pa),
               n7 = num(by[7], &Summary::pore_pressure_min_Pa);
  const double pos = std::max({u6, u1, u7}) - std::min({u6, u1, u7}), neg = std::max({n6, n1, n7}) - std::min({n6, n1, n7});
  obs.push_back(decide("Larger mu: positive pore pressures similar, negative ones differ.",
                       "spread of u_max over tests 6, 1, 7 < 0.5 x spread of u_min",
                       "u_max " + fixed(u6 / 1e3, 1) + ", " + fixed(u1 / 1e3, 1) + ", " + fixed(u7 / 1e3, 1) +
                           " kPa; u_min " + fixed(n6 / 1e3, 1) + ", " + fixed(n1 / 1e3, 1) + ", " + fixed(n7 / 1e3, 1) +
                           " kPa",
                       all_finite({pos, neg}), {0.5 * neg - pos}));
}

// Observations 10 and 11: constant volume against coupled (curves; shear band against bulging).
void constant_volume_against_coupled(const ByTest& by, [[maybe_unused]] double end, std::vector<Observation>& obs) {
  const Curve q1 = curve(by[1], &SeriesRow::deviator, 1e-3), q8 = curve(by[8], &SeriesRow::deviator, 1e-3);
  double d_all = NAN, d_early = NAN, d_68 = NAN;
  if (!q1.empty() && !q8.empty()) {
    auto mean_diff = [&](double a, double b) {
      double s = 0;
      int n = 0;
      for (double x = a; x <= b + 1e-12; x += 0.0005, ++n) s += std::fabs(q1.at(x) - q8.at(x));
      return n ? s / n : NAN;
    };
    d_all = mean_diff(0, end);
    d_early = mean_diff(0, std::min(end, 0.06));
    d_68 = end >= 0.08 ? mean_diff(0.06, 0.08) : NAN;
  }
  const double qp = q1.max();
  obs.push_back(decide("Constant volume (test 8) vs coupled (test 1): similar overall, differing around 6-8% strain.",
                       "mean |q_8 - q_1| over the test <= 0.15 q_peak(1), and larger over 6-8% than over 0-6%",
                       "mean |q_8 - q_1|: all " + fixed(d_all, 0) + " kPa, 0-6% " + fixed(d_early, 0) + " kPa, 6-8% " +
                           fixed(d_68, 0) + " kPa; q_peak(1) " + fixed(qp, 0) + " kPa",
                       all_finite({d_all, d_early, d_68, qp}), {0.15 * qp - d_all, d_68 - d_early}));
  const double l1 = num(by[1], &Summary::shear_localisation_index), l8 = num(by[8], &Summary::shear_localisation_index);
  const double b1 = num(by[1], &Summary::bulge_ratio), b8 = num(by[8], &Summary::bulge_ratio);
  obs.push_back(decide(
      "The constant-volume specimen forms a shear band, the coupled one fails by bulging.",
      "at the end, localisation index (mean local shear strain of the top tenth of grains / mean) larger in test 8 "
      "than in test 1, and bulge ratio (membrane width at mid-height / near the ends) larger in test 1",
      "localisation " + fixed(l8, 2) + " (8) vs " + fixed(l1, 2) + " (1); bulge " + fixed(b8, 3) + " (8) vs " +
          fixed(b1, 3) + " (1)",
      all_finite({l1, l8, b1, b8}), {l8 - l1, b1 - b8}));
}

// Observation 12: the fabric of test 1.
void fabric_evolution(const ByTest& by, [[maybe_unused]] double end, std::vector<Observation>& obs) {
  const json f0 = fabric_at(by[1], 0.0), f1 = fabric_at(by[1], 0.01);
  const char* key = summary_key(&Summary::fabric);
  const json* fabric = by[1] && by[1]->summary.is_object() && by[1]->summary.contains(key) ? &by[1]->summary[key] : nullptr;
  const json fend = fabric && fabric->is_array() && !fabric->empty() ? fabric->back() : json(nullptr);
  const bool ok = !f0.is_null() && !f1.is_null() && !fend.is_null();
  double a0 = NAN, a1 = NAN, af0 = NAN, af1 = NAN, dir1 = NAN, c0 = NAN, cend = NAN;
  if (ok) {
    a0 = f0["orientation_anisotropy"].get<double>();
    a1 = f1["orientation_anisotropy"].get<double>();
    af0 = f0["force_anisotropy"].get<double>();
    af1 = f1["force_anisotropy"].get<double>();
    dir1 = f1["force_direction_deg"].get<double>();
    c0 = f0["contacts"].get<double>();
    cend = fend["contacts"].get<double>();
  }
  obs.push_back(decide(
      "Fabric (test 1): isotropic at start; by 1% the contact forces are strongly anisotropic (vertical forces "
      "grow) while contact orientations change little; the number of contacts falls as strain grows.",
      "a(0) < 0.1; a_f(1%) >= 0.2 with its major direction within 20 deg of vertical, and a_f(1%) - a_f(0) > 2 x "
      "(a(1%) - a(0)); grain-grain contacts at the last fabric strain < at 0",
      "a " + fixed(a0) + " -> " + fixed(a1) + ", a_f " + fixed(af0) + " -> " + fixed(af1) + " (direction " +
          fixed(dir1, 1) + " deg); contacts " + fixed(c0, 0) + " -> " + fixed(cend, 0),
      ok, {0.1 - a0, af1 - 0.2, 20 - std::fabs(dir1 - 90), af1 - af0 - 2 * (a1 - a0), c0 - cend}));
}

}  // namespace

namespace {

using Observer = void (*)(const ByTest&, double, std::vector<Observation>&);
constexpr Observer kObservers[] = {drained_contraction_then_dilation, undrained_void_ratio_constant,
                                   undrained_pore_pressure_sign, drained_stronger_at_small_strain,
                                   similar_friction_angles, effect_of_void_ratio, effect_of_sigma3,
                                   effect_of_friction, friction_and_pore_pressure, constant_volume_against_coupled,
                                   fabric_evolution};

// The observations on one set of tests (a realisation, or the mean of several).
std::vector<Observation> observe_all(const ByTest& by) {
  std::vector<Observation> obs;
  const double end = num(by[1] ? by[1] : by[9], &Summary::axial_strain_final);
  for (Observer observe : kObservers) observe(by, end, obs);
  return obs;
}

// The summary keys a report gives as mean and sd per test, and the paper's stated values.
std::optional<double> Summary::* const kStatFields[] = {
    &Summary::sin_phi_peak,          &Summary::sin_phi_at_1p6pct,          &Summary::sin_phi_at_10pct,
    &Summary::sin_phi_mean_5_10pct,  &Summary::sin_phi_contacts_peak,      &Summary::sin_phi_contacts_at_1p6pct,
    &Summary::sin_phi_contacts_at_10pct, &Summary::sin_phi_contacts_mean_5_10pct, &Summary::deviator_peak_Pa,
    &Summary::pore_pressure_max_Pa,  &Summary::pore_pressure_min_Pa,       &Summary::void_ratio_initial,
    &Summary::void_ratio_interior_initial};

// What the paper states of each test (Table 6's void ratios; tests 1 and 9: "a peak at
// approximately 0.44 and a residual value of 0.36 of sin(phi)", read as the 5-10% plateau;
// test 1: 26.4 deg at 1.6% and 22.6 deg at 10%).
json paper_values(int test) {
  static const double e0[10] = {NAN, 0.158, 0.170, 0.176, 0.153, 0.148, 0.158, 0.158, 0.158, 0.158};
  json p = json::object();
  if (test < 1 || test > 9) return p;
  p[summary_key(&Summary::void_ratio_initial)] = e0[test];
  if (test == 1 || test == 9) {
    p[summary_key(&Summary::sin_phi_peak)] = 0.44;
    p[summary_key(&Summary::sin_phi_mean_5_10pct)] = 0.36;
  }
  if (test == 1) {
    p[summary_key(&Summary::sin_phi_at_1p6pct)] = std::sin(26.4 * kPi / 180.0);
    p[summary_key(&Summary::sin_phi_at_10pct)] = std::sin(22.6 * kPi / 180.0);
  }
  return p;
}

json stat_keys(const json& summary) {
  json out = json::object();
  for (const auto field : kStatFields) {
    const char* k = summary_key(field);
    out[k] = summary.is_object() && summary.contains(k) ? summary[k] : json(nullptr);
  }
  return out;
}

// The completed runs of each test over the realisations `use` (indices into `sets`).
std::vector<TestResult> means_over(const std::vector<std::vector<TestResult>>& sets, const std::vector<std::size_t>& use) {
  std::vector<TestResult> means;
  for (int n = 1; n <= 9; ++n) {
    std::vector<const TestResult*> runs;
    for (std::size_t k : use)
      for (const TestResult& t : sets[k])
        if (t.number == n && is_status(t.status, RunStatus::completed)) runs.push_back(&t);
    if (!runs.empty()) means.push_back(mean_result(runs));
  }
  return means;
}

void index_tests(const std::vector<TestResult>& tests, const TestResult* (&by)[10]) {
  for (const TestResult& t : tests)
    if (t.number >= 1 && t.number <= 9 && is_status(t.status, RunStatus::completed)) by[t.number] = &t;
}

}  // namespace

json report_json(const std::vector<TestResult>& tests, double wall_time_s, bool quick) {
  return report_json(std::vector<std::vector<TestResult>>{tests}, wall_time_s, quick);
}

namespace {

// The report's row of each test: the means' figures (the run's, for one realisation),
// each key's mean and sd over the completed realisations, and the paper's values.
json test_rows(const std::vector<std::vector<TestResult>>& realisations, const std::vector<TestResult>& means) {
  json rows = json::array();
  for (int number = 1; number <= 9; ++number) {
    std::vector<json> summaries;
    const TestResult* first = nullptr;
    for (const auto& set : realisations)
      for (const TestResult& t : set)
        if (t.number == number) {
          if (!first) first = &t;
          if (is_status(t.status, RunStatus::completed)) summaries.push_back(stat_keys(t.summary));
        }
    if (!first) continue;
    const TestResult* mean = nullptr;
    for (const TestResult& t : means)
      if (t.number == number) mean = &t;
    json row = test_row(mean ? *mean : *first);
    row["realisations_completed"] = summaries.size();
    row["mean"] = summaries.empty() ? stat_keys(json(nullptr)) : mean_json(summaries);
    row["sd"] = summaries.empty() ? stat_keys(json(nullptr)) : sd_json(summaries);
    row["paper"] = paper_values(number);
    rows.push_back(row);
  }
  return rows;
}

// The observations on the means; with several realisations each margin is weighed
// against its jackknife standard error (the same observation on the means without one
// realisation at a time). Fills r's observations and their counts.
void decide_observations(const std::vector<std::vector<TestResult>>& realisations,
                         const std::vector<TestResult>& means, json& r) {
  const std::size_t n = realisations.size();
  const TestResult* by[10] = {};
  index_tests(means, by);
  std::vector<Observation> obs = observe_all(by);
  std::vector<std::vector<Observation>> loo;
  if (n > 1)
    for (std::size_t leave = 0; leave < n; ++leave) {
      std::vector<std::size_t> use;
      for (std::size_t k = 0; k < n; ++k)
        if (k != leave) use.push_back(k);
      const std::vector<TestResult> m = means_over(realisations, use);
      const TestResult* b[10] = {};
      index_tests(m, b);
      loo.push_back(observe_all(b));
    }
  json o = json::array();
  int reproduced = 0, evaluated = 0, within_noise = 0;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    Observation& x = obs[i];
    json margins = json::array();
    bool fails = false, undecided = false;
    for (std::size_t j = 0; j < x.margins.size(); ++j) {
      const double m = x.margins[j];
      double se = 0;
      if (n > 1) {
        std::vector<double> v;
        for (const auto& l : loo) v.push_back(l[i].margins[j]);
        se = jackknife_se(v);
      }
      bool holds = false, fail = false;
      if (!std::isfinite(m)) {
        fail = n == 1;  // one realisation: a criterion that cannot be computed does not hold
      } else if (std::isfinite(se)) {
        holds = m > 0 && m > kSignificance * se;
        fail = m < -kSignificance * se || (se == 0 && m <= 0);
      }
      fails = fails || fail;
      undecided = undecided || (!holds && !fail);
      margins.push_back({{"margin", std::isfinite(m) ? json(m) : json(nullptr)},
                         {"standard_error", n > 1 && std::isfinite(se) ? json(se) : json(nullptr)}});
    }
    x.verdict = !x.evaluable ? "not evaluated" : fails ? "not reproduced" : undecided ? "within noise" : "reproduced";
    o.push_back({{"observation", x.text}, {"criterion", x.criterion}, {"measured", x.measured}, {"verdict", x.verdict},
                 {"margins", margins}});
    evaluated += x.verdict != "not evaluated";
    reproduced += x.verdict == "reproduced";
    within_noise += x.verdict == "within noise";
  }
  r["observations"] = o;
  r["observations_reproduced"] = reproduced;
  r["observations_within_noise"] = within_noise;
  r["observations_evaluated"] = evaluated;
}

}  // namespace

json report_json(const std::vector<std::vector<TestResult>>& realisations, double wall_time_s, bool quick) {
  json r = json::object();
  const std::size_t n = realisations.size();
  r["porebox_reproduce"] = quick ? "quick (reduced specimens, shorter shear: a smoke test, not the paper's scale)"
                                 : "full scale (Table 6)";
  r["wall_time_s"] = std::isfinite(wall_time_s) ? json(wall_time_s) : json(nullptr);
  r["smoothing_window_axial_strain"] = kWindow;
  r["realisation_count"] = n;
  r["significance_standard_errors"] = kSignificance;

  // Each test: the mean of its completed realisations (the run itself for one).
  std::vector<std::size_t> all(n);
  for (std::size_t k = 0; k < n; ++k) all[k] = k;
  const std::vector<TestResult> means = n == 1 ? realisations.front() : means_over(realisations, all);
  r["tests"] = test_rows(realisations, means);
  decide_observations(realisations, means, r);
  return r;
}

std::string report_markdown(const json& r) {
  std::ostringstream s;
  const int n = r.value("realisation_count", 1);
  s << "# porebox reproduce: Table 6\n\n"
    << "Mode: " << r["porebox_reproduce"].get<std::string>()
    << (r.contains("scenes") ? ", scenes `" + r["scenes"].get<std::string>() + "`" : std::string()) << ". Wall time "
    << (r["wall_time_s"].is_number() ? fixed(r["wall_time_s"].get<double>(), 0) : std::string("n/a"))
    << " s. Made by `porebox reproduce`; every number below is read from the runs in this directory.";
  if (n > 1)
    s << " Each figure is the mean over " << n << " realisations (the scenes' seeds and " << n - 1
      << " more, in `seed<s>/`) +- their standard deviation; the paper's stated value in brackets.";
  s << "\n\n| test | status | sigma3 (kPa) | mu | e0 | sin phi' peak | at 1.6% | at 10% | mean 5-10% | contacts: "
       "peak | contacts: mean 5-10% | q peak (kPa) | u max (kPa) | u min (kPa) | wall (s) |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto cell = [&](const json& row, const char* key, int digits) {
    return row.contains(key) && row[key].is_number() ? fixed(row[key].get<double>(), digits) : std::string("-");
  };
  // mean +- sd of a summary key, scaled, and the paper's value where it states one.
  auto stat = [&](const json& row, std::optional<double> Summary::*field, int digits, double scale = 1.0) {
    const char* key = summary_key(field);
    const json& m = row.contains("mean") ? row["mean"] : json(nullptr);
    if (!m.is_object() || !m.contains(key) || !m[key].is_number()) return std::string("-");
    std::string t = fixed(m[key].get<double>() * scale, digits);
    const json& sd = row["sd"];
    if (n > 1 && sd.is_object() && sd.contains(key) && sd[key].is_number())
      t += " +- " + fixed(sd[key].get<double>() * scale, digits);
    const json& p = row.contains("paper") ? row["paper"] : json(nullptr);
    if (p.is_object() && p.contains(key) && p[key].is_number())
      t += " (" + fixed(p[key].get<double>() * scale, digits) + ")";
    return t;
  };
  for (const auto& row : r["tests"]) {
    std::string status = row["status"].get<std::string>();
    if (n > 1) status = std::to_string(row.value("realisations_completed", 0)) + " of " + std::to_string(n) + " completed";
    s << "| " << row["test"].get<int>() << " " << row["name"].get<std::string>() << " | " << status << " | "
      << cell(row, "sigma3_kPa", 0) << " | " << cell(row, "friction", 2) << " | " << stat(row, &Summary::void_ratio_initial, 4)
      << " | " << stat(row, &Summary::sin_phi_peak, 3) << " | " << stat(row, &Summary::sin_phi_at_1p6pct, 3) << " | "
      << stat(row, &Summary::sin_phi_at_10pct, 3) << " | " << stat(row, &Summary::sin_phi_mean_5_10pct, 3) << " | "
      << stat(row, &Summary::sin_phi_contacts_peak, 3) << " | " << stat(row, &Summary::sin_phi_contacts_mean_5_10pct, 3)
      << " | " << stat(row, &Summary::deviator_peak_Pa, 0, 1e-3) << " | " << stat(row, &Summary::pore_pressure_max_Pa, 1, 1e-3)
      << " | " << stat(row, &Summary::pore_pressure_min_Pa, 1, 1e-3) << " | " << cell(row, "wall_time_s", 0) << " |\n";
  }
  s << "\nsin phi' by the boundary stresses less u; contacts: by the grains' own contact stress (Love-Weber). at 10%: "
       "of a test that stops earlier (quick), at its end. Peaks: maximum of the curve smoothed over "
    << fixed(100 * r["smoothing_window_axial_strain"].get<double>(), 1)
    << "% axial strain; u: mean pore pressure (test 8: sigma3 - sigma3'); q = sigma1 - sigma3.\n\n"
    << "## The paper's observations\n\n"
    << r["observations_reproduced"].get<int>() << " of " << r["observations_evaluated"].get<int>()
    << " evaluated observations reproduced";
  if (n > 1)
    s << ", " << r.value("observations_within_noise", 0) << " within noise. Each is decided on the mean curves and "
      << "numbers over the " << n << " realisations: every part of its criterion is a margin, positive when it holds, "
      << "and counts only when it is more than " << fixed(r.value("significance_standard_errors", 2.0), 0)
      << " standard errors from zero (jackknife over the realisations: the criterion again on the means without one "
         "realisation at a time). Reproduced: every margin holds; not reproduced: one fails; within noise: none "
         "fails but not all hold. The measured values are those of the means.";
  else
    s << ". These verdicts are one realisation's: those near their bounds change with the seed, and the coupled "
         "tests' q peak moves by up to about 20% with rounding alone (README, Results); `porebox reproduce --seeds 5` "
         "decides each on the means of five realisations.";
  s << "\n\n| observation | criterion | measured | verdict |\n|---|---|---|---|\n";
  for (const auto& o : r["observations"])
    s << "| " << o["observation"].get<std::string>() << " | " << o["criterion"].get<std::string>() << " | "
      << o["measured"].get<std::string>() << " | **" << o["verdict"].get<std::string>() << "** |\n";
  s << "\n## Figures\n\n"
    << "- comparisons: `plots/compare_1_9.png` (drained vs undrained), `plots/compare_1_2_3.png` (void ratio), "
       "`plots/compare_1_4_5.png` (sigma3), `plots/compare_1_6_7.png` (friction), `plots/compare_1_8.png` "
       "(coupled vs constant volume)"
    << (n > 1 ? ": mean curves with a band of +- one standard deviation (`mean/<test>.csv`)" : "") << "\n"
    << "- per test: `<test>/curves.png`; fabric roses `<test>/fabric/rose_*.png`; frames of tests 1 and 8 "
       "`<test>/frames/*.png`\n";
  return s.str();
}

}  // namespace porebox
