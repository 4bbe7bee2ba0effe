#pragma once
// What a scene will need of the machine, estimated before anything is built, so a
// scene that cannot fit is refused up front with the estimate rather than failing
// (or swapping) hours into a run.
//
// Memory model, fitted to peak RSS measured on this machine (summary.json
// "peak_memory_MB"): 30 MB of program and libraries, 2.2 KB per body (Box2D body,
// fixture, proxy and contacts, our arrays) and 0.6 KB per pore cell at 64 x 128
// (grid, matrix, Cholesky factor); both taken at twice the measured cost, and the
// cell cost grows with log2(cells) / 13 for the factor's fill.
#include <cstdint>
#include <string>

#include "scene/scene.h"

namespace porebox {

struct MemoryEstimate {
  double bytes = 0;        // estimated peak, B
  double body_bytes = 0;   // of which bodies, B
  double cell_bytes = 0;   // of which the pore grid, B
};
MemoryEstimate estimate_memory(const Scene& scene);

// Memory this process may use, B: the smallest of MemAvailable (/proc/meminfo), the
// cgroup limit (/sys/fs/cgroup/memory.max, as a Slurm job has), and
// POREBOX_MEMORY_LIMIT_MB when set. 0 when none is known.
double available_memory();

// Throws SceneError naming the key that dominates (/grains/count or /fluid/cells_x)
// when the estimate exceeds 80% of `available` bytes (0 = no limit known).
void check_resources(const Scene& scene, const std::string& file, double available);

}  // namespace porebox
