// Pressure solve cost per step: direct (LDLT), CG from the last pressure preconditioned by
// the LDLT's factors, and the paper's fixed point, on the paper's 3 x 6 grid and a 24 x 48
// one, with cell properties of a dense specimen (B ~ 7e9 Pa, k ~ 1e-5 m/s) that do not
// change (so the factors are the matrix's own every step: a drifting matrix, as in
// shear, is bench_dem's fluid_24x48_shear and fluid_24x48_shear_cg).
// Build: cmake --build build --target bench_pressure_solve; run ./build/bench_pressure_solve
#include <chrono>
#include <cmath>
#include <cstdio>

#include "fluid/pressure_solver.h"

using namespace porebox;

int main() {
  for (int nx : {3, 24}) {
    const int ny = 2 * nx;
    FlowCells c;
    c.nx = nx;
    c.ny = ny;
    c.dx = 0.1 / nx;
    c.dy = 0.2 / ny;
    for (int i = 0; i < nx * ny; ++i) {
      c.volume.push_back(c.dx * c.dy * (0.9 + 0.1 * std::sin(i)));
      c.modulus.push_back(7e9 * (1 + 0.05 * std::cos(i)));
      c.conductivity.push_back(1e-5 * (1 + 0.2 * std::sin(3.0 * i)));
    }
    std::vector<double> u(nx * ny), next;
    for (int i = 0; i < nx * ny; ++i) u[i] = 1e4 * std::sin(0.7 * i);
    const double dt = 1.7e-6;
    const int steps = 20000;
    double us_direct = 0, us_cg = 0, us_fixed = 0;
    int cg_iterations = 0;
    std::vector<double> ref;
    for (const Named<SolverMethod>& m : kSolverMethods) {
      const char* method = m.name;
      PressureSolver s;
      std::vector<double> p = u;
      const auto t0 = std::chrono::steady_clock::now();
      for (int k = 0; k < steps; ++k) {
        const FlowResult r = s.solve(c, p, dt, 0.6, m.value, 3, next);
        if (std::string(method) == "cg") cg_iterations += r.iterations;
        p.swap(next);
      }
      const double us = 1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / steps;
      double diff = 0;
      if (ref.empty()) ref = p;
      for (int i = 0; i < nx * ny; ++i) diff = std::max(diff, std::fabs(p[i] - ref[i]));
      std::printf("%2d x %2d  %-12s %8.2f us/step   max |u - u_direct| after %d steps: %.3g Pa\n", nx, ny, method, us,
                  steps, diff);
      (std::string(method) == "direct" ? us_direct : std::string(method) == "cg" ? us_cg : us_fixed) = us;
    }
    std::printf("%2d x %2d  cg mean iterations %.2f; cg/direct time ratio %.2f\n", nx, ny,
                double(cg_iterations) / steps, us_cg / us_direct);
  }
}
