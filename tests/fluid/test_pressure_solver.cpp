// The implicit pore-pressure solve: Terzaghi's 1D consolidation against the series
// solution, mass balance, and the paper's fixed-point iteration.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fluid/pressure_solver.h"
#include "sim/verification_cases.h"

using namespace porebox;

namespace {


struct Column {
  FlowCells cells;
  double cv;  // consolidation coefficient k B / gamma_w, m^2/s
};

Column column(int ny, double H) {
  Column c;
  c.cells.nx = 1;
  c.cells.ny = ny;
  c.cells.dx = 0.05;
  c.cells.dy = H / ny;
  const double k = 1e-5, B = 1e8;
  c.cells.volume.assign(ny, c.cells.dx * c.cells.dy);
  c.cells.modulus.assign(ny, B);
  c.cells.conductivity.assign(ny, k);
  c.cells.drained_top = true;
  c.cv = k * B / c.cells.unit_weight;
  return c;
}

// Max error of the pressure profile over u0 at Tv, and the error in U.
void terzaghi_errors(int ny, double alpha, int steps, double Tv_end, double& profile_error, double& u_error) {
  TerzaghiCase c;
  c.cells_x = 1;
  c.cells_y = ny;
  c.width = 0.05;
  c.alpha = alpha;
  c.steps = steps;
  c.time_factor = Tv_end;
  const TerzaghiResult r = terzaghi_consolidation(c);
  REQUIRE_FALSE(r.diverged);
  profile_error = r.max_error;
  u_error = r.degree_error;
}

}  // namespace

TEST_CASE("Terzaghi 1D consolidation: profile and degree of consolidation within 1% at a fine grid") {
  for (double Tv : {0.05, 0.2, 0.5}) {
    double profile, degree;
    terzaghi_errors(96, 0.6, 2000, Tv, profile, degree);
    INFO("Tv = " << Tv << ": max profile error " << profile << ", error in U " << degree);
    CHECK(profile < 0.01);
    CHECK(degree < 0.01);
  }
}

TEST_CASE("Terzaghi: the observed orders of convergence are the scheme's, 2 in space and 1 in time at alpha 0.6") {
  // Cell-centred finite volumes are second order in the cell size; the theta scheme is
  // first order in the step for alpha != 1/2 (its leading error is (alpha - 1/2) dt).
  // Each order is read off two halvings in the asymptotic range, the other error made
  // negligible (many steps for the grid's order, a fine grid for the step's), and must
  // lie within 0.25 of the theory's: the pre-asymptotic terms left at these sizes.
  auto order = [](double coarse, double fine) { return std::log2(coarse / fine); };
  double e[3], d;
  const int rows[3] = {6, 12, 24};
  for (int k = 0; k < 3; ++k) terzaghi_errors(rows[k], 0.5, 20000, 0.2, e[k], d);
  MESSAGE("grid: profile errors " << e[0] << ", " << e[1] << ", " << e[2] << "; orders " << order(e[0], e[1]) << ", "
                                  << order(e[1], e[2]));
  CHECK(order(e[0], e[1]) == doctest::Approx(2.0).epsilon(0.125));
  CHECK(order(e[1], e[2]) == doctest::Approx(2.0).epsilon(0.125));
  const int steps[3] = {25, 50, 100};
  double u[3];
  for (int k = 0; k < 3; ++k) terzaghi_errors(384, 0.6, steps[k], 0.2, e[k], u[k]);
  MESSAGE("step: errors in U " << u[0] << ", " << u[1] << ", " << u[2] << "; orders " << order(u[0], u[1]) << ", "
                               << order(u[1], u[2]));
  CHECK(order(u[0], u[1]) == doctest::Approx(1.0).epsilon(0.25));
  CHECK(order(u[1], u[2]) == doctest::Approx(1.0).epsilon(0.25));
}

TEST_CASE("closed cells: the fluid taken in sums to zero (mass balance) for both solvers") {
  FlowCells c;
  c.nx = 3;
  c.ny = 6;
  c.dx = c.dy = 0.033;
  for (int i = 0; i < 18; ++i) {
    c.volume.push_back(c.dx * c.dy * (0.7 + 0.02 * i));
    c.modulus.push_back(5e9 + 1e8 * i);
    c.conductivity.push_back(1e-5 * (1 + 0.1 * (i % 4)));
  }
  std::vector<double> u, out;
  for (int i = 0; i < 18; ++i) u.push_back(1e4 * std::sin(i));
  PressureSolver s;
  for (const Named<SolverMethod>& m : kSolverMethods) {
    const SolverMethod method = m.value;
    const FlowResult r = s.solve(c, u, 2e-6, 0.6, method, 10, out);
    double pore = 0;
    for (double v : c.volume) pore += 0.2 * v;
    INFO(m.name);
    CHECK(std::fabs(r.storage) / pore < 1e-12);
    CHECK(r.boundary_inflow == 0.0);
  }
}

