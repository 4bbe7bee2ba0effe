#include "geometry_areas.h"

#include <algorithm>
#include <cmath>

namespace porebox {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Integral of sqrt(r^2 - t^2) from -r to t (t in [-r, r]): the area of the half disk
// Y >= 0 left of X = t.
double half_strip(double t, double r) {
  t = std::clamp(t, -r, r);
  return 0.5 * (t * std::sqrt(std::max(0.0, r * r - t * t)) + r * r * std::asin(t / r)) + 0.25 * kPi * r * r;
}

// Area of the disk of radius r at the origin with X <= x and Y <= y.
// Per column X, the chord is |Y| <= s(X) = sqrt(r^2 - X^2); its part below y has
// length clamp(y + s, 0, 2s). With c = sqrt(r^2 - y^2):
//   y >= 0: 2s outside |X| < c, s + y inside;
//   y <  0: nothing outside |X| < c, s + y inside.
double quadrant(double x, double y, double r) {
  x = std::clamp(x, -r, r);
  y = std::clamp(y, -r, r);
  const double c = std::sqrt(std::max(0.0, r * r - y * y));
  const double a = -c, b = std::min(x, c);  // the columns |X| < c left of x
  const double inner = b > a ? (half_strip(b, r) - half_strip(a, r)) + y * (b - a) : 0.0;
  if (y < 0) return inner;
  // Outside |X| < c: the full chord 2s, on [-r, min(x, -c)] and [c, x].
  double outer = 2.0 * (half_strip(std::min(x, a), r) - half_strip(-r, r));
  if (x > c) outer += 2.0 * (half_strip(x, r) - half_strip(c, r));
  return inner + outer;
}

}  // namespace

double disk_rectangle_area(double cx, double cy, double r, double x0, double y0, double x1, double y1) {
  if (x1 <= cx - r || x0 >= cx + r || y1 <= cy - r || y0 >= cy + r) return 0.0;
  if (x0 <= cx - r && x1 >= cx + r && y0 <= cy - r && y1 >= cy + r) return kPi * r * r;
  const double ax = x0 - cx, bx = x1 - cx, ay = y0 - cy, by = y1 - cy;
  const double area = quadrant(bx, by, r) - quadrant(ax, by, r) - quadrant(bx, ay, r) + quadrant(ax, ay, r);
  return std::max(0.0, area);
}

double polygon_area(const std::vector<Point>& p) {
  double twice = 0;
  for (std::size_t i = 0, n = p.size(); i < n; ++i) {
    const Point& a = p[i];
    const Point& b = p[(i + 1) % n];
    twice += a.x * b.y - a.y * b.x;
  }
  return 0.5 * twice;
}

namespace {

// Keep the part of `in` on the side inside(p) of one rectangle edge.
template <class Inside, class Cross>
void clip(const std::vector<Point>& in, std::vector<Point>& out, Inside inside, Cross cross) {
  out.clear();
  const std::size_t n = in.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = in[i];
    const Point& b = in[(i + 1) % n];
    const bool ia = inside(a), ib = inside(b);
    if (ia) out.push_back(a);
    if (ia != ib) out.push_back(cross(a, b));
  }
}

}  // namespace

double polygon_rectangle_area(const std::vector<Point>& poly, double x0, double y0, double x1, double y1,
                              std::vector<Point>& a, std::vector<Point>& b) {
  auto at_x = [](double x) {
    return [x](const Point& p, const Point& q) { return Point{x, p.y + (q.y - p.y) * (x - p.x) / (q.x - p.x)}; };
  };
  auto at_y = [](double y) {
    return [y](const Point& p, const Point& q) { return Point{p.x + (q.x - p.x) * (y - p.y) / (q.y - p.y), y}; };
  };
  clip(poly, a, [x0](const Point& p) { return p.x >= x0; }, at_x(x0));
  clip(a, b, [x1](const Point& p) { return p.x <= x1; }, at_x(x1));
  clip(b, a, [y0](const Point& p) { return p.y >= y0; }, at_y(y0));
  clip(a, b, [y1](const Point& p) { return p.y <= y1; }, at_y(y1));
  return std::fabs(polygon_area(b));
}

}  // namespace porebox
