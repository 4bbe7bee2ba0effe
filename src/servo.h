#pragma once
// Stress servo of a rigid wall (PFC's): the wall moves so that, with the stiffness
// of the contacts it has, the next step removes `relax` of the stress error:
//   v = relax * (sigma_target - sigma) * L / (kn * N_c * dt),
// L the loaded length of the wall, N_c its contacts (1 when it has none), clamped to
// max_speed. v > 0 moves the wall along its normal, into the specimen.
#include <algorithm>

namespace porebox {

struct WallServo {
  double relax = 0.5;      // fraction of the stress error removed per step, -
  double kn = 1e8;         // contact stiffness of the wall, N/m
  double max_speed = 0.1;  // m/s

  double speed(double stress_error, double length, int contacts, double dt) const {
    const double v = relax * stress_error * length / (kn * std::max(contacts, 1) * dt);
    return std::clamp(v, -max_speed, max_speed);
  }
};

}  // namespace porebox
