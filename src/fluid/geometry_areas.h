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
// Area of the disk (cx, cy, r) in the quadrant {X <= x, Y <= y}, m^2 (that closed form).
double disk_quadrant_area(double cx, double cy, double r, double x, double y);

// Area of the simple polygon `poly` (either orientation) inside [x0, x1] x [y0, y1],
// m^2: Sutherland-Hodgman clipping, then the shoelace formula. `scratch` is reused.
double polygon_rectangle_area(const std::vector<Point>& poly, double x0, double y0, double x1, double y1,
                              std::vector<Point>& scratch_a, std::vector<Point>& scratch_b);

double polygon_area(const std::vector<Point>& poly);  // signed: > 0 counter-clockwise
// Area of the disk (cx, r) left of the vertical line X = x (any direction works by
// symmetry: pass the signed distance along the axis), m^2: a circular segment, one acos.
double disk_left_of_area(double cx, double r, double x);
// Area of the simple polygon `poly` (either orientation) inside every cell of the grid
// of nx x ny cells of dx x dy from (x0, y0), m^2, row-major into `area` (resized).
// Exact, all cells at once in O(edges x cells each edge crosses + cells): on a
// vertical line the polygon covers the spans between its crossings, so the area in a
// cell is the sum over edges of the signed integral of the edge's height, clamped to
// the cell's rows, over the cell's columns (Green's theorem on vertical strips). The
// rows wholly below an edge piece get its full width times dy, summed down each column
// once at the end. Parts of the polygon outside the grid are not counted. `scratch`
// is reused.
void polygon_grid_areas(const std::vector<Point>& poly, double x0, double y0, double dx, double dy, int nx, int ny,
                        std::vector<double>& area, std::vector<double>& scratch);

}  // namespace porebox
