// Whole runs through the command line, on reduced scenes: outputs written, the
// physics the spec asks for visible in them.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cstdlib>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <cctype>
#include <set>
#include <sstream>

#include "engine/cost_settings.h"
#include "specimen/servo.h"
#include "support/temp_files.h"
#include "app/cli.h"
#include "scene/scene_fields.h"

using namespace porebox;
namespace fs = std::filesystem;

namespace {

struct Run {
  int code;
  json summary;
  std::vector<std::vector<double>> rows;
  std::vector<std::string> columns;
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return int(i);
    return -1;
  }
};

Run run_scene(const std::string& scene, const std::string& tag, std::vector<std::string> extra = {}) {
  const std::string out = (fs::temp_directory_path() / ("porebox_e2e_" + tag + "_" + std::to_string(::getpid()))).string();
  fs::remove_all(out);
  std::vector<std::string> args{"run", std::string(POREBOX_SOURCE_DIR) + "/" + scene, "--out", out, "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  std::ostringstream o, e;
  Run r;
  r.code = cli_main(args, o, e);
  std::ifstream s(out + "/summary.json");
  if (s) r.summary = json::parse(s);
  std::ifstream csv(out + "/series.csv");
  std::string line;
  if (std::getline(csv, line)) {
    std::stringstream h(line);
    std::string c;
    while (std::getline(h, c, ',')) r.columns.push_back(c);
  }
  while (std::getline(csv, line)) {
    std::vector<double> row;
    std::stringstream l(line);
    std::string v;
    while (std::getline(l, v, ',')) row.push_back(std::stod(v));
    r.rows.push_back(row);
  }
  fs::remove_all(out);
  return r;
}

// The names docs/outputs.md documents: its table rows' first cells, `name`.
std::set<std::string> documented_outputs() {
  std::ifstream in(std::string(POREBOX_SOURCE_DIR) + "/docs/outputs.md");
  std::set<std::string> names;
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("| `", 0) == 0) names.insert(line.substr(3, line.find('`', 3) - 3));
  return names;
}

// A cell's column as the document names it: u_r3_c1_Pa -> u_r{j}_c{i}_Pa. (No
// std::regex: GCC 12 warns inside it under the sanitizer build's -O1.)
std::string column_pattern(const std::string& c) {
  auto digits_from = [&](std::size_t i) {
    std::size_t k = i;
    while (k < c.size() && std::isdigit(static_cast<unsigned char>(c[k]))) ++k;
    return k > i ? k : std::string::npos;
  };
  for (std::size_t at = c.find("_r"); at != std::string::npos; at = c.find("_r", at + 1)) {
    const std::size_t row_end = digits_from(at + 2);
    if (row_end == std::string::npos || c.compare(row_end, 2, "_c") != 0) continue;
    const std::size_t col_end = digits_from(row_end + 2);
    if (col_end == std::string::npos) continue;
    return c.substr(0, at) + "_r{j}_c{i}" + c.substr(col_end);
  }
  return c;
}

}  // namespace

TEST_CASE("docs/outputs.md names every summary key and series column of real runs (drained - coupled - cyclic)" *
          doctest::test_suite("slow")) {
  const std::set<std::string> doc = documented_outputs();
  REQUIRE(doc.size() > 100);
  for (const auto& [scene, extra] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"scenes/default.json", {"--set", "shear.axial_strain_end=0.002"}},
           {"scenes/verify/undrained_small.json", {"--set", "shear.axial_strain_end=0.002"}},
           {"scenes/cyclic/small.json", {"--set", "shear.cyclic.cycles=0.2"}}}) {
    const Run r = run_scene(scene, "documented", extra);
    REQUIRE(r.code == 0);
    INFO(scene);
    CHECK(r.summary.size() > 40);
    for (const auto& [key, value] : r.summary.items()) CHECK_MESSAGE(doc.count(key), "summary key " << key);
    CHECK(r.columns.size() > 25);
    for (const std::string& c : r.columns) CHECK_MESSAGE(doc.count(column_pattern(c)), "series column " << c);
  }
}

