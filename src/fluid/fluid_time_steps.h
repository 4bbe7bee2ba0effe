#pragma once
// The pore fluid's own bounds on the explicit step, s: what the overlay adds to the
// stiffness the bodies see (sim/time_step.h combines them with the contacts').
// B is the stiffest mixture modulus the cells reach (eq 4), dx, dy a cell's size, m.
#include <algorithm>
#include <cmath>

namespace porebox {

// A cell's beads moving out by d change its volume by (dy/s) s d: its pressure by
// B dy d / V, pushing each bead back with that times s. For an edge cell (about half
// inside the specimen, V = dx dy / 2) each bead sits on a spring of k_f = 2 B s / dx.
// The mode is a collective one already, so the limit is half its critical step:
//   dt_f = 0.5 * 2 sqrt(m_bead / (kn + k_f)).
// m_bead: kg per metre; kn_bead: its contact stiffness, N/m; spacing s, m.
inline double bead_fluid_time_step(double m_bead, double kn_bead, double B, double spacing, double dx) {
  const double k_f = 2.0 * B * spacing / dx;
  return std::sqrt(m_bead / (kn_bead + k_f));
}

// A grain of radius r straddling a cell face, moved by d across it, moves up to 2 r d
// of pore area from one cell to the other: each cell's pressure changes by B 2 r d / V
// (eq 6, V = dx dy) and the pressure gradient at the grain by up to 2 B 2 r d / (V dx);
// buoyancy (eq 18) on its area pi r^2 is then a spring k_g = 4 pi B r^3 / (dx^2 dy) on
// m = rho pi r^2, critical step 2 sqrt(m / k_g) = sqrt(rho dx^2 dy / (B r)), for the
// largest grain and, as for the beads, half of it for the collective modes of a cell's
// grains. It matters for cells smaller than the grains: at 0.5 mm cells it is 5e-8 s.
inline double grain_fluid_time_step(double density, double B, double dx, double dy, double r) {
  return 0.5 * std::sqrt(density * dx * dx * dy / (B * r));
}

// Whether the cells drain within a step of dt (diffusion number cv dt / dx^2 above
// 1/2, cv = k B / gamma_w): they then no longer hold the pressure as a spring, the
// grains feel only the last step's increment, a force on their last displacement. For
// m x'' = -k (x_n - x_(n-1)) the explicit step is stable for dt^2 k / m <= 2, against
// 4 for the spring: both fluid bounds shrink by sqrt(2). That holds for the increment
// added after the flow (eq 15). Taken as the flow solve's source (fluid.increment =
// in_solve), a cell's response to its last displacement is du / (1 + theta lambda),
// lambda = dt B T / V its drainage in a step, and for one bead on one cell the step's
// amplification stays within 1 up to the undrained spring's limit at every lambda
// (docs/stability.md): the bounds stay the spring's.
// k: permeability, m/s; unit_weight gamma_w, N/m^3.
inline bool drains_within_step(double k, double B, double unit_weight, double dt, double dx, double dy) {
  const double cv = k * B / unit_weight;
  return cv * dt / (std::min(dx, dy) * std::min(dx, dy)) > 0.5;
}

// The paper's fixed-point iteration contracts by alpha (B dt / V) sum of 2 T per
// iteration (pressure_solver.h); it converges for dt below the step where that is 1.
inline double fixed_point_time_step(double k, double unit_weight, double alpha, double B, double dx, double dy) {
  const double T = k / unit_weight * (dy / dx + dx / dy);  // a face each way
  return 1.0 / (alpha * B / (dx * dy) * 2.0 * 2.0 * T);
}

}  // namespace porebox
