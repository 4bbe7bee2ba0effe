// Cost of one porebox step on a prepared specimen, and the same packing exported for
// LAMMPS. Used by bench/run.
//   bench_dem SPECIMEN SCENE STEPS REPEATS LAMMPS_DATA_OUT [CASE]
// (CASE: run only that case, e.g. dry_shear, for perf record.)
// Prints one line per case: "case <name> ns_per_particle_step min <x> median <y> dt <s>
// contacts_per_particle <z> load_ns <l>" (l: the median time per particle-step of the
// membrane's load, timed on its own: FluidCoupling::step in the fluid cases, i.e. the
// overlay with the membrane's load, and apply_confining_pressure in the dry ones; the
// overlay's own cost is the difference).
//   bench_dem SPECIMEN SCENE STEPS 1 OUT overlay_state
// The 3 x 6 coupled shear run STEPS steps, then the overlay's input (bead centres, bead
// radius, grid bounds, grains) written to OUT for bench/overlay_ab.
//   bench_dem SPECIMEN SCENE 0 1 - layout_drift
// The dry shear of the specimen to 10% axial strain with its grains laid out along the
// curve once, at the start: each 1% of strain, "layout_drift strain <e> mean_slot_gap
// <g> near_share <s>" (over the touching grain pairs: the mean |slot(a) - slot(b)|, and
// the share within 64 slots, a few cache lines of HotState), which says whether the
// layout decays enough as the grains move to be worth making again during a run.
//   bench_dem SPECIMEN SCENE STEPS REPEATS - scaling [as_generated]
// The dry shear of 1, 12 and 120 copies of the specimen side by side (1.5k, 18k and
// 183k particles): "scaling <particles> ns_per_particle_step min <x> median <y>
// contacts_per_particle <z>". as_generated: the grains of all copies in one random
// order, as generation numbers the grains of a specimen that size, and left in it
// (BodyOrder::as_built) rather than laid out along the curve.
//   bench_dem SPECIMEN SCENE STEPS REPEATS - floor
// The dry shear's contact and damping-and-integration phases beside their floor
// (bench/floor.h) on the same bodies and pairs: floor_contact_ns=, floor_integration_ns=,
// porebox_contact_ns=, porebox_integration_ns=, contact_phase_over_floor=,
// integration_phase_over_floor=; then the floor's contact pass with porebox's choices
// added one by one: floor_rung_records_ns=, floor_rung_fixed_ns=, floor_rung_pairs_ns=.
#include "floor.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "base/parallel.h"
#include "base/random.h"
#include "engine/cost_settings.h"
#include "sim/time_step.h"
#include "sim/fluid_coupling.h"
#include "sim/membrane_load.h"
#include "sim/step.h"
#include "specimen/measure.h"
#include "sim/run_guard.h"
#include "scene/scene_load.h"
#include "specimen/specimen_file.h"

using namespace porebox;

namespace {

struct CaseTime {
  double ns = 0;                    // per particle-step
  double contacts_per_particle = 0;  // touching pairs (walls included) over particles, at the end
  double load_ns = 0;  // per particle-step in the fluid phase and the membrane's load
  StepTimes phases;    // ns per particle-step in each phase of the step
};

// The cell pressure on several rings side by side (the scaling case's copies).
class RingsLoad : public Part {
 public:
  explicit RingsLoad(const std::vector<MembraneRing>& rings) : rings_(rings) {}
  const char* name() const override { return "rings' load"; }
  unsigned hooks() const override { return boundary; }
  void on_boundary(StepContext& ctx) override {
    for (const MembraneRing& ring : rings_) apply_confining_pressure(*ctx.a.world, ring, 100e3);
  }

