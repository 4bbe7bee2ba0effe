// Cyclic undrained loading (shear.cyclic) on the reduced scene scenes/cyclic/small.json:
// stress control to liquefaction and past it, the constant-volume method, strain
// control with its extension, and the scenes a cyclic test refuses.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/cli.h"
#include "observe/series_table.h"
#include "scene/scene_load.h"

using namespace porebox;
namespace fs = std::filesystem;

namespace {

struct Run {
  int code = -1;
  std::string err;
  json summary;
  json scene;  // the resolved scene the run wrote (what it ran with)
  Series series;
  const json& cyclic() const { return scene["shear"]["cyclic"]; }
};

Run run_small(const std::string& tag, const std::vector<std::string>& sets) {
  const std::string out = (fs::temp_directory_path() / ("porebox_cyclic_" + tag + "_" + std::to_string(::getpid()))).string();
  fs::remove_all(out);
  std::vector<std::string> args = {"run", std::string(POREBOX_SOURCE_DIR) + "/scenes/cyclic/small.json", "--out", out, "--quiet"};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  std::ostringstream o, e;
  Run r;
  r.code = cli_main(args, o, e);
  r.err = e.str();
  std::ifstream s(out + "/summary.json");
  if (s) r.summary = json::parse(s);
  std::ifstream scene(out + "/scene.json");
  if (scene) r.scene = json::parse(scene);
  r.series = read_series(out + "/series.csv");
  fs::remove_all(out);
  return r;
}

bool all_finite(const Series& s) {
  for (const auto& [name, v] : s.col)
    for (double x : v)
      if (!std::isfinite(x)) return false;
  return true;
}

// The first row at or after `cycles`.
std::size_t row_at(const Series& s, double cycles) {
  const auto& c = s["cycles"];
  std::size_t i = 0;
  while (i + 1 < c.size() && c[i] < cycles) ++i;
  return i;
}

}  // namespace

