#pragma once
// Forces of the pore fluid on the grains (the paper's eqs 1, 2, 18-20), per cell of the
// pore grid, shared among the grains by their solid area in the cell.
#include <vector>

#include "fluid/pore_grid.h"

namespace porebox {

// grad u per cell by central differences between neighbouring cell centres,
// one-sided at the edges of the grid (eqs 18, 19), Pa/m.
void pressure_gradient(const PoreGrid& grid, const std::vector<double>& u, std::vector<double>& gx,
                       std::vector<double>& gy);

// Ergun drag per unit volume of the cell (eq 20), N/m^3, along w = v_f - v_p:
//   f_d = (1 - n) [150 mu (1 - n) / (n d50^2) + 1.75 rho |w| / d50] w.
void ergun_drag(double n, double d50, double viscosity, double density, double wx, double wy, double& fx,
                double& fy);

struct CouplingParams {
  double viscosity = 1e-3, density = 1000, unit_weight = 9810, d50 = 4.59e-3;
  bool buoyancy = true, drag = true;
  bool seepage = false;  // drag = -n grad(ubar) (the fluid's balance) instead of Ergun's
};

// Forces on each grain: buoyancy -grad(u) A_piece (gx, gy: the gradient of the
// pressure at the end of the step) and the cell's drag shared by solid area. The
// relative fluid velocity of each cell comes from Darcy (eqs 1, 2),
// n (v_f - v_p) = -(k / gamma_w) grad u, on the gradient the flow solve moved fluid
// with (flow_gx, flow_gy: of ubar, eq 14), so the drag is that of the flux that
// flowed. (The pressure increment of eq 6 is added after the solve and has not driven
// any flow yet; at high k it would imply flows of km/s that no step carries.)
// Adds into fx, fy (one per grain). `scratch` (2 per cell), if given, is reused: the
// step allocates nothing.
void grain_coupling_forces(const PoreGrid& grid, const std::vector<double>& gx, const std::vector<double>& gy,
                           const std::vector<double>& flow_gx, const std::vector<double>& flow_gy,
                           const std::vector<double>& conductivity, const CouplingParams& p,
                           std::vector<double>& fx, std::vector<double>& fy, std::vector<double>* scratch = nullptr);

}  // namespace porebox
