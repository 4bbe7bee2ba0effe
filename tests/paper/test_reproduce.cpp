// `porebox reproduce`: the report's observations decided from synthetic runs with
// known answers, and the whole command in --quick mode.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "paper/realisations.h"
#include "paper/reproduce.h"
#include "paper/report.h"
#include "scene/scene_load.h"
#include "base/subprocess.h"

using namespace porebox;
namespace fs = std::filesystem;

namespace {

// A drained test whose e dips by `dip` then rises by `rise`; q peaks at 3% then falls by `drop`.
TestResult drained(double dip, double rise, double drop) {
  TestResult t;
  t.number = 9;
  t.name = "test9_drained";
  t.status = "completed";
  t.set_summary({{"status", "completed"}, {"axial_strain_final", 0.10}});
  for (int i = 0; i <= 1000; ++i) {
    const double s = 1e-4 * i;
    const double e = 0.2 - dip * std::min(s, 0.02) / 0.02 + (s > 0.02 ? (dip + rise) * (s - 0.02) / 0.08 : 0.0);
    const double q = s < 0.03 ? 500e3 * s / 0.03 : 500e3 * (1 - drop * (s - 0.03) / 0.07);
    t.series.col["axial_strain"].push_back(s);
    t.series.col["void_ratio"].push_back(e);
    t.series.col["deviator_Pa"].push_back(q);
  }
  return t;
}

const json& observation(const json& report, const std::string& starts_with) {
  for (const auto& o : report["observations"])
    if (o["observation"].get<std::string>().rfind(starts_with, 0) == 0) return o;
  static const json none;
  FAIL("no observation starting with " << starts_with);
  return none;
}

}  // namespace

TEST_CASE("report: the drained observation is decided by its stated numbers") {
  const json yes = report_json({drained(0.002, 0.02, 0.3)}, 1.0, false);
  CHECK(observation(yes, "Drained dense")["verdict"] == "reproduced");
  const json no_dilation = report_json({drained(0.002, -0.001, 0.3)}, 1.0, false);
  CHECK(observation(no_dilation, "Drained dense")["verdict"] == "not reproduced");
  const json no_softening = report_json({drained(0.002, 0.02, 0.0)}, 1.0, false);
  CHECK(observation(no_softening, "Drained dense")["verdict"] == "not reproduced");
  // Without the other tests, what needs them is not evaluated (never guessed).
  CHECK(observation(yes, "Larger sigma3")["verdict"] == "not evaluated");
  CHECK(yes["observations_evaluated"] == 1);
  CHECK(yes["tests"].size() == 1);
  const std::string md = report_markdown(yes);
  CHECK(md.find("| 9 test9_drained | completed |") != std::string::npos);
  CHECK(md.find("**reproduced**") != std::string::npos);
}

TEST_CASE("read_series drops a torn last line (an interrupted run's)") {
  const std::string path = (fs::temp_directory_path() / ("porebox_series_" + std::to_string(::getpid()) + ".csv")).string();
  std::ofstream(path) << "axial_strain,deviator_Pa\n0,1\n0.001,2\n0.002,";
  const Series s = read_series(path);
  CHECK(s["axial_strain"].size() == 2);
  CHECK(s["deviator_Pa"][1] == 2.0);
  fs::remove(path);
}

TEST_CASE("porebox reproduce --quick: nine tests - report - plots - roses and frames" * doctest::test_suite("slow")) {
  const std::string out = (fs::temp_directory_path() / ("porebox_reproduce_" + std::to_string(::getpid()))).string();
  fs::remove_all(out);
  const std::string cmd = std::string("cd ") + POREBOX_SOURCE_DIR + " && " + POREBOX_BINARY +
                          " reproduce --quick --out " + out + " > " + out + ".log 2>&1";
  const int code = std::system(cmd.c_str());
  std::ifstream log(out + ".log");
  std::stringstream ls;
  ls << log.rdbuf();
  INFO(ls.str());
  REQUIRE(code == 0);
  std::ifstream in(out + "/report.json");
  const json r = json::parse(in);
  REQUIRE(r["tests"].size() == 9);
  CHECK(r["scenes"] == "scenes/paper");  // the paper's system unless --scenes says otherwise
  for (const auto& t : r["tests"]) {
    CHECK(t["status"] == "completed");
    CHECK(t["sin_phi_peak"].get<double>() > 0.2);
    CHECK(t["sin_phi_peak"].get<double>() < 0.7);
  }
  CHECK(r["observations"].size() == 12);
  CHECK(r["observations_evaluated"].get<int>() >= 9);
  for (const auto& o : r["observations"]) {
    CHECK(!o["criterion"].get<std::string>().empty());
    CHECK(!o["measured"].get<std::string>().empty());
  }
  CHECK(fs::exists(out + "/report.md"));
  // Specimens prepared once: tests 1, 6, 7, 8, 9 share one.
  int specimens = 0;
  for (const auto& e : fs::directory_iterator(out + "/specimens")) specimens += e.path().extension() == ".specimen";
  CHECK(specimens == 5);
  CHECK(fs::exists(out + "/test1_undrained_coupled/frames/frame_04.00pct.png"));
  CHECK(fs::exists(out + "/test8_undrained_constant_volume/frames/frame_04.00pct.png"));
  CHECK(fs::exists(out + "/test1_undrained_coupled/fabric/rose_01.00pct.png"));
  CHECK(fs::exists(out + "/test1_undrained_coupled/fabric/fabric_00.00pct.csv"));
  CHECK(fs::exists(out + "/plots/compare_1_9.gp"));
  if (on_path("gnuplot")) {
    CHECK(fs::exists(out + "/plots/compare_1_9.png"));
    CHECK(fs::exists(out + "/test9_drained/curves.png"));
  }
  fs::remove_all(out);
  fs::remove(out + ".log");
}