// A column drained at its top under a uniform, steady increment du a step (a skeleton
// contracting at a constant rate): cv u'' = -du/dt, u'(0) = 0, u(H) = 0 gives
// u(z) = (du/dt) (H^2 - z^2) / (2 cv). The cell-centred differences are exact for a
// parabola but the drained face, half a cell from the last centre, takes the flux
// (u_top - 0) / (dy/2): conservation then lifts the whole discrete profile by
// (du/dt) dy^2 / (8 cv). With du as the flow solve's source that is the steady state at
// any alpha and step; added after the solve (eq 15), each step's last increment is not
// drained yet, and the reported pressure carries alpha du more.
TEST_CASE(
    "increment as the solve's source: a steady contraction reaches the Darcy steady state - added after it alpha du "
    "above") {
  const int ny = 24;
  const double H = 0.2, du = 50.0;
  Column c = column(ny, H);
  const double dy = c.cells.dy, dt = 20 * dy * dy / c.cv;  // a cell drains 20 times over in a step
  std::vector<double> exact(ny);
  for (int i = 0; i < ny; ++i) {
    const double z = (i + 0.5) * dy;
    exact[i] = du / dt * ((H * H - z * z) / (2 * c.cv) + dy * dy / (8 * c.cv));
  }
  const std::vector<double> source(ny, du);
  for (const Named<SolverMethod>& m : {kSolverMethods[0], kSolverMethods[1]})
    for (double alpha : {0.6, 1.0})
      for (bool in_solve : {true, false}) {
        PressureSolver s;
        std::vector<double> u(ny, 0.0), next;
        double balance = 0;
        for (int step = 0; step < 3000; ++step) {
          const FlowResult r = s.solve(c.cells, u, dt, alpha, m.value, 0, next, in_solve ? &source : nullptr);
          balance = std::max(balance, std::fabs(r.storage - r.boundary_inflow));
          if (!in_solve)
            for (double& v : next) v += du;  // eq (15)
          u = next;
        }
        double worst = 0;
        for (int i = 0; i < ny; ++i)
          worst = std::max(worst, std::fabs(u[i] - exact[i] - (in_solve ? 0.0 : alpha * du)) / exact[0]);
        INFO(std::string(m.name) << ", alpha " << alpha << std::string(in_solve ? ", in the solve" : ", after it")
                                 << ": max error " << worst << " of u(0) = " << exact[0] << " Pa");
        CHECK(worst < 1e-10);  // round-off of 3000 steps; cg's residual is 1e-10 of the right side
        // The solve's own balance: what the cells took in by flow is what came in by the
        // drained side, against the fluid volume one step's increment displaces.
        CHECK(balance < 1e-9 * du * H * c.cells.dx / 1e8);
      }
}

TEST_CASE("fixed-point iteration converges to the direct solution where it is stable") {
  Column c = column(6, 0.2);
  std::vector<double> u{0, 2e4, 5e4, 1e5, 1e5, 1e5}, direct, fixed;
  PressureSolver s;
  const double dt = 1e-4;
  s.solve(c.cells, u, dt, 0.6, SolverMethod::direct, 0, direct);
  s.solve(c.cells, u, dt, 0.6, SolverMethod::fixed_point, 60, fixed);
  for (int i = 0; i < 6; ++i) CHECK(fixed[i] == doctest::Approx(direct[i]).epsilon(1e-9));
  std::vector<double> cg;
  s.solve(c.cells, u, dt, 0.6, SolverMethod::cg, 0, cg);
  for (int i = 0; i < 6; ++i) CHECK(cg[i] == doctest::Approx(direct[i]).epsilon(1e-9));
}

// A 24 x 48 grid whose conductivities and volumes drift by `drift` per step, as in
// shear; u the previous step's answer.
static FlowCells drifting_cells(int step, double drift) {
  FlowCells c;
  c.nx = 24;
  c.ny = 48;
  c.dx = c.dy = 0.1 / 24;
  for (int i = 0; i < c.nx * c.ny; ++i) {
    const double wobble = 1 + drift * step * std::sin(0.37 * i);
    c.volume.push_back(c.dx * c.dy * (0.8 + 0.2 * std::cos(i)) * wobble);
    c.modulus.push_back(4e9);
    c.conductivity.push_back(1e-5 * (1 + 0.5 * std::sin(1.3 * i)) * (2 - wobble));
  }
  return c;
}

