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

std::string cycle_label(double cycles) {
  char b[32];
  std::snprintf(b, sizeof b, "cycle%07.2f", cycles);
  return b;
}

Snapshots::Snapshots(const Scene& scene, std::string dir, std::vector<BodyPose> reference)
    : scene_(scene), dir_(std::move(dir)), reference_(std::move(reference)) {
  const double end = axis_end();
  if (scene.shear->cyclic) {
    // A cyclic test's axis is its cycles: a rose (and a frame) at each chosen cycle.
    fabric_at_ = strain_targets(scene.shear->cyclic->frames_at_cycles, end);
    if (scene.frames) frame_at_ = fabric_at_;
  } else {
    fabric_at_ = strain_targets(scene.output.fabric_strains, end);
  }
  if (scene.frames && !scene.shear->cyclic) {
    std::vector<double> f = scene.frames->at_strains;
    if (scene.frames->interval_strain > 0)
      for (int k = 0; k * scene.frames->interval_strain <= end + 1e-12; ++k)
        f.push_back(k * scene.frames->interval_strain);
    frame_at_ = strain_targets(f, end);
  }
  if (!fabric_at_.empty()) std::filesystem::create_directories(dir_ + "/fabric");
  if (!frame_at_.empty()) std::filesystem::create_directories(dir_ + "/frames");
}

void Snapshots::restore(const SnapshotState& saved) {
  reference_ = saved.reference;
  fabric_at_ = saved.fabric_left;
  frame_at_ = saved.frames_left;
  fabric_ = saved.fabric;
  frames_ = saved.frames;
}

SnapshotState Snapshots::state() const { return {reference_, fabric_at_, frame_at_, fabric_, frames_}; }

double Snapshots::axis_end() const {
  return scene_.shear->cyclic ? scene_.shear->cyclic->cycles : scene_.shear->axial_strain_end;
}

bool Snapshots::due(const std::vector<double>& t, double at, bool last) const {
  return !t.empty() && (at >= t.front() - 1e-12 || (last && t.front() >= axis_end() - 1e-9));
}

void Snapshots::rose(const Assembly& a, const std::string& label, bool cycles, double target, double strain) {
  std::filesystem::create_directories(dir_ + "/fabric");
  const Fabric f = measure_fabric(*a.world);
  const std::string name = "fabric/fabric_" + label;
  write_file_atomic(dir_ + "/" + name + ".csv", fabric_csv(f));
  const std::string rose = "fabric/rose_" + label + ".png";
  render_rose(f, caption(scene_, a, strain)).save_png(dir_ + "/" + rose);
  FabricRecord r;
  (cycles ? r.target_cycles : r.target_strain) = target;
  r.axial_strain = strain;
  r.contacts = f.contacts;
  r.orientation_anisotropy = f.orientation.a;
  r.orientation_direction_deg = f.orientation.direction_deg;
  r.force_anisotropy = f.force.a;
  r.force_direction_deg = f.force.direction_deg;
  r.csv = name + ".csv";
  r.rose_png = rose;
  fabric_.push_back(r);
}

void Snapshots::frame(const Assembly& a, const PoreFluid* fluid, const std::string& label, double strain) {
  std::filesystem::create_directories(dir_ + "/frames");
  FrameInput in{&a, &reference_, fluid, caption(scene_, a, strain)};
  const std::string name = "frames/frame_" + label + ".png";
  render_frame(in, *scene_.frames).save_png(dir_ + "/" + name);
  frames_.push_back(name);
}

void Snapshots::take(const Assembly& a, const PoreFluid* fluid, double at, bool last, double strain) {
  const bool cyclic = bool(scene_.shear->cyclic);
  if (!cyclic) strain = at;
  const auto label = [&](double target) { return cyclic ? cycle_label(target) : strain_label(target); };
  while (due(fabric_at_, at, last)) {
    const double target = fabric_at_.front();
    fabric_at_.erase(fabric_at_.begin());
    rose(a, label(target), cyclic, target, strain);
  }
  while (due(frame_at_, at, last)) {
    const double target = frame_at_.front();
    frame_at_.erase(frame_at_.begin());
    frame(a, fluid, label(target), strain);
  }
}

void Snapshots::take_named(const Assembly& a, const PoreFluid* fluid, const std::string& label, double at, double strain) {
  rose(a, label, bool(scene_.shear->cyclic), at, strain);
  if (scene_.frames) frame(a, fluid, label, strain);
}

}  // namespace porebox
