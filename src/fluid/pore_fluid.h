#pragma once
// The pore-pressure overlay of the coupled undrained method, one step at a time:
//   measure     the grid over the specimen: cell volumes, solid areas, porosity n2
//   mechanics   eqs (3)-(6): eps_v = (n1 - n2) / (1 - n2), 1/B = n_av/Bw + (1 - n_av)/Bp,
//               du = eps_v B; eq (13): k = k0 (e / e0)^2 per cell
//   flow        eqs (7)-(14): u* from the implicit theta scheme (pressure_solver.h)
//   total       eq (15): u(t + dt) = u* + du; or, fluid.increment = in_solve, du the
//               flow solve's source and u(t + dt) = u*
//   forces      buoyancy and drag on the grains (coupling_forces.h); the membrane beads
//               read the pressure of their cell (pressure_at) to push outwards.
// Built only when the scene declares `fluid`.
#include <vector>

#include "fluid/coupling_forces.h"
#include "fluid/pore_grid.h"
#include "fluid/pressure_solver.h"
#include "scene/scene.h"

namespace porebox {

// What one step of the pore fluid carries to the next (a checkpoint keeps it).
struct FluidState {
  bool present = false;
  std::vector<double> u, u_star, n1, pore1;
  std::vector<double> factored;  // the pressure matrix whose factors the solver keeps (empty: none)
  bool first = true;
  double max_balance = 0;
  template <class V>
  void fields(V& v) {
    v("present", present);
    v("u", u);
    v("u_star", u_star);
    v("n1", n1);
    v("pore1", pore1);
    v("factored", factored);
    v("first", first);
    v("max_balance", max_balance);
  }
};

class PoreFluid {
 public:
  // e_initial: the specimen's mean void ratio at the start of shearing (eq 13).
  PoreFluid(const Fluid& params, double grain_bulk_modulus, double d50, double e_initial);

  // bead_centres: the membrane (counter-clockwise); bead_radius 0 for a plain polygon.
  void step(const std::vector<Point>& bead_centres, double bead_radius, double x0, double y0, double x1,
            double y1, const std::vector<GrainView>& grains, double dt);

  const std::vector<double>& grain_fx() const { return fx_; }
  const std::vector<double>& grain_fy() const { return fy_; }
  double pressure_at(double x, double y) const { return u_[grid_.cell_at(x, y)]; }
  // The same extended linearly from the cell's centre by the cell's gradient (the one
  // buoyancy uses): exact for a linear field, so the membrane's push at the boundary
  // and the grains' -grad(u) V then sum to zero (fluid.drag_law = seepage). The cell's
  // own value, as above, sits half a cell inside the boundary and under-counts the
  // pressure difference across the specimen by one column in nx (a third at 3 x 6).
  double pressure_extended_to(double x, double y) const {
    const int c = grid_.cell_at(x, y);
    const double xc = grid_.x0() + ((c % grid_.nx()) + 0.5) * grid_.dx();
    const double yc = grid_.y0() + ((c / grid_.nx()) + 0.5) * grid_.dy();
    return u_[c] + gx_[c] * (x - xc) + gy_[c] * (y - yc);
  }
  bool seepage_drag() const { return coupling_.seepage; }
  const std::vector<double>& pressure() const { return u_; }  // per cell, row-major from the bottom, Pa
  const std::vector<double>& porosity() const { return n2_; }  // per cell, this step's, -
  const std::vector<double>& permeability() const { return cells_.conductivity; }  // per cell, eq (13), m/s
  double mean_pressure() const;                                // volume-weighted, Pa
  double balance_error() const { return balance_; }            // |storage - boundary inflow| / pore volume, -
  double max_balance_error() const { return max_balance_; }
  const PoreGrid& grid() const { return grid_; }
  // What one step carries to the next (checkpoint.h).
  FluidState state() const;
  void set_state(const FluidState& s);

 private:
  Fluid params_;
  double bp_, e0_;
  CouplingParams coupling_;
  PoreGrid grid_;
  PressureSolver solver_;
  std::vector<double> per_area_;  // coupling forces per unit solid area, 2 per cell
  FlowCells cells_;
  std::vector<double> u_, u_star_, du_, n1_, pore1_, gx_, gy_, fx_, fy_;
  std::vector<double> ubar_, flow_gx_, flow_gy_;
  // Cut-cell groups (merge_small_cells) and the per-cell and per-group sums of a step.
  void merge_small_cells();
  double cell_increments();
  void solve_flow(double dt);
  std::vector<int> root_, order_, group_size_;
  std::vector<double> n2_, vol_, pore2_, g_vol_, g_pore1_, g_pore2_, g_n1v_;  // theta-weighted pressure of the flow solve and its gradient
  FlowResult flow_;
  bool first_ = true;
  bool conservative_ = true;  // fluid.strain == "pore_volume"
  double balance_ = 0, max_balance_ = 0;
};

}  // namespace porebox
