#include "fluid/pressure_solver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace porebox {

double face_conductance(double k_a, double k_b, double face_length, double distance, double unit_weight) {
  if (k_a + k_b <= 0) return 0.0;
  const double k_eq = 2.0 * k_a * k_b / (k_a + k_b);  // eq (8), harmonic mean
  return k_eq * face_length / (distance * unit_weight);
}

namespace {

// Calls f(i, j, T) for every interior face between cells i and j, and g(i, Tb) for
// every face of cell i on a drained side.
template <class Face, class Boundary>
void for_each_face(const FlowCells& c, Face f, Boundary g) {
  const double gw = c.unit_weight;
  for (int row = 0; row < c.ny; ++row)
    for (int col = 0; col < c.nx; ++col) {
      const int i = row * c.nx + col;
      const double k = c.conductivity[i];
      if (col + 1 < c.nx) f(i, i + 1, face_conductance(k, c.conductivity[i + 1], c.dy, c.dx, gw));
      if (row + 1 < c.ny) f(i, i + c.nx, face_conductance(k, c.conductivity[i + c.nx], c.dx, c.dy, gw));
      // A drained side at u = 0, half a cell from the centre: T = k L / ((d/2) gamma_w).
      if (col == 0 && c.drained_left) g(i, k * c.dy / (0.5 * c.dx * gw));
      if (col == c.nx - 1 && c.drained_right) g(i, k * c.dy / (0.5 * c.dx * gw));
      if (row == 0 && c.drained_bottom) g(i, k * c.dx / (0.5 * c.dy * gw));
      if (row == c.ny - 1 && c.drained_top) g(i, k * c.dx / (0.5 * c.dy * gw));
    }
}

}  // namespace

double fixed_point_bound(const FlowCells& c, double dt, double alpha) {
  std::vector<double> row_sum(std::size_t(c.nx) * std::size_t(c.ny), 0.0);
  for_each_face(
      c,
      [&](int i, int j, double t) {
        row_sum[i] += 2 * t;
        row_sum[j] += 2 * t;
      },
      [&](int i, double t) { row_sum[i] += t; });
  double rho = 0;
  for (std::size_t i = 0; i < row_sum.size(); ++i)
    if (c.volume[i] > 0) rho = std::max(rho, alpha * c.modulus[i] * dt / c.volume[i] * row_sum[i]);
  return rho;
}

// The 5-point pattern of the grid (both triangles), built once per grid size, and
// where each entry sits in the value array.
void PressureSolver::build_pattern(const FlowCells& c) {
  const int n = c.nx * c.ny;
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, 1.0);
  for (int row = 0; row < c.ny; ++row)
    for (int col = 0; col < c.nx; ++col) {
      const int i = row * c.nx + col;
      if (col + 1 < c.nx) t.insert(t.end(), {{i, i + 1, 1.0}, {i + 1, i, 1.0}});
      if (row + 1 < c.ny) t.insert(t.end(), {{i, i + c.nx, 1.0}, {i + c.nx, i, 1.0}});
    }
  matrix_.resize(n, n);
  matrix_.setFromTriplets(t.begin(), t.end());
  matrix_.makeCompressed();
  auto at = [&](int r, int col) {
    const int* inner = matrix_.innerIndexPtr();
    const int* outer = matrix_.outerIndexPtr();
    return int(std::lower_bound(inner + outer[col], inner + outer[col + 1], r) - inner);
  };
  diag_at_.assign(n, -1);
  east_at_.assign(2 * n, -1);
  north_at_.assign(2 * n, -1);
  for (int row = 0; row < c.ny; ++row)
    for (int col = 0; col < c.nx; ++col) {
      const int i = row * c.nx + col;
      diag_at_[i] = at(i, i);
      if (col + 1 < c.nx) {
        east_at_[2 * i] = at(i, i + 1);
        east_at_[2 * i + 1] = at(i + 1, i);
      }
      if (row + 1 < c.ny) {
        north_at_[2 * i] = at(i, i + c.nx);
        north_at_[2 * i + 1] = at(i + c.nx, i);
      }
    }
  ldlt_.analyzePattern(matrix_);
  pattern_nx_ = c.nx;
  pattern_ny_ = c.ny;
  factored_values_.clear();
}

