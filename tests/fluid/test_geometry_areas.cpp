// Exact disk-in-rectangle and polygon-in-rectangle areas against closed forms and a
// fine numerical integration.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "fluid/geometry_areas.h"
#include "base/constants.h"

using namespace porebox;

namespace {

double numeric_disk_rect(double cx, double cy, double r, double x0, double y0, double x1, double y1) {
  // Midpoint rule on columns, exact chord per column: error ~ 1e-9 relative.
  const int n = 200000;
  double sum = 0;
  const double a = std::max(x0, cx - r), b = std::min(x1, cx + r);
  if (b <= a) return 0;
  const double h = (b - a) / n;
  for (int i = 0; i < n; ++i) {
    const double x = a + (i + 0.5) * h;
    const double s = std::sqrt(std::max(0.0, r * r - (x - cx) * (x - cx)));
    const double lo = std::max(y0, cy - s), hi = std::min(y1, cy + s);
    if (hi > lo) sum += (hi - lo) * h;
  }
  return sum;
}

// The quadrant's closed form with each half strip evaluated on its own (six asin where
// geometry_areas.cpp takes two): the reference its shared strips must match to the bit.
double reference_half_strip(double t, double r) {
  t = std::clamp(t, -r, r);
  return 0.5 * (t * std::sqrt(std::max(0.0, r * r - t * t)) + r * r * std::asin(t / r)) + 0.25 * kPi * r * r;
}
double reference_quadrant(double x, double y, double r) {
  x = std::clamp(x, -r, r);
  y = std::clamp(y, -r, r);
  const double c = std::sqrt(std::max(0.0, r * r - y * y));
  const double a = -c, b = std::min(x, c);
  const double inner = b > a ? (reference_half_strip(b, r) - reference_half_strip(a, r)) + y * (b - a) : 0.0;
  if (y < 0) return inner;
  double outer = 2.0 * (reference_half_strip(std::min(x, a), r) - reference_half_strip(-r, r));
  if (x > c) outer += 2.0 * (reference_half_strip(x, r) - reference_half_strip(c, r));
  return inner + outer;
}
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
}  // namespace

TEST_CASE("disk quadrant: the shared half strips give every bit of the strips taken one by one") {
  // The sharing rests on asin(-t) being -asin(t) to the bit in this libm.
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int odd_failures = 0;
  for (int i = 0; i < 200000; ++i) {
    const double t = std::ldexp(unit(gen), -int(gen() % 40));
    if (!same_bits(std::asin(-t), -std::asin(t))) ++odd_failures;
  }
  CHECK(odd_failures == 0);
  // Corners anywhere about the disk, and on the places where the cases meet: x at +-c,
  // +-r and 0, y at +-r and 0, beyond the disk on either side.
  const double r = 2.5e-3, cx = 0.01, cy = -0.02;
  std::vector<double> xs, ys;
  for (double f : {-1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5}) {
    xs.push_back(f * r);
    ys.push_back(f * r);
  }
  for (double y : {-0.6 * r, 0.3 * r, 0.8 * r}) {
    const double c = std::sqrt(r * r - y * y);
    xs.insert(xs.end(), {c, -c, std::nextafter(c, 1.0), std::nextafter(-c, -1.0)});
    ys.push_back(y);
  }
  for (int i = 0; i < 200000; ++i) {
    xs.push_back((2.4 * unit(gen) - 1.2) * r);
    ys.push_back((2.4 * unit(gen) - 1.2) * r);
  }
  int differ = 0;
  const std::size_t n = std::min(xs.size(), ys.size());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j : {i, n - 1 - i}) {  // the edge values against each other and the random ones
      const double got = disk_quadrant_area(cx, cy, r, cx + xs[i], cy + ys[j]);
      if (!same_bits(got, reference_quadrant(cx + xs[i] - cx, cy + ys[j] - cy, r))) ++differ;
    }
  for (double x : xs)
    for (double y : {-r, -0.3 * r, 0.0, 0.7 * r, r})
      if (!same_bits(disk_quadrant_area(cx, cy, r, cx + x, cy + y), reference_quadrant(cx + x - cx, cy + y - cy, r))) ++differ;
  CHECK(differ == 0);
}

