#include "sim/membrane_load.h"

#include "sim/fluid_coupling.h"

namespace porebox {

void MembraneLoad::on_boundary(StepContext& ctx) {
  Assembly& a = ctx.a;
  if (a.ring.empty()) return;
  if (!ctx.fluid) {
    apply_confining_pressure(*a.world, a.ring, ctx.m.boundary, ctx.cell_pressure);
    return;
  }
  const std::vector<double>& u = ctx.fluid->bead_pore_pressure;
  load_.resize(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) load_[i] = ctx.cell_pressure - u[i];
  apply_membrane_pressures(*a.world, a.ring, ctx.m.boundary, load_);
  ctx.bead_load = &load_;
}

}  // namespace porebox
