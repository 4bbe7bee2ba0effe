#pragma once
// The pore-pressure flow step between cells, eqs (7)-(14), solved implicitly.
//
// Per cell i (volume V_i, mixture modulus B_i), inflow from each neighbour j across
// their shared face (eqs 9-12): q_ij = k_ij (u_j - u_i) / (d_ij gamma_w) * L_ij, with
// the harmonic-mean conductivity k_ij = 2 k_i k_j / (k_i + k_j) (eq 8), d the centre
// distance and L the face length. Eq (7) with the theta scheme (14) on the pressure:
//   (V_i / (B_i dt)) (u*_i - u_i) = sum_j T_ij (ubar_j - ubar_i) + T_bi (u_b - ubar_i),
//   ubar = (1 - alpha) u + alpha u*,  T_ij = k_ij L_ij / (d_ij gamma_w),
// T_bi the conductance to a drained side at u_b = 0 (half a cell away). That is the
// symmetric positive definite system
//   [D + alpha (L + T_b)] u* = D u - (1 - alpha) (L + T_b) u,   D = diag(V / (B dt)),
// L the graph Laplacian of the T_ij. With a source du (the step's increment of eq 6
// taken into the solve, fluid.increment = in_solve), the storage term is
// (V_i / (B_i dt)) (u*_i - u_i - du_i) and D (u + du) stands for D u on the right.
// "direct": Eigen's sparse Cholesky (LDLT), whose symbolic analysis is kept while the
// grid size stays; the matrix's values are written in place into the fixed 5-point
// pattern. The numeric factors are kept while the
// conductivities and volumes drift: the system is solved by iterative refinement on
// the last factors, x += F^-1 (b - A x), which contracts the error by about the
// matrix's relative change per pass (~1e-4 a step in shear), until the residual is
// below kRefineTolerance of b; only when that takes more than kMaxRefinements passes
// is A factorised again. (The answer differs from a fresh factorisation's by that
// tolerance.) "fixed_point": the paper's
// iteration of (7)-(14), u*_(m+1) = u + D^-1 [flux of ubar(u*_m)], for comparison.
// "cg": conjugate gradients from u (+ du), preconditioned by the kept factors of the
// direct solve, to a residual of kCgTolerance of b (2-norms); past kMaxCgIterations on
// another matrix's factors A is factorised again (bench/pressure_solve.cpp compares the
// three methods; tests/fluid/test_pressure_solver.cpp bounds cg's answer against direct's).
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "scene/scene.h"

namespace porebox {

// The pressure solve failed (no convergence, a failed factorisation, a non-finite
// pressure): the run stops as unstable (exit 3) with the stage, step and time.
class SolverDiverged : public std::runtime_error {
 public:
  explicit SolverDiverged(const std::string& what) : std::runtime_error(what) {}
};

struct FlowCells {
  int nx = 0, ny = 0;             // columns, rows; cell (row j, column i) at index j * nx + i
  double dx = 0, dy = 0;          // cell width and height, m
  std::vector<double> volume;     // V: area of the cell inside the specimen (x 1 m), m^2
  std::vector<double> modulus;    // B, Pa
  std::vector<double> conductivity;  // k, m/s
  double unit_weight = 9810;      // gamma_w, N/m^3
  bool drained_left = false, drained_right = false, drained_bottom = false, drained_top = false;
};

struct FlowResult {
  int iterations = 0;             // fixed point and cg: iterations done; direct: 1
  double storage = 0;             // sum V (u* - u - du) / B: fluid volume taken in by the cells, m^2
  double boundary_inflow = 0;     // dt x flux in through drained sides, m^2
};

class PressureSolver {
 public:
  static constexpr double kRefineTolerance = 1e-12;  // max |b - A x| / max |b|, -
  static constexpr int kMaxRefinements = 4;          // refinement passes before refactorising, -
  static constexpr double kCgTolerance = 1e-10;      // cg: ||b - A x|| / ||b||, -
  // cg: iterations on kept factors before refactorising, -; at 24 x 48 in shear 3 is the
  // cheapest of 2 (a factorisation every step), 3, 4 and 6 (bench/README.md, Fine grids).
  static constexpr int kMaxCgIterations = 3;
  static constexpr int kMaxCgIterationsOwn = 20;     // cg: on the matrix's own factors, before it has failed, -