 private:
  const std::vector<MembraneRing>& rings_;
};

// The bench's stage: the membrane at a cell pressure of 100 kPa, nothing else.
Stage membrane_stage(const char* name, MembraneLoad& membrane) {
  Stage stage;
  stage.name = name;
  stage.parts.push_back(&membrane);
  stage.sigma3 = stage.cell_pressure = 100e3;
  return stage;
}

// The specimen as a case steps it: sheared, the top platen moves at the bench's rate
// (0.5 /s) and grains are damped relative to their neighbours where the scene's shear
// is (as biaxial_test).
Assembly case_assembly(const Scene& scene, const SpecimenState& spec, double dt, bool shear) {
  Assembly a = build(spec, scene, shear_friction(scene), dt);
  if (shear) a.world->set_wall_velocity(a.top, 0, -0.5 * specimen_height(a));
  a.world->set_damping_relative_to_neighbours(shear && scene.damping.shear_frame == ShearFrame::neighbours);
  return a;
}

CaseTime run_case(const Scene& scene, const SpecimenState& spec, double dt, int steps, bool shear, const Fluid* fluid) {
  Assembly a = case_assembly(scene, spec, dt, shear);
  DemWorld& w = *a.world;
  FluidCoupling coupling;
  if (fluid) coupling.fluid = std::make_unique<PoreFluid>(*fluid, scene.grains.bulk_modulus, median_diameter(a), void_ratio(a));
  int bodies = 0;
  for (int id = 0; id < w.size(); ++id) bodies += w.alive(id) && w.kind(id) != Kind::wall;
  // The shear's phases at 100 kPa; timed on a stable run only (the guards every 100
  // steps): at a step above the case's own stable one the grains fly apart and the
  // broad phase's pair search is what gets timed.
  StepTimes times;
  MembraneLoad membrane;
  Stage stage = membrane_stage("bench", membrane);
  stage.times = &times;
  stage.fluid = fluid ? &coupling : nullptr;
  StepContext ctx(a);
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  for (int s = 0; s < steps; ++s) step(stage, ctx, s + 1 == steps);  // records as the shear loop (and the count at the end)
  const double secs = std::chrono::duration<double>(Clock::now() - t0).count();
  const double per = 1e9 / (double(steps) * bodies);
  CaseTime c{per * secs, double(w.contacts().size()) / bodies, per * (times.fluid_forces + times.boundary_loads), times};
  StepTimes::fields(c.phases, [per](const char*, double& t) { t *= per; });
  return c;
}

// The dry shear's contact and integration phases against their floor (bench/floor.h),
// on the same bodies and pairs, in one run.
void floor_case(const Scene& scene, const SpecimenState& spec, double dt, int steps, int repeats) {
  std::vector<CaseTime> runs;
  for (int r = 0; r < repeats; ++r) runs.push_back(run_case(scene, spec, dt, steps, true, nullptr));
  std::sort(runs.begin(), runs.end(), [](const CaseTime& x, const CaseTime& y) { return x.ns < y.ns; });
  const StepTimes& p = runs.front().phases;
  Assembly a = case_assembly(scene, spec, dt, true);
  MembraneLoad membrane;
  const Stage stage = membrane_stage("bench floor", membrane);
  StepContext ctx(a);
  step(stage, ctx);  // Box2D's pairs found
  const FloorTimes f = measure_floor(a, scene.damping.local, dt, steps, repeats, [&] { step(stage, ctx); });
  std::printf("floor_contact_ns=%.1f floor_integration_ns=%.1f porebox_contact_ns=%.1f "
              "porebox_integration_ns=%.1f contact_phase_over_floor=%.2f integration_phase_over_floor=%.2f\n",
              f.contact_ns, f.integration_ns, p.contact_forces, p.damping_and_integration,
              p.contact_forces / f.contact_ns, p.damping_and_integration / f.integration_ns);
  std::printf("floor_rung_records_ns=%.1f floor_rung_fixed_ns=%.1f floor_rung_pairs_ns=%.1f\n", f.records_ns,
              f.fixed_ns, f.pairs_ns);
}

void layout_drift(const Scene& scene, const SpecimenState& spec, double dt) {
  Assembly a = build(spec, scene, shear_friction(scene), dt);
  DemWorld& w = *a.world;
  const double h0 = specimen_height(a), rate = 0.5;  // 1/s, the bench's shear rate
  w.set_wall_velocity(a.top, 0, -rate * h0);
  w.set_damping_relative_to_neighbours(scene.damping.shear_frame == ShearFrame::neighbours);
  MembraneLoad membrane;
  const Stage stage = membrane_stage("bench layout drift", membrane);
  StepContext ctx(a);
  const long long per_percent = (long long)std::llround(0.01 / (rate * dt));
  for (int percent = 0; percent <= 10; ++percent) {
    if (percent > 0)
      for (long long s = 0; s < per_percent; ++s) step(stage, ctx, s + 1 == per_percent);
    else
      step(stage, ctx, true);
    double gap = 0;
    int pairs = 0, near = 0;
    for (const ContactRecord& c : w.contacts())
      if (w.kind(c.a) == Kind::grain && w.kind(c.b) == Kind::grain) {
        const int d = std::abs(w.slot(c.a) - w.slot(c.b));
        gap += d;
        near += d <= 64;
        ++pairs;
      }
    std::printf("layout_drift strain %.3f mean_slot_gap %.1f near_share %.3f\n", 1.0 - specimen_height(a) / h0,
                gap / std::max(1, pairs), double(near) / std::max(1, pairs));
    std::fflush(stdout);
  }
}

// The packing as a LAMMPS data file (atom_style hybrid sphere bond: grains and
// beads as disks, the ring's links as bonds), and the membrane's push on each bead at
// 100 kPa as two LAMMPS atomfiles (PATH.fx, PATH.fy: a count, then "id force" lines,
// N per metre) that the bench applies as constant forces. LAMMPS has no tension-only
// links and no pressure; without the forces the packing, consolidated at 100 kPa
// with micrometre overlaps, springs apart within 500 steps (coordination 3.6 -> 0.07)
// and LAMMPS times a loose gas; without the bonds the beads, pushed and unlinked, are
// squeezed out between the grains. The bonds are harmonic, stiffness
// 2K = 1e8 N/m (the contacts'), each at rest at its present length (PATH.bonds holds
// their bond_coeff lines); unlike porebox's tension-only links they also push.
void export_lammps(const SpecimenState& spec, const std::vector<std::vector<int>>& rings, const Scene& scene,
                   const std::string& path) {
  Assembly a = build(spec, scene, shear_friction(scene), 2e-6);
  DemWorld& w = *a.world;
  w.begin_step();
  for (const auto& beads : rings) {
    const MembraneRing ring{beads, spec.bead_radius, spec.spacing, spec.link_length};
    apply_confining_pressure(w, ring, 100e3);
  }
  std::vector<int> lammps_id(spec.bodies.size(), 0);
  int n = 0;
  double x0 = 1, x1 = -1, y0 = 1, y1 = -1;
  for (std::size_t k = 0; k < spec.bodies.size(); ++k) {
    const BodyState& b = spec.bodies[k];
    if (b.kind == Kind::wall) continue;
    lammps_id[k] = ++n;
    x0 = std::min(x0, b.x - b.radius);
    x1 = std::max(x1, b.x + b.radius);
    y0 = std::min(y0, b.y - b.radius);
    y1 = std::max(y1, b.y + b.radius);
  }
  std::size_t bonds = 0, beads = 0;
  for (const auto& ring : rings) {
    bonds += ring.size();
    beads += ring.size();
  }
  std::ofstream f(path), fx(path + ".fx"), fy(path + ".fy");
  for (std::ofstream* o : {&f, &fx, &fy}) o->precision(17);
  f << "porebox specimen (grains and membrane beads, the rings' links as bonds)\n\n"
    << n << " atoms\n" << bonds << " bonds\n1 atom types\n" << bonds << " bond types\n\n"
    << x0 - 0.01 << " " << x1 + 0.01 << " xlo xhi\n" << y0 - 0.01 << " " << y1 + 0.01
    << " ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # hybrid sphere bond\n\n";
  // hybrid: id type x y z, then sphere's diameter density, then bond's molecule id
  for (std::size_t k = 0; k < spec.bodies.size(); ++k) {
    const BodyState& b = spec.bodies[k];
    if (b.kind != Kind::wall)
      f << lammps_id[k] << " 1 " << b.x << " " << b.y << " 0 " << 2 * b.radius << " " << b.density << " 1\n";
  }
  // Each bond its own type, at rest at its present length (the ring's links are
  // slack or taut, never pushing; a bond at the link length would push slack beads
  // apart with up to 1e5 N).
  f << "\nBonds\n\n";
  std::ofstream coeffs(path + ".bonds");
  coeffs.precision(17);
  std::size_t id = 0;
  for (const auto& ring : rings)
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const int i = ring[k], j = ring[(k + 1) % ring.size()];
      ++id;
      f << id << " " << id << " " << lammps_id[i] << " " << lammps_id[j] << "\n";
      coeffs << "bond_coeff " << id << " 5.0e7 " << (w.position(j) - w.position(i)).Length() << "\n";
    }
  fx << beads << "\n";
  fy << beads << "\n";
  for (const auto& ring : rings)
    for (int b : ring) {
      fx << lammps_id[b] << " " << w.force_x(b) << "\n";
      fy << lammps_id[b] << " " << w.force_y(b) << "\n";
    }
  std::printf("walls y %.17g %.17g\n", spec.bodies[spec.bottom].y, spec.bodies[spec.top].y);
}

