#pragma once
// What the fuzzers feed (tests/fuzz/run) and the regression test replays
// (tests/test_fuzz_regressions.cpp): any bytes must end in a result or in the
// loader's own error, never a crash, a hang or an unbounded allocation.
#include <string>

#include "sim/checkpoint.h"
#include "scene/scene_load.h"
#include "specimen/specimen_file.h"

namespace porebox::fuzz {

// A scene: the bytes as the JSON text; if they hold a line "--set ..." at the start,
// that line is an override too.
inline void scene(const std::string& bytes) {
  std::vector<std::string> sets;
  std::string text = bytes;
  if (text.rfind("--set ", 0) == 0) {
    const auto nl = text.find('\n');
    sets.push_back(text.substr(6, nl == std::string::npos ? std::string::npos : nl - 6));
    text = nl == std::string::npos ? "" : text.substr(nl + 1);
  }
  try {
    const LoadedScene s = load_scene_text(text, "fuzz.json", sets);
    (void)resolved_json(s.scene).dump();
  } catch (const SceneError&) {
  }
}

// A state file: read as a specimen and as a checkpoint.
inline void state_file(const std::string& bytes) {
  try {
    (void)decode_specimen(bytes, "fuzz.specimen");
  } catch (const StateFileError&) {
  }
  try {
    (void)decode_checkpoint(bytes, "fuzz.pbox");
  } catch (const StateFileError&) {
  }
}

}  // namespace porebox::fuzz
