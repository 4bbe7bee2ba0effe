// Large-strain monotonic shears read for their state: a loose specimen that flows
// undrained (static liquefaction), and the critical state study on small specimens,
// its line and end states against the variants' own summaries.
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "support/temp_files.h"
#include "app/cli.h"
#include "observe/series_table.h"

using namespace porebox;
namespace fs = std::filesystem;

namespace {

const std::string kBase = std::string(POREBOX_SOURCE_DIR) + "/scenes/critical_state/base.json";

// `porebox study ARGS` as a child process of the porebox binary (this test's own
// executable would run the tests again): its exit status (-1: it did not exit), what it
// printed in `text`.
int porebox_study(const std::string& args, const std::string& log, std::string& text) {
  const int status = std::system(("'" + std::string(POREBOX_BINARY) + "' study " + args + " > " + log + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream said;
  said << in.rdbuf();
  text = said.str();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("static liquefaction: a loose 300-grain specimen sheared undrained flows - sin phi' read only where p' is" *
          doctest::test_suite("slow")) {
  const std::string out = testing::temp_dir("cs", "flow") + "/run";
  std::ostringstream o, e;
  const int code = cli_main({"run", kBase, "--out", out, "--quiet", "--set", "grains.count=300", "--set",
                             "membrane.beads=150", "--set", "generation.friction=1.0", "--set",
                             "shear.axial_strain_end=0.1"},
                            o, e);
  INFO(e.str());
  REQUIRE(code == 0);
  const json s = testing::read_json(out + "/summary.json");
  const Series series = read_series(out + "/series.csv");
  const double sigma3 = s["sigma3_Pa"].get<double>();
  // Flow: the strength collapses after its peak (Bishop's brittleness index above 0.5,
  // the study's criterion) while u climbs to nearly sigma3' (ru toward 1: above the 0.9
  // the study's check reads; a dense specimen's u turns negative instead).
  CHECK(s["brittleness_index"].get<double>() > 0.5);
  CHECK(s["pore_pressure_max_Pa"].get<double>() > 0.9 * sigma3);
  // p' fell below the floor, and the rows there are left out of the sin phi' results:
  // the count is the series' rows with p' below it, and the peak lies where p' is above.
  const double floor = s["sin_phi_min_mean_stress_Pa"].get<double>();
  CHECK(floor == doctest::Approx(0.1 * sigma3));
  const auto& s1 = series["sigma1_eff_Pa"];
  const auto& s3 = series["sigma3_eff_Pa"];
  const auto& strain = series["axial_strain"];
  std::int64_t below = 0;
  for (std::size_t i = 0; i < s1.size(); ++i) below += 0.5 * (s1[i] + s3[i]) < floor;
  CHECK(below > 0);
  CHECK(s["sin_phi_rows_below"].get<std::int64_t>() == below);
  const double at_peak = s["axial_strain_at_peak"].get<double>();
  std::size_t k = 0;
  while (k + 1 < strain.size() && strain[k] < at_peak) ++k;
  CHECK(0.5 * (s1[k] + s3[k]) >= floor);
  // Its least p' is the smoothed curve's: no lower than the rows' own least.
  double p_min = INFINITY;
  for (std::size_t i = 0; i < s1.size(); ++i) p_min = std::min(p_min, 0.5 * (s1[i] + s3[i]));
  CHECK(s["mean_effective_stress_min_Pa"].get<double>() >= p_min - 1e-9);
  CHECK(s["mean_effective_stress_min_Pa"].get<double>() < floor);
  fs::remove_all(fs::path(out).parent_path());
}

TEST_CASE("study critical_state: the line and the end states are the variants' own - the checks decided" *
          doctest::test_suite("slow")) {
  const std::string dir = testing::temp_dir("cs", "study");
  std::ofstream(dir + "/s.json") << R"({
    "name": "cs_test", "kind": "critical_state", "seeds": 2,
    "base": { "scene": ")" << kBase << R"(",
              "set": { "grains.count": 200, "membrane.beads": 120, "shear.axial_strain_end": 0.06,
                       "shear.critical_state.window": 0.03 } },
    "curves": [
      { "label": "drained", "with": { "shear.method": "drained", "fluid": null },
        "vary": { "consolidation.sigma3": [50000, 200000] } },
      { "label": "constant volume",
        "with": { "shear.method": "constant_volume", "fluid": null, "consolidation.sigma3": 200000 },
        "vary": { "generation.friction": [0.0, 1.0] } } ] })";
  const std::string log = dir + "/log.txt";
  std::string text;
  const int status = porebox_study(dir + "/s.json --out " + dir + "/run --quiet", log, text);
  INFO(text);
  REQUIRE(status == 0);
  const json s = testing::read_json(dir + "/run/study.json");
  // The line fitted here from the variants' summaries (least squares, e on ln p').
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, spp = 0, spq = 0;
  std::map<std::string, std::vector<double>> by_test;
  for (const json& v : s["variants"]) {
    REQUIRE(v["status"] == "completed");
    const json sum = testing::read_json(dir + "/run/variants/" + v["id"].get<std::string>() + "/summary.json");
    const double p = sum["mean_effective_stress_critical_Pa"].get<double>(), q = sum["deviator_critical_Pa"].get<double>();
    const double x = std::log(p / 1e3), y = sum["void_ratio_critical"].get<double>();
    n += 1, sx += x, sy += y, sxx += x * x, sxy += x * y, spp += p * p, spq += p * q;
    by_test["c" + std::to_string(v["curve"].get<int>()) + "v" + std::to_string(v["index"].get<int>())].push_back(y);
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  CHECK(s["csl"]["lambda"].get<double>() == doctest::Approx(-slope).epsilon(1e-9));
  CHECK(s["csl"]["gamma"].get<double>() == doctest::Approx((sy - slope * sx) / n).epsilon(1e-9));
  CHECK(s["csl"]["M"].get<double>() == doctest::Approx(spq / spp).epsilon(1e-9));
  CHECK(s["csl"]["gamma_se"].get<double>() > 0);
  CHECK(s["csl"]["tests"] == 8);
  // Each test's end state: the mean over its two seeds.
  REQUIRE(s["end_states"].size() == 4);
  for (const json& t : s["end_states"]) {
    const auto& ys = by_test[t["test"].get<std::string>()];
    REQUIRE(ys.size() == 2);
    CHECK(t["mean"]["void_ratio_critical"].get<double>() == doctest::Approx(0.5 * (ys[0] + ys[1])).epsilon(1e-12));
    CHECK(t["sd"]["void_ratio_critical"].get<double>() == doctest::Approx(std::fabs(ys[0] - ys[1]) / std::sqrt(2.0)).epsilon(1e-9));
  }
  // The checks: each a verdict from its margin and standard error.
  REQUIRE(s["checks"].is_array());
  CHECK(s["checks"].size() >= 4);
  for (const json& c : s["checks"]) {
    INFO(c.dump());
    const std::string v = c["verdict"];
    CHECK((v == "holds" || v == "does not hold" || v == "within noise"));
    CHECK(c["holds"].get<bool>() == (v == "holds"));
    if (v == "holds") CHECK(c["margin"].get<double>() > 2 * c["standard_error"].get<double>());
  }
  // One specimen per preparation: the dense constant-volume test at 200 kPa shears the
  // drained test's specimen, so three preparations a seed.
  int specimens = 0;
  for (const auto& f : fs::directory_iterator(dir + "/run/specimens")) specimens += f.path().extension() == ".specimen";
  CHECK(specimens == 6);
  const auto source = [&](const char* id) {
    return testing::read_json(dir + "/run/variants/" + id + "/summary.json")["specimen_source"].get<std::string>();
  };
  const auto file = [&](const char* id) { return source(id).substr(source(id).rfind(' ') + 1); };  // "... saved to F" or F
  CHECK(file("c1v0s1") == file("c0v1s1"));
  CHECK(file("c1v0s1") != file("c1v1s1"));
  CHECK(fs::exists(dir + "/run/study.png"));
  // Resumed, the study finds every result standing: its runs are of the scenes its
  // variants run (the specimen of their preparation), so no command is left to emit.
  std::string said;
  CHECK(porebox_study(dir + "/s.json --out " + dir + "/run --resume --emit-jobs", log, said) == 0);
  INFO(said);
  CHECK(said.find("--resume: 8 of 8 variants kept, 0 to run") != std::string::npos);
  fs::remove_all(dir);
}
