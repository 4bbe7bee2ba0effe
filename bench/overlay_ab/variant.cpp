// One side of bench/overlay_ab: compiled twice, with -Dporebox=pold -DFN=pold against
// an older tree's pore-grid sources and with -Dporebox=pnew -DFN=pnew against the work
// tree's, so one process times both. Each function times REPS calls on one state and
// returns microseconds per call, with a checksum of the cells it measured.
#include <chrono>
#include <vector>

#include "fluid/geometry_areas.h"
#include "fluid/pore_grid.h"

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)

double CAT(FN, _measure)(const double* beads, int nb, double rb, double x0, double y0, double x1, double y1,
                         const double* g5, int ng, int nx, int ny, int reps, double* checksum) {
  std::vector<porebox::Point> b(nb);
  for (int i = 0; i < nb; ++i) b[i] = {beads[2 * i], beads[2 * i + 1]};
  std::vector<porebox::GrainView> g(ng);
  for (int i = 0; i < ng; ++i) g[i] = {g5[5 * i], g5[5 * i + 1], g5[5 * i + 2], g5[5 * i + 3], g5[5 * i + 4]};
  porebox::PoreGrid grid(nx, ny);
  grid.measure(b, rb, x0, y0, x1, y1, g);  // as in a run, where the grid measured the step before
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < reps; ++k) grid.measure(b, rb, x0, y0, x1, y1, g);
  const double us = 1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / reps;
  double s = 0;
  for (int c = 0; c < grid.cells(); ++c) s += grid.volume(c) * 1e3 + grid.solid(c) * 7 + grid.grain_vx(c) + grid.grain_vy(c);
  *checksum = s;
  return us;
}

double CAT(FN, _polygon)(const double* beads, int nb, double x0, double y0, double dx, double dy, int nx, int ny,
                         int reps, double* checksum) {
  std::vector<porebox::Point> b(nb);
  for (int i = 0; i < nb; ++i) b[i] = {beads[2 * i], beads[2 * i + 1]};
  std::vector<double> area, full;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < reps; ++k) porebox::polygon_grid_areas(b, x0, y0, dx, dy, nx, ny, area, full);
  const double us = 1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / reps;
  double s = 0;
  for (double a : area) s += a;
  *checksum = s;
  return us;
}
