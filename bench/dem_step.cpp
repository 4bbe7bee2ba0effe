// Cost of one porebox step on a prepared specimen, and the same packing exported for
// LAMMPS. Used by bench/run.
//   bench_dem SPECIMEN SCENE STEPS REPEATS LAMMPS_DATA_OUT [CASE]
// (CASE: run only that case, e.g. dry_shear, for perf record.)
// Prints one line per case: "case <name> ns_per_particle_step min <x> median <y>".
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "fluid_coupling.h"
#include "measure.h"
#include "scene_load.h"
#include "specimen_file.h"

using namespace porebox;

namespace {

double run_case(const Scene& scene, const SpecimenState& spec, double dt, int steps, bool shear, const Fluid* fluid) {
  Assembly a = build(spec, scene, scene.grains.contact.friction, dt);
  DemWorld& w = *a.world;
  if (shear) w.set_wall_velocity(a.top, 0, -0.5 * specimen_height(a));
  FluidCoupling coupling;
  if (fluid) coupling.fluid = std::make_unique<PoreFluid>(*fluid, scene.grains.bulk_modulus, median_diameter(a), void_ratio(a));
  int bodies = 0;
  for (int id = 0; id < w.size(); ++id) bodies += w.alive(id) && w.kind(id) != Kind::wall;
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) {
    w.begin_step();
    w.compute_contact_forces(dt);
    if (fluid)
      coupling.step(a, 100e3);
    else
      apply_confining_pressure(w, a.ring, 100e3);
    w.integrate(dt);
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return 1e9 * secs / (double(steps) * bodies);
}

void export_lammps(const SpecimenState& spec, const std::string& path) {
  std::ofstream f(path);
  int n = 0;
  double x0 = 1, x1 = -1, y0 = 1, y1 = -1;
  for (const auto& b : spec.bodies) {
    if (b.kind == Kind::wall) continue;
    ++n;
    x0 = std::min(x0, b.x - b.radius);
    x1 = std::max(x1, b.x + b.radius);
    y0 = std::min(y0, b.y - b.radius);
    y1 = std::max(y1, b.y + b.radius);
  }
  f << "porebox specimen (grains and membrane beads)\n\n" << n << " atoms\n1 atom types\n\n";
  f.precision(17);
  f << x0 - 0.01 << " " << x1 + 0.01 << " xlo xhi\n" << y0 - 0.01 << " " << y1 + 0.01 << " ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n";
  int id = 0;
  for (const auto& b : spec.bodies) {
    if (b.kind == Kind::wall) continue;
    f << ++id << " 1 " << 2 * b.radius << " " << b.density << " " << b.x << " " << b.y << " 0\n";
  }
  std::printf("walls y %.17g %.17g\n", spec.bodies[spec.bottom].y, spec.bodies[spec.top].y);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr, "usage: bench_dem SPECIMEN SCENE STEPS REPEATS LAMMPS_DATA_OUT\n");
    return 2;
  }
  const SpecimenState spec = load_specimen(argv[1]);
  const Scene scene = load_scene_file(argv[2]).scene;
  const int steps = std::atoi(argv[3]), repeats = std::atoi(argv[4]);
  const double dt = 2e-6;  // the LAMMPS peer's step, for a like-for-like cost
  export_lammps(spec, argv[5]);
  Fluid paper, fine;
  fine.cells_x = 24;
  fine.cells_y = 48;
  struct Case { const char* name; bool shear; const Fluid* fluid; };
  for (const Case& c : {Case{"dry_static", false, nullptr}, Case{"dry_shear", true, nullptr},
                        Case{"fluid_3x6_shear", true, &paper}, Case{"fluid_24x48_shear", true, &fine}}) {
    if (argc > 6 && std::string(argv[6]) != c.name) continue;
    std::vector<double> t;
    for (int r = 0; r < repeats; ++r) t.push_back(run_case(scene, spec, dt, steps, c.shear, c.fluid));
    std::sort(t.begin(), t.end());
    std::printf("case %s ns_per_particle_step min %.1f median %.1f\n", c.name, t.front(), t[t.size() / 2]);
  }
}
