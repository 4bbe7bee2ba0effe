// Preparation that follows the specimen's size: the settling time allowed grows with
// the grain count when the scene sets none, and the paper's scenes prepare at the
// defaults from 300 to 4912 grains (0.5 s at 4912 failed: "generation did not settle").
#include <doctest/doctest.h>

#include <cmath>

#include "scene/scene_load.h"
#include "sim/preparation.h"
#include "sim/time_step.h"

using namespace porebox;

namespace {

const std::string kTest9 = std::string(POREBOX_SOURCE_DIR) + "/scenes/consistent/test9_drained.json";

Scene test9(int grains, int beads, std::vector<std::string> more = {}) {
  more.push_back("grains.count=" + std::to_string(grains));
  more.push_back("membrane.beads=" + std::to_string(beads));
  more.push_back("specimen.file=\"\"");
  return load_scene_file(kTest9, more).scene;
}

// Generation and consolidation at the scene's own limits; throws StageFailed past them.
SpecimenState prepared(const Scene& s) {
  Scene dry = s;
  dry.fluid.reset();
  return prepare(s, choose_time_step(dry, kTest9), StageIO{}, nullptr);
}

}  // namespace

TEST_CASE("generation.max_time unset follows the grain count - set, it is kept") {
  for (int n : {150, 300, 1228})  // up to the paper's count: the 0.5 s that always held there
    CHECK(test9(n, 300).generation.max_time == 0.5);
  CHECK(test9(4912, 600).generation.max_time == doctest::Approx(0.5 * std::pow(4.0, 2.0 / 3.0)).epsilon(1e-14));
  CHECK(test9(20000, 1211).generation.max_time == doctest::Approx(0.5 * std::pow(20000 / 1228.0, 2.0 / 3.0)).epsilon(1e-14));
  CHECK(test9(4912, 600, {"generation.max_time=0.7"}).generation.max_time == 0.7);
  // The resolved scene records the value used, so a run resumed from scene.json uses it too.
  const LoadedScene l = load_scene_file(kTest9, {"grains.count=4912", "membrane.beads=600"});
  CHECK(l.resolved["generation"]["max_time"].get<double>() == l.scene.generation.max_time);
}

TEST_CASE("300 grains prepare at the defaults") {
  const SpecimenState s = prepared(test9(300, 150));
  CHECK(s.grains.size() == 300);
  CHECK(s.void_ratio > 0.1027);  // above the hexagonal packing, the densest of equal disks
  CHECK(s.void_ratio < test9(300, 150).generation.initial_void_ratio);  // the box only closes in
}

// In the suite "large" (95 s on one core): left out of the default test run, which it
// would take past its 15 minutes; `ctest --test-dir build -L large` runs it.
TEST_CASE("4912 grains prepare at the defaults: the box settles and consolidation reaches equilibrium" *
          doctest::test_suite("large")) {
  // Measured at seed 1: settled at 0.71 s of the 1.26 s allowed (0.5 s failed), then
  // consolidated in 0.011 s of the 1 s allowed (as at 1228 grains: an intensive criterion).
  const SpecimenState s = prepared(test9(4912, 600));
  CHECK(s.grains.size() == 4912);
  CHECK(s.void_ratio > 0.1027);
  CHECK(s.void_ratio < 0.2008);  // denser than 1228 grains' 0.2008 (less of it near the walls)
}
