#include "fluid/pore_grid.h"

#include <algorithm>
#include <cmath>
#include "base/constants.h"

namespace porebox {

namespace {

// clamp(floor(t), 0, n - 1) without floor (a libm call on the x86-64 baseline) and
// without a branch: truncation agrees with floor for t >= 0, and everything below 0
// clamps to 0 (NaN too: the max below returns its first operand unless the second is
// greater). As a branch, the clamp at n - 1 depends on the grain's column and row,
// which a branch predictor cannot guess.
inline int cell_index(double t, int n) {
  const double top = double(n - 1);
  const double below_top = top < t ? top : t;  // minsd
  return int(below_top > 0.0 ? below_top : 0.0);  // maxsd
}
}

PoreGrid::Span PoreGrid::span(double x, double y, double r) const {
  return {cell_index((x - r - x0_) * inv_dx_, nx_), cell_index((x + r - x0_) * inv_dx_, nx_),
          cell_index((y - r - y0_) * inv_dy_, ny_), cell_index((y + r - y0_) * inv_dy_, ny_)};
}

bool PoreGrid::at_home(Home h, double x, double y, double r) const {
  if (h.i < 0) return false;
  const Bounds bx = bounds_x_[h.i], by = bounds_y_[h.j];
  return x - r >= bx.lo && x + r < bx.hi && y - r >= by.lo && y + r < by.hi;
}

PoreGrid::Span PoreGrid::rebin(Home& h, double x, double y, double r) const {
  const Span sp = span(x, y, r);
  h = sp.i0 == sp.i1 && sp.j0 == sp.j1 ? Home{sp.i0, sp.j0} : Home{-1, 0};
  return sp;
}

template <class F>
void PoreGrid::for_each_piece(double x, double y, double r, Span sp, F f) const {
  const int i0 = sp.i0, i1 = sp.i1, j0 = sp.j0, j1 = sp.j1;
  if (i0 == i1 && j0 == j1) {
    f(j0 * nx_ + i0, kPi * r * r);
    return;
  }
  // Across one grid line only (most straddling grains): two circular segments.
  if (j0 == j1 && i1 == i0 + 1) {
    const double left = disk_left_of_area(x, r, x0_ + i1 * dx_);
    if (left > 0) f(j0 * nx_ + i0, left);
    if (kPi * r * r - left > 0) f(j0 * nx_ + i1, kPi * r * r - left);
    return;
  }
  if (i0 == i1 && j1 == j0 + 1) {
    const double below = disk_left_of_area(y, r, y0_ + j1 * dy_);
    if (below > 0) f(j0 * nx_ + i0, below);
    if (kPi * r * r - below > 0) f(j1 * nx_ + i0, kPi * r * r - below);
    return;
  }
  // Across several lines: G(X, Y), the disk's area left of X and below Y, at the
  // grid lines it crosses (the span's outer lines lie beyond the disk: G is 0 or the
  // whole there, as at the grid's edges, where the cells reach to infinity), and each
  // cell's piece by inclusion-exclusion, G(X1, Y1) - G(X0, Y1) - G(X1, Y0) + G(X0, Y0):
  // one quadrant per corner inside the disk's span and one segment per line, rather
  // than four quadrants per cell.
  const int ni = i1 - i0;
  const double full = kPi * r * r;
  std::vector<double>& lo = corner_lo_;
  std::vector<double>& hi = corner_hi_;
  lo.assign(ni + 2, 0.0);  // G along Y = -infinity
  hi.resize(ni + 2);
  for (int j = j0; j <= j1; ++j) {
    const bool last = j == j1;  // the row's top is Y = +infinity
    const double yt = y0_ + (j + 1) * dy_;
    hi[0] = 0.0;
    for (int k = 1; k <= ni; ++k) {
      const double xl = x0_ + (i0 + k) * dx_;
      hi[k] = last ? disk_left_of_area(x, r, xl) : disk_quadrant_area(x, y, r, xl, yt);
    }
    hi[ni + 1] = last ? full : disk_left_of_area(y, r, yt);
    for (int k = 0; k <= ni; ++k) {
      const double a = hi[k + 1] - hi[k] - lo[k + 1] + lo[k];
      if (a > 0) f(j * nx_ + i0 + k, a);
    }
    std::swap(lo, hi);
  }
}

double PoreGrid::porosity(int c) const {
  if (volume_[c] <= 0) return 1.0;
  return std::clamp(1.0 - solid_[c] / volume_[c], 0.0, 1.0);
}

int PoreGrid::cell_at(double x, double y) const {
  return cell_index((y - y0_) * inv_dy_, ny_) * nx_ + cell_index((x - x0_) * inv_dx_, nx_);
}

void PoreGrid::measure(const std::vector<Point>& boundary, double bead_radius, double x0, double y0, double x1,
                       double y1, const std::vector<GrainView>& grains) {
  x0_ = x0;
  y0_ = y0;
  dx_ = (x1 - x0) / nx_;
  dy_ = (y1 - y0) / ny_;
  inv_dx_ = 1.0 / dx_;
  inv_dy_ = 1.0 / dy_;
  // Binning kept from step to step: a disk wholly inside one cell last step (most
  // grains on the paper's grid, most beads) is first tested against that cell as the
  // grid lies now (the grid moves with the specimen), and only a disk that left it or
  // straddles lines is binned afresh (span()). The test compares the disk's extent
  // with the cell's lines moved inwards by 1e-9 of a cell, far beyond the rounding of
  // either computation: a disk it keeps home is one span() puts in that cell alone,
  // and a disk nearer a line than that goes to span(). So the pieces are bit for bit
  // those of binning afresh (and a resumed run, which starts with no homes, continues
  // bit for bit).
  bounds_x_.resize(nx_);
  bounds_y_.resize(ny_);
  const double mx = 1e-9 * dx_, my = 1e-9 * dy_;
  for (int i = 0; i < nx_; ++i)
    bounds_x_[i] = {i == 0 ? -INFINITY : x0_ + i * dx_ + mx, i == nx_ - 1 ? INFINITY : x0_ + (i + 1) * dx_ - mx};
  for (int j = 0; j < ny_; ++j)
    bounds_y_[j] = {j == 0 ? -INFINITY : y0_ + j * dy_ + my, j == ny_ - 1 ? INFINITY : y0_ + (j + 1) * dy_ - my};
  // Cell areas inside the specimen: the polygon's exact area in every cell at once.
  polygon_grid_areas(boundary, x0, y0, dx_, dy_, nx_, ny_, volume_, scratch_);
  // Less the beads' inner halves, split over the cells as their disks are.
  if (bead_radius > 0) {
    if (bead_home_.size() != boundary.size()) bead_home_.assign(boundary.size(), Home{-1, 0});
    const double half = 0.5 * (kPi * bead_radius * bead_radius);
    for (std::size_t k = 0; k < boundary.size(); ++k) {
      const Point& b = boundary[k];
      Home& h = bead_home_[k];
      if (at_home(h, b.x, b.y, bead_radius))
        volume_[h.j * nx_ + h.i] -= half;
      else
        for_each_piece(b.x, b.y, bead_radius, rebin(h, b.x, b.y, bead_radius), [&](int c, double a) { volume_[c] -= 0.5 * a; });
    }
  }
  for (double& v : volume_) v = std::max(v, 0.0);
  // Grains split over the cells they straddle, exactly.
  std::fill(solid_.begin(), solid_.end(), 0.0);
  std::fill(vx_.begin(), vx_.end(), 0.0);
  std::fill(vy_.begin(), vy_.end(), 0.0);
  pieces_.clear();
  first_.resize(grains.size() + 1);
  if (home_.size() != grains.size()) home_.assign(grains.size(), Home{-1, 0});
  for (std::size_t g = 0; g < grains.size(); ++g) {
    const GrainView& p = grains[g];
    first_[g] = int(pieces_.size());
    auto add = [&](int c, double a) {
      // Field by field: a piece built on the stack and copied in stalls the
      // store-to-load forwarding (a 4- and an 8-byte store read back as one 16-byte
      // load).
      GrainPiece& piece = pieces_.emplace_back();
      piece.cell = c;
      piece.area = a;
      solid_[c] += a;
      vx_[c] += a * p.vx;
      vy_[c] += a * p.vy;
    };
    Home& h = home_[g];
    if (at_home(h, p.x, p.y, p.r))
      add(h.j * nx_ + h.i, kPi * p.r * p.r);
    else
      for_each_piece(p.x, p.y, p.r, rebin(h, p.x, p.y, p.r), add);
  }
  first_[grains.size()] = int(pieces_.size());
  for (int c = 0; c < cells(); ++c)
    if (solid_[c] > 0) {
      vx_[c] /= solid_[c];
      vy_[c] /= solid_[c];
    }
}

}  // namespace porebox
