#include "sim/part.h"

#include "sim/fluid_coupling.h"

namespace porebox {

const PoreFluid* pore_fluid(const StepContext& ctx) { return ctx.fluid ? ctx.fluid->fluid.get() : nullptr; }

double mean_pore_pressure(const StepContext& ctx) {
  return ctx.fluid ? ctx.fluid->fluid->mean_pressure() : ctx.sigma3 - ctx.cell_pressure;
}

}  // namespace porebox
