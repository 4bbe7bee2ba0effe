// The interior region follows a bulged specimen: against a ring whose sides are known
// curves, its area in closed form, every point of it inside the ring and `inset` from
// the sides, and the void ratio against disks whose areas in it are known.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "base/constants.h"
#include "observe/interior_void_ratio.h"

using namespace porebox;

namespace {

// A specimen of width W and height H bulged by b at mid-height: sides x = +-(W/2 +
// b sin(pi y / H)), ends straight along y = 0 and y = H, counter-clockwise, n points a side.
constexpr double W = 0.03, H = 0.06, B = 0.004;
double half_width(double y) { return 0.5 * W + B * std::sin(kPi * y / H); }

std::vector<Vec2> bulged_ring(int n) {
  std::vector<Vec2> q;
  for (int i = 0; i <= n; ++i) q.push_back({half_width(H * i / n), H * i / n});          // right side, up
  for (int i = 1; i < 40; ++i) q.push_back({half_width(H) - (2 * half_width(H)) * i / 40, H});  // top end
  for (int i = n; i >= 0; --i) q.push_back({-half_width(H * i / n), H * i / n});         // left side, down
  for (int i = 1; i < 40; ++i) q.push_back({-half_width(0) + (2 * half_width(0)) * i / 40, 0});  // bottom end
  return q;
}

bool inside(const std::vector<Vec2>& poly, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i].y > y) != (poly[j].y > y) &&
        x < poly[j].x + (y - poly[j].y) / (poly[i].y - poly[j].y) * (poly[i].x - poly[j].x))
      in = !in;
  return in;
}

double distance_to_segment(double x, double y, const Vec2& a, const Vec2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double t = std::clamp(((x - a.x) * dx + (y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(x - a.x - t * dx, y - a.y - t * dy);
}

}  // namespace

TEST_CASE("interior region on a bulged ring: its area in closed form - inside the ring and inset from its sides") {
  const std::vector<Vec2> ring = bulged_ring(2000);
  const double d = 1e-3, inset = 3 * d, y0 = inset, y1 = H - inset;
  const std::vector<Rect> strips = interior_region(ring, y0, y1, inset, d);
  // Each strip [ya, yb] spans the sides' innermost x over [ya - inset, yb + inset]: the
  // half width is concave in y, so its least there is at an end of that band.
  const int n = int(std::floor((y1 - y0) / d));
  const double h = (y1 - y0) / n;
  REQUIRE(strips.size() == std::size_t(n));
  double expected = 0, area = 0;
  for (int k = 0; k < n; ++k) {
    const double lo = std::max(0.0, y0 + k * h - inset), hi = std::min(H, y0 + (k + 1) * h + inset);
    const double half = std::min(half_width(lo), half_width(hi));
    expected += 2 * (half - inset) * h;
    area += strips[std::size_t(k)].area();
  }
  // The ring's chords lie inside the curve by at most B (pi / n)^2 / 8 over a 2000-point side.
  CHECK(area == doctest::Approx(expected).epsilon(1e-6));
  // The bulge: the region is wider at mid-height than near the ends by about 2 B.
  const Rect& mid = strips[std::size_t(n / 2)];
  CHECK(mid.x1 - mid.x0 > strips.front().x1 - strips.front().x0 + B);
  // Every corner inside the ring and at least `inset` from its sides (its ends are the
  // limits y0, y1 themselves).
  for (const Rect& r : strips)
    for (double x : {r.x0, r.x1})
      for (double y : {r.y0, r.y1}) {
        CHECK(inside(ring, x, y));
        double nearest = INFINITY;
        for (std::size_t i = 0; i < ring.size(); ++i) {
          const Vec2 &a = ring[i], &b = ring[(i + 1) % ring.size()];
          if (std::fabs(b.y - a.y) >= std::fabs(b.x - a.x)) nearest = std::min(nearest, distance_to_segment(x, y, a, b));
        }
        CHECK(nearest >= inset * (1 - 1e-9));
      }
}

TEST_CASE("interior region: the void ratio of disks whose areas in it are known") {
  const std::vector<Vec2> ring = bulged_ring(2000);
  const double d = 1e-3, inset = 3 * d;
  const std::vector<Rect> strips = interior_region(ring, inset, H - inset, inset, d);
  // Disks wholly inside (a lattice around the centre, across strips' edges) and one
  // cut in half by a strip's vertical edge, within that strip's height.
  std::vector<Disk> disks;
  const double r = 0.4e-3;
  for (int i = -5; i <= 5; ++i)
    for (int j = -10; j <= 10; ++j) disks.push_back({i * 1e-3, 0.5 * H + j * 1.3e-3, r});
  const Rect& s = strips[strips.size() / 3];
  disks.push_back({s.x0, 0.5 * (s.y0 + s.y1), 0.49 * (s.y1 - s.y0)});
  const double half = 0.5 * kPi * std::pow(disks.back().r, 2);
  const double solid = 231 * kPi * r * r + half;
  CHECK(solid_area_in(strips, disks) == doctest::Approx(solid).epsilon(1e-12));
  // A disk outside the region adds nothing.
  disks.push_back({0, 0.5 * inset, 0.2e-3});
  CHECK(solid_area_in(strips, disks) == doctest::Approx(solid).epsilon(1e-12));
}