  // u: pressures at the start of the step (Pa); returns u* in `u_star`. source: the
  // increment du (Pa) per cell that the step's volume change adds, or null.
  FlowResult solve(const FlowCells& cells, const std::vector<double>& u, double dt, double alpha, SolverMethod method,
                   int iterations, std::vector<double>& u_star, const std::vector<double>* source = nullptr);

  // The matrix the kept factors belong to (empty: none), for a checkpoint: a resumed
  // run factorises the same values again, and its refinements then match the
  // uninterrupted run's bit for bit.
  const std::vector<double>& factored_values() const { return factored_values_; }
  void restore_factors(const std::vector<double>& values) { pending_factors_ = values; }
  long long factorisations() const { return factorisations_; }  // numeric factorisations so far
  long long direct_solves() const { return direct_solves_; }

 private:
  // Every face's conductance, computed once a solve (the matrix, the right side and the
  // balance read them), in the order for_each_face gives them: sums over the list add in
  // the order they did over the faces.
  struct Face {
    int i, j;  // the cells it joins; j = -1: a face of cell i on a drained side
    double t;  // its conductance T, m^2 / (Pa s)
  };
  void list_faces(const FlowCells& c);
  template <class F, class G>
  void for_each_listed_face(F f, G g) const {
    for (const Face& face : faces_)
      if (face.j >= 0)
        f(face.i, face.j, face.t);
      else
        g(face.i, face.t);
  }
  double inflow(const std::vector<double>& p);  // into flux_; returns the drained sides'
  // The storage term's start, u (+ du), is `start` here and what u_star holds on entry
  // to solve_cg and solve_direct.
  void right_side(const FlowCells& c, const std::vector<double>& u, const std::vector<double>& start, double dt,
                  double alpha);  // into rhs_
  bool cg_run(double tolerance, int allowance, int& total);
  int solve_cg(const FlowCells& c, const std::vector<double>& u, double dt, double alpha, std::vector<double>& u_star);
  void solve_direct(const FlowCells& c, const std::vector<double>& u, double dt, double alpha,
                    std::vector<double>& u_star);
  void build_pattern(const FlowCells& c);
  void assemble_values(const FlowCells& c, double dt, double alpha);
  void factorise(const double* values);
  void take_restored_factors(std::size_t nnz);  // a checkpoint's factors, at the first solve after it
  Eigen::SparseMatrix<double> matrix_;  // column-major, both triangles
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
  int pattern_nx_ = -1, pattern_ny_ = -1;
  std::vector<int> diag_at_;              // value index of (i, i)
  std::vector<int> east_at_, north_at_;   // value indices of (i, i+1), (i+1, i); (i, i+nx), (i+nx, i)
  std::vector<double> factored_values_;   // the matrix ldlt_ holds the factors of
  std::vector<double> pending_factors_;   // restored from a checkpoint, factorised at the next solve
  long long factorisations_ = 0, direct_solves_ = 0;
  std::vector<Face> faces_;
  std::vector<double> flux_, ubar_, start_;
  Eigen::VectorXd rhs_, x_, r_, dx_, p_, ap_;
};

// Conductance of every face, as used by the solver (exposed for the fluid-velocity
// and balance bookkeeping and for tests). Faces: east of (j, i) and north of (j, i).
double face_conductance(double k_a, double k_b, double face_length, double distance, double unit_weight);

// Bound on the spectral radius of the paper's fixed-point map u*_(m+1) = u + D^-1 F(ubar(u*_m)),
// whose error contracts by alpha D^-1 (L + T_b) per iteration: by Gershgorin,
// rho <= alpha max_i (B_i dt / V_i) 2 sum_j T_ij (+ T_bi). Below 1 the iteration
// converges; on a uniform grid it is 4 alpha cv dt (1/dx^2 + 1/dy^2), the explicit
// diffusion limit. (Cells with no volume are skipped.)
double fixed_point_bound(const FlowCells& cells, double dt, double alpha);

}  // namespace porebox