TEST_CASE("report over realisations: decided on the means against the jackknife standard error") {
  // Dilation after the dip (e_final - e_min - 0.002 > 0): clear in all three, absent in
  // all three, and mixed (two yes, one no) so that the mean's margin is within two
  // standard errors of zero.
  const auto three = [](double a, double b, double c) {
    return std::vector<std::vector<TestResult>>{{drained(0.002, a, 0.3)}, {drained(0.002, b, 0.3)}, {drained(0.002, c, 0.3)}};
  };
  CHECK(observation(report_json(three(0.020, 0.021, 0.019), 1.0, false), "Drained dense")["verdict"] == "reproduced");
  CHECK(observation(report_json(three(-0.001, -0.002, -0.0015), 1.0, false), "Drained dense")["verdict"] ==
        "not reproduced");
  const json mixed = report_json(three(0.020, -0.001, 0.020), 1.0, false);
  const json& o = observation(mixed, "Drained dense");
  CHECK(o["verdict"] == "within noise");
  // This margin is nearly linear in the curves (only the smoothed minimum's row moves):
  // the margin of the means is close to the mean of each realisation's margin, and its
  // jackknife standard error to the standard error of that mean, sd / sqrt(3).
  std::vector<double> each;
  for (double rise : {0.020, -0.001, 0.020})
    each.push_back(observation(report_json({drained(0.002, rise, 0.3)}, 1.0, false), "Drained dense")["margins"][1]["margin"].get<double>());
  const double m = (each[0] + each[1] + each[2]) / 3;
  const double sd = std::sqrt((std::pow(each[0] - m, 2) + std::pow(each[1] - m, 2) + std::pow(each[2] - m, 2)) / 2);
  CHECK(o["margins"][1]["margin"].get<double>() == doctest::Approx(m).epsilon(0.01));
  CHECK(o["margins"][1]["standard_error"].get<double>() == doctest::Approx(sd / std::sqrt(3.0)).epsilon(0.01));
  CHECK(m < 2 * sd / std::sqrt(3.0));
  CHECK(mixed["realisation_count"] == 3);
  CHECK(mixed["observations_within_noise"] == 1);
  // Per test: mean and sd of the summary's keys, the paper's stated values.
  const json& row = mixed["tests"][0];
  CHECK(row["realisations_completed"] == 3);
  CHECK(row["mean"].contains("sin_phi_mean_5_10pct"));
  CHECK(row["paper"]["sin_phi_peak"] == 0.44);
  CHECK(row["paper"]["void_ratio_initial"] == 0.158);
  const std::string md = report_markdown(mixed);
  CHECK(md.find("mean over 3 realisations") != std::string::npos);
  CHECK(md.find("**within noise**") != std::string::npos);
}

TEST_CASE("mean over realisations: series on the first run's strains, summaries element by element") {
  TestResult a = drained(0.002, 0.02, 0.3), b = drained(0.004, 0.02, 0.3);
  a.summary["fabric"] = json::array({{{"contacts", 100.0}}, {{"contacts", 90.0}}});
  b.summary["fabric"] = json::array({{{"contacts", 110.0}}, {{"contacts", 94.0}}});
  b.series.col["axial_strain"].pop_back();  // b ends one row earlier
  for (auto& [name, c] : b.series.col) c.resize(b.series.col["axial_strain"].size());
  const TestResult m = mean_result({&a, &b});
  CHECK(m.series["axial_strain"].size() == a.series["axial_strain"].size() - 1);
  // At 2% both are at their dip: 0.198 and 0.196.
  CHECK(m.series["void_ratio"][200] == doctest::Approx(0.197).epsilon(1e-12));
  CHECK(m.summary["fabric"][1]["contacts"] == 92.0);
  CHECK(m.summary["status"] == "completed");
  const json sd = sd_json({a.summary, b.summary});
  CHECK(sd["fabric"][0]["contacts"].get<double>() == doctest::Approx(std::sqrt(50.0)));
  const Series s = mean_series_with_sd({&a, &b});
  CHECK(s["void_ratio_sd"][200] == doctest::Approx(std::sqrt(2e-6)).epsilon(1e-9));
}

TEST_CASE("reproduce --grains: counts in proportion, beads with the perimeter, cells of the scenes' size in grains") {
  const std::string dir = std::string(POREBOX_SOURCE_DIR) + "/scenes/consistent/";
  const Scene test1 = load_scene_file(dir + "test1_undrained_coupled.json").scene;
  const Scene test3 = load_scene_file(dir + "test3_undrained_coupled.json").scene;
  // Four times the grains: the side of the specimen doubles, so do beads and cells.
  CHECK(grain_scaling(test1, 1228, 4912) ==
        std::vector<std::string>{"grains.count=4912", "membrane.beads=600", "fluid.cells_x=6", "fluid.cells_y=12"});
  // Another test keeps its count's ratio to test 1's (1209 / 1228); twice the grains
  // scales the side by sqrt 2: 300 -> 424 beads, 3 x 6 -> 4 x 8 cells (rounded).
  CHECK(grain_scaling(test3, 1228, 4912)[0] == "grains.count=" + std::to_string(std::lround(1209 * 4.0)));
  CHECK(grain_scaling(test1, 1228, 2456) ==
        std::vector<std::string>{"grains.count=2456", "membrane.beads=424", "fluid.cells_x=4", "fluid.cells_y=8"});
  // The drained test has no fluid: no cells to scale.
  const Scene test9 = load_scene_file(dir + "test9_drained.json").scene;
  CHECK(grain_scaling(test9, 1228, 4912).size() == 2);
}
