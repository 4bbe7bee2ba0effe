#pragma once
// A measured curve y(x) (x = axial strain, rising), as the summary, the report and the
// studies read it: interpolation, a centred moving average, extremes, means.
#include <algorithm>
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

// One curve: y against x, x rising.
struct Curve {
  std::vector<double> x, y;
  bool empty() const { return x.empty(); }
  double at(double s) const { return interpolate(x, y, s); }
  Curve smoothed(double window) const { return {x, porebox::smoothed(x, y, window)}; }
  double max() const { return empty() ? NAN : *std::max_element(y.begin(), y.end()); }
  double min() const { return empty() ? NAN : *std::min_element(y.begin(), y.end()); }
  double argmax() const { return empty() ? NAN : x[std::size_t(std::max_element(y.begin(), y.end()) - y.begin())]; }
  double argmin() const { return empty() ? NAN : x[std::size_t(std::min_element(y.begin(), y.end()) - y.begin())]; }
  // Least-squares slope dy/dx of the rows with x in [a, b]; NaN with fewer than 3.
  double slope(double a, double b) const {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (x[i] < a || x[i] > b) continue;
      n += 1;
      sx += x[i];
      sy += y[i];
      sxx += x[i] * x[i];
      sxy += x[i] * y[i];
    }
    const double d = n * sxx - sx * sx;
    return n >= 3 && d > 0 ? (n * sxy - sx * sy) / d : NAN;
  }
  // Mean over [a, b] of x (trapezoid on the interpolated curve); NaN if they do not meet.
  double mean(double a, double b) const {
    double sum = 0, len = 0;
    for (std::size_t i = 1; i < x.size(); ++i) {
      const double lo = std::max(a, x[i - 1]), hi = std::min(b, x[i]);
      if (hi <= lo) continue;
      sum += 0.5 * (at(lo) + at(hi)) * (hi - lo);
      len += hi - lo;
    }
    return len > 0 ? sum / len : NAN;
  }
};

}  // namespace porebox
