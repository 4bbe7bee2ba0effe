#pragma once
// The critical state of a monotonic shear, found in its rows: the state at which the
// specimen deforms at constant stresses and volume (Roscoe, Schofield & Wroth 1958).
// A window of axial strain [b - W, b] is steady when the least-squares slopes over it
// satisfy |dq/deps1| <= r_s p, |dp'/deps1| <= r_s p and |de/deps1| <= r_e (scene:
// shear.critical_state), p the window's mean p' or the stresses' noise floor p_floor,
// whichever is larger (a flowing loose specimen's p' of a few kPa is steady to within
// the noise, not to within itself). The critical state is reached when
// the last window of the test is steady; its window runs from the start of the earliest
// window of the unbroken run of steady windows (ends W/10 apart) that reaches the end,
// to the end. Not reached, the window is the last one: the test's end state.
#include <vector>

#include "scene/scene.h"

namespace porebox {

// A monotonic shear's rows as the criterion reads them.
struct StatePath {
  std::vector<double> strain;  // -, axial strain, rising
  std::vector<double> q;       // Pa, deviator
  std::vector<double> p;       // Pa, p' = (sigma1' + sigma3') / 2
  std::vector<double> e;       // -, void ratio
};

struct CriticalStateWindow {
  bool reached = false;
  double from = 0, to = 0;  // -, axial strain (both NaN: the test is shorter than a window)
};

// Whether [b - W, b] is steady by the criterion (false with fewer than 3 rows in it).
bool steady_window(const StatePath& path, double b, const CriticalStateCriterion& c, double p_floor);
CriticalStateWindow find_critical_state(const StatePath& path, const CriticalStateCriterion& c, double p_floor);

}  // namespace porebox
