// The command line: exit codes, --set, the resolved scene written.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/temp_files.h"
#include "app/cli.h"
#include "app/resources.h"
#include "scene/scene_load.h"
#include "sim/run.h"

using namespace porebox;
namespace fs = std::filesystem;

namespace {

struct Result {
  int code;
  std::string out, err;
};

Result cli(std::vector<std::string> args) {
  std::ostringstream out, err;
  const int code = cli_main(args, out, err);
  return {code, out.str(), err.str()};
}

std::string write_scene(const std::string& dir, const std::string& text) {
  fs::create_directories(dir);
  const std::string path = dir + "/scene.json";
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("--version names porebox, Box2D and its precision") {
  const auto r = cli({"--version"});
  CHECK(r.code == 0);
  CHECK(r.out.find("porebox 0.1.0") != std::string::npos);
  CHECK(r.out.find("Box2D 2.4.1 (double precision") != std::string::npos);
  CHECK(r.out.find("sizeof(b2Vec2::x) = 8") != std::string::npos);
}

TEST_CASE("usage errors exit 2") {
  CHECK(cli({}).code == kExitBadInput);
  CHECK(cli({"frobnicate"}).code == kExitBadInput);
  CHECK(cli({"run"}).code == kExitBadInput);
  CHECK(cli({"run", "a.json", "--bogus"}).err.find("unknown option --bogus") != std::string::npos);
  CHECK(cli({"run", "a.json", "--set"}).err.find("--set needs a value") != std::string::npos);
  CHECK(cli({"reproduce", "--seeds", "0"}).err.find("--seeds needs a whole number in [1, 100], found \"0\"") != std::string::npos);
  CHECK(cli({"reproduce", "--seeds", "0"}).code == kExitBadInput);
  CHECK(cli({"help"}).code == 0);
}

TEST_CASE("a bad scene exits 2 with the validator's message and writes nothing") {
  const std::string dir = testing::temp_dir("test", "bad", false);
  const std::string scene = write_scene(dir, R"({"grains": {"contact": {"kn": -1}}})");
  const auto r = cli({"run", scene, "--out", dir + "/out", "--quiet"});
  CHECK(r.code == kExitBadInput);
  CHECK(r.err == "porebox: " + scene + ": at /grains/contact/kn: expected a number > 0 (N/m), found -1\n");
  CHECK_FALSE(fs::exists(dir + "/out"));
  fs::remove_all(dir);
}

TEST_CASE("run writes the resolved scene, with --set applied, and a summary") {
  const std::string dir = testing::temp_dir("test", "run", false);
  const std::string scene = write_scene(dir, R"({"name": "t", "grains": {"count": 10}})");
  const auto r = cli({"run", scene, "--out", dir + "/out", "--quiet", "--set", "seed=42"});
  REQUIRE(r.code == 0);
  std::ifstream f(dir + "/out/scene.json");
  const auto resolved = json::parse(f);
  CHECK(resolved["seed"] == 42);
  CHECK(resolved["grains"]["count"] == 10);
  CHECK(resolved["grains"]["contact"]["kn"] == 1e8);  // defaults are written out
  CHECK(resolved["porebox"]["version"] == "0.1.0");
  CHECK(fs::exists(dir + "/out/summary.json"));
  // The resolved scene runs again as it is: a run can be repeated exactly.
  const std::string copy = dir + "/again.json";
  fs::copy_file(dir + "/out/scene.json", copy);
  CHECK(cli({"check", copy}).code == 0);
  // An existing, non-empty output directory is not overwritten without --force.
  const auto again = cli({"run", scene, "--out", dir + "/out", "--quiet"});
  CHECK(again.code == kExitBadInput);
  CHECK(again.err.find("exists and is not empty (pass --force") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("the real binary's exit code for a bad scene is 2") {
  const std::string dir = testing::temp_dir("test", "bin", false);
  const std::string scene = write_scene(dir, R"({"grains": {"count": -3}})");
  const std::string cmd = std::string(POREBOX_BINARY) + " check " + scene + " 2> " + dir + "/err.txt";
  const int status = std::system(cmd.c_str());
  CHECK(WEXITSTATUS(status) == 2);
  std::ifstream e(dir + "/err.txt");
  std::string line;
  std::getline(e, line);
  CHECK(line == "porebox: " + scene + ": at /grains/count: expected a whole number in [1, 5000000], found -3");
  fs::remove_all(dir);
}

TEST_CASE("SIGINT ends a run cleanly: exit 130, outputs kept, summary says interrupted") {
  const std::string dir = testing::temp_dir("test", "sigint", false);
  const std::string scene = std::string(POREBOX_SOURCE_DIR) + "/scenes/default.json";
  const std::string cmd = std::string(POREBOX_BINARY) + " run " + scene + " --out " + dir + "/out --quiet > " + dir + "/log 2>&1 & pid=$!; sleep 2; kill -INT $pid; wait $pid; echo $? > " +
                          dir + "/code";
  std::system(("mkdir -p " + dir + " && sh -c '" + cmd + "'").c_str());
  std::ifstream c(dir + "/code");
  int code = -1;
  c >> code;
  CHECK(code == 130);
  std::ifstream s(dir + "/out/summary.json");
  REQUIRE(s);
  const auto summary = json::parse(s);
  CHECK(summary["status"] == "interrupted");
  CHECK(summary["message"].get<std::string>().find("interrupted by SIGINT in stage") == 0);
  CHECK(fs::exists(dir + "/out/scene.json"));
  CHECK(fs::exists(dir + "/out/preparation.csv"));
  fs::remove_all(dir);
}

TEST_CASE("a time step above the stable one is refused with the mechanism named, exit 2") {
  const std::string scene = std::string(POREBOX_SOURCE_DIR) + "/scenes/paper/test1_undrained_coupled.json";
  const auto r = cli({"check", scene, "--set", "time.dt=1e-4"});
  CHECK(r.code == kExitBadInput);
  CHECK(r.err.find("at /time/dt: expected a time step below the stable one of the fluid coupling") != std::string::npos);
  CHECK(r.err.find("found 0.0001") != std::string::npos);
  CHECK(cli({"check", scene, "--set", "time.dt=1e-6"}).code == 0);
}

TEST_CASE("a scene larger than the machine's memory is refused up front with the estimate") {
  Scene s;
  s.grains.count = 5000000;
  const MemoryEstimate m = estimate_memory(s);
  CHECK(m.bytes > 20e9);  // 2 x 2.2 KB per body
  try {
    check_resources(s, "big.json", 8e9);
    FAIL("accepted");
  } catch (const SceneError& e) {
    CHECK(std::string(e.what()) ==
          "big.json: at /grains/count: expected a scene that fits in this machine's memory (it needs about 22.0 GB; "
          "8.0 GB is available, and porebox uses at most 80% of it), found 5000000 grains");
  }
  Scene paper;
  paper.membrane.emplace();
  paper.fluid.emplace();
  CHECK(estimate_memory(paper).bytes < 100e6);  // a paper-scale test: well under 100 MB
  CHECK_NOTHROW(check_resources(paper, "paper.json", 8e9));
  Scene grid = paper;
  grid.fluid->cells_x = grid.fluid->cells_y = 4096;
  try {
    check_resources(grid, "grid.json", 8e9);
    FAIL("accepted");
  } catch (const SceneError& e) {
    CHECK(std::string(e.what()).find("grid.json: at /fluid/cells_x: expected a scene that fits") == 0);
    CHECK(std::string(e.what()).find("found 4096 x 4096 cells") != std::string::npos);
  }
  // Through the command line, with the limit a job scheduler would set.
  setenv("POREBOX_MEMORY_LIMIT_MB", "100", 1);
  const auto r = cli({"check", std::string(POREBOX_SOURCE_DIR) + "/scenes/default.json", "--set", "grains.count=100000"});
  unsetenv("POREBOX_MEMORY_LIMIT_MB");
  CHECK(r.code == kExitBadInput);
  CHECK(r.err.find("at /grains/count: expected a scene that fits in this machine's memory") != std::string::npos);
}

TEST_CASE("every test case name is one CTest entry (no semicolon or comma, which CTest and doctest split on)") {
  // A name with ';' becomes two CTest entries that match no doctest case, so the case
  // never runs; one with ',' gets no label from its test suite (doctest's filters split
  // on commas), so a "slow" case would run under the sanitizers.
  int names = 0;
  for (const auto& e : fs::recursive_directory_iterator(std::string(POREBOX_SOURCE_DIR) + "/tests")) {
    if (e.path().extension() != ".cpp") continue;
    std::ifstream in(e.path());
    std::string line;
    while (std::getline(in, line)) {
      const auto at = line.find("TEST_CASE(\"");
      if (at == std::string::npos || line.find("line.find") != std::string::npos) continue;
      const auto end = line.find('"', at + 11);
      const std::string name = line.substr(at + 11, end == std::string::npos ? std::string::npos : end - at - 11);
      ++names;
      CHECK_MESSAGE(name.find(';') == std::string::npos, e.path().filename().string() << ": " << name);
      if (line.find("test_suite(") != std::string::npos)
        CHECK_MESSAGE(name.find(',') == std::string::npos, e.path().filename().string() << ": " << name);
    }
  }
  CHECK(names > 50);
}

namespace {

std::string read_doc(const std::string& name) {
  std::ifstream in(std::string(POREBOX_SOURCE_DIR) + "/docs/" + name);
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TEST_CASE("docs/scene-keys.md is what porebox keys prints (tools/scene_keys_doc writes it)") {
  const Result r = cli({"keys"});
  REQUIRE(r.code == 0);
  const std::string doc = read_doc("scene-keys.md");
  const auto table = doc.find("| key |");
  REQUIRE(table != std::string::npos);
  CHECK_MESSAGE(doc.substr(table) == r.out, "docs/scene-keys.md is out of date: run tools/scene_keys_doc");
}

TEST_CASE("docs/outputs.md ends with what porebox outputs prints (tools/outputs_doc writes it)") {
  const Result r = cli({"outputs"});
  REQUIRE(r.code == 0);
  const std::string doc = read_doc("outputs.md");
  const std::string marker = "<!-- generated by tools/outputs_doc: everything below this line -->\n\n";
  const auto at = doc.find(marker);
  REQUIRE(at != std::string::npos);
  CHECK_MESSAGE(doc.substr(at + marker.size()) == r.out, "docs/outputs.md is out of date: run tools/outputs_doc");
}

TEST_CASE("every verb answers --help and help VERB with its usage and exit 0") {
  for (const char* verb : {"run", "resume", "check", "reproduce", "study", "keys", "outputs", "help"}) {
    INFO(verb);
    const Result a = cli({verb, "--help"});
    CHECK(a.code == 0);
    CHECK(a.out.rfind(std::string("usage: porebox ") + verb, 0) == 0);
    const Result b = cli({"help", verb});
    CHECK(b.code == 0);
    CHECK(b.out == a.out);
  }
  CHECK(cli({"run", "scenes/default.json", "-h"}).code == 0);  // anywhere among the arguments
  const Result bad = cli({"help", "nosuch"});
  CHECK(bad.code == 2);
  CHECK(bad.err.find("no command 'nosuch'") != std::string::npos);
  // The general usage lists every verb's synopsis from the same table.
  const Result all = cli({"help"});
  CHECK(all.code == 0);
  for (const char* verb : {"run", "resume", "check", "reproduce", "study", "keys"})
    CHECK(all.out.find(std::string("  ") + verb) != std::string::npos);
  // The batch verbs' help states the checkpoint interval their runs get by default.
  for (const char* verb : {"reproduce", "study"})
    CHECK(cli({verb, "--help"}).out.find("default " + std::to_string(kBatchCheckpointEvery)) != std::string::npos);
}
