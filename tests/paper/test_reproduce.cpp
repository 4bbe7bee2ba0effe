// `porebox reproduce`: the report's observations decided from synthetic runs with
// known answers, and the whole command in --quick mode.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "paper/report.h"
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
  t.summary = {{"status", "completed"}, {"axial_strain_final", 0.10}};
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

TEST_CASE("report: verdicts counted over realisations (reproduce --seeds)") {
  const json yes = report_json({drained(0.002, 0.02, 0.3)}, 1.0, false);
  const json no = report_json({drained(0.002, -0.001, 0.3)}, 1.0, false);
  const json a = across_realisations({yes, no, yes});
  CHECK(a["count"] == 3);
  const json& drained_row = a["observations"][0];
  CHECK(drained_row["observation"].get<std::string>().rfind("Drained dense", 0) == 0);
  CHECK(drained_row["verdicts"] == json::array({"reproduced", "not reproduced", "reproduced"}));
  CHECK(drained_row["reproduced_in"] == 2);
  CHECK(drained_row["evaluated_in"] == 3);
  // Only the drained observation is evaluable here: in a majority, not in all, not in none.
  CHECK(a["in_all"] == 0);
  CHECK(a["in_majority"] == 1);
  CHECK(a["in_none"] == 0);
  json top = yes;
  top["realisations"] = a;
  const std::string md = report_markdown(top);
  CHECK(md.find("## Across 3 realisations") != std::string::npos);
  CHECK(md.find("| yes, no, yes | 2 of 3 |") != std::string::npos);
}
