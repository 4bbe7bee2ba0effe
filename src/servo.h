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

// Constant-volume servo (spec, test 8): the membrane pressure p is adjusted so the
// specimen area stays at A0. An integral controller: per step
//   p <- max(0, p + (dt / tau) K (A - A0) / A0),
// K an estimate of the skeleton's bulk modulus (how much pressure a unit area strain
// takes) and tau the time over which an area error is worked off (many steps, so the
// specimen's response keeps up and the loop does not ring).
struct AreaServo {
  double stiffness = 5e7;   // K, Pa
  double time_constant = 1e-3;  // tau, s

  double update(double p, double area, double area0, double dt) const {
    return std::max(0.0, p + dt / time_constant * stiffness * (area - area0) / area0);
  }
};

}  // namespace porebox
