#include "sim/fluid_coupling.h"

#include <algorithm>
#include <cmath>

namespace porebox {

double median_diameter(const Assembly& a) {
  std::vector<double> d;
  for (int id : a.grains) d.push_back(2.0 * a.world->radius(id));
  std::sort(d.begin(), d.end());
  return d.empty() ? 0.0 : d[d.size() / 2];
}

void FluidCoupling::step(const Assembly& a, const std::vector<Vec2>& inner) {
  const DemWorld& w = *a.world;
  grains.resize(a.grains.size());
  for (std::size_t g = 0; g < a.grains.size(); ++g) {
    const int id = a.grains[g];
    const Vec2 p = w.position(id), v = w.velocity(id);
    grains[g] = {p.x, p.y, v.x, v.y, w.radius(id)};
  }
  // The grid spans the bead disks: laterally the ring's extent, vertically the walls.
  const std::size_t nb = a.ring.beads.size();
  const double rb = a.ring.bead_radius;
  boundary.resize(nb);
  double x0 = INFINITY, x1 = -INFINITY;
  for (std::size_t i = 0; i < nb; ++i) {
    const Vec2 p = w.position(a.ring.beads[i]);
    boundary[i] = {p.x, p.y};
    x0 = std::min(x0, p.x - rb);
    x1 = std::max(x1, p.x + rb);
  }
  const double y0 = w.position(a.bottom).y, y1 = w.position(a.top).y;
  fluid->step(boundary, rb, x0, y0, x1, y1, grains, a.dt);
  // With the seepage drag the pressure is taken where it acts, at the boundary (the
  // beads' inner points), extended by the cell's gradient: the fluid's forces on the
  // solid then cancel. With the paper's Ergun drag, the bead's cell value (the paper's).
  bead_pore_pressure.resize(nb);
  if (fluid->seepage_drag()) {
    for (std::size_t i = 0; i < nb; ++i) bead_pore_pressure[i] = fluid->pressure_extended_to(inner[i].x, inner[i].y);
  } else {
    for (std::size_t i = 0; i < nb; ++i) bead_pore_pressure[i] = fluid->pressure_at(boundary[i].x, boundary[i].y);
  }
}

void FluidCoupling::add_to_grains(Assembly& a) const {
  for (std::size_t g = 0; g < a.grains.size(); ++g)
    a.world->add_force(a.grains[g], fluid->grain_fx()[g], fluid->grain_fy()[g]);
}

FluidCoupling::Forces FluidCoupling::forces_on_solid(const Assembly& a, const std::vector<Vec2>& inner,
                                                     const std::vector<double>& bead_load, double cell_pressure) const {
  Forces f;
  for (std::size_t g = 0; g < a.grains.size(); ++g) {
    f.grains_x += fluid->grain_fx()[g];
    f.grains_y += fluid->grain_fy()[g];
  }
  const std::size_t nb = bead_load.size();
  for (std::size_t i = 0; i < nb; ++i) {
    const double u = cell_pressure - bead_load[i];
    const Vec2 chord = inner[(i + 1) % nb] - inner[(i + nb - 1) % nb];
    f.membrane_x += 0.5 * u * chord.y;
    f.membrane_y -= 0.5 * u * chord.x;
  }
  return f;
}

}  // namespace porebox