TEST_CASE("cyclic - stress control - coupled: q follows its target - ru rises to liquefaction - p' falls to near zero - the strain grows after" *
          doctest::test_suite("slow")) {
  const Run r = run_small("stress", {});
  INFO(r.err);
  REQUIRE(r.code == kExitOk);
  CHECK(r.summary["status"] == "completed");
  CHECK(r.summary["stop_reason"] == "cycles");
  CHECK(r.summary["cycles_completed"].get<double>() == doctest::Approx(3.0).epsilon(1e-3));
  CHECK(all_finite(r.series));
  // The servo: at the first compression peak q is within 15% of the amplitude of its target.
  const double sigma3 = r.scene["consolidation"]["sigma3"].get<double>();
  const double amplitude = 2 * r.cyclic()["csr"].get<double>() * sigma3;
  const std::size_t k = row_at(r.series, 0.25);
  CHECK(std::fabs(r.series["deviator_Pa"][k] - r.series["deviator_target_Pa"][k]) < 0.15 * amplitude);
  // Two-way: the extension half reaches at least half the amplitude below zero.
  double q_min = 0;
  for (std::size_t i = 0; i < row_at(r.series, 1.0); ++i) q_min = std::min(q_min, r.series["deviator_Pa"][i]);
  CHECK(q_min < -0.5 * amplitude);
  // Liquefaction by ru where the series says: the first row whose ru_filtered reaches
  // ru_liquefaction lies within one row of the summary's cycles (the criterion reads
  // every step, the rows come every 1 / rows_per_cycle). This scene reaches it (CSR 0.2
  // on its loose specimen): p' then near zero.
  const double threshold = r.cyclic()["ru_liquefaction"].get<double>();
  const double row_spacing = 1.0 / r.cyclic()["rows_per_cycle"].get<double>();
  // The summary's cycles at a criterion lie between the row before the first row that
  // meets it and that row.
  auto bracketed = [&](const char* key, const char* column, double at_least) {
    INFO(key);
    const auto& v = r.series[column];
    std::size_t met = 0;
    while (met < v.size() && v[met] < at_least) ++met;
    REQUIRE(met < v.size());
    REQUIRE(r.summary[key].is_number());
    const double n = r.summary[key].get<double>();
    CHECK(n <= r.series["cycles"][met] + 1e-9);
    CHECK(n > r.series["cycles"][met] - row_spacing - 1e-9);
    return n;
  };
  const double n_ru = bracketed("cycles_to_liquefaction_ru", "ru_filtered", threshold);
  // The criteria beside the scene's: ru 0.90 first met no later than 0.95, DA 2.5% than
  // 5% (a cycle's double amplitude only grows); p' <= 5% of sigma3' met exactly when
  // the least averaged p' went below it.
  CHECK(bracketed("cycles_to_ru_0p90", "ru_filtered", 0.90) <= n_ru);
  const double n_da = bracketed("cycles_to_double_amplitude_2p5pct", "double_amplitude_strain", 0.025);
  if (r.summary["cycles_to_liquefaction_strain"].is_number())
    CHECK(n_da <= r.summary["cycles_to_liquefaction_strain"].get<double>());
  CHECK(r.summary["cycles_to_mean_effective_stress_5pct"].is_number() ==
        (r.summary["mean_effective_stress_min_Pa"].get<double>() <= 0.05 * sigma3));
  CHECK(r.summary["pore_pressure_ratio_max"].get<double>() >= threshold);
  // At ru = threshold, p' = (1 - ru) sigma3 + q / 2, and q passes zero twice a cycle;
  // 0.1 sigma3 more for the 1% filter's lag.
  CHECK(r.summary["mean_effective_stress_min_Pa"].get<double>() < (1 - threshold + 0.1) * sigma3);
  const json& at = r.summary["state_at_liquefaction_ru"];
  REQUIRE(at.is_object());
  CHECK(at["contacts"].get<double>() > 0);
  CHECK(at["ru"].get<double>() > 0.8);
  // The strain amplitude grows as p' falls: the largest |axial strain| of the last
  // cycle is more than twice that of the first compression half-cycle (the stiff
  // skeleton's response before the pore pressure has built up).
  double first = 0, last = 0;
  for (std::size_t i = 0; i < r.series["cycles"].size(); ++i) {
    const double c = r.series["cycles"][i], e = std::fabs(r.series["axial_strain"][i]);
    if (c < 0.5) first = std::max(first, e);
    if (c >= 2.0) last = std::max(last, e);
  }
  CHECK(last > 2 * first);
  CHECK(r.summary["per_cycle"].size() >= 2);  // a record per completed cycle
  // The amplitude the servo delivered in cycle 1, half the range of q averaged over 1%
  // of a period, against the rows' raw q over the cycle (their extremes carry the
  // dynamic noise of a few percent, the filter attenuates a sine by 0.2%: within 10%),
  // and against the target's amplitude as the first peak is (15%).
  const double delivered = r.summary["per_cycle"][0]["deviator_amplitude_delivered_Pa"].get<double>();
  double q_lo = INFINITY, q_hi = -INFINITY;
  for (std::size_t i = 0; i < r.series["cycles"].size() && r.series["cycles"][i] < 1.0; ++i) {
    q_lo = std::min(q_lo, r.series["deviator_Pa"][i]);
    q_hi = std::max(q_hi, r.series["deviator_Pa"][i]);
  }
  MESSAGE("cycle 1: delivered " << delivered << " Pa, rows " << 0.5 * (q_hi - q_lo) << " Pa, target " << amplitude);
  CHECK(delivered == doctest::Approx(0.5 * (q_hi - q_lo)).epsilon(0.10));
  CHECK(delivered == doctest::Approx(amplitude).epsilon(0.15));
  // ru of every cell in the series, and the frames at a cycle and at liquefaction.
  CHECK(!r.series["ru_r5_c2"].empty());
  bool rose_at_liquefaction = false;
  for (const auto& f : r.summary["fabric"]) rose_at_liquefaction |= f["rose_png"] == "fabric/rose_liquefaction_ru.png";
  CHECK(rose_at_liquefaction);
}

TEST_CASE("cyclic: stop_at_liquefaction ends the test once both criteria are met - saying so" * doctest::test_suite("slow")) {
  const Run r = run_small("stop", {"shear.cyclic.stop_at_liquefaction=true", "shear.cyclic.strain_liquefaction=0.01",
                                   "shear.cyclic.cycles=6", "shear.cyclic.frames_at_cycles=[]"});
  INFO(r.err);
  REQUIRE(r.code == kExitOk);
  CHECK(r.summary["stop_reason"] == "liquefaction");
  const double n_ru = r.summary["cycles_to_liquefaction_ru"].get<double>();
  const double n_strain = r.summary["cycles_to_liquefaction_strain"].get<double>();
  CHECK(r.summary["cycles_completed"].get<double>() >= std::max(n_ru, n_strain));
  CHECK(r.summary["cycles_completed"].get<double>() < 6.0);
}