TEST_CASE("the default scene runs a drained biaxial test to its end" * doctest::test_suite("slow")) {
  const Run r = run_scene("scenes/default.json", "default");
  REQUIRE(r.code == 0);
  CHECK(r.summary["status"] == "completed");
  CHECK(r.summary["axial_strain_final"].get<double>() >= 0.05);
  for (const char* k : {"test", "method", "particles", "void_ratio_initial", "sigma3_Pa", "friction", "sin_phi_peak",
                        "axial_strain_at_peak", "sin_phi_at_1p6pct", "sin_phi_at_10pct", "deviator_peak_Pa",
                        "void_ratio_min", "void_ratio_final", "steps", "dt_s", "wall_time_s"})
    CHECK_MESSAGE(r.summary.contains(k), k);
  for (const char* c : {"step", "time_s", "axial_strain", "sigma1_Pa", "sigma3_Pa", "deviator_Pa", "pore_pressure_Pa",
                        "sin_phi", "void_ratio", "volumetric_strain", "contacts", "unbalanced_force_ratio"})
    CHECK_MESSAGE(r.column(c) >= 0, c);
  // 5% < 10%: not reached, so null rather than the end value.
  CHECK(r.summary["sin_phi_at_10pct"].is_null());
  CHECK(r.summary["sin_phi_final"].is_number());
  // Fabric at the default strains that the test reaches (0 and 1%), in series.csv too.
  REQUIRE(r.summary["fabric"].size() == 2);
  CHECK(r.summary["fabric"][0]["orientation_anisotropy"].get<double>() < 0.2);
  CHECK(r.summary["fabric"][1]["force_anisotropy"].get<double>() > r.summary["fabric"][0]["force_anisotropy"].get<double>());
  CHECK(r.column("fabric_anisotropy") >= 0);
  CHECK(r.column("force_direction_deg") >= 0);
  CHECK(r.summary["frames"].empty());  // no frames declared: no renderer
  // The deviator builds up from (about) zero.
  CHECK(r.rows.front()[r.column("deviator_Pa")] < r.summary["deviator_peak_Pa"].get<double>() / 3);
  CHECK(r.summary["sin_phi_peak"].get<double>() > 0.2);
}

TEST_CASE("undrained coupled, reduced: void ratio near constant, pore pressure builds, fluid balance closed") {
  const Run r = run_scene("scenes/verify/undrained_small.json", "undrained");
  REQUIRE(r.code == 0);
  const int e = r.column("void_ratio"), ev = r.column("volumetric_strain");
  REQUIRE(e >= 0);
  double max_ev = 0;
  for (const auto& row : r.rows) max_ev = std::max(max_ev, std::fabs(row[ev]));
  CHECK(max_ev < 1e-4);  // undrained: the specimen keeps its volume
  CHECK(r.summary["pore_pressure_max_Pa"].get<double>() > 5e3);
  CHECK(r.summary["fluid_balance_max_rel_error"].get<double>() < 1e-9);
  CHECK(r.column("u_r5_c2_Pa") >= 0);
  CHECK(r.column("sigma1_eff_Pa") >= 0);
  // The force audit: buoyancy on the grains, summed, is about (1 - n) H du across the
  // specimen: with H near 0.1 m and the cells' u differing by tens of kPa (they do once
  // the specimen dilates in a band), kN per metre; 1 kN/m is a tenth of that order.
  const int gx = r.column("fluid_force_grains_x_N");
  REQUIRE(gx >= 0);
  double grains_max = 0;
  for (const auto& row : r.rows) grains_max = std::max(grains_max, std::fabs(row[std::size_t(gx)]));
  CHECK(grains_max > 1e3);
  // The interior region's void ratio (three mean diameters inside the boundary): finite
  // and near the specimen's, which also counts the water between the beads.
  const int ei = r.column("void_ratio_interior");
  REQUIRE(ei >= 0);
  for (const auto& row : r.rows) CHECK(std::fabs(row[std::size_t(ei)] - row[std::size_t(e)]) < 0.05);
  const auto& last = r.rows.back();
  // The platens hold the specimen through the membrane (beads slide, do not roll):
  // it stays centred (rolling beads let paper-scale specimens slide 0.13 m).
  CHECK(r.summary["lateral_drift_max_m"].get<double>() < 0.05 * last[r.column("width_m")]);
}

// Two runs of the porebox binary (two processes, as a user reruns a figure).
TEST_CASE("determinism: the same scene and seed give bit-identical series and results" * doctest::test_suite("slow")) {
  const std::string base = (fs::temp_directory_path() / ("porebox_det_" + std::to_string(::getpid()))).string();
  fs::remove_all(base);
  auto run = [&](const std::string& tag) {
    const std::string out = base + "/" + tag;
    const std::string cmd = std::string(POREBOX_BINARY) + " run " + POREBOX_SOURCE_DIR +
                            "/scenes/verify/undrained_small.json --quiet --out " + out +
                            " --set shear.axial_strain_end=0.004 --set grains.count=120 --set membrane.beads=80 > /dev/null";
    REQUIRE(std::system(cmd.c_str()) == 0);
    std::ifstream f(out + "/series.csv");
    std::stringstream ss;
    ss << f.rdbuf();
    std::ifstream s(out + "/summary.json");
    json summary = json::parse(s);
    for (const char* timing : {"wall_time_s", "shear_wall_time_s", "ns_per_particle_step", "peak_memory_MB"}) summary.erase(timing);
    return std::make_pair(ss.str(), summary);
  };
  const auto a = run("a"), b = run("b");
  CHECK(a.first.size() > 1000);
  CHECK(a.first == b.first);  // every byte of series.csv
  CHECK(a.second == b.second);
  fs::remove_all(base);
}

