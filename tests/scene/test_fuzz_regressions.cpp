// Every input the fuzzers (tests/fuzz/run) found crashing (tests/fuzz/regressions/,
// committed), and the local corpus when there is one, replayed through the same entry
// points: each must end in a result or the loader's own error.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzz/fuzz_entry.h"

namespace fs = std::filesystem;

namespace {

int replay(const std::string& dir, void (*entry)(const std::string&)) {
  int n = 0;
  if (!fs::is_directory(dir)) return 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    INFO(e.path().string());
    CHECK_NOTHROW(entry(ss.str()));
    ++n;
  }
  return n;
}

}  // namespace

TEST_CASE("fuzz regressions: crashing inputs found by tests/fuzz/run end in clear errors") {
  const std::string base = std::string(POREBOX_SOURCE_DIR) + "/tests/fuzz/";
  int n = 0;
  for (const char* kind : {"regressions", "corpus"}) {
    n += replay(base + kind + "/fuzz_scene", porebox::fuzz::scene);
    n += replay(base + kind + "/fuzz_state_file", porebox::fuzz::state_file);
  }
  // Hand-made cases that must stay errors: deep nesting, huge counts, truncation.
  porebox::fuzz::scene(std::string(100000, '[') + std::string(100000, ']'));
  porebox::fuzz::scene("{\"grains\": {\"count\": 1e300}}");
  porebox::fuzz::scene("--set /a/b/c/d=1\n{}");
  std::string huge("PBOXSPEC\x01\x00\x00\x00", 12);
  huge += std::string("\xff\xff\xff\xff\xff\xff\xff\x7f", 8) + std::string(64, '\xff');
  porebox::fuzz::state_file(huge);
  porebox::fuzz::state_file(std::string("PBOXCKPT\x01\x00\x00\x00", 12));
  CHECK(n >= 3);  // the committed regressions are there
}
