#pragma once
// The pore grid: nx x ny cells laid over the specimen every step, spanning the
// specimen's height (between the bead layers on the walls) and the membrane's
// lateral extent, so the grid follows the specimen as it shortens and bulges.
// Per cell: its area inside the specimen (exact area of the boundary polygon), the
// solid area of the grains in it (exact disk-rectangle pieces), porosity, and the
// solid-area-weighted grain velocity. It sees grains only as GrainView: no Box2D.
#include <vector>

#include "fluid/geometry_areas.h"

namespace porebox {

struct GrainView {
  double x, y, vx, vy, r;  // m, m/s, m
};

struct GrainPiece {
  int cell;     // cell index (row * nx + column)
  double area;  // solid area of the grain in that cell, m^2
};

class PoreGrid {
 public:
  PoreGrid(int nx, int ny) : nx_(nx), ny_(ny), volume_(nx * ny), solid_(nx * ny), vx_(nx * ny), vy_(nx * ny) {}

  // Lay the grid over [x0, x1] x [y0, y1] and measure it for the specimen given as
  // the polygon through the bead centres less the beads' inner halves (half of each
  // bead's area in a cell comes off that cell), and these grains.
  void measure(const std::vector<Point>& bead_centres, double bead_radius, double x0, double y0, double x1,
               double y1, const std::vector<GrainView>& grains);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int cells() const { return nx_ * ny_; }
  double dx() const { return dx_; }
  double dy() const { return dy_; }
  double x0() const { return x0_; }
  double y0() const { return y0_; }
  double volume(int c) const { return volume_[c]; }   // cell area inside the specimen, m^2
  double solid(int c) const { return solid_[c]; }     // grain area in the cell, m^2
  double porosity(int c) const;                        // 1 - solid / volume, -
  double grain_vx(int c) const { return vx_[c]; }     // solid-area-weighted mean, m/s
  double grain_vy(int c) const { return vy_[c]; }
  // The cell holding point (x, y), clamped into the grid.
  int cell_at(double x, double y) const;
  // Pieces of grain g: pieces()[first(g) .. first(g + 1)).
  const std::vector<GrainPiece>& pieces() const { return pieces_; }
  int first(int g) const { return first_[g]; }

 private:
  // The cells a disk's bounding box spans: columns i0..i1, rows j0..j1.
  struct Span {
    int i0, i1, j0, j1;
  };
  Span span(double x, double y, double r) const;
  // The cell (column, row) a disk was wholly inside at the last measure; i = -1: none
  // (it straddled lines).
  struct Home {
    int i, j;
  };
  // The disk still wholly inside its home cell, against the lines as they are now.
  bool at_home(Home h, double x, double y, double r) const;
  // The disk's span, and its home set from it.
  Span rebin(Home& h, double x, double y, double r) const;
  // Calls f(cell, area) for each cell a disk spanning sp covers; edge cells extend to
  // infinity outwards, so a disk poking past the grid is still counted whole.
  template <class F>
  void for_each_piece(double x, double y, double r, Span sp, F f) const;

  int nx_, ny_;
  double x0_ = 0, y0_ = 0, dx_ = 0, dy_ = 0;
  double inv_dx_ = 0, inv_dy_ = 0;  // 1/m (binning multiplies, it does not divide)
  std::vector<double> volume_, solid_, vx_, vy_;
  std::vector<GrainPiece> pieces_;
  std::vector<int> first_;
  std::vector<Home> home_, bead_home_;  // each grain's and bead's
  // Each column's and row's lines now, moved inwards by 1e-9 of a cell (at_home), m; the
  // outer ones at infinity.
  struct Bounds {
    double lo, hi;
  };
  std::vector<Bounds> bounds_x_, bounds_y_;
  std::vector<double> scratch_;  // polygon_grid_areas' column sums
  mutable std::vector<double> corner_lo_, corner_hi_;  // for_each_piece's G along two grid rows
};

}  // namespace porebox
