#include "run.h"

#include <chrono>
#include <ostream>

#include "box2d_build.h"
#include "cli.h"
#include "output_files.h"
#include "version.h"

namespace porebox {

json scene_record(const LoadedScene& scene) {
  Scene s = scene.scene;
  s.porebox = Provenance{kVersion, std::string(kBox2DVersion) + " (" + kBox2DBuild + ")"};
  return resolved_json(s);
}

int run_scene(const LoadedScene& scene, const RunOptions& opt, std::ostream& out, std::ostream& err) {
  const std::string bad_dir = prepare_output_dir(opt.out_dir, opt.force);
  if (!bad_dir.empty()) {
    err << "porebox: --out " << bad_dir << "\n";
    return kExitBadInput;
  }
  const auto t0 = std::chrono::steady_clock::now();
  try {
    write_file_atomic(opt.out_dir + "/scene.json", scene_record(scene).dump(2) + "\n");
    json summary = json::object();
    summary["scene"] = scene.scene.name;
    summary["status"] = "completed";
    summary["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_file_atomic(opt.out_dir + "/summary.json", summary.dump(2) + "\n");
  } catch (const std::exception& e) {
    err << "porebox: " << e.what() << "\n";
    return kExitFailed;
  }
  out << "porebox: wrote " << opt.out_dir << "/scene.json and summary.json\n";
  return kExitOk;
}

}  // namespace porebox