// The whole specimen (grains, beads and their ring) copied n times side by side, a
// bead diameter apart, between one pair of platens: n independent specimens in one
// world, each under its own cell pressure, so the cost per particle-step is measured
// on exactly the loading of the real test. Bodies are created specimen by specimen
// (each one's bodies together in memory, as in a single specimen).
struct Tiled {
  SpecimenState state;                           // walls + every copy's bodies, no ring
  std::vector<std::vector<int>> rings;           // each copy's beads, counter-clockwise
};

Tiled tiled(const SpecimenState& spec, int n) {
  double x0 = 1e9, x1 = -1e9;
  for (const auto& b : spec.bodies)
    if (b.kind != Kind::wall) {
      x0 = std::min(x0, b.x - b.radius);
      x1 = std::max(x1, b.x + b.radius);
    }
  const double pitch = x1 - x0 + 2 * spec.bead_radius;
  Tiled t;
  SpecimenState& s = t.state;
  s.bead_radius = spec.bead_radius;
  s.spacing = spec.spacing;
  s.link_length = spec.link_length;
  BodyState bottom = spec.bodies[spec.bottom], top = spec.bodies[spec.top];
  bottom.x = top.x = x0 + 0.5 * n * pitch;
  bottom.half_length = top.half_length = 0.5 * n * pitch + 0.01;
  s.bottom = 0;
  s.top = 1;
  s.bodies = {bottom, top};
  std::vector<int> index(spec.bodies.size(), -1);
  for (int i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < spec.bodies.size(); ++k) {
      if (spec.bodies[k].kind == Kind::wall) continue;
      BodyState b = spec.bodies[k];
      b.x += i * pitch;
      index[k] = int(s.bodies.size());
      s.bodies.push_back(b);
    }
    index[spec.bottom] = s.bottom;
    index[spec.top] = s.top;
    for (int g : spec.grains) s.grains.push_back(index[g]);
    std::vector<int> ring;
    for (int b : spec.beads) ring.push_back(index[b]);
    t.rings.push_back(ring);
    for (const auto& h : spec.history) s.history.push_back({index[h.a], index[h.b], h.shear});
  }
  return t;
}

