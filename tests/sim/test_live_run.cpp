// The live run (sim/live_run.h): paused at the steps asked, stage by stage, it is the
// run `porebox run` makes, file for file; a look that ends a stage ends it there; a
// run closed while shearing stops as on SIGINT, with a checkpoint.
#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>

#include "sim/live_run.h"
#include "support/temp_files.h"

using namespace porebox;
namespace fs = std::filesystem;

namespace {

std::string fresh_dir(const std::string& name) { return testing::temp_dir("live", name, false); }
using testing::slurp;

LoadedScene small(double strain_end) {
  return load_scene_file(std::string(POREBOX_SOURCE_DIR) + "/scenes/verify/undrained_small.json",
                         {"shear.axial_strain_end=" + std::to_string(strain_end)});
}

RunOptions into(const std::string& dir) {
  RunOptions o;
  o.out_dir = dir;
  return o;
}

}  // namespace

TEST_CASE("a live run paused step by step and stage by stage writes the files porebox run writes" *
          doctest::test_suite("slow")) {
  const std::string live_dir = fresh_dir("paused"), plain_dir = fresh_dir("plain");
  {
    LiveRun live(small(0.001), into(live_dir));
    long long looks = 0;
    live.set_callback({500}, [&](const StepView& v) {
      ++looks;
      CHECK(v.id.stage_step % 500 == 0);
      CHECK(!v.measures().empty());
      return true;
    });
    REQUIRE(live.advance(LiveRun::Until::steps, 7));
    CHECK(std::string(live.view()->stage) == "generation");
    CHECK(live.view()->id.run_step == 7);
    REQUIRE(live.advance(LiveRun::Until::next_stage));
    CHECK(std::string(live.view()->stage) == "consolidation");
    CHECK(live.view()->id.stage_step == 1);
    REQUIRE(live.advance(LiveRun::Until::next_stage));
    CHECK(std::string(live.view()->stage) == "shear");
    REQUIRE(live.advance(LiveRun::Until::steps, 3));
    CHECK(live.view()->id.stage_step == 4);
    CHECK_FALSE(live.advance(LiveRun::Until::end));
    CHECK(live.finished());
    CHECK(live.exit_code() == 0);
    CHECK(looks > 10);
    CHECK(live.ended().empty());
  }
  std::ostringstream out, err;
  REQUIRE(run_scene(small(0.001), into(plain_dir), out, err) == 0);
  for (const char* f : {"preparation.csv", "series.csv", "specimen.bin", "scene.json"})
    CHECK_MESSAGE(slurp(live_dir + "/" + f) == slurp(plain_dir + "/" + f), f);
  fs::remove_all(live_dir);
  fs::remove_all(plain_dir);
}

TEST_CASE("a look that ends the shear ends it at that step - a run closed while shearing stops with a checkpoint" *
          doctest::test_suite("slow")) {
  const std::string ended_dir = fresh_dir("ended"), closed_dir = fresh_dir("closed");
  {
    LiveRun live(small(0.001), into(ended_dir));
    live.set_callback({1}, [](const StepView& v) { return !(std::string(v.stage) == "shear" && v.id.stage_step == 40); });
    CHECK_FALSE(live.advance(LiveRun::Until::end));
    REQUIRE(live.ended().size() == 1);
    CHECK(live.ended()[0] == "shear at step 40");
    CHECK(slurp(ended_dir + "/summary.json").find("\"stop_reason\": \"callback\"") != std::string::npos);
  }
  {
    LiveRun live(small(0.001), into(closed_dir));
    REQUIRE(live.advance(LiveRun::Until::next_stage));
    REQUIRE(live.advance(LiveRun::Until::next_stage));
    REQUIRE(live.advance(LiveRun::Until::steps, 20));
    live.close();
    CHECK(live.finished());
    CHECK(live.exit_code() == 130);
    CHECK(fs::exists(closed_dir + "/checkpoint.pbox"));
    CHECK(slurp(closed_dir + "/summary.json").find("\"status\": \"interrupted\"") != std::string::npos);
  }
  fs::remove_all(ended_dir);
  fs::remove_all(closed_dir);
}