TEST_CASE("disk in rectangle: whole, halves, quarters, exact") {
  const double r = 2e-3;
  CHECK(disk_rectangle_area(0, 0, r, -1, -1, 1, 1) == doctest::Approx(kPi * r * r));
  CHECK(disk_rectangle_area(0, 0, r, 0, -1, 1, 1) == doctest::Approx(0.5 * kPi * r * r).epsilon(1e-12));
  CHECK(disk_rectangle_area(0, 0, r, 0, 0, 1, 1) == doctest::Approx(0.25 * kPi * r * r).epsilon(1e-12));
  CHECK(disk_rectangle_area(0, 0, r, 5e-3, 0, 1, 1) == 0.0);
  // A segment: the part beyond x = r/2 is r^2 (acos(1/2) - (1/2) sqrt(3/4)).
  const double seg = r * r * (std::acos(0.5) - 0.5 * std::sqrt(0.75));
  CHECK(disk_rectangle_area(0, 0, r, 0.5 * r, -1, 1, 1) == doctest::Approx(seg).epsilon(1e-12));
}

TEST_CASE("disk in rectangle: arbitrary cuts against numerical integration") {
  const double r = 2.3e-3;
  const double cases[][4] = {{-1e-3, -0.5e-3, 1.2e-3, 3e-3},  {0.3e-3, -3e-3, 3e-3, 0.7e-3},
                             {-2e-3, -2e-3, -0.1e-3, -0.2e-3}, {-0.4e-3, -0.4e-3, 0.4e-3, 0.4e-3},
                             {-3e-3, 1.9e-3, 3e-3, 3e-3},     {1.0e-3, 1.0e-3, 5e-3, 5e-3}};
  for (const auto& c : cases) {
    INFO(c[0] << " " << c[1] << " " << c[2] << " " << c[3]);
    CHECK(disk_rectangle_area(0.1, 0.2, r, 0.1 + c[0], 0.2 + c[1], 0.1 + c[2], 0.2 + c[3]) ==
          doctest::Approx(numeric_disk_rect(0.1, 0.2, r, 0.1 + c[0], 0.2 + c[1], 0.1 + c[2], 0.2 + c[3])).epsilon(1e-7));
  }
}

TEST_CASE("disk split over a grid: the pieces add up to the disk") {
  const double r = 2.79e-3, cx = 0.0123, cy = 0.0457, d = 4e-3;
  double sum = 0;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 20; ++j) sum += disk_rectangle_area(cx, cy, r, i * d, j * d, (i + 1) * d, (j + 1) * d);
  CHECK(sum == doctest::Approx(kPi * r * r).epsilon(1e-12));
}

TEST_CASE("polygon in rectangle") {
  std::vector<Point> a, b;
  const std::vector<Point> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  CHECK(polygon_area(square) == 4.0);
  CHECK(polygon_rectangle_area(square, 1, 1, 3, 3, a, b) == doctest::Approx(1.0));
  CHECK(polygon_rectangle_area(square, -1, -1, 3, 3, a, b) == doctest::Approx(4.0));
  CHECK(polygon_rectangle_area(square, 3, 3, 4, 4, a, b) == 0.0);
  const std::vector<Point> tri{{0, 0}, {2, 0}, {0, 2}};  // cut by x <= 1: area 2 - 0.5
  CHECK(polygon_rectangle_area(tri, -1, -1, 1, 3, a, b) == doctest::Approx(1.5));
  // A 600-gon (a near circle) over a 3 x 3 grid: the cells add up to the polygon.
  std::vector<Point> circle;
  for (int i = 0; i < 600; ++i) circle.push_back({0.05 * std::cos(2 * kPi * i / 600), 0.05 * std::sin(2 * kPi * i / 600)});
  double sum = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      sum += polygon_rectangle_area(circle, -0.05 + i * 0.1 / 3, -0.05 + j * 0.1 / 3, -0.05 + (i + 1) * 0.1 / 3,
                                    -0.05 + (j + 1) * 0.1 / 3, a, b);
  CHECK(sum == doctest::Approx(polygon_area(circle)).epsilon(1e-12));
}

#include "fluid/pore_grid.h"

