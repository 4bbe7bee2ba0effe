// Exact disk-in-rectangle and polygon-in-rectangle areas against closed forms and a
// fine numerical integration.
#include <doctest/doctest.h>

#include <cmath>

#include "geometry_areas.h"

using namespace porebox;

namespace {
constexpr double kPi = 3.14159265358979323846;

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
}  // namespace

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

#include "pore_grid.h"

TEST_CASE("pore grid cell volumes: clipping only the cells the boundary crosses is exact") {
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
