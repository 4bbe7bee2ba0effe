#pragma once
// The membrane: a closed ring of boundary beads around the assembly, neighbours
// linked by tension-only distance joints, loaded by follower forces (the paper's
// lateral boundary, docs/model.md). It lies between the assembly and the walls too.
#include <vector>

#include "engine/dem_world.h"
#include "scene/scene.h"

namespace porebox {

struct MembraneRing {
  std::vector<int> beads;          // body ids, counter-clockwise
  double bead_radius = 0;          // m
  double spacing = 0;              // m, centre spacing the ring was built with
  double link_length = 0;          // m, centre spacing at which a link goes taut
  bool empty() const { return beads.empty(); }
};

// Beads of the ring around the rectangle [x0, x1] x [y0, y1] (the space of the
// grains): bead centres on the rectangle offset outwards by one bead radius, with
// quarter-circle corners, evenly spaced, so the beads' inner edges trace the
// rectangle. The N links (taut at spacing s) close the ring; with bead_diameter = 0
// the beads are bead_fraction x s across, so neighbours start with a small gap: the
// ring can shorten (up to 1 - fraction) as the specimen shortens, and cannot lengthen.
MembraneRing build_membrane(DemWorld& world, const Membrane& params, double x0, double y0, double x1,
                            double y1);

double membrane_bead_radius(const Membrane& params, double width, double height);

// The specimen's boundary: the polygon through the beads' inner points
// q_i = x_i - r n_i, n_i the ring's outward unit normal at bead i (normal to
// x_{i+1} - x_{i-1}): the line the beads' inner edges trace. The functions below that
// take `q` want this step's inner points (a step measures them once: measure.h).
void inner_points(const DemWorld& world, const MembraneRing& ring, std::vector<Vec2>& q);

// Follower forces of a cell pressure p acting from outside on the specimen's
// boundary, carried by the beads: each bead gets p times its tributary length of the
// boundary along the inward normal, F_i = p * rot90(q_{i+1} - q_{i-1}) / 2
// (counter-clockwise ring: rot90 points in). The boundary, not the line through the
// bead centres, so that the grains carry sigma3 and not sigma3 * (1 + 2 r / L): at a
// bead ring around a corner the centre line is longer than the boundary.
// Over a closed ring the forces sum to zero exactly, whatever its shape. Beads between
// the grains and a wall are pressed onto the grains too, as a triaxial cell's
// pressure acts on the top cap: the walls then carry only the deviator,
// sigma1 = p + (wall load) / W.
void apply_confining_pressure(DemWorld& world, const MembraneRing& ring, const std::vector<Vec2>& q, double p);
// The same, measuring the inner points itself (a test or a benchmark outside a step).
void apply_confining_pressure(DemWorld& world, const MembraneRing& ring, double p);
// The same with a pressure per bead (the cell pressure less the pore pressure next
// to it), Pa.
void apply_membrane_pressures(DemWorld& world, const MembraneRing& ring, const std::vector<Vec2>& q,
                              const std::vector<double>& p);

// An extra pressure dp (Pa; negative: a pull) on the beads between the grains and the
// platens only, the ends of the ring (those whose boundary runs within 45 degrees of
// horizontal), as a triaxial piston pulling on the top cap lowers the axial stress
// below the cell pressure: a cyclic test's extension, which the platens cannot pull
// themselves. Returns the extra force's vertical resultant on the upper end, N per
// metre (negative: downward, into the specimen).
double apply_end_cap_pressure(DemWorld& world, const MembraneRing& ring, const std::vector<Vec2>& q, double dp,
                              double y_mid);

// The specimen's area: the polygon through the bead centres less the beads' inner
// halves, A = A_centres - N pi r^2 / 2, m^2 (as the model suggests). The one definition
// of the specimen's area, used for void ratio, width, volumetric strain and, cell by
// cell, by the pore grid. It counts the water between the beads, which belongs to
// the specimen, and stays well defined when the beads zig-zag into the grains' dips.
double enclosed_area(const DemWorld& world, const MembraneRing& ring);

// Area of the polygon through the inner points (where the cell pressure acts), m^2:
// the region over which the grains' contact stress is averaged (Love-Weber).
double boundary_area(const DemWorld& world, const MembraneRing& ring);

// Horizontal extent of the beads' inner edges: [min x + r, max x - r], m.
void lateral_extent(const DemWorld& world, const MembraneRing& ring, double& x_min, double& x_max);

}  // namespace porebox
