#include "pore_grid.h"

#include <algorithm>
#include <cmath>

namespace porebox {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

template <class F>
void PoreGrid::for_each_piece(double x, double y, double r, F f) const {
  const int i0 = std::clamp(int(std::floor((x - r - x0_) / dx_)), 0, nx_ - 1);
  const int i1 = std::clamp(int(std::floor((x + r - x0_) / dx_)), 0, nx_ - 1);
  const int j0 = std::clamp(int(std::floor((y - r - y0_) / dy_)), 0, ny_ - 1);
  const int j1 = std::clamp(int(std::floor((y + r - y0_) / dy_)), 0, ny_ - 1);
  if (i0 == i1 && j0 == j1) {
    f(j0 * nx_ + i0, kPi * r * r);
    return;
  }
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const double cx0 = i == 0 ? -INFINITY : x0_ + i * dx_, cx1 = i == nx_ - 1 ? INFINITY : x0_ + (i + 1) * dx_;
      const double cy0 = j == 0 ? -INFINITY : y0_ + j * dy_, cy1 = j == ny_ - 1 ? INFINITY : y0_ + (j + 1) * dy_;
      const double a = disk_rectangle_area(x, y, r, cx0, cy0, cx1, cy1);
      if (a > 0) f(j * nx_ + i, a);
    }
}

double PoreGrid::porosity(int c) const {
  if (volume_[c] <= 0) return 1.0;
  return std::clamp(1.0 - solid_[c] / volume_[c], 0.0, 1.0);
}

int PoreGrid::cell_at(double x, double y) const {
  const int i = std::clamp(int(std::floor((x - x0_) / dx_)), 0, nx_ - 1);
  const int j = std::clamp(int(std::floor((y - y0_) / dy_)), 0, ny_ - 1);
  return j * nx_ + i;
}

void PoreGrid::measure(const std::vector<Point>& boundary, double bead_radius, double x0, double y0, double x1,
                       double y1, const std::vector<GrainView>& grains) {
  x0_ = x0;
  y0_ = y0;
  dx_ = (x1 - x0) / nx_;
  dy_ = (y1 - y0) / ny_;
  // Cell areas inside the specimen. Cells the boundary passes through: the polygon
  // clipped to the cell, exactly. The others are wholly inside or outside: decided by
  // the crossings of the polygon with the row's centre line (even-odd rule).
  const int cells_n = nx_ * ny_;
  touched_.assign(cells_n, 0);
  const std::size_t nb = boundary.size();
  auto col = [&](double x) { return std::clamp(int(std::floor((x - x0) / dx_)), 0, nx_ - 1); };
  auto row = [&](double y) { return std::clamp(int(std::floor((y - y0) / dy_)), 0, ny_ - 1); };
  for (std::size_t k = 0; k < nb; ++k) {
    const Point& a = boundary[k];
    const Point& b = boundary[(k + 1) % nb];
    for (int j = row(std::min(a.y, b.y)); j <= row(std::max(a.y, b.y)); ++j)
      for (int i = col(std::min(a.x, b.x)); i <= col(std::max(a.x, b.x)); ++i) touched_[j * nx_ + i] = 1;
  }
  for (int j = 0; j < ny_; ++j) {
    const double yc = y0 + (j + 0.5) * dy_;
    crossings_.clear();
    for (std::size_t k = 0; k < nb; ++k) {
      const Point& a = boundary[k];
      const Point& b = boundary[(k + 1) % nb];
      if ((a.y <= yc) != (b.y <= yc)) crossings_.push_back(a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y));
    }
    std::sort(crossings_.begin(), crossings_.end());
    for (int i = 0; i < nx_; ++i) {
      const int c = j * nx_ + i;
      const double cx0 = x0 + i * dx_, cy0 = y0 + j * dy_;
      if (touched_[c]) {
        volume_[c] = polygon_rectangle_area(boundary, cx0, cy0, cx0 + dx_, cy0 + dy_, clip_a_, clip_b_);
      } else {
        const double xc = cx0 + 0.5 * dx_;
        const auto left = std::lower_bound(crossings_.begin(), crossings_.end(), xc) - crossings_.begin();
        volume_[c] = (left % 2 == 1) ? dx_ * dy_ : 0.0;
      }
    }
  }
  // Less the beads' inner halves, split over the cells as their disks are.
  if (bead_radius > 0)
    for (const Point& b : boundary)
      for_each_piece(b.x, b.y, bead_radius, [&](int c, double a) { volume_[c] -= 0.5 * a; });
  for (double& v : volume_) v = std::max(v, 0.0);
  // Grains split over the cells they straddle, exactly.
  std::fill(solid_.begin(), solid_.end(), 0.0);
  std::fill(vx_.begin(), vx_.end(), 0.0);
  std::fill(vy_.begin(), vy_.end(), 0.0);
  pieces_.clear();
  first_.resize(grains.size() + 1);
  for (std::size_t g = 0; g < grains.size(); ++g) {
    const GrainView& p = grains[g];
    first_[g] = int(pieces_.size());
    for_each_piece(p.x, p.y, p.r, [&](int c, double a) { pieces_.push_back({c, a}); });
    for (int k = first_[g]; k < int(pieces_.size()); ++k) {
      const GrainPiece& piece = pieces_[k];
      solid_[piece.cell] += piece.area;
      vx_[piece.cell] += piece.area * p.vx;
      vy_[piece.cell] += piece.area * p.vy;
    }
  }
  first_[grains.size()] = int(pieces_.size());
  for (int c = 0; c < cells(); ++c)
    if (solid_[c] > 0) {
      vx_[c] /= solid_[c];
      vy_[c] /= solid_[c];
    }
}

}  // namespace porebox