// The grains' entries of `t` in a random order (indices in grains, rings and
// histories follow), the rest in place.
void shuffle_grains(Tiled& t, std::uint64_t seed) {
  SpecimenState& s = t.state;
  std::vector<int> slots;
  for (int g : s.grains) slots.push_back(g);
  std::sort(slots.begin(), slots.end());
  std::vector<int> order = slots;
  Random rng(seed);
  for (std::size_t k = order.size(); k > 1; --k)
    std::swap(order[k - 1], order[std::min(k - 1, std::size_t(rng.uniform() * double(k)))]);
  std::vector<int> to(s.bodies.size());  // where each body's entry goes
  for (std::size_t i = 0; i < to.size(); ++i) to[i] = int(i);
  for (std::size_t k = 0; k < slots.size(); ++k) to[std::size_t(order[k])] = slots[k];
  std::vector<BodyState> bodies(s.bodies.size());
  for (std::size_t i = 0; i < to.size(); ++i) bodies[std::size_t(to[i])] = s.bodies[i];
  s.bodies = bodies;
  for (int& g : s.grains) g = to[std::size_t(g)];
  for (auto& h : s.history) {
    h.a = to[std::size_t(h.a)];
    h.b = to[std::size_t(h.b)];
  }
  for (auto& ring : t.rings)
    for (int& b : ring) b = to[std::size_t(b)];
}

