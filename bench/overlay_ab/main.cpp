// bench/overlay_ab: PoreGrid::measure and polygon_grid_areas of an older tree (pold)
// against the work tree's (pnew) on a state written by `bench_dem ... overlay_state`,
// alternating ROUNDS times, min of each: the machine's phases fall on both alike.
//   ab STATE [ROUNDS] [mode] [NXxNY]   mode: all (default), single (every grain shrunk to
//   a hundredth of its radius: none straddles a line), nograins (polygon and beads
//   only); the grid's columns and rows (default 3x6, the paper's)
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

double pold_measure(const double*, int, double, double, double, double, double, const double*, int, int, int, int,
                    double*);
double pnew_measure(const double*, int, double, double, double, double, double, const double*, int, int, int, int,
                    double*);
double pold_polygon(const double*, int, double, double, double, double, int, int, int, double*);
double pnew_polygon(const double*, int, double, double, double, double, int, int, int, double*);

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: ab STATE [ROUNDS] [all|single|nograins] [NXxNY]\n");
    return 2;
  }
  FILE* f = std::fopen(argv[1], "rb");
  if (!f) {
    std::fprintf(stderr, "ab: cannot open %s\n", argv[1]);
    return 1;
  }
  std::int32_t nb = 0, ng = 0;
  double head[5];
  bool ok = std::fread(&nb, 4, 1, f) == 1 && std::fread(&ng, 4, 1, f) == 1 && std::fread(head, 8, 5, f) == 5;
  std::vector<double> b(2 * std::size_t(nb)), g(5 * std::size_t(ng));
  ok = ok && std::fread(b.data(), 8, b.size(), f) == b.size() && std::fread(g.data(), 8, g.size(), f) == g.size();
  std::fclose(f);
  if (!ok) {
    std::fprintf(stderr, "ab: %s is not an overlay state\n", argv[1]);
    return 1;
  }
  const double rb = head[0], x0 = head[1], y0 = head[2], x1 = head[3], y1 = head[4];
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 30, reps = 200;
  const std::string mode = argc > 3 ? argv[3] : "all";
  int nx = 3, ny = 6;
  if (argc > 4 && std::sscanf(argv[4], "%dx%d", &nx, &ny) != 2) {
    std::fprintf(stderr, "ab: the grid is NXxNY, not %s\n", argv[4]);
    return 2;
  }
  if (mode == "single")
    for (int i = 0; i < ng; ++i) g[5 * i + 4] *= 0.01;
  if (mode == "nograins") ng = 0;
  double mo = 1e9, mn = 1e9, po = 1e9, pn = 1e9, co = 0, cn = 0, qo = 0, qn = 0;
  for (int r = 0; r < rounds; ++r) {
    mo = std::min(mo, pold_measure(b.data(), nb, rb, x0, y0, x1, y1, g.data(), ng, nx, ny, reps, &co));
    mn = std::min(mn, pnew_measure(b.data(), nb, rb, x0, y0, x1, y1, g.data(), ng, nx, ny, reps, &cn));
    po = std::min(po, pold_polygon(b.data(), nb, x0, y0, (x1 - x0) / nx, (y1 - y0) / ny, nx, ny, reps, &qo));
    pn = std::min(pn, pnew_polygon(b.data(), nb, x0, y0, (x1 - x0) / nx, (y1 - y0) / ny, nx, ny, reps, &qn));
  }
  std::printf("%s %dx%d: measure old %.2f us new %.2f us (new/old %.3f); polygon old %.2f new %.2f (%.3f); "
              "cell checksums %s (%.17g, %.17g)\n",
              mode.c_str(), nx, ny, mo, mn, mn / mo, po, pn, pn / po, co == cn && qo == qn ? "equal" : "differ", co, cn);
}
