#include "observe/shear_band.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace porebox {

double otsu_threshold(std::vector<double> values, std::vector<double> weights) {
  const std::size_t n = values.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  double w_all = 0, s_all = 0;
  for (std::size_t i = 0; i < n; ++i) {
    w_all += weights[i];
    s_all += weights[i] * values[i];
  }
  double best = -1, threshold = NAN, w0 = 0, s0 = 0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const std::size_t i = order[k], j = order[k + 1];
    w0 += weights[i];
    s0 += weights[i] * values[i];
    if (values[j] == values[i]) continue;
    const double w1 = w_all - w0, m0 = s0 / w0, m1 = (s_all - s0) / w1;
    const double between = w0 * w1 * (m0 - m1) * (m0 - m1);
    if (between > best) {
      best = between;
      threshold = 0.5 * (values[i] + values[j]);
    }
  }
  return threshold;
}

ShearBandVoidRatios shear_band_void_ratios(const std::vector<Rect>& strips, const std::vector<Disk>& disks,
                                           const std::vector<Vec2>& centres, const std::vector<double>& gamma,
                                           double mean_diameter) {
  ShearBandVoidRatios out;
  if (strips.empty()) return out;
  // Cells: kBandCellDiameters strips high, kBandCellDiameters mean diameters wide from
  // the region's leftmost edge; a cell is its strips' pieces within its columns.
  double x_min = INFINITY, x_max = -INFINITY;
  for (const Rect& s : strips) {
    x_min = std::min(x_min, s.x0);
    x_max = std::max(x_max, s.x1);
  }
  const double c = kBandCellDiameters * mean_diameter, y0 = strips.front().y0;
  const double h = strips.front().y1 - strips.front().y0;
  const int cols = std::max(1, int(std::ceil((x_max - x_min) / c)));
  const int rows = int(std::floor((strips.back().y0 - y0) / h + 0.5)) / kBandCellDiameters + 1;
  std::vector<std::vector<Rect>> cells(std::size_t(rows) * std::size_t(cols));
  for (const Rect& s : strips) {
    const int row = int(std::floor((s.y0 - y0) / h + 0.5)) / kBandCellDiameters;
    for (int col = 0; col < cols; ++col) {
      const double a = std::max(s.x0, x_min + col * c), b = std::min(s.x1, x_min + (col + 1) * c);
      if (b > a) cells[std::size_t(row) * std::size_t(cols) + std::size_t(col)].push_back({a, s.y0, b, s.y1});
    }
  }
  // Each cell's area, solid and mean strain of the grains whose centres are in it.
  std::vector<double> area(cells.size(), 0.0), solid(cells.size()), gsum(cells.size(), 0.0), gn(cells.size(), 0.0);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    for (const Rect& r : cells[k]) area[k] += r.area();
    solid[k] = cells[k].empty() ? 0.0 : solid_area_in(cells[k], disks);
  }
  for (std::size_t id = 0; id < centres.size() && id < gamma.size(); ++id) {
    if (!std::isfinite(gamma[id])) continue;
    const Vec2& p = centres[id];
    const int col = int(std::floor((p.x - x_min) / c)), row = int(std::floor((p.y - y0) / (h * kBandCellDiameters)));
    if (col < 0 || col >= cols || row < 0 || row >= rows) continue;
    const std::size_t k = std::size_t(row) * std::size_t(cols) + std::size_t(col);
    for (const Rect& r : cells[k])
      if (p.x >= r.x0 && p.x < r.x1 && p.y >= r.y0 && p.y < r.y1) {
        gsum[k] += gamma[id];
        gn[k] += 1;
        break;
      }
  }
  std::vector<double> values, weights;
  std::vector<std::size_t> which;
  for (std::size_t k = 0; k < cells.size(); ++k)
    if (gn[k] > 0) {
      values.push_back(gsum[k] / gn[k]);
      weights.push_back(area[k]);
      which.push_back(k);
    }
  out.strain_threshold = otsu_threshold(values, weights);
  if (std::isnan(out.strain_threshold)) return out;
  double a_band = 0, s_band = 0, a_out = 0, s_out = 0;
  for (std::size_t i = 0; i < which.size(); ++i) {
    const std::size_t k = which[i];
    (values[i] > out.strain_threshold ? a_band : a_out) += area[k];
    (values[i] > out.strain_threshold ? s_band : s_out) += solid[k];
  }
  out.band = s_band > 0 ? (a_band - s_band) / s_band : NAN;
  out.outside = s_out > 0 ? (a_out - s_out) / s_out : NAN;
  out.band_area_fraction = a_band / (a_band + a_out);
  return out;
}

}  // namespace porebox
