#pragma once
// The dilatancy of a shear in plane strain, from its void ratio: the volumetric strain
// eps_v = (e0 - e) / (1 + e0) (contraction positive, the solid's area constant), the
// dilatancy rate d = -deps_v/deps1 = (de/deps1) / (1 + e0), and the dilatancy angle
// sin psi = -deps_v / dgamma = d / (2 + d), with dgamma = deps1 - deps3 and
// deps_v = deps1 + deps3 (Bolton 1986 in plane strain). Rates are least-squares slopes
// over kDilatancyWindow of axial strain centred on each row.
#include <cmath>
#include <vector>

namespace porebox {

constexpr double kDilatancyWindow = 0.01;  // -, axial strain: wide enough that e's noise averages out

struct Dilatancy {
  double rate_max = NAN;       // -, the largest -deps_v/deps1
  double angle_max_deg = NAN;  // deg, psi at it
  double strain_at_max = NAN;  // -, axial strain there
};

Dilatancy dilatancy(const std::vector<double>& strain, const std::vector<double>& e);

}  // namespace porebox