void scaling(const SpecimenState& spec, const Scene& scene, double dt, int steps, int repeats, bool as_generated) {
  // The sizes interleaved within each repeat (the machine's slow and fast phases last
  // minutes, so the sizes' minima come from the same phases).
  const std::vector<int> copies = {1, 12, 120};
  std::vector<std::vector<double>> ns(copies.size());
  std::vector<StepTimes> phases(copies.size());  // of the fastest repeat, ns per particle-step
  std::vector<double> contacts_per_particle(copies.size(), 0.0);
  std::vector<int> particles(copies.size(), 0);
  std::vector<Tiled> tiles;
  for (int n : copies) {
    tiles.push_back(tiled(spec, n));
    if (as_generated) shuffle_grains(tiles.back(), 17);
  }
  if (as_generated) set_body_order(BodyOrder::as_built);
  for (int r = 0; r < repeats; ++r) {
    for (std::size_t size = 0; size < copies.size(); ++size) {
      const Tiled& t = tiles[size];
      Assembly a = build(t.state, scene, shear_friction(scene), dt);
      DemWorld& w = *a.world;
      std::vector<MembraneRing> rings;
      for (const auto& beads : t.rings) {
        MembraneRing ring;
        ring.beads.assign(beads.begin(), beads.end());
        ring.bead_radius = t.state.bead_radius;
        ring.spacing = t.state.spacing;
        ring.link_length = t.state.link_length;
        const int nb = int(beads.size());
        for (int k = 0; k < nb; ++k) w.link(beads[k], beads[(k + 1) % nb], ring.link_length);
        rings.push_back(ring);
      }
      w.set_wall_velocity(a.top, 0, -0.5 * (w.position(a.top).y - w.position(a.bottom).y));
      w.set_damping_relative_to_neighbours(scene.damping.shear_frame == ShearFrame::neighbours);
      particles[size] = 0;
      for (int id = 0; id < w.size(); ++id) particles[size] += w.alive(id) && w.kind(id) != Kind::wall;
      RingsLoad load(rings);
      Stage stage;
      stage.name = "bench scaling";
      stage.parts.push_back(&load);
      stage.check_every = 0;
      StepTimes times;
      stage.times = &times;
      StepContext ctx(a);
      const auto t0 = std::chrono::steady_clock::now();
      for (int s = 0; s < steps; ++s) step(stage, ctx, s + 1 == steps);  // contacts per particle counted after the last
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double per = 1e9 / (double(steps) * particles[size]);
      if (ns[size].empty() || secs * per < *std::min_element(ns[size].begin(), ns[size].end())) {
        StepTimes::fields(times, [per](const char*, double& t) { t *= per; });
        phases[size] = times;
      }
      ns[size].push_back(secs * per);
      contacts_per_particle[size] = double(w.contacts().size()) / particles[size];
    }
  }
  for (std::size_t size = 0; size < copies.size(); ++size) {
    std::sort(ns[size].begin(), ns[size].end());
    std::printf("scaling %d ns_per_particle_step min %.1f median %.1f contacts_per_particle %.2f\n", particles[size],
                ns[size].front(), ns[size][ns[size].size() / 2], contacts_per_particle[size]);
    std::printf("scaling_phases %d", particles[size]);
    StepTimes::fields(phases[size], [](const char* name, double t) { std::printf(" %s=%.1f", name, t); });
    std::printf("\n");
  }
  std::fflush(stdout);
}

}  // namespace

// Binary, little-endian as the machine: int32 beads, int32 grains, then doubles: bead
// radius, x0, y0, x1, y1 (the grid's bounds as FluidCoupling::step lays them), the bead
// centres (x, y) and the grains (x, y, vx, vy, r).
void write_overlay_state(const SpecimenState& spec, const Scene& scene, double dt, int steps, const std::string& path) {
  Assembly a = case_assembly(scene, spec, dt, true);
  DemWorld& w = *a.world;
  Fluid paper;
  FluidCoupling coupling;
  coupling.fluid = std::make_unique<PoreFluid>(paper, scene.grains.bulk_modulus, median_diameter(a), void_ratio(a));
  MembraneLoad membrane;
  Stage stage = membrane_stage("overlay state", membrane);
  stage.check_every = 0;
  stage.fluid = &coupling;
  StepContext ctx(a);
  for (int s = 0; s < steps; ++s) step(stage, ctx, true);
  const double rb = a.ring.bead_radius;
  double x0 = INFINITY, x1 = -INFINITY;
  for (int b : a.ring.beads) {
    x0 = std::min(x0, w.position(b).x - rb);
    x1 = std::max(x1, w.position(b).x + rb);
  }
  const double y0 = w.position(a.bottom).y, y1 = w.position(a.top).y;
  std::ofstream f(path, std::ios::binary);
  const std::int32_t nb = std::int32_t(a.ring.beads.size()), ng = std::int32_t(a.grains.size());
  f.write(reinterpret_cast<const char*>(&nb), 4);
  f.write(reinterpret_cast<const char*>(&ng), 4);
  auto put = [&](double v) { f.write(reinterpret_cast<const char*>(&v), 8); };
  for (double v : {rb, x0, y0, x1, y1}) put(v);
  for (int b : a.ring.beads) {
    put(w.position(b).x);
    put(w.position(b).y);
  }
  for (int g : a.grains)
    for (double v : {w.position(g).x, w.position(g).y, w.velocity(g).x, w.velocity(g).y, w.radius(g)}) put(v);
}