TEST_CASE("direct solve: kept factors refined while the matrix drifts, within 1e-11 of a fresh factorisation") {
  PressureSolver kept;
  std::vector<double> u(24 * 48), ours, fresh_u;
  for (int i = 0; i < int(u.size()); ++i) u[i] = 1e5 * std::sin(0.1 * i);
  const double dt = 1e-4;  // large enough that the flow terms matter against storage
  const int steps = 40;
  for (int s = 0; s < steps; ++s) {
    const FlowCells c = drifting_cells(s, 1e-4);
    kept.solve(c, u, dt, 0.6, SolverMethod::direct, 0, ours);
    PressureSolver fresh;
    fresh.solve(c, u, dt, 0.6, SolverMethod::direct, 0, fresh_u);
    double err = 0, scale = 0;
    for (std::size_t i = 0; i < u.size(); ++i) {
      err = std::max(err, std::fabs(ours[i] - fresh_u[i]));
      scale = std::max(scale, std::fabs(fresh_u[i]));
    }
    CHECK(err <= 1e-11 * scale);
    u = ours;
  }
  CHECK(kept.direct_solves() == steps);
  CHECK(kept.factorisations() < steps / 4);  // refactorised only when refinement slows
  // A large jump is refactorised, not refined badly.
  const long long before = kept.factorisations();
  kept.solve(drifting_cells(1, 0.3), u, dt, 0.6, SolverMethod::direct, 0, ours);
  PressureSolver fresh;
  fresh.solve(drifting_cells(1, 0.3), u, dt, 0.6, SolverMethod::direct, 0, fresh_u);
  for (std::size_t i = 0; i < u.size(); ++i) CHECK(ours[i] == doctest::Approx(fresh_u[i]).epsilon(1e-11));
  CHECK(kept.factorisations() == before + 1);
}

TEST_CASE("direct and cg: a solver restored from the kept matrix continues bit for bit (checkpoints)") {
  for (SolverMethod method : {SolverMethod::direct, SolverMethod::cg}) {
    PressureSolver a;
    std::vector<double> u(24 * 48), ua, ub;
    for (int i = 0; i < int(u.size()); ++i) u[i] = 1e5 * std::cos(0.05 * i);
    for (int s = 0; s < 5; ++s) {
      a.solve(drifting_cells(s, 1e-4), u, 1e-4, 0.6, method, 0, ua);
      u = ua;
    }
    PressureSolver b;
    b.restore_factors(a.factored_values());
    for (int s = 5; s < 15; ++s) {
      const FlowCells c = drifting_cells(s, 1e-4);
      std::vector<double> u_a = u, u_b = u;
      a.solve(c, u_a, 1e-4, 0.6, method, 0, ua);
      b.solve(c, u_b, 1e-4, 0.6, method, 0, ub);
      CHECK(ua == ub);
      u = ua;
    }
  }
}


// The right side of the theta scheme, b = D u + (1 - alpha) L u on closed cells, from the
// faces' conductances, apart from the solver's own assembly.
static std::vector<double> right_side_of(const FlowCells& c, const std::vector<double>& u, double dt, double alpha) {
  std::vector<double> b(u.size());
  for (int row = 0; row < c.ny; ++row)
    for (int col = 0; col < c.nx; ++col) {
      const int i = row * c.nx + col;
      double flux = 0;
      auto face = [&](int j, double length, double distance) {
        flux += face_conductance(c.conductivity[i], c.conductivity[j], length, distance, c.unit_weight) * (u[j] - u[i]);
      };
      if (col > 0) face(i - 1, c.dy, c.dx);
      if (col + 1 < c.nx) face(i + 1, c.dy, c.dx);
      if (row > 0) face(i - c.nx, c.dx, c.dy);
      if (row + 1 < c.ny) face(i + c.nx, c.dx, c.dy);
      b[i] = c.volume[i] / (c.modulus[i] * dt) * u[i] + (1 - alpha) * flux;
    }
  return b;
}

static double norm2(const std::vector<double>& a, const std::vector<double>& b = {}) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - (b.empty() ? 0.0 : b[i])) * (a[i] - (b.empty() ? 0.0 : b[i]));
  return std::sqrt(s);
}

