#include "app/resources.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace porebox {

namespace {
constexpr double kBase = 30e6, kPerBody = 2 * 2.2e3, kPerCell = 2 * 0.6e3;  // B (see resources.h)

std::string gb(double bytes) {
  std::ostringstream s;
  s.precision(bytes < 1e9 ? 0 : 1);
  if (bytes < 1e9) s << std::fixed << bytes / 1e6 << " MB";
  else s << std::fixed << bytes / 1e9 << " GB";
  return s.str();
}
}  // namespace

MemoryEstimate estimate_memory(const Scene& s) {
  MemoryEstimate m;
  const double bodies = double(s.grains.count) + (s.membrane ? s.membrane->beads : 0) + 4;
  m.body_bytes = kPerBody * bodies;
  if (s.fluid) {
    const double cells = double(s.fluid->cells_x) * double(s.fluid->cells_y);
    m.cell_bytes = kPerCell * cells * std::max(1.0, std::log2(std::max(cells, 2.0)) / 13.0);
  }
  m.bytes = kBase + m.body_bytes + m.cell_bytes;
  return m;
}

double available_memory() {
  double avail = 0;
  std::ifstream mi("/proc/meminfo");
  std::string key;
  double kb;
  std::string unit;
  while (mi >> key >> kb >> unit)
    if (key == "MemAvailable:") avail = kb * 1024.0;
  std::ifstream cg("/sys/fs/cgroup/memory.max");
  std::string limit;
  if (cg >> limit && limit != "max") {
    const double l = std::strtod(limit.c_str(), nullptr);
    if (l > 0) avail = avail > 0 ? std::min(avail, l) : l;
  }
  if (const char* env = std::getenv("POREBOX_MEMORY_LIMIT_MB")) {
    const double l = std::strtod(env, nullptr) * 1024.0 * 1024.0;
    if (l > 0) avail = avail > 0 ? std::min(avail, l) : l;
  }
  return avail;
}

void check_resources(const Scene& scene, const std::string& file, double available) {
  if (!(available > 0)) return;
  const MemoryEstimate m = estimate_memory(scene);
  if (m.bytes <= 0.8 * available) return;
  const bool cells = m.cell_bytes > m.body_bytes;
  const std::string found = cells ? std::to_string(scene.fluid->cells_x) + " x " + std::to_string(scene.fluid->cells_y) + " cells"
                                  : std::to_string(scene.grains.count) + " grains";
  throw SceneError(file, cells ? "/fluid/cells_x" : "/grains/count",
                   "a scene that fits in this machine's memory (it needs about " + gb(m.bytes) + "; " +
                       gb(available) + " is available, and porebox uses at most 80% of it)",
                   found);
}

}  // namespace porebox
