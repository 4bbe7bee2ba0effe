#include "observe/critical_state.h"

#include <algorithm>
#include <cmath>

#include "base/curve.h"

namespace porebox {

bool steady_window(const StatePath& path, double b, const CriticalStateCriterion& c, double p_floor) {
  const double a = b - c.window;
  const double p = std::max(Curve{path.strain, path.p}.mean(a, b), p_floor);
  const double dq = Curve{path.strain, path.q}.slope(a, b);
  const double dp = Curve{path.strain, path.p}.slope(a, b);
  const double de = Curve{path.strain, path.e}.slope(a, b);
  if (!(p > 0) || std::isnan(dq) || std::isnan(dp) || std::isnan(de)) return false;
  return std::fabs(dq) <= c.max_stress_rate * p && std::fabs(dp) <= c.max_stress_rate * p &&
         std::fabs(de) <= c.max_void_ratio_rate;
}

CriticalStateWindow find_critical_state(const StatePath& path, const CriticalStateCriterion& c, double p_floor) {
  CriticalStateWindow w;
  if (path.strain.empty() || path.strain.back() - path.strain.front() < c.window) {
    w.from = w.to = NAN;
    return w;
  }
  const double end = path.strain.back(), start = path.strain.front() + c.window, step = 0.1 * c.window;
  w.to = end;
  w.from = end - c.window;
  w.reached = steady_window(path, end, c, p_floor);
  if (!w.reached) return w;
  for (int k = 1;; ++k) {
    const double b = end - k * step;
    if (b < start - 1e-12 || !steady_window(path, b, c, p_floor)) break;
    w.from = b - c.window;
  }
  return w;
}

}  // namespace porebox
