// The extreme scenes (scenes/extreme/, reduced): each either completes with finite,
// bounded results, or is refused / stopped with the message meant for it: never a
// crash, never a NaN in the outputs. README "Extreme cases" says what each does and why.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/cli.h"
#include "scene/scene_fields.h"

using namespace porebox;
namespace fs = std::filesystem;

namespace {

struct Outcome {
  int code = -1;
  std::string err;
  json summary;
  bool finite_series = true;
  int rows = 0;
};

Outcome run_extreme(const std::string& name) {
  const std::string out = (fs::temp_directory_path() / ("porebox_extreme_" + name + "_" + std::to_string(::getpid()))).string();
  fs::remove_all(out);
  std::ostringstream o, e;
  Outcome r;
  r.code = cli_main({"run", std::string(POREBOX_SOURCE_DIR) + "/scenes/extreme/" + name + ".json", "--out", out, "--quiet"}, o, e);
  r.err = e.str();
  std::ifstream s(out + "/summary.json");
  if (s) r.summary = json::parse(s);
  std::ifstream csv(out + "/series.csv");
  std::string line;
  std::getline(csv, line);  // header
  while (std::getline(csv, line)) {
    ++r.rows;
    std::stringstream l(line);
    for (std::string v; std::getline(l, v, ',');)
      if (!std::isfinite(std::strtod(v.c_str(), nullptr))) r.finite_series = false;
  }
  fs::remove_all(out);
  return r;
}

// Completed, every value written finite, more than a handful of rows.
void completes_finite(const Outcome& r) {
  INFO(r.err);
  REQUIRE(r.code == kExitOk);
  CHECK(r.summary["status"] == "completed");
  CHECK(r.finite_series);
  CHECK(r.rows > 10);
}

void completes(const Outcome& r) {
  completes_finite(r);
  const double s = r.summary["sin_phi_peak"].get<double>();
  CHECK(std::isfinite(s));
  CHECK(s > 0.0);
  // sin phi' = (s1' - s3') / (s1' + s3') reaches 1 only where s3' = sigma3 - u <= 0: the
  // pore pressure above the cell pressure (loading 100x faster does that, u_max 146 kPa
  // at sigma3 100 kPa on seed 1). Anywhere else it stays below 1.
  if (r.summary.contains("pore_pressure_max_Pa") && r.summary["pore_pressure_max_Pa"].get<double>() >= r.summary["sigma3_Pa"].get<double>())
    CHECK(s > 0.5);
  else
    CHECK(s < 1.0);
}

void stops_unstable(const Outcome& r, const std::string& stage) {
  INFO(r.err);
  CHECK(r.code == kExitUnstable);
  CHECK(r.summary["status"] == "unstable");
  CHECK(r.summary["message"].get<std::string>().find("unstable: ") == 0);
  CHECK(r.summary["message"].get<std::string>().find("(stage " + stage) != std::string::npos);
  CHECK(r.finite_series);  // what was written before the stop is finite
}

}  // namespace