TEST_CASE("cyclic - constant volume: the membrane servo holds the area - u = sigma3 - sigma3' rises to liquefaction" * doctest::test_suite("slow")) {
  const Run r = run_small("cv", {"shear.method=\"constant_volume\"", "fluid=null"});
  INFO(r.err);
  REQUIRE(r.code == kExitOk);
  CHECK(all_finite(r.series));
  CHECK(r.summary["area_error_max"].get<double>() < 2e-3);
  CHECK(r.summary["pore_pressure_ratio_max"].get<double>() > 0.5);
  CHECK(r.series["ru_r0_c0"].empty());  // no cells without a fluid
}

TEST_CASE("cyclic - strain control: the axial strain follows its sine - extension included - and q changes sign" * doctest::test_suite("slow")) {
  const Run r = run_small("strain", {"shear.cyclic.control=\"strain\"", "shear.cyclic.strain_amplitude=0.004",
                                     "shear.cyclic.cycles=2", "shear.cyclic.frames_at_cycles=[]"});
  INFO(r.err);
  REQUIRE(r.code == kExitOk);
  CHECK(all_finite(r.series));
  const auto& t = r.series["time_s"];
  const auto& e = r.series["axial_strain"];
  const double amplitude = r.cyclic()["strain_amplitude"].get<double>(), f = r.cyclic()["frequency"].get<double>();
  double worst = 0;
  for (std::size_t i = 0; i < t.size(); ++i) worst = std::max(worst, std::fabs(e[i] - amplitude * std::sin(2 * M_PI * f * t[i])));
  CHECK(worst < 2e-4);  // a step's travel of the platen at the largest rate, and the rows' own rounding
  double q_min = 0, q_max = 0;
  for (double q : r.series["deviator_Pa"]) {
    q_min = std::min(q_min, q);
    q_max = std::max(q_max, q);
  }
  CHECK(q_max > 20e3);
  CHECK(q_min < -5e3);  // the end caps' pull: the platens alone would keep q >= 0
  // The inertial number I = |d eps1/dt| d50 sqrt(rho_s / p'): under strain control the
  // rate peaks at 2 pi f A (the sine's), d50 by mass of diameters uniform by count is
  // cbrt((a^3 + b^3) / 2), and the filtered p' the cycle's I reads lies within the range
  // of the rows' p' (an average of them; 5% for the rows' sampling). So each cycle's
  // largest I lies between the peak rate over the largest p' and over the least
  // (2% for a step's travel beyond the sine).
  const json& g = r.scene["grains"];
  const double a = g["diameter_min"].get<double>(), b = g["diameter_max"].get<double>();
  const double d50 = std::cbrt(0.5 * (a * a * a + b * b * b)), rho = g["density"].get<double>();
  const double rate = 2 * M_PI * f * amplitude, floor = 0.05 * r.summary["sigma3_Pa"].get<double>();
  const json& cycles = r.summary["per_cycle"];
  REQUIRE(cycles.size() >= 1);
  const auto& n = r.series["cycles"];
  const auto& p = r.series["mean_effective_stress_Pa"];
  double largest = 0;
  for (const json& c : cycles) {
    const int k = c["cycle"].get<int>();
    double p_lo = INFINITY, p_hi = 0;
    for (std::size_t i = 0; i < n.size(); ++i)
      if (n[i] >= k - 1 && n[i] < k) {
        p_lo = std::min(p_lo, p[i]);
        p_hi = std::max(p_hi, p[i]);
      }
    const double inertial = c["inertial_number_max"].get<double>();
    CAPTURE(k);
    CHECK(inertial >= 0.98 * rate * d50 * std::sqrt(rho / (1.05 * p_hi)));
    CHECK(inertial <= 1.02 * rate * d50 * std::sqrt(rho / std::max(0.95 * p_lo, floor)));
    largest = std::max(largest, inertial);
  }
  CHECK(r.summary["inertial_number_max"].get<double>() >= largest);
}

TEST_CASE("cyclic - VTK frames: every_cycles from 0 to the end - one more at each moment of liquefaction" * doctest::test_suite("slow")) {
  const Run r = run_small("vtk", {"shear.cyclic.frames_at_cycles=[]", R"(vtk={"every_cycles": 1, "contacts": false})"});
  INFO(r.err);
  REQUIRE(r.code == kExitOk);
  // Targets 0, 1, 2, 3 (the last step), and a frame per moment a criterion was met (this
  // scene liquefies by ru within its 3 cycles: the stress-control test above).
  int moments = 0;
  for (const char* k : {"state_at_liquefaction_ru", "state_at_liquefaction_strain"}) moments += r.summary[k].is_object();
  REQUIRE(moments >= 1);
  const bool one_moment = moments == 2 && r.summary["state_at_liquefaction_ru"]["time_s"] == r.summary["state_at_liquefaction_strain"]["time_s"];
  CHECK(r.summary["vtk_frames"].get<int>() == 4 + moments - int(one_moment));
}

