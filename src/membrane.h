#pragma once
// The membrane: a closed ring of boundary beads around the assembly, neighbours
// linked by tension-only distance joints, loaded by follower forces (spec:
// "Lateral boundary"). It lies between the assembly and the walls too.
#include <vector>

#include "dem_world.h"
#include "scene.h"

namespace porebox {

struct MembraneRing {
  std::vector<int> beads;          // body ids, counter-clockwise
  double bead_radius = 0;          // m
  double link_length = 0;          // m, centre spacing at which a link goes taut
  bool empty() const { return beads.empty(); }
};

// Beads of the ring around the rectangle [x0, x1] x [y0, y1] (the space of the
// grains): bead centres on the rectangle offset outwards by one bead radius, with
// quarter-circle corners, evenly spaced, so the beads' inner edges trace the
// rectangle. With bead_diameter = 0 the beads just close the ring: for N beads
// and perimeter 2(W + H) + 2 pi r, r = 2(W + H) / (2N - 2 pi).
MembraneRing build_membrane(DemWorld& world, const Membrane& params, double x0, double y0, double x1,
                            double y1);

double membrane_bead_radius(const Membrane& params, double width, double height);

// Follower forces of a cell pressure p acting from outside on every bead: each bead
// gets p times its tributary length along the ring's inward normal,
// F_i = p * rot90(x_{i+1} - x_{i-1}) / 2 (counter-clockwise ring: rot90 points in).
// Over a closed ring they sum to zero exactly, whatever its shape. Beads between
// the grains and a wall are pressed onto the grains too, as a triaxial cell's
// pressure acts on the top cap: the walls then carry only the deviator,
// sigma1 = p + (wall load) / W.
void apply_confining_pressure(DemWorld& world, const MembraneRing& ring, double p);

// Area enclosed by the beads' inner edges: the polygon through the bead centres
// shrunk by one bead radius (Steiner: A - r P + pi r^2), m^2. The one definition of
// the specimen's area used for void ratio, width and volumetric strain.
double enclosed_area(const DemWorld& world, const MembraneRing& ring);

// Horizontal extent of the beads' inner edges: [min x + r, max x - r], m.
void lateral_extent(const DemWorld& world, const MembraneRing& ring, double& x_min, double& x_max);

}  // namespace porebox