TEST_CASE("extreme: kn = 1e10 N/m completes (dt follows the stiffness)" * doctest::test_suite("slow")) {
  const Outcome r = run_extreme("kn_1e10");
  completes(r);
  CHECK(r.summary["dt_s"].get<double>() < 3e-7);
}
TEST_CASE("extreme: Bw = 2e11 Pa completes (dt from the fluid coupling)" * doctest::test_suite("slow")) {
  const Outcome r = run_extreme("bw_2e11");
  completes(r);
  CHECK(r.summary["dt_limited_by"] == "fluid coupling (membrane beads)");
}
TEST_CASE("extreme: permeability 1e-12 m/s completes" * doctest::test_suite("slow")) { completes(run_extreme("permeability_1e-12")); }
TEST_CASE("extreme: permeability 1 m/s completes (drained-cell bound on dt - drag capped by the gradient)" * doctest::test_suite("slow")) {
  const Outcome r = run_extreme("permeability_1");
  completes(r);
  CHECK(r.summary["dt_limited_by"] == "fluid coupling (membrane beads)");
}
TEST_CASE(
    "extreme: permeability 1 m/s with the increment in the flow solve completes at the undrained bound (sqrt 2 above)" *
    doctest::test_suite("slow")) {
  const Outcome after = run_extreme("permeability_1");
  const Outcome in = run_extreme("permeability_1_in_solve");
  completes(in);
  // The cells drain within a step in both; only the increment added after the solve
  // leaves the grains a force on their last displacement (fluid/fluid_time_steps.h).
  CHECK(in.summary["dt_s"].get<double>() ==
        doctest::Approx(std::sqrt(2.0) * after.summary["dt_s"].get<double>()).epsilon(1e-12));
}
TEST_CASE("extreme: one pore cell completes" * doctest::test_suite("slow")) { completes(run_extreme("cells_1x1")); }
TEST_CASE("extreme: 64 x 128 cells (smaller than the grains) complete at the grains' fluid-coupling time step" * doctest::test_suite("slow")) {
  const Outcome r = run_extreme("cells_64x128");
  completes(r);
  CHECK(r.summary["dt_limited_by"] == "fluid coupling (grains)");
  CHECK(r.summary["dt_s"].get<double>() < 0.01 * r.summary["dt_critical_contact_s"].get<double>());
}
TEST_CASE("extreme: sigma3 = 1 kPa completes (consolidated at the dry preparation step)" * doctest::test_suite("slow")) {
  const Outcome r = run_extreme("sigma3_1kPa");
  completes(r);
  CHECK(r.summary["dt_preparation_s"].get<double>() > r.summary["dt_s"].get<double>());
}
TEST_CASE("extreme: sigma3 = 10 MPa stops as unstable (overlap beyond half a radius)" * doctest::test_suite("slow")) {
  const Outcome r = run_extreme("sigma3_10MPa");
  // A bead-grain overlap of 0.61 r while consolidating, 50 steps before a check: the
  // guard reads the deepest overlap of every step since the last check.
  stops_unstable(r, "consolidation");
  CHECK(r.summary["message"].get<std::string>().find("of the smaller radius (bound 0.5, ") != std::string::npos);
}
TEST_CASE("extreme: a loose specimen (target e = 0.30) completes at the loosest e reached" * doctest::test_suite("slow")) {
  const Outcome r = run_extreme("loose_e030");
  completes(r);
  // 0.30 is beyond the loosest this generation makes, so the search stops at its loose
  // end, friction 1, and the specimen is that trial's: the tuning record says so.
  CHECK(r.summary["void_ratio_target_reached"] == false);
  const std::string tuning = r.summary["void_ratio_tuning"].get<std::string>();
  const std::string loosest = "generation friction 1 -> e = ";
  const auto at = tuning.find(loosest);
  REQUIRE(at != std::string::npos);
  const double e_loosest = std::stod(tuning.substr(at + loosest.size()));  // written to 6 digits
  CHECK(r.summary["void_ratio_prepared"].get<double>() == doctest::Approx(e_loosest).epsilon(1e-5));
  CHECK(e_loosest < 0.30);
}
TEST_CASE("extreme: loading 100x faster completes" * doctest::test_suite("slow")) { completes(run_extreme("fast_100x")); }
TEST_CASE("extreme: theta-scheme alpha = 0.5 completes" * doctest::test_suite("slow")) { completes(run_extreme("theta_0p5")); }
TEST_CASE("extreme: theta-scheme alpha = 1 completes" * doctest::test_suite("slow")) { completes(run_extreme("theta_1")); }
TEST_CASE("extreme: a time step 10x above the critical one is refused before anything is built" * doctest::test_suite("slow")) {
  const Outcome r = run_extreme("dt_10x_critical");
  CHECK(r.code == kExitBadInput);
  CHECK(r.err.find("at /time/dt: expected a time step below the stable one of the fluid coupling") != std::string::npos);
  CHECK(r.summary.is_null());  // nothing written
}

TEST_CASE("extreme: the paper's fixed-point solve diverges on a 12 x 24 grid and stops the run as unstable - naming it" * doctest::test_suite("slow")) {
  const std::string out = (fs::temp_directory_path() / ("porebox_extreme_fp_" + std::to_string(::getpid()))).string();
  fs::remove_all(out);
  std::ostringstream o, e;
  const int code = cli_main({"run", std::string(POREBOX_SOURCE_DIR) + "/scenes/extreme/theta_1.json", "--out", out,
                             "--quiet", "--set", "fluid.solver=fixed_point", "--set", "fluid.cells_x=12", "--set",
                             "fluid.cells_y=24"},
                            o, e);
  std::ifstream s(out + "/summary.json");
  const json summary = json::parse(s);
  CHECK(code == kExitUnstable);
  CHECK(summary["message"].get<std::string>().find("unstable: pore pressure not finite in cell") == 0);
  CHECK(summary["message"].get<std::string>().find("the fixed-point iteration diverged (use solver \"direct\")") !=
        std::string::npos);
  fs::remove_all(out);
}

// A cyclic extreme: completes, nothing non-finite written, the guards quiet.
void cyclic_completes(const Outcome& r) {
  completes_finite(r);
  CHECK(r.summary["pore_pressure_ratio_max"].get<double>() < 1.2);
}

TEST_CASE("extreme: cyclic CSR 0.6 liquefies at once and stops at its strain limit - not a blow-up" * doctest::test_suite("slow")) {
  const Outcome r = run_extreme("cyclic_csr_0p6");
  cyclic_completes(r);
  CHECK(r.summary["stop_reason"] == "axial_strain_limit");
  CHECK(std::fabs(r.summary["axial_strain_final"].get<double>()) >= 0.04);
  CHECK(r.summary["cycles_to_liquefaction_strain"].get<double>() < 2.0);
}
TEST_CASE("extreme: cyclic strain control at 5% amplitude - p' through zero and back - completes" * doctest::test_suite("slow")) {
  const Outcome r = run_extreme("cyclic_strain_5pct");
  cyclic_completes(r);
  CHECK(r.summary["stop_reason"] == "cycles");
  CHECK(r.summary["area_error_max"].get<double>() < 2e-3);
  CHECK(r.summary["mean_effective_stress_min_Pa"].get<double>() < 0.1 * 100e3);
}
