#include "run.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <ostream>

#include "biaxial_test.h"
#include "box2d_build.h"
#include "cli.h"
#include "output_files.h"
#include "plot_scripts.h"
#include "interrupt.h"
#include "preparation.h"
#include "run_guard.h"
#include "specimen_file.h"
#include "version.h"

namespace porebox {

json scene_record(const LoadedScene& scene) {
  Scene s = scene.scene;
  s.porebox = Provenance{kVersion, std::string(kBox2DVersion) + " (" + kBox2DBuild + ")"};
  return resolved_json(s);
}

namespace {

// The prepared specimen: from scene.specimen.file when it holds one made from the
// same preparation settings, else prepared now (and saved there).
SpecimenState obtain_specimen(const Scene& scene, double dt, const StageIO& io, std::ostream& out, json& summary) {
  const std::string& cache = scene.specimen.file;
  const std::string key = preparation_key(scene);
  if (!cache.empty() && std::filesystem::exists(cache)) {
    SpecimenState s = load_specimen(cache);
    if (s.preparation_key == key) {
      out << "porebox: specimen from " << cache << " (e = " << s.void_ratio << ")\n";
      summary["specimen_source"] = cache;
      return s;
    }
    out << "porebox: " << cache << " was prepared with other settings; preparing a new specimen\n";
  }
  std::string tuning;
  SpecimenState s = prepare(scene, dt, io, &tuning);
  if (!tuning.empty()) {
    summary["void_ratio_tuning"] = tuning;
    out << tuning;
  }
  if (!cache.empty()) {
    const auto parent = std::filesystem::path(cache).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    save_specimen(cache, s);
  }
  summary["specimen_source"] = cache.empty() ? "prepared in this run" : "prepared in this run, saved to " + cache;
  return s;
}

}  // namespace

int run_scene(const LoadedScene& loaded, const RunOptions& opt, std::ostream& out, std::ostream& err) {
  const Scene& scene = loaded.scene;
  double dt = 0;
  try {
    dt = choose_time_step(scene, opt.scene_file);
  } catch (const SceneError& e) {
    err << "porebox: " << e.what() << "\n";
    return kExitBadInput;
  }
  const std::string bad_dir = prepare_output_dir(opt.out_dir, opt.force);
  if (!bad_dir.empty()) {
    err << "porebox: --out " << bad_dir << "\n";
    return kExitBadInput;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::string dir = opt.out_dir;
  install_interrupt_handlers();
  json summary = json::object();
  summary["test"] = scene.name;
  summary["particles"] = scene.grains.count;
  summary["dt_s"] = dt;
  const StableTimeSteps stable = stable_time_steps(scene);
  summary["dt_critical_contact_s"] = stable.contact;
  if (std::isfinite(stable.fluid)) summary["dt_stable_fluid_s"] = stable.fluid;
  summary["dt_limited_by"] = scene.time.dt > 0                               ? "scene (time.dt)"
                             : stable.fluid < scene.time.safety * stable.contact ? "fluid coupling"
                                                                                 : "contact springs";
  std::ostream* progress = opt.progress ? &err : nullptr;
  auto finish = [&](const std::string& status, const std::string& message) {
    summary["status"] = status;
    if (!message.empty()) summary["message"] = message;
    summary["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_file_atomic(dir + "/summary.json", summary.dump(2) + "\n");
  };
  try {
    write_file_atomic(dir + "/scene.json", scene_record(loaded).dump(2) + "\n");
    SeriesWriter prep_csv, series;
    prep_csv.open(dir + "/preparation.csv", preparation_columns());
    StageIO io{&prep_csv, progress};
    SpecimenState specimen = obtain_specimen(scene, dt, io, out, summary);
    save_specimen(dir + "/specimen.bin", specimen);
    summary["void_ratio_prepared"] = specimen.void_ratio;
    summary["void_ratio_generation"] = specimen.generation_void_ratio;
    summary["generation_friction"] = specimen.generation_friction;
    if (scene.generation.target_void_ratio > 0) {
      summary["void_ratio_target"] = scene.generation.target_void_ratio;
      summary["void_ratio_target_reached"] =
          std::fabs(specimen.void_ratio - scene.generation.target_void_ratio) <= scene.generation.target_tolerance;
    }
    if (scene.shear) {
      series.open(dir + "/series.csv", series_columns(scene));
      run_biaxial_test(scene, specimen, dt, dir, series, progress, summary);
    }
    finish("completed", "");
    if (scene.shear && scene.output.plots) {
      const std::vector<std::string> cols = series_columns(scene);
      const auto first = std::find(cols.begin(), cols.end(), "u_r0_c0_Pa");
      const int cells = scene.fluid ? scene.fluid->cells_x * scene.fluid->cells_y : 0;
      std::string note;
      try {
        note = write_and_plot(dir, "plots.gp", curves_script(scene.name, int(first - cols.begin()) + 1, cells));
      } catch (const std::exception& e) {
        note = std::string("plots not made: ") + e.what();  // the results stand without them
      }
      if (!note.empty()) out << "porebox: " << note << "\n";
    }
  } catch (const Interrupted& e) {
    err << "\nporebox: " << e.what() << "\nporebox: outputs so far kept in " << dir
        << " (series.csv up to the last row; no checkpoint/resume yet: run the scene again to redo it)\n";
    finish("interrupted", e.what());
    return 128 + e.signal();
  } catch (const UnstableRun& e) {
    err << "\nporebox: " << e.what() << "\nporebox: outputs so far kept in " << dir << "\n";
    finish("unstable", e.what());
    return kExitUnstable;
  } catch (const SpecimenFileError& e) {
    err << "\nporebox: " << e.what() << "\n";
    finish("failed", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "\nporebox: " << e.what() << "\nporebox: outputs so far kept in " << dir << "\n";
    try {
      finish("failed", e.what());
    } catch (...) {
    }
    return kExitFailed;
  }
  out << "porebox: " << scene.name << " done in " << summary["wall_time_s"].get<double>() << " s; outputs in "
      << dir << "\n";
  return kExitOk;
}

}  // namespace porebox
