#include "observe/undrained_response.h"

#include <algorithm>
#include <cmath>

#include "base/curve.h"

namespace porebox {

UndrainedResponse undrained_response(const StatePath& path, double sigma3_eff) {
  UndrainedResponse r;
  if (path.strain.empty()) return r;
  const std::vector<double> q = smoothed(path.strain, path.q, kPeakWindow);
  const std::vector<double> p = smoothed(path.strain, path.p, kPeakWindow);
  const std::size_t peak = std::size_t(std::max_element(q.begin(), q.end()) - q.begin());
  r.deviator_min_after_peak = *std::min_element(q.begin() + std::ptrdiff_t(peak), q.end());
  r.brittleness_index = q[peak] > 0 ? (q[peak] - r.deviator_min_after_peak) / q[peak] : NAN;
  const std::size_t low = std::size_t(std::min_element(p.begin(), p.end()) - p.begin());
  r.mean_effective_stress_min = p[low];
  const double after = *std::max_element(p.begin() + std::ptrdiff_t(low), p.end());
  if (after - p[low] >= kPhaseTransformationRise * sigma3_eff) r.phase_transformation_strain = path.strain[low];
  return r;
}

}  // namespace porebox