TEST_CASE("cyclic - the deviator loop: the amplitude the open loop loses as the specimen softens is restored" *
          doctest::test_suite("slow")) {
  // Open loop the delivered amplitude decays with the specimen's stiffness (at CSR 0.12
  // on this scene over seeds 1-3, cycles 2-10: 0.73 +- 0.03 of the target); the loop at
  // gain 1 keeps it at 0.95 +- 0.02 (docs/cyclic.md). Cycles 2-4 of seed 1 read 0.84
  // open and 0.95 with the loop: the check asks the loop's mean to be nearer the target
  // by at least half that gap, and each of its cycles within the 25% the seeds' sd (0.11)
  // allows at two sd.
  const std::vector<std::string> sets = {"shear.cyclic.csr=0.12", "shear.cyclic.cycles=4"};
  std::vector<std::string> with = sets;
  with.push_back("shear.cyclic.deviator_feedback=1");
  const Run open = run_small("open_loop", sets), loop = run_small("deviator_loop", with);
  REQUIRE(open.code == 0);
  REQUIRE(loop.code == 0);
  const double amplitude = 2 * 0.12 * 100e3;
  auto mean_error = [&](const Run& r) {
    double e = 0;
    int n = 0;
    for (const json& c : r.summary["per_cycle"])
      if (c["cycle"].get<int>() >= 2) e += std::fabs(c["deviator_amplitude_delivered_Pa"].get<double>() / amplitude - 1), ++n;
    REQUIRE(n == 3);
    return e / n;
  };
  const double e_open = mean_error(open), e_loop = mean_error(loop);
  MESSAGE("cycles 2-4: mean |delivered / target - 1| open " << e_open << ", with the loop " << e_loop);
  CHECK(e_loop < e_open - 0.05);
  for (const json& c : loop.summary["per_cycle"])
    CHECK(c["deviator_amplitude_delivered_Pa"].get<double>() == doctest::Approx(amplitude).epsilon(0.25));
}

TEST_CASE("cyclic: refused with a drained method - with VTK output - or an amplitude beyond the strain limit") {
  const std::string base = R"("walls": {}, "membrane": {}, "consolidation": {}, )";
  auto rejection = [&](const std::string& text) {
    try {
      load_scene_text(text, "s.json", {});
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(rejection("{" + base + R"("shear": {"method": "drained", "cyclic": {}}})").find("at /shear/cyclic: expected an undrained method") != std::string::npos);
  CHECK(rejection("{" + base + R"("shear": {"method": "constant_volume", "cyclic": {}}, "vtk": {"interval_strain": 0.01}})")
            .find("at /vtk: expected frames of a cyclic test by cycles") != std::string::npos);
  CHECK(rejection("{" + base + R"("shear": {"method": "constant_volume", "cyclic": {}}, "vtk": {"at_liquefaction": false}})")
            .find("at /vtk: expected when to write: every_steps > 0, every_cycles > 0, at_cycles or at_liquefaction") != std::string::npos);
  CHECK(rejection("{" + base + R"("shear": {"method": "constant_volume"}, "vtk": {"every_cycles": 0.5}})")
            .find("at /vtk: expected triggers by axial strain or steps in a monotonic test") != std::string::npos);
  CHECK(rejection("{" + base + R"("shear": {"method": "constant_volume", "cyclic": {}}, "vtk": {"every_cycles": 0.5}})").empty());
  CHECK(rejection("{" + base + R"("shear": {"method": "constant_volume", "cyclic": {"control": "strain", "strain_amplitude": 0.2}}})")
            .find("at /shear/cyclic/strain_amplitude: expected an amplitude below axial_strain_limit (0.15)") != std::string::npos);
  CHECK(rejection("{" + base + R"("shear": {"method": "constant_volume", "cyclic": {"control": "sine"}}})")
            .find("at /shear/cyclic/control: expected one of \"stress\", \"strain\"") != std::string::npos);
  CHECK(rejection("{" + base + R"("shear": {"method": "constant_volume", "cyclic": {}}})").empty());
}
