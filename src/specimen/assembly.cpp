#include "specimen/assembly.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "scene/scene_load.h"
#include "base/constants.h"

namespace porebox {

namespace {

PairLaw pair_law(const ContactMaterial& m, double dashpot) { return {m.kn, m.ks, m.friction, dashpot}; }
}  // namespace

void configure_laws(DemWorld& world, const Scene& scene, double grain_friction) {
  const double beta = scene.damping.normal_viscous;
  ContactMaterial g = scene.grains.contact;
  g.friction = grain_friction;
  world.set_law(Kind::grain, Kind::grain, pair_law(g, beta));
  // The generation box uses the wall law too; without a `walls` component, Table 4's.
  const ContactMaterial wall = scene.walls ? scene.walls->contact : Walls{}.contact;
  world.set_law(Kind::wall, Kind::grain, pair_law(wall, beta));
  world.set_law(Kind::wall, Kind::bead, pair_law(wall, beta));
  const ContactMaterial bead = scene.membrane ? scene.membrane->contact : Membrane{}.contact;
  world.set_law(Kind::bead, Kind::grain, pair_law(bead, beta));
  world.set_law(Kind::bead, Kind::bead, pair_law(bead, beta));
  world.set_local_damping(scene.damping.local);
  const Membrane m = scene.membrane ? *scene.membrane : Membrane{};
  world.set_link_iterations(m.link_velocity_iterations, m.link_position_iterations);
  world.set_beads_rotate(m.beads_rotate);
}

StableTimeSteps stable_time_steps(const Scene& scene) {
  StableTimeSteps out;
  const Grains& g = scene.grains;
  double m_min = g.density * kPi * 0.25 * g.diameter_min * g.diameter_min;
  double kn = g.contact.kn, ks = g.contact.ks;
  const ContactMaterial wall = scene.walls ? scene.walls->contact : Walls{}.contact;
  kn = std::max(kn, wall.kn);
  ks = std::max(ks, wall.ks);
  // The smallest box the grains could fill (void ratio of the densest disk packing),
  // so the bounds below hold for any specimen they make.
  const double a = g.diameter_min, b = g.diameter_max;
  const double mean_d2 = g.distribution == Distribution::uniform_area ? a * b : (a * a + a * b + b * b) / 3.0;
  const double area = g.count * kPi * 0.25 * mean_d2 * (1.0 + kHexagonalVoidRatio);
  const double w = std::sqrt(area / scene.generation.aspect_ratio), h = w * scene.generation.aspect_ratio;
  double m_bead = INFINITY, spacing = 0;
  if (scene.membrane) {
    const double rb = membrane_bead_radius(*scene.membrane, w, h) * 0.97;  // equal-chord spacing is a bit shorter
    m_bead = scene.membrane->density * kPi * rb * rb;
    spacing = 2.0 * rb / scene.membrane->bead_fraction;
    m_min = std::min(m_min, m_bead);
    kn = std::max(kn, scene.membrane->contact.kn);
    ks = std::max(ks, scene.membrane->contact.ks);
  }
  out.contact = critical_time_step(m_min, kn, ks);
  if (scene.fluid && scene.membrane) {
    // A cell's beads moving out by d change its volume by (dy/s) s d: its pressure by
    // B dy d / V, pushing each bead back with that times s. For an edge cell (about
    // half inside the specimen, V = dx dy / 2) each bead sits on a spring of
    // k_f = 2 B s / dx, B the stiffest mixture modulus (porosity 0.1). The mode is a
    // collective one already, so the limit is half its critical step:
    // dt_f = 0.5 * 2 sqrt(m_bead / (kn + k_f)).
    const Fluid& f = *scene.fluid;
    const double n = 0.1;
    const double B = 1.0 / (n / f.water_bulk_modulus + (1.0 - n) / g.bulk_modulus);
    const double dx = w / f.cells_x;
    const double k_f = 2.0 * B * spacing / dx;
    out.fluid = std::sqrt(m_bead / (scene.membrane->contact.kn + k_f));
  }
  if (scene.fluid) {
    // A grain of radius r straddling a cell face, moved by d across it, moves up to
    // 2 r d of pore area from one cell to the other: each cell's pressure changes by
    // B 2 r d / V (eq 6, V = dx dy) and the pressure gradient at the grain by up to
    // 2 B 2 r d / (V dx); buoyancy (eq 18) on its area pi r^2 is then a spring
    //   k_g = 4 pi B r^3 / (dx^2 dy)  on  m = rho pi r^2,
    // critical step 2 sqrt(m / k_g) = sqrt(rho dx^2 dy / (B r)), for the largest grain
    // and, as for the beads, half of it for the collective modes of a cell's grains.
    // It matters for cells smaller than the grains: at 0.5 mm cells it is 5e-8 s.
    const Fluid& f = *scene.fluid;
    const double n = 0.1;
    const double B = 1.0 / (n / f.water_bulk_modulus + (1.0 - n) / g.bulk_modulus);
    const double dx = w / f.cells_x, dy = h / f.cells_y, r = 0.5 * g.diameter_max;
    out.grains_fluid = 0.5 * std::sqrt(g.density * dx * dx * dy / (B * r));
    // Cells that drain within a step (diffusion number cv dt / dx^2 above 1/2, cv =
    // k B / gamma_w) no longer hold the pressure as a spring: the grains feel only
    // the last step's increment, a force on their last displacement. For
    // m x'' = -k (x_n - x_(n-1)) the explicit step is stable for dt^2 k / m <= 2,
    // against 4 for the spring: both fluid bounds shrink by sqrt(2).
    const double dt = std::min(out.fluid, out.grains_fluid);
    const double k = permeability_used(scene);
    const double cv = k * B / f.unit_weight;
    if (cv * dt / (std::min(dx, dy) * std::min(dx, dy)) > 0.5) {
      out.fluid /= std::sqrt(2.0);
      out.grains_fluid /= std::sqrt(2.0);
    }
    // The paper's fixed-point iteration contracts by alpha (B dt / V) sum of 2 T per
    // iteration (pressure_solver.h); it converges for dt below the step where that is 1.
    if (f.solver == SolverMethod::fixed_point) {
      const double T = k / f.unit_weight * (dy / dx + dx / dy);  // a face each way
      out.fixed_point = 1.0 / (f.alpha * B / (dx * dy) * 2.0 * 2.0 * T);
    }
  }
  return out;
}


double choose_time_step(const Scene& scene, const std::string& file) {
  const StableTimeSteps st = stable_time_steps(scene);
  if (scene.time.dt > 0) {
    if (scene.time.dt > st.limit()) {
      std::string each = "contact springs on the lightest disk " + format_number(st.contact) + " s";
      if (std::isfinite(st.fluid)) each += ", membrane beads on the pore fluid " + format_number(st.fluid) + " s";
      if (std::isfinite(st.grains_fluid)) each += ", grains on the pore fluid " + format_number(st.grains_fluid) + " s";
      if (std::isfinite(st.fixed_point)) each += ", fixed-point convergence " + format_number(st.fixed_point) + " s";
      throw SceneError(file, "/time/dt",
                       "a time step below the stable one of the " + std::string(st.limited_by()) + " (" +
                           format_number(st.limit()) + " s; " + each + ")",
                       format_number(scene.time.dt));
    }
    return scene.time.dt;
  }
  // The safety factor covers a contact spring's neighbours; the fluid bound already
  // carries its own factor.
  return std::min(scene.time.safety * st.contact, st.fluid_limit());
}

SpecimenState capture(const Assembly& a) {
  const DemWorld& w = *a.world;
  SpecimenState s;
  std::vector<int> index(w.size(), -1);
  for (int id = 0; id < w.size(); ++id) {
    if (!w.alive(id)) continue;
    index[id] = int(s.bodies.size());
    BodyState b;
    b.kind = w.kind(id);
    const Vec2 p = w.position(id), v = w.velocity(id);
    b.x = p.x;
    b.y = p.y;
    b.angle = w.angle(id);
    b.vx = v.x;
    b.vy = v.y;
    b.w = w.spin(id);
    b.radius = w.radius(id);
    b.mass = w.mass(id);
    b.inertia = w.inertia(id);
    b.density = w.density(id);
    if (b.kind == Kind::wall) {
      b.nx = w.wall_normal(id).x;
      b.ny = w.wall_normal(id).y;
      b.half_length = w.wall_half_length(id);
    }
    s.bodies.push_back(b);
  }
  for (int id : a.grains) s.grains.push_back(index[id]);
  for (int id : a.ring.beads) s.beads.push_back(index[id]);
  s.bead_radius = a.ring.bead_radius;
  s.spacing = a.ring.spacing;
  s.link_length = a.ring.link_length;
  s.bottom = a.bottom >= 0 ? index[a.bottom] : -1;
  s.top = a.top >= 0 ? index[a.top] : -1;
  // Contact histories in a canonical order (by body pair), not Box2D's list order.
  for (const auto& h : w.histories()) {
    if (h.shear == 0.0 || index[h.a] < 0 || index[h.b] < 0) continue;
    s.history.push_back({index[h.a], index[h.b], h.shear});
  }
  std::sort(s.history.begin(), s.history.end(), [](const ContactHistory& x, const ContactHistory& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  return s;
}

Assembly build(const SpecimenState& s, const Scene& scene, double grain_friction, double dt) {
  Assembly a;
  a.world = std::make_unique<DemWorld>(scene.gravity[0], scene.gravity[1]);
  DemWorld& w = *a.world;
  configure_laws(w, scene, grain_friction);
  for (const BodyState& b : s.bodies) {
    int id;
    if (b.kind == Kind::wall) {
      id = w.add_wall(b.x, b.y, b.nx, b.ny, b.half_length);
      w.set_wall_velocity(id, b.vx, b.vy);
    } else {
      id = w.add_disk(b.kind, b.x, b.y, b.radius, b.density);
      w.set_mass(id, b.mass, b.inertia);
      w.set_position(id, b.x, b.y, b.angle);
      w.set_velocity(id, b.vx, b.vy, b.w);
    }
    (void)id;
  }
  a.grains = s.grains;
  a.ring.beads = s.beads;
  a.ring.bead_radius = s.bead_radius;
  a.ring.spacing = s.spacing;
  a.ring.link_length = s.link_length;
  const int n = int(s.beads.size());
  for (int i = 0; i < n; ++i) w.link(s.beads[i], s.beads[(i + 1) % n], s.link_length);
  a.bottom = s.bottom;
  a.top = s.top;
  a.dt = dt;
  w.refresh_pairs();
  std::map<std::pair<int, int>, double> saved;
  for (const auto& h : s.history) saved[{h.a, h.b}] = h.shear;
  w.restore_histories([&](int i, int j) {
    auto it = saved.find({std::min(i, j), std::max(i, j)});
    return it == saved.end() ? 0.0 : it->second;
  });
  return a;
}

}  // namespace porebox
