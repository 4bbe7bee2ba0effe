#include "observe/snapshots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "observe/fabric.h"
#include "base/output_files.h"
#include "observe/render_frame.h"
#include "observe/render_rose.h"

namespace porebox {

std::string strain_label(double strain) {
  char b[32];
  std::snprintf(b, sizeof b, "%05.2fpct", 100.0 * strain);
  return b;
}

namespace {

// Targets up to the end strain, sorted, duplicates (within 1e-9) removed.
std::string caption(const Scene& scene, const Assembly& a, double strain) {
  std::ostringstream s;
  s.precision(2);
  s << std::fixed << scene.name << "   axial strain " << 100 * strain << " %   t = ";
  s.precision(4);
  s << a.time << " s   step " << a.steps;
  return s.str();
}

}  // namespace

std::vector<double> strain_targets(std::vector<double> t, double end) {
  t.erase(std::remove_if(t.begin(), t.end(), [&](double s) { return s > end + 1e-12; }), t.end());
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end(), [](double a, double b) { return std::fabs(a - b) < 1e-9; }), t.end());
  return t;
}

Snapshots::Snapshots(const Scene& scene, std::string dir, std::vector<BodyPose> reference)
    : scene_(scene), dir_(std::move(dir)), reference_(std::move(reference)) {
  const double end = scene.shear->axial_strain_end;
  fabric_at_ = strain_targets(scene.output.fabric_strains, end);
  if (scene.frames) {
    std::vector<double> f = scene.frames->at_strains;
    if (scene.frames->interval_strain > 0)
      for (int k = 0; k * scene.frames->interval_strain <= end + 1e-12; ++k)
        f.push_back(k * scene.frames->interval_strain);
    frame_at_ = strain_targets(f, end);
  }
  if (!fabric_at_.empty()) std::filesystem::create_directories(dir_ + "/fabric");
  if (!frame_at_.empty()) std::filesystem::create_directories(dir_ + "/frames");
  record_["fabric"] = json::array();
  record_["frames"] = json::array();
}

Snapshots::Snapshots(const Scene& scene, std::string dir, const SnapshotState& saved)
    : scene_(scene), dir_(std::move(dir)), reference_(saved.reference), fabric_at_(saved.fabric_left),
      frame_at_(saved.frames_left), record_(json::parse(saved.record)) {
  if (!fabric_at_.empty()) std::filesystem::create_directories(dir_ + "/fabric");
  if (!frame_at_.empty()) std::filesystem::create_directories(dir_ + "/frames");
}

SnapshotState Snapshots::state() const { return {reference_, fabric_at_, frame_at_, record_.dump()}; }

bool Snapshots::due(const std::vector<double>& t, double strain, bool last) const {
  return !t.empty() && (strain >= t.front() - 1e-12 || (last && t.front() >= scene_.shear->axial_strain_end - 1e-9));
}

void Snapshots::take(const Assembly& a, const PoreFluid* fluid, double strain, bool last) {
  while (due(fabric_at_, strain, last)) {
    const double target = fabric_at_.front();
    fabric_at_.erase(fabric_at_.begin());
    const Fabric f = measure_fabric(*a.world);
    const std::string name = "fabric/fabric_" + strain_label(target);
    write_file_atomic(dir_ + "/" + name + ".csv", fabric_csv(f));
    const std::string rose = "fabric/rose_" + strain_label(target) + ".png";
    render_rose(f, caption(scene_, a, strain)).save_png(dir_ + "/" + rose);
    record_["fabric"].push_back({{"target_strain", target},
                                 {"axial_strain", strain},
                                 {"contacts", f.contacts},
                                 {"orientation_anisotropy", f.orientation.a},
                                 {"orientation_direction_deg", f.orientation.direction_deg},
                                 {"force_anisotropy", f.force.a},
                                 {"force_direction_deg", f.force.direction_deg},
                                 {"csv", name + ".csv"},
                                 {"rose_png", rose}});
  }
  while (due(frame_at_, strain, last)) {
    const double target = frame_at_.front();
    frame_at_.erase(frame_at_.begin());
    FrameInput in{&a, &reference_, fluid, caption(scene_, a, strain)};
    const std::string name = "frames/frame_" + strain_label(target) + ".png";
    render_frame(in, *scene_.frames).save_png(dir_ + "/" + name);
    record_["frames"].push_back(name);
  }
}

}  // namespace porebox
