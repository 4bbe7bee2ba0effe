#pragma once
// Exact areas the pore grid needs: a disk inside an axis-aligned rectangle, and a
// polygon inside one. Plain 2D geometry, no Box2D types.
#include <vector>

namespace porebox {

struct Point {
  double x = 0, y = 0;
};

// Area of the disk (cx, cy, r) inside [x0, x1] x [y0, y1], m^2. Exact: built from
// the area of the disk in a quadrant {X <= x, Y <= y} (closed form in asin and
// square roots) by inclusion-exclusion over the rectangle's corners.
double disk_rectangle_area(double cx, double cy, double r, double x0, double y0, double x1, double y1);

// Area of the simple polygon `poly` (either orientation) inside [x0, x1] x [y0, y1],
// m^2: Sutherland-Hodgman clipping, then the shoelace formula. `scratch` is reused.
double polygon_rectangle_area(const std::vector<Point>& poly, double x0, double y0, double x1, double y1,
                              std::vector<Point>& scratch_a, std::vector<Point>& scratch_b);

double polygon_area(const std::vector<Point>& poly);  // signed: > 0 counter-clockwise

}  // namespace porebox
