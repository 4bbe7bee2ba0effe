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

// Constant-volume servo (the paper's test 8): the membrane pressure p is adjusted so the
// specimen area stays at A0. A proportional-integral controller in velocity form: per
// step, with the area strain e = (A - A0) / A0,
//   p <- max(0, p + (dt / tau) K e + K (e - e_prev)),
// K an estimate of the skeleton's bulk modulus (how much pressure a unit area strain
// takes) and tau the time over which an area error is worked off (many steps, so the
// specimen's response keeps up). The proportional part K (e - e_prev) answers the area's
// rate at once, which damps the loop; and because the clamp at p = 0 acts on p itself,
// nothing winds up while the membrane cannot pull. An integral alone lets a specimen
// that has liquefied (u = sigma3, p = 0) dilate by several percent before p catches
// up, then overshoot to MPa and crush it.
struct AreaServo {
  double stiffness = 5e7;   // K, Pa
  double time_constant = 1e-3;  // tau, s

  // e_prev: the previous step's area strain, updated.
  double update(double p, double area, double area0, double dt, double& e_prev) const {
    const double e = (area - area0) / area0;
    const double next = std::max(0.0, p + dt / time_constant * stiffness * e + stiffness * (e - e_prev));
    e_prev = e;
    return next;
  }
};

}  // namespace porebox