TEST_CASE("constant volume - reduced: the servo holds the area within 0.1% - u = sigma3 - sigma3'" * doctest::test_suite("slow")) {
  const Run r = run_scene("scenes/default.json", "cv", {"--set", "shear.method=constant_volume", "--set",
                                                        "shear.axial_strain_end=0.02"});
  REQUIRE(r.code == 0);
  CHECK(r.summary["area_error_max"].get<double>() < 1e-3);
  double max_ev = 0;
  for (const auto& row : r.rows) max_ev = std::max(max_ev, std::fabs(row[r.column("volumetric_strain")]));
  CHECK(max_ev < 1e-3);
  const auto& last = r.rows.back();
  // The membrane stress holding the area is sigma3' = sigma3 - u.
  CHECK(last[r.column("sigma3_eff_Pa")] == doctest::Approx(100e3 - last[r.column("pore_pressure_Pa")]));
  CHECK(std::fabs(r.summary["pore_pressure_max_Pa"].get<double>()) > 1e3);
}

TEST_CASE("determinism inside one process: a second run of the same scene gives the same rows" * doctest::test_suite("slow")) {
  const std::vector<std::string> shorter{"--set", "shear.axial_strain_end=0.004", "--set", "grains.count=120",
                                         "--set", "membrane.beads=80"};
  const Run a = run_scene("scenes/verify/undrained_small.json", "inproc_a", shorter);
  const Run b = run_scene("scenes/verify/undrained_small.json", "inproc_b", shorter);
  REQUIRE(a.code == 0);
  REQUIRE(b.code == 0);
  CHECK(a.rows.size() > 10);
  CHECK(a.rows == b.rows);
}

// The whole run (generation, consolidation, the coupled shear) on grains laid out as
// they were made and along the curve: every output the same (engine/cost_settings.h).
TEST_CASE("body order: a fresh run with the grains along the curve gives the as-built run's outputs byte for byte (preparation - series - summary - frames - VTK files)" *
          doctest::test_suite("slow")) {
  auto run = [](BodyOrder order, const std::string& tag) {
    const BodyOrder was = body_order();
    set_body_order(order);
    const std::string out = testing::temp_dir("order", tag, false);
    std::ostringstream o, e;
    const int code = cli_main({"run", std::string(POREBOX_SOURCE_DIR) + "/scenes/verify/undrained_small.json", "--out",
                               out, "--quiet", "--set", "grains.count=120", "--set", "membrane.beads=80", "--set",
                               "shear.axial_strain_end=0.004", "--set",
                               R"(frames={"at_strains":[0.004],"width":300,"force_network":true})", "--set",
                               R"(vtk={"interval_strain":0,"at_strains":[0.004]})"},
                              o, e);
    set_body_order(was);
    REQUIRE(code == 0);
    json summary = json::parse(testing::slurp(out + "/summary.json"));
    for (const char* timing : {"wall_time_s", "shear_wall_time_s", "ns_per_particle_step", "peak_memory_MB"}) summary.erase(timing);
    std::vector<std::string> files{testing::slurp(out + "/preparation.csv"), testing::slurp(out + "/series.csv"), summary.dump()};
    for (const auto& f : fs::recursive_directory_iterator(out))  // the frames and the VTK files, by name
      if (f.is_regular_file() && (f.path().extension() == ".png" || f.path().parent_path().filename() == "vtk"))
        files.push_back(f.path().filename().string() + "\n" + testing::slurp(f.path().string()));
    std::sort(files.begin() + 3, files.end());
    fs::remove_all(out);
    return files;
  };
  const auto built = run(BodyOrder::as_built, "built"), curve = run(BodyOrder::along_curve, "curve");
  CHECK(built[0].size() > 1000);
  CHECK(built[1].size() > 1000);
  REQUIRE(built.size() >= 7);  // the 3 above, a frame, bodies, contacts, walls and the pore grid at least
  REQUIRE(curve.size() == built.size());
  for (std::size_t k = 0; k < built.size(); ++k) {
    CAPTURE(built[k].substr(0, built[k].find('\n')));
    CHECK(built[k] == curve[k]);
  }
}

