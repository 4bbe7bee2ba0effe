#pragma once
// The fluid phase of one step, between the engine and the pore fluid: the grains
// and the membrane handed to the overlay as plain data, its forces handed back to
// the bodies, and sigma3 - u applied on each bead (the cell pressure in, the pore
// pressure of the bead's cell out).
#include <memory>
#include <vector>

#include "specimen/assembly.h"
#include "fluid/pore_fluid.h"

namespace porebox {

struct FluidCoupling {
  std::unique_ptr<PoreFluid> fluid;
  std::vector<GrainView> grains;
  std::vector<Point> boundary;  // bead centres
  std::vector<double> bead_pressure;
  double sigma3 = 0;  // Pa, the cell pressure of the last step

  // The fluid's forces on the solid in the last step, N per metre: summed over the
  // grains (buoyancy and drag), and the pore pressure's push on the membrane (the -u part
  // of each bead's load; the cell pressure's part sums to zero over the closed ring).
  // Read between the step's forces and its integration (a series row).
  struct Forces {
    double grains_x = 0, grains_y = 0, membrane_x = 0, membrane_y = 0;
  };
  Forces forces_on_solid(const Assembly& a) const;

  // Grid over the bead disks: laterally the ring's extent, vertically the walls.
  void step(Assembly& a, double sigma3);
};

// Median grain diameter (eq 20's d50), m.
double median_diameter(const Assembly& a);

}  // namespace porebox