void PressureSolver::assemble_values(const FlowCells& c, double dt, double alpha) {
  if (pattern_nx_ != c.nx || pattern_ny_ != c.ny) build_pattern(c);
  double* v = matrix_.valuePtr();
  std::fill(v, v + matrix_.nonZeros(), 0.0);
  const int n = c.nx * c.ny;
  for (int i = 0; i < n; ++i) v[diag_at_[i]] = c.volume[i] / (c.modulus[i] * dt);
  for_each_listed_face(
      [&](int i, int j, double t) {
        v[diag_at_[i]] += alpha * t;
        v[diag_at_[j]] += alpha * t;
        const int* at = j == i + 1 && east_at_[2 * i] >= 0 ? &east_at_[2 * i] : &north_at_[2 * i];  // (nx = 1: north is i + 1)
        v[at[0]] -= alpha * t;
        v[at[1]] -= alpha * t;
      },
      [&](int i, double t) { v[diag_at_[i]] += alpha * t; });
}

void PressureSolver::factorise(const double* values) {
  const std::size_t nnz = std::size_t(matrix_.nonZeros());
  if (values == matrix_.valuePtr()) {
    ldlt_.factorize(matrix_);
  } else {
    Eigen::SparseMatrix<double> m = matrix_;
    std::copy(values, values + nnz, m.valuePtr());
    ldlt_.factorize(m);
  }
  ++factorisations_;
  if (ldlt_.info() != Eigen::Success) {
    factored_values_.clear();
    throw SolverDiverged("pore pressure: the sparse factorisation failed (a cell with no volume or modulus?)");
  }
  factored_values_.assign(values, values + nnz);
}

void PressureSolver::list_faces(const FlowCells& c) {
  faces_.clear();
  for_each_face(
      c, [&](int i, int j, double t) { faces_.push_back({i, j, t}); }, [&](int i, double t) { faces_.push_back({i, -1, t}); });
}

void PressureSolver::take_restored_factors(std::size_t nnz) {
  if (pending_factors_.empty()) return;
  if (pending_factors_.size() == nnz) factorise(pending_factors_.data());
  pending_factors_.clear();
}

double PressureSolver::inflow(const std::vector<double>& p) {
  // Net inflow of each cell for a pressure field p (the right side of eq 7), and the
  // inflow through drained sides.
  std::fill(flux_.begin(), flux_.end(), 0.0);
  double boundary = 0;
  for_each_listed_face(
      [&](int i, int j, double t) {
        const double q = t * (p[j] - p[i]);
        flux_[i] += q;
        flux_[j] -= q;
      },
      [&](int i, double t) {
        const double q = -t * p[i];
        flux_[i] += q;
        boundary += q;
      });
  return boundary;
}

void PressureSolver::right_side(const FlowCells& c, const std::vector<double>& u, const std::vector<double>& start,
                                double dt, double alpha) {
  const int n = c.nx * c.ny;
  inflow(u);
  rhs_.resize(n);
  for (int i = 0; i < n; ++i) rhs_[i] = c.volume[i] / (c.modulus[i] * dt) * start[i] + (1.0 - alpha) * flux_[i];
}

// Preconditioned conjugate gradients from x_ on the factors ldlt_ holds, at most
// `allowance` iterations (each counted in `total`); true once |b - A x| <= tolerance.
bool PressureSolver::cg_run(double tolerance, int allowance, int& total) {
  r_ = rhs_;
  r_.noalias() -= matrix_ * x_;
  if (r_.norm() <= tolerance) return true;
  dx_ = ldlt_.solve(r_);
  p_ = dx_;
  double rz = r_.dot(dx_);
  for (int k = 0; k < allowance; ++k) {
    ap_.noalias() = matrix_ * p_;
    const double step = rz / p_.dot(ap_);
    x_ += step * p_;
    r_ -= step * ap_;
    ++total;
    if (r_.norm() <= tolerance) return true;
    dx_ = ldlt_.solve(r_);
    const double rz_next = r_.dot(dx_);
    p_ = dx_ + (rz_next / rz) * p_;
    rz = rz_next;
  }
  return false;
}

