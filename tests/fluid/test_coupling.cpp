// Fluid-solid coupling against closed forms: buoyancy, Ergun drag, Skempton-type
// undrained loading, mass balance under shear.
#include <doctest/doctest.h>

#include <cmath>

#include "fluid/coupling_forces.h"
#include "sim/fluid_coupling.h"
#include "sim/membrane_load.h"
#include "sim/step.h"
#include "sim/time_step.h"
#include "specimen/measure.h"
#include "support/small_specimen.h"
#include "base/constants.h"

using namespace porebox;
using namespace porebox::testing;

namespace {

// A 6 x 12 grid over a 0.06 x 0.12 m box with grains on a lattice (some straddling cells).
PoreGrid lattice_grid(std::vector<GrainView>& grains) {
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 24; ++j) grains.push_back({0.0025 + i * 0.005, 0.0025 + j * 0.005, 0, 0, 0.002});
  PoreGrid grid(6, 12);
  const std::vector<Point> box{{0, 0}, {0.06, 0}, {0.06, 0.12}, {0, 0.12}};
  grid.measure(box, 0.0, 0, 0, 0.06, 0.12, grains);
  return grid;
}

}  // namespace

TEST_CASE("buoyancy: uniform pressure gives no force, a linear field gives -grad(u) Vp exactly") {
  std::vector<GrainView> grains;
  PoreGrid grid = lattice_grid(grains);
  CouplingParams p;
  p.drag = false;
  std::vector<double> k(grid.cells(), 1e-5), gx, gy, fx(grains.size()), fy(grains.size());
  std::vector<double> uniform(grid.cells(), 3e5);
  pressure_gradient(grid, uniform, gx, gy);
  grain_coupling_forces(grid, gx, gy, gx, gy, k, p, fx, fy);
  for (std::size_t g = 0; g < grains.size(); ++g) {
    CHECK(fx[g] == 0.0);
    CHECK(fy[g] == 0.0);
  }
  // u = a x + b y sampled at cell centres: central and one-sided differences are exact.
  const double a = 2e5, b = -7e5;
  std::vector<double> linear(grid.cells());
  for (int j = 0; j < grid.ny(); ++j)
    for (int i = 0; i < grid.nx(); ++i)
      linear[j * grid.nx() + i] = a * (i + 0.5) * grid.dx() + b * (j + 0.5) * grid.dy();
  pressure_gradient(grid, linear, gx, gy);
  std::fill(fx.begin(), fx.end(), 0.0);
  std::fill(fy.begin(), fy.end(), 0.0);
  grain_coupling_forces(grid, gx, gy, gx, gy, k, p, fx, fy);
  const double vp = kPi * 0.002 * 0.002;
  for (std::size_t g = 0; g < grains.size(); ++g) {
    CHECK(fx[g] == doctest::Approx(-a * vp).epsilon(1e-12));
    CHECK(fy[g] == doctest::Approx(-b * vp).epsilon(1e-12));
  }
}

