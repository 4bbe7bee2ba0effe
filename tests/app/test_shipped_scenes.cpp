// Every scene and study file shipped under scenes/ is accepted: a scene resolves as
// `porebox check` resolves it, a study (a file with a "kind") emits its jobs. A shipped
// file that a change of keys or checks left behind fails here, naming the file. The
// one shipped to be refused (a time step ten times the stable one, docs/stability.md)
// must be refused with exit 2.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/cli.h"
#include "support/temp_files.h"

using namespace porebox;
namespace fs = std::filesystem;

TEST_CASE("shipped scenes and studies: every file under scenes/ is accepted") {
  const std::string out = testing::temp_dir("shipped", "studies");
  const fs::path was = fs::current_path();
  fs::current_path(POREBOX_SOURCE_DIR);  // the studies name their base scenes from the project's root
  int scenes = 0, studies = 0;
  for (const auto& e : fs::recursive_directory_iterator(std::string(POREBOX_SOURCE_DIR) + "/scenes")) {
    if (e.path().extension() != ".json") continue;
    const std::string file = e.path().string();
    const json j = testing::read_json(file);
    std::ostringstream o, err;
    int code = 0;
    if (j.contains("kind")) {
      const std::string dir = out + "/" + std::to_string(studies++);
      code = cli_main({"study", file, "--emit-jobs", "--out", dir}, o, err);
    } else {
      ++scenes;
      code = cli_main({"check", file}, o, err);
    }
    const bool refused = e.path().filename() == "dt_10x_critical.json";
    CHECK_MESSAGE(code == (refused ? 2 : 0), file << ": " << err.str());
  }
  fs::current_path(was);
  CHECK(scenes >= 40);
  CHECK(studies > 8);
  fs::remove_all(out);
}
