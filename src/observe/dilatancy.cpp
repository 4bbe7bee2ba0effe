#include "observe/dilatancy.h"

#include <cmath>

#include "base/constants.h"
#include "base/curve.h"

namespace porebox {

Dilatancy dilatancy(const std::vector<double>& strain, const std::vector<double>& e) {
  Dilatancy d;
  if (strain.empty()) return d;
  const Curve void_ratio{strain, e};
  const double h = 0.5 * kDilatancyWindow, e0 = e.front();
  for (double s : strain) {
    if (s - h < strain.front() || s + h > strain.back()) continue;  // whole windows only
    const double rate = void_ratio.slope(s - h, s + h) / (1.0 + e0);
    if (std::isnan(rate) || (!std::isnan(d.rate_max) && rate <= d.rate_max)) continue;
    d.rate_max = rate;
    d.strain_at_max = s;
  }
  if (!std::isnan(d.rate_max)) d.angle_max_deg = std::asin(d.rate_max / (2.0 + d.rate_max)) * 180.0 / kPi;
  return d;
}

}  // namespace porebox