TEST_CASE("pore grid cell volumes: the strip integrals equal the clip of the whole polygon in every cell") {
  // A wavy ring (bulging, 300 vertices) over a 24 x 48 and a 3 x 6 grid: every cell's
  // volume equals the brute-force clip of the whole polygon.
  std::vector<Point> ring;
  for (int k = 0; k < 300; ++k) {
    const double t = 2 * kPi * k / 300;
    const double r = 1.0 + 0.03 * std::sin(7 * t) + 0.01 * std::sin(53 * t);
    ring.push_back({0.05 * r * std::cos(t), 0.1 * r * std::sin(t)});
  }
  std::vector<Point> a, b;
  for (int nx : {3, 24}) {
    PoreGrid grid(nx, 2 * nx);
    const double x0 = -0.056, x1 = 0.056, y0 = -0.112, y1 = 0.112;
    grid.measure(ring, 0.0, x0, y0, x1, y1, {});
    double total = 0;
    for (int j = 0; j < 2 * nx; ++j)
      for (int i = 0; i < nx; ++i) {
        const double dx = (x1 - x0) / nx, dy = (y1 - y0) / (2 * nx);
        const double brute = polygon_rectangle_area(ring, x0 + i * dx, y0 + j * dy, x0 + (i + 1) * dx, y0 + (j + 1) * dy, a, b);
        CHECK(grid.volume(j * nx + i) == doctest::Approx(brute).epsilon(1e-12));
        total += grid.volume(j * nx + i);
      }
    CHECK(total == doctest::Approx(polygon_area(ring)).epsilon(1e-12));
  }
}

TEST_CASE("polygon grid areas: either orientation, a polygon larger than the grid, a concave one") {
  // A concave comb-like polygon, counter-clockwise and clockwise, on grids that cover
  // it, cut through it, and lie partly outside it: each cell against the clip.
  std::vector<Point> comb{{0, 0}, {1, 0}, {1, 1}, {0.8, 1}, {0.8, 0.3}, {0.6, 0.3}, {0.6, 0.9},
                          {0.35, 0.9}, {0.35, 0.2}, {0.2, 0.2}, {0.2, 0.7}, {0, 0.7}};
  std::vector<Point> cw(comb.rbegin(), comb.rend());
  std::vector<Point> a, b;
  std::vector<double> areas, scratch;
  struct Grid { double x0, y0, dx, dy; int nx, ny; };
  for (const Grid& g : {Grid{-0.1, -0.1, 0.3, 0.3, 4, 4}, Grid{0.1, 0.15, 0.07, 0.11, 9, 7}, Grid{-0.5, -0.5, 0.4, 0.3, 5, 6},
                        Grid{0.25, 0.25, 2.0, 2.0, 1, 1}})
    for (const auto* poly : {&comb, &cw}) {
      polygon_grid_areas(*poly, g.x0, g.y0, g.dx, g.dy, g.nx, g.ny, areas, scratch);
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          const double clip = polygon_rectangle_area(*poly, g.x0 + i * g.dx, g.y0 + j * g.dy, g.x0 + (i + 1) * g.dx,
                                                     g.y0 + (j + 1) * g.dy, a, b);
          CHECK(areas[j * g.nx + i] == doctest::Approx(clip).scale(1.0).epsilon(1e-13));
        }
    }
}

TEST_CASE("polygon grid areas: short edges inside cells and ending on grid lines") {
  // A sloped-sided hexagon with its corners on grid lines and nodes, each side cut into
  // 10 short edges (most inside one cell, as a membrane's links are; some ending exactly
  // on a line), on the grid through those lines and on one shifted off them.
  const std::vector<Point> corners{{0.25, 0.0}, {0.75, 0.0}, {1.0, 0.5}, {0.75, 1.0}, {0.25, 1.0}, {0.0, 0.5}};
  std::vector<Point> poly;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Point& p = corners[k];
    const Point& q = corners[(k + 1) % corners.size()];
    for (int s = 0; s < 10; ++s) poly.push_back({p.x + (q.x - p.x) * s / 10.0, p.y + (q.y - p.y) * s / 10.0});
  }
  std::vector<Point> a, b;
  std::vector<double> areas, scratch;
  for (double shift : {0.0, 0.013}) {
    const double x0 = shift, y0 = -shift, d = 0.25;
    polygon_grid_areas(poly, x0, y0, d, d, 4, 4, areas, scratch);
    double total = 0;
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        const double clip = polygon_rectangle_area(poly, x0 + i * d, y0 + j * d, x0 + (i + 1) * d, y0 + (j + 1) * d, a, b);
        CHECK(areas[j * 4 + i] == doctest::Approx(clip).scale(1.0).epsilon(1e-13));
        total += areas[j * 4 + i];
      }
    if (shift == 0.0) CHECK(total == doctest::Approx(0.75).epsilon(1e-13));  // the hexagon's area
  }
}