TEST_CASE("Ergun drag: with buoyancy, a fixed bed carries the Ergun pressure drop") {
  // Ergun: dp/dx = 150 mu (1-n)^2 U / (n^3 d^2) + 1.75 rho (1-n) U^2 / (n^3 d), U superficial.
  // Eq (20) per unit volume is n dp/dx at w = U / n, and buoyancy carries (1 - n) dp/dx,
  // so the bed takes the whole drop. Checked for the formula alone and end to end.
  const double mu = 1e-3, rho = 1000, d = 4.59e-3;
  for (double n : {0.15, 0.3, 0.45})
    for (double U : {1e-5, 1e-3, 0.05}) {
      const double G = 150 * mu * (1 - n) * (1 - n) * U / (n * n * n * d * d) +
                       1.75 * rho * (1 - n) * U * U / (n * n * n * d);
      double fx, fy;
      ergun_drag(n, d, mu, rho, U / n, 0, fx, fy);
      CHECK((1 - n) * G + fx == doctest::Approx(G).epsilon(1e-12));
      CHECK(fy == 0.0);
    }
  // End to end: pressure falling along x by G, conductivity such that Darcy gives
  // w = U / n; the forces on the grains of an interior cell add up to G V.
  std::vector<GrainView> grains;
  PoreGrid grid = lattice_grid(grains);
  const int cell = 5 * grid.nx() + 2;
  const double n = grid.porosity(cell), U = 1e-3;
  const double G = 150 * mu * (1 - n) * (1 - n) * U / (n * n * n * d * d) + 1.75 * rho * (1 - n) * U * U / (n * n * n * d);
  std::vector<double> u(grid.cells()), gx, gy, fx(grains.size()), fy(grains.size());
  for (int j = 0; j < grid.ny(); ++j)
    for (int i = 0; i < grid.nx(); ++i) u[j * grid.nx() + i] = -G * (i + 0.5) * grid.dx();
  CouplingParams p;
  p.d50 = d;
  std::vector<double> k(grid.cells(), U * p.unit_weight / G);  // n w = U = k G / gamma_w
  pressure_gradient(grid, u, gx, gy);
  grain_coupling_forces(grid, gx, gy, gx, gy, k, p, fx, fy);
  double total = 0;
  for (std::size_t g = 0; g < grains.size(); ++g)
    for (int q = grid.first(g); q < grid.first(g + 1); ++q)
      if (grid.pieces()[q].cell == cell) total += fx[g] * grid.pieces()[q].area / (kPi * 0.002 * 0.002);
  CHECK(total == doctest::Approx(G * grid.volume(cell)).epsilon(1e-9));
}

TEST_CASE("seepage drag: the grains of each cell carry the whole drop G V, at any permeability") {
  // fluid.drag_law = seepage: f_d = -n grad(u) per unit volume, so with buoyancy the
  // grains of a cell take G V whatever k is (Ergun's G above needs k matched to it);
  // the membrane's push then cancels it over the specimen.
  std::vector<GrainView> grains;
  PoreGrid grid = lattice_grid(grains);
  const double G = 2.5e6;  // Pa/m
  std::vector<double> u(grid.cells()), gx, gy, fx(grains.size()), fy(grains.size());
  for (int j = 0; j < grid.ny(); ++j)
    for (int i = 0; i < grid.nx(); ++i) u[j * grid.nx() + i] = -G * (i + 0.5) * grid.dx();
  pressure_gradient(grid, u, gx, gy);
  for (double k_value : {1e-12, 1e-5, 1.0}) {
    CouplingParams p;
    p.seepage = true;
    std::vector<double> k(grid.cells(), k_value);
    std::fill(fx.begin(), fx.end(), 0.0);
    std::fill(fy.begin(), fy.end(), 0.0);
    grain_coupling_forces(grid, gx, gy, gx, gy, k, p, fx, fy);
    for (int cell : {5 * grid.nx() + 1, 5 * grid.nx() + 2, 3 * grid.nx() + 3}) {
      double total = 0, total_y = 0;
      for (std::size_t g = 0; g < grains.size(); ++g)
        for (int q = grid.first(g); q < grid.first(g + 1); ++q)
          if (grid.pieces()[q].cell == cell) {
            total += fx[g] * grid.pieces()[q].area / (kPi * 0.002 * 0.002);
            total_y += fy[g] * grid.pieces()[q].area / (kPi * 0.002 * 0.002);
          }
      INFO("k " << k_value << " cell " << cell);
      CHECK(total == doctest::Approx(G * grid.volume(cell)).epsilon(1e-12));
      CHECK(std::fabs(total_y) <= 1e-12 * G * grid.volume(cell));
    }
  }
}