TEST_CASE("cg on the kept factors: within its residual's bound of the direct answer as the matrix drifts") {
  // A = D + alpha L with L positive semidefinite, so |A^-1| <= 1 / min D, and an answer with
  // residual r is within |r| / min D of the exact one: here |r| <= 1e-10 |b|.
  PressureSolver cg;
  std::vector<double> u(24 * 48), ours, direct;
  for (int i = 0; i < int(u.size()); ++i) u[i] = 1e5 * std::sin(0.1 * i);
  const double dt = 1e-4, alpha = 0.6;
  const int steps = 40;
  int iterations = 0;
  for (int s = 0; s < steps; ++s) {
    const FlowCells c = drifting_cells(s, 1e-4);
    const FlowResult r = cg.solve(c, u, dt, alpha, SolverMethod::cg, 0, ours);
    iterations += r.iterations;
    PressureSolver fresh;
    fresh.solve(c, u, dt, alpha, SolverMethod::direct, 0, direct);
    double d_min = INFINITY;
    for (std::size_t i = 0; i < u.size(); ++i) d_min = std::min(d_min, c.volume[i] / (c.modulus[i] * dt));
    const double bound = PressureSolver::kCgTolerance * norm2(right_side_of(c, u, dt, alpha)) / d_min;
    INFO("step " << s << ": |cg - direct| " << norm2(ours, direct) << " against " << bound);
    CHECK(norm2(ours, direct) <= bound + 1e-11 * norm2(direct));  // + the direct solve's own round-off
    u = ours;
  }
  // The kept factors serve several steps; each step a few iterations.
  CHECK(cg.factorisations() < steps / 4);
  CHECK(iterations <= steps * PressureSolver::kMaxCgIterations);
  MESSAGE("cg: " << iterations << " iterations and " << cg.factorisations() << " factorisations in " << steps
                 << " steps");
}

TEST_CASE("fluid.laboratory_strain_rate: k scaled with the loading's speed-up keeps the drainage number") {
  // A column consolidating while the model shears to 1% axial strain: at any loading
  // rate the scaled k gives the pressure of the laboratory test at that strain, i.e.
  // Terzaghi's series at Tv = k_lab B t_lab / (gamma_w H^2), t_lab = 1% / rate_lab.
  Scene scene;
  scene.fluid = Fluid{};
  scene.shear = Shear{};
  Fluid& f = *scene.fluid;
  f.permeability = 1e-8;
  f.laboratory_strain_rate = 1.0 / 6000.0;  // 1%/min
  auto k_at = [&](double rate) {
    scene.shear->strain_rate = rate;
    return permeability_used(scene);
  };
  const double H = 0.2, B = 1e8, strain = 0.01;
  const double Tv = f.permeability * B / 9810.0 * (strain / f.laboratory_strain_rate) / (H * H);
  std::vector<std::vector<double>> profiles;
  for (double rate : {0.5, 0.05}) {
    Column c = column(48, H);
    c.cells.conductivity.assign(48, k_at(rate));
    const int steps = 400;
    const double dt = strain / rate / steps;
    std::vector<double> u(48, 1.0), next;
    PressureSolver solver;
    for (int s = 0; s < steps; ++s) {
      solver.solve(c.cells, u, dt, 0.6, SolverMethod::direct, 1, next);
      u.swap(next);
    }
    double err = 0;
    for (int row = 0; row < 48; ++row) err = std::max(err, std::fabs(u[row] - terzaghi_pressure(H - (row + 0.5) * H / 48, H, Tv)));
    INFO("rate " << rate << "/s: k " << k_at(rate) << " m/s, Tv " << Tv << ", max error " << err);
    CHECK(err < 2e-3);
    profiles.push_back(u);
  }
  for (int row = 0; row < 48; ++row) CHECK(profiles[0][row] == doctest::Approx(profiles[1][row]).epsilon(1e-9));
  CHECK(k_at(0.5) == doctest::Approx(3000 * f.permeability));
  f.laboratory_strain_rate = 0;  // off: k as given
  CHECK(k_at(0.5) == f.permeability);
  // A cyclic test scales by its frequency over the laboratory's.
  scene.shear->cyclic = Cyclic{};
  scene.shear->cyclic->frequency = 10;
  scene.shear->cyclic->laboratory_frequency = 0.1;
  CHECK(permeability_used(scene) == doctest::Approx(100 * f.permeability));
}