int main(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr, "usage: bench_dem SPECIMEN SCENE STEPS REPEATS LAMMPS_DATA_OUT\n");
    return 2;
  }
  set_threads(std::getenv("POREBOX_THREADS") ? default_threads(1) : 1);  // one core unless asked
  const SpecimenState spec = load_specimen(argv[1]);
  const Scene scene = load_scene_file(argv[2]).scene;
  const int steps = std::atoi(argv[3]), repeats = std::atoi(argv[4]);
  const double dt = 2e-6;  // the LAMMPS peer's step, for a like-for-like cost
  if (argc > 6 && std::string(argv[6]) == "overlay_state") {
    write_overlay_state(spec, scene, std::min(dt, choose_time_step(scene, argv[2])), steps, argv[5]);
    return 0;
  }
  if (argc > 6 && std::string(argv[6]) == "floor") {
    floor_case(scene, spec, dt, steps, repeats);
    return 0;
  }
  if (argc > 6 && std::string(argv[6]) == "layout_drift") {
    layout_drift(scene, spec, dt);
    return 0;
  }
  if (argc > 6 && std::string(argv[6]) == "scaling") {
    scaling(spec, scene, dt, steps, repeats, argc > 7 && std::string(argv[7]) == "as_generated");
    return 0;
  }
  if (argc > 7 && std::string(argv[6]) == "export_tiled") {  // the scaling case's N copies, for LAMMPS
    const Tiled t = tiled(spec, std::atoi(argv[7]));
    export_lammps(t.state, t.rings, scene, argv[5]);
    return 0;
  }
  const std::vector<std::vector<int>> one_ring(1, spec.beads);
  export_lammps(spec, one_ring, scene, argv[5]);
  Fluid paper, fine;
  fine.cells_x = 24;
  fine.cells_y = 48;
  Fluid fine_cg = fine;
  fine_cg.solver = SolverMethod::cg;
  struct Case { const char* name; bool shear; const Fluid* fluid; };
  for (const Case& c : {Case{"dry_static", false, nullptr}, Case{"dry_shear", true, nullptr},
                        Case{"fluid_3x6_shear", true, &paper}, Case{"fluid_24x48_shear", true, &fine},
                        Case{"fluid_24x48_shear_cg", true, &fine_cg}}) {
    if (argc > 6 && std::string(argv[6]) != c.name) continue;
    // The dry cases at the LAMMPS peer's step (stable for them); the fluid cases at the
    // step a run of them would take, at most that.
    Scene sc = scene;
    if (c.fluid) sc.fluid = *c.fluid; else sc.fluid.reset();
    const double dt_case = c.fluid ? std::min(dt, choose_time_step(sc, argv[2])) : dt;
    std::vector<CaseTime> runs;
    for (int r = 0; r < repeats; ++r) runs.push_back(run_case(scene, spec, dt_case, steps, c.shear, c.fluid));
    std::sort(runs.begin(), runs.end(), [](const CaseTime& x, const CaseTime& y) { return x.ns < y.ns; });
    std::vector<double> load;
    for (const CaseTime& r : runs) load.push_back(r.load_ns);
    std::sort(load.begin(), load.end());
    std::printf("case %s ns_per_particle_step min %.1f median %.1f dt %.3g contacts_per_particle %.2f load_ns %.2f\n",
                c.name, runs.front().ns, runs[runs.size() / 2].ns, dt_case, runs.back().contacts_per_particle,
                load[load.size() / 2]);
    // The step by phase, ns per particle-step, of the fastest repeat.
    std::printf("phases %s", c.name);
    StepTimes::fields(runs.front().phases, [](const char* name, double ns) { std::printf(" %s=%.1f", name, ns); });
    std::printf("\n");
  }
}