TEST_CASE("disk left of a line: the circular segment against the rectangle formula") {
  const double r = 1e-3;
  for (double h : {-1.5e-3, -1e-3, -0.7e-3, -1e-9, 0.0, 2e-4, 0.999e-3, 2e-3}) {
    INFO("h = " << h);
    CHECK(disk_left_of_area(0.2, r, 0.2 + h) == doctest::Approx(disk_rectangle_area(0.2, 0.5, r, -1, -1, 0.2 + h, 1)).scale(r * r).epsilon(1e-13));
  }
  CHECK(disk_left_of_area(0, r, 0) == doctest::Approx(0.5 * kPi * r * r).epsilon(1e-14));
}

TEST_CASE("pore grid: grains across one grid line split as the exact disk-rectangle pieces") {
  // Grains straddling one vertical line, one horizontal line, a corner, and none; the
  // pieces (fast path for one line) against disk_rectangle_area cell by cell.
  const std::vector<Point> box{{0, 0}, {0.03, 0}, {0.03, 0.06}, {0, 0.06}};
  PoreGrid grid(3, 6);
  const std::vector<GrainView> grains{{0.0101, 0.015, 0, 0, 1e-3}, {0.015, 0.0195, 0, 0, 1.2e-3},
                                      {0.0198, 0.0302, 0, 0, 1e-3}, {0.005, 0.005, 0, 0, 1e-3},
                                      {0.0295, 0.059, 0, 0, 1e-3}};
  grid.measure(box, 0.0, 0, 0, 0.03, 0.06, grains);
  for (std::size_t g = 0; g < grains.size(); ++g) {
    double total = 0;
    for (int k = grid.first(int(g)); k < grid.first(int(g) + 1); ++k) {
      const GrainPiece& p = grid.pieces()[k];
      const int i = p.cell % 3, j = p.cell / 3;
      // Edge cells extend outwards without bound (a grain poking past the grid counts whole).
      const double cx0 = i == 0 ? -1 : i * 0.01, cx1 = i == 2 ? 1 : (i + 1) * 0.01;
      const double cy0 = j == 0 ? -1 : j * 0.01, cy1 = j == 5 ? 1 : (j + 1) * 0.01;
      const GrainView& v = grains[g];
      CHECK(p.area == doctest::Approx(disk_rectangle_area(v.x, v.y, v.r, cx0, cy0, cx1, cy1)).scale(v.r * v.r).epsilon(1e-13));
      total += p.area;
    }
    CHECK(total == doctest::Approx(kPi * grains[g].r * grains[g].r).epsilon(1e-13));
  }
}

TEST_CASE("pore grid: grains across several grid lines split as the exact disk-rectangle pieces (every cell)") {
  // Cells of 1 mm under grains of 1.3-2.8 mm radius: 3-6 cells across, some poking
  // out of the grid. The pieces (inclusion-exclusion over the crossed lines) against
  // disk_rectangle_area in every cell of the grid, and their sum against pi r^2.
  const int nx = 30, ny = 60;
  const double d = 1e-3;
  const std::vector<Point> box{{0, 0}, {nx * d, 0}, {nx * d, ny * d}, {0, ny * d}};
  PoreGrid grid(nx, ny);
  std::vector<GrainView> grains;
  for (int g = 0; g < 40; ++g) {
    const double u = std::fmod(0.6180339887 * (g + 1), 1.0), v = std::fmod(0.7548776662 * (g + 1), 1.0);
    grains.push_back({-0.002 + u * (nx * d + 0.004), -0.002 + v * (ny * d + 0.004), 0, 0, 1.3e-3 + 1.5e-3 * std::fmod(0.5698402910 * g, 1.0)});
  }
  grains.push_back({0.01, 0.02, 0, 0, 2.5e-3});  // centred on a grid corner
  grid.measure(box, 0.0, 0, 0, nx * d, ny * d, grains);
  for (std::size_t g = 0; g < grains.size(); ++g) {
    const GrainView& v = grains[g];
    std::vector<double> piece(nx * ny, 0.0);
    double total = 0;
    for (int k = grid.first(int(g)); k < grid.first(int(g) + 1); ++k) {
      piece[grid.pieces()[k].cell] += grid.pieces()[k].area;
      total += grid.pieces()[k].area;
    }
    for (int c = 0; c < nx * ny; ++c) {
      const int i = c % nx, j = c / nx;
      const double cx0 = i == 0 ? -1 : i * d, cx1 = i == nx - 1 ? 1 : (i + 1) * d;
      const double cy0 = j == 0 ? -1 : j * d, cy1 = j == ny - 1 ? 1 : (j + 1) * d;
      CHECK(piece[c] == doctest::Approx(disk_rectangle_area(v.x, v.y, v.r, cx0, cy0, cx1, cy1)).scale(v.r * v.r).epsilon(1e-12));
    }
    CHECK(total == doctest::Approx(kPi * v.r * v.r).epsilon(1e-12));
  }
}

