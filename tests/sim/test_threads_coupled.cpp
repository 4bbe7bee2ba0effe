// A coupled run on threads: the fluid overlay beside the contact pass, the membrane's
// island beside the grains' damping, the lanes and chunks on the pool. Against the same
// run on one thread, where every job runs in order on the caller: the same bits in
// every output but the timings.
#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.h"
#include "base/parallel.h"
#include "support/temp_files.h"

using namespace porebox;
using namespace porebox::testing;
namespace fs = std::filesystem;

namespace {

// scenes/cyclic/small.json (300 grains, 3 x 6 cells, the consistent coupling) for one
// cycle on `threads` threads; its output directory.
std::string run_small_cyclic(int threads) {
  const std::string out = temp_dir("threads", "t" + std::to_string(threads), false);
  std::ostringstream o, e;
  const int code = cli_main({"run", std::string(POREBOX_SOURCE_DIR) + "/scenes/cyclic/small.json", "--out", out,
                             "--quiet", "--threads", std::to_string(threads), "--set", "shear.cyclic.cycles=1"},
                            o, e);
  INFO(e.str());
  REQUIRE(code == 0);
  return out;
}

}  // namespace

TEST_CASE("threads: a coupled cyclic run on 2 and 3 threads writes the bits of one thread's run") {
  const int before = threads();
  const std::string one = run_small_cyclic(1);
  for (int t : {2, 3}) {
    CAPTURE(t);
    const std::string many = run_small_cyclic(t);
    int compared = 0;
    for (const auto& e : fs::recursive_directory_iterator(one)) {
      if (!e.is_regular_file()) continue;
      const std::string rel = fs::relative(e.path(), one).string();
      if (rel == "summary.json") continue;  // its wall times and peak memory differ; its results are in series.csv
      CAPTURE(rel);
      CHECK(slurp(e.path().string()) == slurp(many + "/" + rel));
      ++compared;
    }
    CHECK(compared >= 4);  // series, preparation, scene, specimen at least
    fs::remove_all(many);
  }
  fs::remove_all(one);
  set_threads(before);
}
