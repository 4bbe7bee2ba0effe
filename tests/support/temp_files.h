#pragma once
// Files the tests make and read: a fresh directory of their own under the system's temp
// directory (named for the test and the process, so parallel test runs never share
// one), and a file's bytes or its JSON.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "scene/scene_fields.h"

namespace porebox::testing {

// <tmp>/porebox_<kind>_<name>_<pid>, emptied; created unless `create` is false (a run
// that must make it itself).
inline std::string temp_dir(const std::string& kind, const std::string& name, bool create = true) {
  namespace fs = std::filesystem;
  const auto d = fs::temp_directory_path() / ("porebox_" + kind + "_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  if (create) fs::create_directories(d);
  return d.string();
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline json read_json(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

}  // namespace porebox::testing
