#pragma once
// The fluid phase of one step, between the engine and the pore fluid: the grains
// and the membrane handed to the overlay as plain data, its forces handed back to
// the grains, and the pore pressure next to each bead, which the membrane's load
// (sim/membrane_load.h) takes from the cell pressure.
#include <memory>
#include <vector>

#include "fluid/pore_fluid.h"
#include "specimen/assembly.h"

namespace porebox {

struct FluidCoupling {
  std::unique_ptr<PoreFluid> fluid;
  std::vector<GrainView> grains;
  std::vector<Point> boundary;         // bead centres
  std::vector<double> bead_pore_pressure;  // Pa, u next to each bead this step

  // Grid over the bead disks: laterally the ring's extent, vertically the walls.
  // `inner`: this step's inner points of the membrane (membrane.h). Reads the world's
  // positions and velocities only (it may run beside the contact pass).
  void step(const Assembly& a, const std::vector<Vec2>& inner);
  // The step's buoyancy and drag added to the grains' forces.
  void add_to_grains(Assembly& a) const;

  // The fluid's forces on the solid in the last step, N per metre: summed over the
  // grains (buoyancy and drag), and the pore pressure's push on the membrane: the part
  // of each bead's load `bead_load` (Pa, what the membrane carried) that is not the cell
  // pressure's, which sums to zero over the closed ring. Read between the step's forces
  // and its integration (a series row).
  struct Forces {
    double grains_x = 0, grains_y = 0, membrane_x = 0, membrane_y = 0;
  };
  Forces forces_on_solid(const Assembly& a, const std::vector<Vec2>& inner, const std::vector<double>& bead_load,
                         double cell_pressure) const;
};

// Median grain diameter (eq 20's d50), m.
double median_diameter(const Assembly& a);

}  // namespace porebox