// Conjugate gradients preconditioned by the kept factors: the matrix drifts little from
// step to step, so the preconditioned system's eigenvalues cluster at 1 and a few
// iterations reach the tolerance (3.1 a step at 24 x 48 in shear, against the direct
// solve's 1 solve and 3.7 refinement passes).
int PressureSolver::solve_cg(const FlowCells& c, const std::vector<double>& u, double dt, double alpha,
                             std::vector<double>& u_star) {
  const int n = c.nx * c.ny;
  assemble_values(c, dt, alpha);
  const double* v = matrix_.valuePtr();
  const std::size_t nnz = std::size_t(matrix_.nonZeros());
  take_restored_factors(nnz);
  right_side(c, u, u_star, dt, alpha);
  x_.resize(n);
  for (int i = 0; i < n; ++i) x_[i] = u_star[i];  // from u (+ du)
  const double tolerance = kCgTolerance * rhs_.norm();
  if (tolerance == 0) {  // b = 0: u* = 0
    for (int i = 0; i < n; ++i) u_star[i] = 0.0;
    return 0;
  }
  if (factored_values_.size() != nnz) factorise(v);
  bool own = std::equal(v, v + nnz, factored_values_.begin());  // the factors are this matrix's
  // Past its allowance on another matrix's factors, A is factorised and the iteration
  // starts again from where it stands.
  int total = 0;
  while (!cg_run(tolerance, own ? kMaxCgIterationsOwn : kMaxCgIterations, total)) {
    if (own)
      throw SolverDiverged("pore pressure: conjugate gradients on the matrix's own factors did not reach " +
                           std::to_string(kCgTolerance) + " of the right side in " +
                           std::to_string(kMaxCgIterationsOwn) + " iterations (residual " +
                           std::to_string(r_.norm() / rhs_.norm()) + ")");
    factorise(v);
    own = true;
  }
  for (int i = 0; i < n; ++i) u_star[i] = x_[i];
  return total;
}

void PressureSolver::solve_direct(const FlowCells& c, const std::vector<double>& u, double dt, double alpha,
                                  std::vector<double>& u_star) {
  const int n = c.nx * c.ny;
  assemble_values(c, dt, alpha);
  const double* v = matrix_.valuePtr();
  const std::size_t nnz = std::size_t(matrix_.nonZeros());
  take_restored_factors(nnz);
  right_side(c, u, u_star, dt, alpha);
  ++direct_solves_;
  bool solved = false;
  if (factored_values_.size() == nnz) {
    x_ = ldlt_.solve(rhs_);
    // The same matrix (a fluid at rest, a consolidation): the factors are its own.
    solved = std::equal(v, v + nnz, factored_values_.begin());
    // Else refine on the kept factors while that converges fast.
    const double b_max = rhs_.lpNorm<Eigen::Infinity>();
    for (int pass = 0; !solved; ++pass) {
      r_ = rhs_;
      r_.noalias() -= matrix_ * x_;
      if (r_.lpNorm<Eigen::Infinity>() <= kRefineTolerance * b_max) {
        solved = true;
      } else if (pass == kMaxRefinements) {
        break;
      } else {
        dx_ = ldlt_.solve(r_);
        x_ += dx_;
      }
    }
  }
  if (!solved) {
    factorise(v);
    x_ = ldlt_.solve(rhs_);
  }
  for (int i = 0; i < n; ++i) u_star[i] = x_[i];
}

FlowResult PressureSolver::solve(const FlowCells& c, const std::vector<double>& u, double dt, double alpha,
                                 SolverMethod method, int iterations, std::vector<double>& u_star,
                                 const std::vector<double>* source) {
  const int n = c.nx * c.ny;
  FlowResult result;
  // The storage term's start, u (+ du): what u* holds on entry to each method.
  std::vector<double>& start = start_;
  start.assign(u.begin(), u.end());
  if (source)
    for (int i = 0; i < n; ++i) start[i] += (*source)[i];
  u_star = start;
  flux_.resize(n);
  list_faces(c);
  std::vector<double>& ubar = ubar_;
  ubar.resize(n);
  if (method == SolverMethod::cg) {
    result.iterations = solve_cg(c, u, dt, alpha, u_star);
  } else if (method == SolverMethod::direct) {
    solve_direct(c, u, dt, alpha, u_star);
    result.iterations = 1;
  } else {
    // Paper: iterate (7)-(14) `iterations` times from u* = u (+ du).
    for (int m = 0; m < iterations; ++m) {
      for (int i = 0; i < n; ++i) ubar[i] = (1.0 - alpha) * u[i] + alpha * u_star[i];
      inflow(ubar);
      for (int i = 0; i < n; ++i) u_star[i] = start[i] + c.modulus[i] * dt / c.volume[i] * flux_[i];
    }
    result.iterations = iterations;
  }
  for (int i = 0; i < n; ++i) {
    ubar[i] = (1.0 - alpha) * u[i] + alpha * u_star[i];
    result.storage += c.volume[i] * (u_star[i] - start[i]) / c.modulus[i];
  }
  result.boundary_inflow = dt * inflow(ubar);
  return result;
}

}  // namespace porebox