TEST_CASE("frames: declared frames are rendered at their strains, fabric roses at output.fabric_strains") {
  const std::string out = (fs::temp_directory_path() / ("porebox_frames_" + std::to_string(::getpid()))).string();
  fs::remove_all(out);
  std::ostringstream o, e;
  const int code = cli_main({"run", std::string(POREBOX_SOURCE_DIR) + "/scenes/verify/undrained_small.json", "--out", out,
                             "--quiet", "--set", "grains.count=120", "--set", "membrane.beads=80", "--set",
                             "shear.axial_strain_end=0.006", "--set",
                             R"(frames={"at_strains":[0.003,0.006],"field":"pore_pressure","width":400})", "--set",
                             "output.fabric_strains=[0.002]", "--set", "output.plots=false"},
                            o, e);
  REQUIRE(code == 0);
  for (const char* f : {"frames/frame_00.30pct.png", "frames/frame_00.60pct.png", "fabric/rose_00.20pct.png",
                        "fabric/fabric_00.20pct.csv"})
    CHECK_MESSAGE(fs::exists(out + "/" + f), f);
  // A PNG of the declared width: bytes 16-19 of the IHDR hold it, big-endian.
  std::ifstream png(out + "/frames/frame_00.60pct.png", std::ios::binary);
  unsigned char h[24] = {};
  png.read(reinterpret_cast<char*>(h), 24);
  CHECK((h[16] << 24 | h[17] << 16 | h[18] << 8 | h[19]) == 400);
  CHECK_FALSE(fs::exists(out + "/plots.gp"));  // output.plots = false
  std::ifstream csv(out + "/fabric/fabric_00.20pct.csv");
  std::string line;
  int rows = -1;
  while (std::getline(csv, line)) ++rows;
  CHECK(rows == 36);  // 5-degree bins over [0, 180)
  fs::remove_all(out);
}

TEST_CASE("area servo: proportional-integral in velocity form, no wind-up while the membrane cannot pull") {
  const AreaServo s{5e7, 1e-3};
  const double dt = 1e-6, A0 = 1.0;
  double e_prev = 0;
  // A step of area strain 1e-4: the proportional part K e at once, plus dt / tau K e.
  double p = s.update(1e5, A0 * (1 + 1e-4), A0, dt, e_prev);
  CHECK(p == doctest::Approx(1e5 + 5e7 * 1e-4 * (1 + dt / 1e-3)).epsilon(1e-12));
  CHECK(e_prev == doctest::Approx(1e-4));
  // Held there: only the integral part adds.
  const double p2 = s.update(p, A0 * (1 + 1e-4), A0, dt, e_prev);
  CHECK(p2 - p == doctest::Approx(5e7 * 1e-4 * dt / 1e-3).epsilon(1e-9));
  // Contracting far: p clamps at 0 and stays there however long (nothing stored).
  for (int k = 0; k < 1000; ++k) p = s.update(p, A0 * (1 - 1e-2), A0, dt, e_prev);
  CHECK(p == 0.0);
  // The area comes back above A0: p answers at once with K times the change.
  p = s.update(p, A0 * (1 + 1e-4), A0, dt, e_prev);
  CHECK(p == doctest::Approx(5e7 * (1e-4 + 1e-2) + 5e7 * 1e-4 * dt / 1e-3).epsilon(1e-9));
}

// The "corner pinch" specimen (tests/fixtures; decisions/beads-do-not-turn.md): with
// rolling beads it slid 0.13 m sideways between the platens and stopped unstable at 7.3%.
TEST_CASE("paper scale: the corner-pinch specimen stays between the platens past 7.3% (test 3)" * doctest::test_suite("slow")) {
  const std::string spec = std::string("specimen.file=\"") + POREBOX_SOURCE_DIR + "/tests/fixtures/test3_corner_pinch.specimen\"";
  const Run r = run_scene("scenes/paper/test3_undrained_coupled.json", "pinch",
                          {"--set", spec, "--set", "specimen.same_preparation=false", "--set", "shear.axial_strain_end=0.075",
                           "--set", "frames=null", "--set", "output.fabric_strains=[]", "--set", "output.plots=false"});
  REQUIRE(r.code == 0);
  CHECK(r.summary["status"] == "completed");
  CHECK(r.summary["axial_strain_final"].get<double>() >= 0.075);
  // Between the platens: they reach (length_factor - 1) / 2 widths past each side of the
  // specimen (1 width by default), beyond which beads leave them; with rolling beads it
  // slid 0.13 m. A tenth of that reach leaves the specimen well on them.
  const double reach = 0.5 * (3.0 - 1.0) * r.rows.back()[std::size_t(r.column("width_m"))];  // walls.length_factor 3
  CHECK(r.summary["lateral_drift_max_m"].get<double>() < 0.1 * reach);
}

