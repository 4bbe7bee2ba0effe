#include "batch/run_left.h"

#include <filesystem>
#include <fstream>

#include "scene/scene_load.h"
#include "sim/checkpoint.h"

namespace porebox {

namespace fs = std::filesystem;

RunLeft run_left(const std::string& dir, const Scene& scene) {
  RunLeft left;
  try {
    if (!fs::exists(dir + "/scene.json") || scene_hash(load_scene_file(dir + "/scene.json").scene) != scene_hash(scene))
      return left;
  } catch (const std::exception&) {
    return left;
  }
  left.of_scene = true;
  left.checkpoint = fs::exists(dir + "/checkpoint.pbox");
  try {
    std::ifstream in(dir + "/summary.json");
    if (!in) return left;
    const json summary = json::parse(in);
    if (summary.is_object() && summary.contains("status") && summary["status"].is_string())
      left.status = summary["status"].get<std::string>();
  } catch (const std::exception&) {
  }
  return left;
}

}  // namespace porebox
