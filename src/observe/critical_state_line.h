#pragma once
// The critical state line through the end states of many shears (Schofield & Wroth
// 1968): in the e - ln p' plane e = Gamma - lambda ln(p' / 1 kPa), in the q - p' plane
// q = M p' through the origin, with q = sigma1 - sigma3 and p' = (sigma1' + sigma3') / 2,
// so that M = 2 sin phi'_cs in plane strain. Least squares with the residuals' standard
// errors (base/line_fit.h); the seeds' standard errors are the studies' to add.
#include <vector>

#include "base/line_fit.h"

namespace porebox {

inline constexpr double kCriticalStateReferenceStress = 1e3;  // Pa: the line's p' unit, 1 kPa

// One shear's end state.
struct EndState {
  double p = 0;  // Pa, mean effective stress p'
  double q = 0;  // Pa, deviator sigma1 - sigma3
  double e = 0;  // -, void ratio
};

struct CriticalStateLine {
  LineFit line;  // e = a + b ln(p' / 1 kPa): Gamma = a, lambda = -b
  LineFit m;     // q = M p': M = b
  double gamma() const { return line.a; }
  double lambda() const { return -line.b; }
  double M() const { return m.b; }
  double e_at(double p) const;  // -, the line's void ratio at p' (Pa)
  // -, the state parameter psi = e - e_cs(p') (Been & Jefferies 1985): positive looser
  // than the line (contracts), negative denser (dilates).
  double state_parameter(double e, double p) const { return e - e_at(p); }
};

// Needs 3 end states with two distinct p' for the e line, 2 for M (else NaN).
CriticalStateLine fit_critical_state_line(const std::vector<EndState>& states);

// deg, phi'_cs of M in plane strain: asin(M / 2).
double critical_friction_angle_deg(double M);

// Stress-dilatancy (Bolton 1986): phi'_peak - phi'_cs (deg) against the peak dilatancy
// angle psi_max (deg), a line whose slope is about 0.8 in plane strain. sin_phi_peak
// and psi_max_deg pair by index; pairs with a value not finite are left out.
LineFit stress_dilatancy_fit(const std::vector<double>& psi_max_deg, const std::vector<double>& sin_phi_peak,
                             double phi_cs_deg);

}  // namespace porebox