namespace {

// Raise the cell pressure by ds on the prepared small specimen and let it settle;
// returns the area strain (contraction > 0) and the mean pore pressure (0 if dry).
void load_isotropically(const Fluid* fluid, double ds, double& strain, double& u) {
  const Scene& scene = small_scene();
  const double dt = small_dt();
  Assembly a = build(small_specimen(), scene, {0.5, 0}, dt);
  FluidCoupling coupling;
  const double A0 = specimen_area(a), p0 = small_specimen().sigma3;
  if (fluid) coupling.fluid = std::make_unique<PoreFluid>(*fluid, 35e9, median_diameter(a), void_ratio(a));
  MembraneLoad membrane;
  Stage stage;
  stage.name = "isotropic loading";
  stage.parts.push_back(&membrane);
  stage.fluid = fluid ? &coupling : nullptr;
  stage.sigma3 = stage.cell_pressure = p0 + ds;
  stage.check_every = 0;
  StepContext ctx(a);
  for (int k = 0; k < 40000; ++k) step(stage, ctx);
  strain = (A0 - specimen_area(a)) / A0;
  u = fluid ? coupling.fluid->mean_pressure() : 0.0;
}

}  // namespace

TEST_CASE("Skempton-type undrained loading: du = d(sigma3) B / (B + K_skel) within 2%") {
  const double ds = 5e3;
  double drained_strain, u0;
  load_isotropically(nullptr, ds, drained_strain, u0);
  const double K = ds / drained_strain;  // skeleton bulk modulus, measured drained
  Fluid fluid;
  fluid.water_bulk_modulus = 1e7;  // so that B ~ K and the split is a real test
  const double n = void_ratio(build(small_specimen(), small_scene(), {0.5, 0}, small_dt())) /
                   (1 + void_ratio(build(small_specimen(), small_scene(), {0.5, 0}, small_dt())));
  const double B = 1.0 / (n / fluid.water_bulk_modulus + (1 - n) / 35e9);  // eq (4)
  // Either place of the increment: the closed cells hold it whether it is added after
  // the flow solve or taken in it as a source.
  for (const Named<PressureIncrement>& inc : kPressureIncrements) {
    fluid.increment = inc.value;
    double undrained_strain, u;
    load_isotropically(&fluid, ds, undrained_strain, u);
    INFO(std::string(inc.name) << ": K_skel = " << K << " Pa, B = " << B << " Pa, du = " << u << " Pa, strains "
                               << drained_strain << ", " << undrained_strain);
    MESSAGE(std::string(inc.name) << ": K_skel = " << K << " Pa, B = " << B << " Pa, du = " << u << " Pa, expected "
                                  << ds * B / (B + K));
    CHECK(u == doctest::Approx(ds * B / (B + K)).epsilon(0.02));
    CHECK(undrained_strain < drained_strain);
  }
}

namespace {

// Reads, in observe (the step's positions, after its fluid phase), the cells' pore
// volumes and the specimen's pore volume from the membrane's and the grains' geometry.
class PoreVolumes : public Part {
 public:
  const char* name() const override { return "pore volumes"; }
  unsigned hooks() const override { return observe; }
  void on_observe(StepContext& ctx) override {
    double cells = 0;
    for (double v : ctx.fluid->fluid->state().pore1) cells += v;  // this step's n V per cell
    this->cells.push_back(cells);
    geometry.push_back(specimen_area(ctx.a) - solid_area(ctx.a));  // shoelace on the beads, less disks
  }
  std::vector<double> cells, geometry;  // m^2 per step
};

}  // namespace

