#include "observe/critical_state_line.h"

#include <cmath>

#include "base/angles.h"

namespace porebox {

double CriticalStateLine::e_at(double p) const { return line.a + line.b * std::log(p / kCriticalStateReferenceStress); }

CriticalStateLine fit_critical_state_line(const std::vector<EndState>& states) {
  std::vector<double> lnp, e, p, q;
  for (const EndState& s : states) {
    lnp.push_back(std::log(s.p / kCriticalStateReferenceStress));
    e.push_back(s.e);
    p.push_back(s.p);
    q.push_back(s.q);
  }
  return {fit_line(lnp, e), fit_through_origin(p, q)};
}

double critical_friction_angle_deg(double M) { return degrees_of_sin(0.5 * M); }

LineFit stress_dilatancy_fit(const std::vector<double>& psi_max_deg, const std::vector<double>& sin_phi_peak,
                             double phi_cs_deg) {
  std::vector<double> x, y;
  for (std::size_t i = 0; i < psi_max_deg.size() && i < sin_phi_peak.size(); ++i)
    if (std::isfinite(psi_max_deg[i]) && std::isfinite(sin_phi_peak[i]))
      x.push_back(psi_max_deg[i]), y.push_back(degrees_of_sin(sin_phi_peak[i]) - phi_cs_deg);
  return fit_line(x, y);
}

}  // namespace porebox