TEST_CASE("pore grid: binning kept between measures gives the pieces of binning afresh, bit for bit") {
  // Grains and beads drifting across a moving 3 x 6 grid, some of them touching a line
  // exactly (x + r on it) or within an ulp of it at some step: one grid measured step
  // after step (keeping its homes) against a fresh grid at every step.
  std::vector<GrainView> grains;
  for (int k = 0; k < 60; ++k)
    grains.push_back({-0.03 + 0.001 * k, -0.06 + 0.002 * k, 0.0, 0.0, 0.0004 + 0.00001 * (k % 7)});
  std::vector<Point> ring;
  for (int k = 0; k < 120; ++k) {
    const double t = 2 * kPi * k / 120;
    ring.push_back({0.035 * std::cos(t), 0.07 * std::sin(t)});
  }
  PoreGrid kept(3, 6);
  for (int step = 0; step < 40; ++step) {
    const double x0 = -0.036 - 1e-4 * step, x1 = 0.036 + 1e-4 * step, y0 = -0.071, y1 = 0.071 - 2e-4 * step;
    const double dx = (x1 - x0) / 3;
    for (std::size_t g = 0; g < grains.size(); ++g) {
      grains[g].x += 3e-4 * std::sin(0.3 * step + g);
      grains[g].y += 3e-4 * std::cos(0.2 * step + 2.0 * g);
      grains[g].vx = std::sin(double(g + step));
      grains[g].vy = std::cos(double(g + step));
    }
    // Two grains put on the first interior vertical line, one exactly, one an ulp inside.
    grains[5].x = x0 + dx - grains[5].r;
    grains[6].x = std::nextafter(x0 + dx - grains[6].r, -1.0);
    // And one where comparing x + r with the line and truncating (x + r - x0) / dx
    // disagree (searched ulp by ulp around the line), after a step well inside.
    GrainView& g7 = grains[7];
    g7.x = x0 + 0.5 * dx;
    if (step % 2 == 1) {
      const double line = x0 + dx, inv = 1.0 / dx;
      double x = line - g7.r;
      for (int k = 0; k < 64; ++k) x = std::nextafter(x, -1.0);
      for (int k = 0; k < 128; ++k, x = std::nextafter(x, 1.0))
        if ((x + g7.r < line) != ((x + g7.r - x0) * inv < 1.0)) {
          g7.x = x;
          break;
        }
    }
    kept.measure(ring, 0.0008, x0, y0, x1, y1, grains);
    PoreGrid fresh(3, 6);
    fresh.measure(ring, 0.0008, x0, y0, x1, y1, grains);
    REQUIRE(kept.pieces().size() == fresh.pieces().size());
    for (std::size_t k = 0; k < kept.pieces().size(); ++k) {
      CHECK(kept.pieces()[k].cell == fresh.pieces()[k].cell);
      CHECK(kept.pieces()[k].area == fresh.pieces()[k].area);
    }
    for (int c = 0; c < kept.cells(); ++c) {
      CHECK(kept.volume(c) == fresh.volume(c));
      CHECK(kept.solid(c) == fresh.solid(c));
      CHECK(kept.grain_vx(c) == fresh.grain_vx(c));
      CHECK(kept.grain_vy(c) == fresh.grain_vy(c));
    }
  }
}
