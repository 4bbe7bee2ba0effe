#pragma once
// A measured curve y(x) (x = axial strain, rising): the two operations the summary
// and the report both need.
#include <cmath>
#include <vector>

namespace porebox {

// Axial strain window of the smoothed curves the peaks and curve errors are read from
// (the wall force carries dynamic noise of a few percent), -.
constexpr double kPeakWindow = 0.005;

// y at x = s by linear interpolation; the end values beyond the ends; NaN if empty.
inline double interpolate(const std::vector<double>& x, const std::vector<double>& y, double s) {
  if (x.empty()) return NAN;
  if (s <= x.front()) return y.front();
  for (std::size_t i = 1; i < x.size(); ++i)
    if (x[i] >= s) return y[i - 1] + (s - x[i - 1]) / (x[i] - x[i - 1]) * (y[i] - y[i - 1]);
  return y.back();
}

// Mean of y over the rows within +- window / 2 of each row's x (a centred moving
// average in x, not in rows: rows are not evenly spaced).
inline std::vector<double> smoothed(const std::vector<double>& x, const std::vector<double>& y, double window) {
  std::vector<double> out(y.size());
  std::size_t lo = 0, hi = 0;
  double sum = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    while (hi < y.size() && x[hi] <= x[i] + 0.5 * window) sum += y[hi++];
    while (x[lo] < x[i] - 0.5 * window) sum -= y[lo++];
    out[i] = sum / double(hi - lo);
  }
  return out;
}

}  // namespace porebox
