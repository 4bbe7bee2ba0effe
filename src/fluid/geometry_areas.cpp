#include "fluid/geometry_areas.h"

#include <algorithm>
#include <cmath>
#include "base/constants.h"

namespace porebox {

namespace {

// S(t) = t sqrt(r^2 - t^2) + r^2 asin(t / r), t clamped to [-r, r]: the integral of
// sqrt(r^2 - X^2) from -r to t, the area of the half disk Y >= 0 left of X = t, is
// S(t) / 2 + pi r^2 / 4. S is odd to the bit (asin is, and the rest is symmetric in t;
// tests/fluid/test_geometry_areas.cpp checks libm's asin), so S(-t) is -S(t) without a
// second asin.
double strip_integral(double t, double r) {
  t = std::clamp(t, -r, r);
  return t * std::sqrt(std::max(0.0, r * r - t * t)) + r * r * std::asin(t / r);
}

// Area of the disk of radius r at the origin with X <= x and Y <= y.
// Per column X, the chord is |Y| <= s(X) = sqrt(r^2 - X^2); its part below y has
// length clamp(y + s, 0, 2s). With c = sqrt(r^2 - y^2):
//   y >= 0: 2s outside |X| < c, s + y inside;
//   y <  0: nothing outside |X| < c, s + y inside.
// The half strips it needs lie at x, +-c and -r: two asin, at x and at c (asin(-1) once).
double quadrant(double x, double y, double r) {
  static const double asin_minus_one = std::asin(-1.0);
  x = std::clamp(x, -r, r);
  y = std::clamp(y, -r, r);
  const double c = std::sqrt(std::max(0.0, r * r - y * y));
  const double a = -c, b = std::min(x, c);  // the columns |X| < c left of x
  if (!(b > a) && y < 0) return 0.0;
  const double quarter = 0.25 * kPi * r * r;
  const double s_c = strip_integral(c, r);
  const double strip_c = 0.5 * s_c + quarter, strip_minus_c = 0.5 * -s_c + quarter;
  // The half strip at x, unless the one at c stands for it (b = c) and nothing else asks.
  const bool x_needed = !(c < x) || y >= 0;
  const double strip_x = x_needed ? 0.5 * strip_integral(x, r) + quarter : 0.0;
  const double strip_b = c < x ? strip_c : strip_x;  // b = min(x, c)
  const double inner = b > a ? (strip_b - strip_minus_c) + y * (b - a) : 0.0;
  if (y < 0) return inner;
  // Outside |X| < c: the full chord 2s, on [-r, min(x, -c)] and [c, x].
  const double strip_minus_r = 0.5 * (-r * 0.0 + r * r * asin_minus_one) + quarter;
  const double strip_m = a < x ? strip_minus_c : strip_x;  // min(x, a)
  double outer = 2.0 * (strip_m - strip_minus_r);
  if (x > c) outer += 2.0 * (strip_x - strip_c);
  return inner + outer;
}

}  // namespace

double disk_quadrant_area(double cx, double cy, double r, double x, double y) { return quadrant(x - cx, y - cy, r); }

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
    const Point& b = p[i + 1 == n ? 0 : i + 1];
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

double disk_left_of_area(double cx, double r, double x) {
  const double h = x - cx;
  if (h <= -r) return 0.0;
  if (h >= r) return kPi * r * r;
  // Segment beyond distance d = |h| from the centre: r^2 acos(d / r) - d sqrt(r^2 - d^2).
  const double d = std::fabs(h);
  const double segment = r * r * std::acos(d / r) - d * std::sqrt(std::max(0.0, r * r - d * d));
  return h < 0 ? segment : kPi * r * r - segment;
}

namespace {

// floor(t) as an int without the libm call (x86-64 baseline): truncate, step down
// below zero.
inline int fast_floor(double t) {
  const int i = int(t);
  return i - (t < double(i));
}

// Integral of g(y) = clamp(y, 0, h) from 0 to y (the cell's rows shifted to [0, h]).
inline double clamped_integral(double y, double h) {
  if (y <= 0) return 0.0;
  if (y <= h) return 0.5 * y * y;
  return 0.5 * h * h + h * (y - h);
}

}  // namespace

void polygon_grid_areas(const std::vector<Point>& poly, double x0, double y0, double dx, double dy, int nx, int ny,
                        std::vector<double>& area, std::vector<double>& full) {
  area.assign(std::size_t(nx) * ny, 0.0);
  // full[j * nx + i]: width times dy of the edge pieces in column i that rows 0 .. j-1
  // lie wholly under; summed down each column at the end.
  full.assign(std::size_t(nx) * (ny + 1), 0.0);
  const double orientation = polygon_area(poly) >= 0 ? 1.0 : -1.0;
  const double inv_dx = 1.0 / dx, inv_dy = 1.0 / dy;
  const std::size_t n = poly.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Point& a = poly[k];
    const Point& b = poly[k + 1 == n ? 0 : k + 1];
    if (a.x == b.x) continue;  // vertical edges span no width
    // Counter-clockwise, the lower boundary runs towards +x and is subtracted, the upper
    // one runs towards -x and is added.
    const double w = (b.x > a.x ? -1.0 : 1.0) * orientation;
    const Point& l = a.x < b.x ? a : b;
    const Point& r = a.x < b.x ? b : a;
    const double ex = r.x - l.x, ey = r.y - l.y;
    const int i0 = std::max(0, fast_floor((l.x - x0) * inv_dx));
    const int i1 = std::min(nx - 1, fast_floor((r.x - x0) * inv_dx));
    // An edge inside one cell (nearly all of them: a membrane link is a bead diameter
    // long): the height above the row's base is linear along it, so its integral is
    // the width times the mean height (the trapezoid, exact), and every row below
    // gets the full height.
    if (i0 == i1 && l.x >= x0 + i0 * dx && r.x <= x0 + (i0 + 1) * dx) {
      const int j = fast_floor((std::min(l.y, r.y) - y0) * inv_dy);
      if (j >= 0 && j < ny && j == fast_floor((std::max(l.y, r.y) - y0) * inv_dy)) {
        area[std::size_t(j) * nx + i0] += w * (std::clamp(0.5 * (l.y + r.y) - (y0 + j * dy), 0.0, dy) * ex);
        if (j > 0) full[std::size_t(j) * nx + i0] += w * ex * dy;
        continue;
      }
    }
    // Along the edge du = dy / slope, so the integral of the clamped height over a piece
    // is the difference of its antiderivative at the two ends divided by the slope
    // (both from one division).
    const double inv = 1.0 / (ex * (ey != 0 ? ey : 1.0));
    const double slope = ey != 0 ? ey * ey * inv : 0.0;
    const double inv_slope = ey != 0 ? ex * ex * inv : 0.0;
    for (int i = i0; i <= i1; ++i) {
      const double u0 = std::max(l.x, x0 + i * dx), u1 = std::min(r.x, x0 + (i + 1) * dx);
      const double du = u1 - u0;
      if (du <= 0) continue;
      const double ya = l.y + slope * (u0 - l.x), yb = l.y + slope * (u1 - l.x);
      const double lo = std::min(ya, yb), hi = std::max(ya, yb);
      const int jlo = fast_floor((lo - y0) * inv_dy), jhi = fast_floor((hi - y0) * inv_dy);
      // Rows wholly below the piece: full height.
      const int below = std::min(std::max(jlo, 0), ny);
      if (below > 0) full[std::size_t(below) * nx + i] += w * du * dy;
      // Rows the piece passes through: the clamped height, integrated exactly along it.
      for (int j = std::max(jlo, 0); j <= std::min(jhi, ny - 1); ++j) {
        const double base = y0 + j * dy;
        double integral;
        if (hi - lo <= 1e-12 * dy)
          integral = std::clamp(0.5 * (ya + yb) - base, 0.0, dy) * du;
        else
          integral = (clamped_integral(yb - base, dy) - clamped_integral(ya - base, dy)) * inv_slope;
        area[std::size_t(j) * nx + i] += w * integral;
      }
    }
  }
  // full[below * nx + i] covers rows 0 .. below - 1 of column i.
  for (int i = 0; i < nx; ++i) {
    double sum = 0;
    for (int j = ny; j >= 1; --j) {
      sum += full[std::size_t(j) * nx + i];
      area[std::size_t(j - 1) * nx + i] += sum;
    }
  }
  for (double& v : area) v = std::max(v, 0.0);  // round-off of cells the polygon all but misses
}

}  // namespace porebox
