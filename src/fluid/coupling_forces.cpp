#include "fluid/coupling_forces.h"

#include <algorithm>
#include <cmath>

namespace porebox {

void pressure_gradient(const PoreGrid& grid, const std::vector<double>& u, std::vector<double>& gx,
                       std::vector<double>& gy) {
  const int nx = grid.nx(), ny = grid.ny();
  gx.assign(nx * ny, 0.0);
  gy.assign(nx * ny, 0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int c = j * nx + i;
      if (nx > 1) {
        const int l = i > 0 ? c - 1 : c, r = i < nx - 1 ? c + 1 : c;
        gx[c] = (u[r] - u[l]) / (double(r - l) * grid.dx());
      }
      if (ny > 1) {
        const int b = j > 0 ? c - nx : c, t = j < ny - 1 ? c + nx : c;
        gy[c] = (u[t] - u[b]) / (double((t - b) / nx) * grid.dy());
      }
    }
}

void ergun_drag(double n, double d50, double viscosity, double density, double wx, double wy, double& fx,
                double& fy) {
  const double w = std::sqrt(wx * wx + wy * wy);
  const double coeff = (1.0 - n) * (150.0 * viscosity * (1.0 - n) / (n * d50 * d50) + 1.75 * density * w / d50);
  fx = coeff * wx;
  fy = coeff * wy;
}

void grain_coupling_forces(const PoreGrid& grid, const std::vector<double>& gx, const std::vector<double>& gy,
                           const std::vector<double>& flow_gx, const std::vector<double>& flow_gy,
                           const std::vector<double>& conductivity, const CouplingParams& p,
                           std::vector<double>& fx, std::vector<double>& fy, std::vector<double>* scratch) {
  const int cells = grid.cells();
  // Force per unit solid area of each cell, drag f_d V / A_solid less buoyancy grad(u):
  // one multiply-add per grain piece.
  std::vector<double> local;
  std::vector<double>& per_area = scratch ? *scratch : local;
  per_area.assign(2 * std::size_t(cells), 0.0);
  double* dx = per_area.data();
  double* dy = dx + cells;
  if (p.drag) {
    for (int c = 0; c < cells; ++c) {
      const double n = std::clamp(grid.porosity(c), 1e-3, 1.0 - 1e-3);
      if (grid.solid(c) <= 0) continue;
      const double wx = -conductivity[c] * flow_gx[c] / (n * p.unit_weight);
      const double wy = -conductivity[c] * flow_gy[c] / (n * p.unit_weight);
      double fdx, fdy;
      if (p.seepage) {
        // The fluid's momentum balance without inertia, n grad(ubar) + f_d = 0 (Darcy's
        // law): the drag is the seepage force, whatever Ergun says at this k; with
        // buoyancy and the membrane push the fluid's forces on the solid cancel.
        fdx = -n * flow_gx[c];
        fdy = -n * flow_gy[c];
      } else {
        ergun_drag(n, p.d50, p.viscosity, p.density, wx, wy, fdx, fdy);
      }
      // The drag cannot exceed what drives the flow: in steady seepage the fluid's
      // momentum balance is n grad u + f_d = 0 (fluid inertia neglected). Ergun with
      // the permeability of eq (13) stays far below that for these grains at the
      // paper's k (2e-4 of it); it would exceed it where the two disagree: at a k
      // far above the grains' own (k = 1 m/s: 20x), and in cells a grain all but
      // fills or all but misses, where porosity is outside Ergun's range.
      const double cap = n * std::sqrt(flow_gx[c] * flow_gx[c] + flow_gy[c] * flow_gy[c]), fd = std::sqrt(fdx * fdx + fdy * fdy);
      if (fd > cap) {
        fdx *= cap / fd;
        fdy *= cap / fd;
      }
      dx[c] = fdx * grid.volume(c) / grid.solid(c);
      dy[c] = fdy * grid.volume(c) / grid.solid(c);
    }
  }
  if (p.buoyancy)
    for (int c = 0; c < cells; ++c) {
      dx[c] -= gx[c];
      dy[c] -= gy[c];
    }
  // Each grain's sum in registers, added to fx[g] once (the same additions in the same
  // order as adding piece by piece to fx[g]).
  const int grains = int(fx.size());
  const GrainPiece* pieces = grid.pieces().data();
  for (int g = 0, k = grid.first(0); g < grains; ++g) {
    double sx = 0.0, sy = 0.0;
    for (const int end = grid.first(g + 1); k < end; ++k) {
      sx += dx[pieces[k].cell] * pieces[k].area;
      sy += dy[pieces[k].cell] * pieces[k].area;
    }
    fx[g] += sx;
    fy[g] += sy;
  }
}

}  // namespace porebox