TEST_CASE("pore volume balance over a coupled shear: the cells' pore volumes add up to the specimen's, to round-off") {
  // The grid's exact disk-cell areas against an independent measure: the polygon through
  // the bead centres less the beads' inner halves less the grains' disks. Both hold the
  // same areas, so they agree to the rounding of sums of ~1e3 terms (1e-12 of the pore
  // volume), step by step and in what changes over the shear.
  Scene scene = small_scene();
  Fluid fluid;
  fluid.permeability = 1e-2;  // drains: the pore volume changes as the specimen is sheared
  scene.fluid = fluid;
  const double dt = choose_time_step(scene, "small.json");  // the bound of cells that drain within a step
  Assembly a = build(small_specimen(), scene, {0.5, 0}, dt);
  FluidCoupling coupling;
  coupling.fluid = std::make_unique<PoreFluid>(fluid, 35e9, median_diameter(a), void_ratio(a));
  a.world->set_wall_velocity(a.top, 0, -0.05);
  MembraneLoad membrane;
  PoreVolumes volumes;
  Stage stage;
  stage.name = "shear";
  stage.parts.push_back(&membrane);
  stage.parts.push_back(&volumes);
  stage.fluid = &coupling;
  stage.sigma3 = stage.cell_pressure = 100e3;
  StepContext ctx(a);
  for (int k = 0; k < 3000; ++k) step(stage, ctx);
  const std::size_t n = volumes.cells.size();
  REQUIRE(n == 3000);
  const double pore = volumes.geometry.front();
  double worst = 0;
  for (std::size_t k = 0; k < n; ++k) worst = std::max(worst, std::fabs(volumes.cells[k] - volumes.geometry[k]) / pore);
  const double change_cells = volumes.cells.back() - volumes.cells.front();
  const double change_geometry = volumes.geometry.back() - volumes.geometry.front();
  MESSAGE("pore volume " << pore << " m^2, changed by " << change_geometry << " m^2; worst step mismatch " << worst);
  const double round_off = 1e-12 * pore;
  CHECK(worst * pore < round_off);
  CHECK(std::fabs(change_geometry) > 1e3 * round_off);  // the shear changed it far beyond the tolerance
  CHECK(std::fabs(change_cells - change_geometry) < round_off);
}

TEST_CASE("membrane pressure extended to the boundary by the cell gradient is exact for a linear field") {
  // 3 x 6 cells over a box of lattice grains, u = u0 + a x + b y at the cell centres
  // (k tiny: the step leaves it linear). At the box's edge the extended pressure is the
  // field's value; the cell's own value is half a cell inside, so over the width it
  // misses one column of the difference (what made the paper's membrane push
  // inconsistent with buoyancy).
  std::vector<GrainView> grains;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 12; ++j) grains.push_back({0.005 + i * 0.01, 0.005 + j * 0.01, 0, 0, 0.003});
  const std::vector<Point> box{{0, 0}, {0.06, 0}, {0.06, 0.12}, {0, 0.12}};
  Fluid params;
  params.permeability = 1e-15;
  PoreFluid fluid(params, 35e9, 6e-3, 0.5);
  const double u0 = 1e5, a = 2e6, b = -5e5;
  FluidState s;
  s.present = true;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 3; ++i) s.u.push_back(u0 + a * (i + 0.5) * 0.02 + b * (j + 0.5) * 0.02);
  s.n1.assign(18, 0.0);
  s.pore1.assign(18, 0.0);
  s.first = true;
  fluid.set_state(s);
  fluid.step(box, 0.0, 0, 0, 0.06, 0.12, grains, 1e-7);
  auto exact = [&](double x, double y) { return u0 + a * x + b * y; };
  for (const Point p : {Point{0, 0.05}, Point{0.06, 0.05}, Point{0.03, 0}, Point{0.03, 0.12}, Point{0, 0}, Point{0.06, 0.12}}) {
    INFO(p.x << ", " << p.y);
    CHECK(fluid.pressure_extended_to(p.x, p.y) == doctest::Approx(exact(p.x, p.y)).epsilon(1e-9));
  }
  // The cell's own value across the width: 2 of the 3 columns' difference.
  const double across = fluid.pressure_at(0.06, 0.05) - fluid.pressure_at(0, 0.05);
  CHECK(across == doctest::Approx(a * 0.04).epsilon(1e-9));
}