// A VTK file that cannot be written (here: a directory where it goes, so that its temp
// file cannot take its place, as a full disk refuses a write) stops the run with the
// file named; the collections list only the frames written whole before it.
TEST_CASE("VTK output: a write that fails stops the run and the collections list only complete files" * doctest::test_suite("slow")) {
  const std::string out = (fs::temp_directory_path() / ("porebox_vtkfail_" + std::to_string(::getpid()))).string();
  fs::remove_all(out);
  fs::create_directories(out + "/vtk/bodies_000002.vtu/x");
  std::ostringstream o, e;
  const int code = cli_main({"run", std::string(POREBOX_SOURCE_DIR) + "/scenes/default.json", "--out", out, "--quiet",
                             "--force", "--set", R"(vtk={"interval_strain": 0.01})"},
                            o, e);
  CHECK(code == kExitFailed);
  CHECK(e.str().find("bodies_000002.vtu.tmp") != std::string::npos);
  std::ifstream s(out + "/summary.json");
  REQUIRE(s);
  const json summary = json::parse(s);
  CHECK(summary["status"] == "failed");
  std::ifstream pvd(out + "/vtk/bodies.pvd");
  std::stringstream text;
  text << pvd.rdbuf();
  CHECK(text.str().find("bodies_000001.vtu") != std::string::npos);
  CHECK(text.str().find("bodies_000002.vtu") == std::string::npos);
  CHECK(fs::file_size(out + "/vtk/bodies_000001.vtu") > 1000);
  fs::remove_all(out);
}

// The skeleton's own stress ratio beside the boundary's: the series column from the
// grains' Love-Weber stress, and the plateau means over 5-10% strain by both.
TEST_CASE("sin phi' from the contacts: the series column and the summary's plateau means" * doctest::test_suite("slow")) {
  const Run r = run_scene("scenes/default.json", "contacts", {"--set", "shear.axial_strain_end=0.1"});
  REQUIRE(r.code == 0);
  const int sxx = r.column("sigma_xx_grains_Pa"), syy = r.column("sigma_yy_grains_Pa");
  const int sc = r.column("sin_phi_contacts"), sb = r.column("sin_phi"), e = r.column("axial_strain");
  REQUIRE(sc >= 0);
  for (const auto& row : r.rows)
    CHECK(row[std::size_t(sc)] == doctest::Approx((row[std::size_t(syy)] - row[std::size_t(sxx)]) /
                                                   (row[std::size_t(syy)] + row[std::size_t(sxx)])).epsilon(1e-12));
  // Trapezoid means over [5%, 10%] of the rows' values, interpolated at the ends.
  auto mean = [&](int col) {
    double sum = 0, len = 0;
    auto at = [&](double s) {
      for (std::size_t i = 1; i < r.rows.size(); ++i)
        if (r.rows[i][std::size_t(e)] >= s) {
          const auto &p = r.rows[i - 1], &q = r.rows[i];
          return p[std::size_t(col)] + (s - p[std::size_t(e)]) / (q[std::size_t(e)] - p[std::size_t(e)]) *
                                           (q[std::size_t(col)] - p[std::size_t(col)]);
        }
      return r.rows.back()[std::size_t(col)];
    };
    for (std::size_t i = 1; i < r.rows.size(); ++i) {
      const double lo = std::max(0.05, r.rows[i - 1][std::size_t(e)]), hi = std::min(0.10, r.rows[i][std::size_t(e)]);
      if (hi <= lo) continue;
      sum += 0.5 * (at(lo) + at(hi)) * (hi - lo);
      len += hi - lo;
    }
    return sum / len;
  };
  CHECK(r.summary["sin_phi_contacts_mean_5_10pct"].get<double>() == doctest::Approx(mean(sc)).epsilon(1e-9));
  CHECK(r.summary["sin_phi_mean_5_10pct"].get<double>() == doctest::Approx(mean(sb)).epsilon(1e-9));
  for (const char* k : {"sin_phi_contacts_peak", "sin_phi_contacts_at_1p6pct", "sin_phi_contacts_at_10pct"})
    CHECK_MESSAGE(r.summary[k].is_number(), k);
  // Drained, no fluid: the boundary and the contacts agree within the dynamic noise.
  CHECK(std::fabs(r.summary["sin_phi_mean_5_10pct"].get<double>() - r.summary["sin_phi_contacts_mean_5_10pct"].get<double>()) < 0.05);
}
