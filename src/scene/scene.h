#pragma once
// The scene: plain parameter structs, SI units, defaults from the paper
// (Khalili & Mahboubi 2013, Tables 3-6). The JSON scene maps onto these one to one
// (scene_fields.h); `porebox keys` prints every key with its unit and default.
// Optional components (std::optional) are built only when the scene declares them.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene_fields.h"

namespace porebox {

// Linear spring contact with a Coulomb slider (Fig. 2), and rolling resistance at the
// contact (engine/contact_law.h: rolling_moment; docs/model.md), off by default.
struct ContactMaterial {
  double kn = 1e8;        // normal stiffness, N/m
  double ks = 1e8;        // shear stiffness, N/m
  double friction = 0.5;  // Coulomb coefficient mu, -
  double rolling_friction = 0;   // mu_r: |M| <= mu_r R* Fn, -
  double rolling_stiffness = 0;  // k_roll: k_r = k_roll R*^2, N/m; 0 = ks
  double rolling_damping = 0;    // fraction of critical on the pair's rolling inertia, -

  template <class V>
  void fields(V& v) {
    v.number("kn", kn, "N/m", positive(), "normal contact stiffness");
    v.number("ks", ks, "N/m", nonnegative(), "shear contact stiffness");
    v.number("friction", friction, "-", nonnegative(), "Coulomb friction coefficient mu (|Fs| <= mu Fn)");
    v.number_if_used("rolling_friction", rolling_friction, "-", nonnegative(),
                     "rolling resistance mu_r: a moment against the pair's relative rotation, |M| <= mu_r R* Fn "
                     "(R* = RA RB / (RA + RB)); 0 = none");
    v.number_if_used("rolling_stiffness", rolling_stiffness, "N/m", nonnegative(),
                     "the rolling spring k_r = rolling_stiffness R*^2 (N m/rad); 0 = ks (PFC's rrlinear, "
                     "LIGGGHTS's epsd2)");
    v.number_if_used("rolling_damping", rolling_damping, "-", between(0, 1),
                     "viscous rolling damping, fraction of critical on the pair's rolling inertia, while the "
                     "moment is below its cap");
  }
  // The rolling spring k_roll in use, N/m: rolling_stiffness, or ks when it is 0.
  double rolling_spring() const { return rolling_stiffness > 0 ? rolling_stiffness : ks; }
};

enum class Distribution { uniform_count, uniform_area };
inline constexpr Named<Distribution> kDistributions[] = {{Distribution::uniform_count, "uniform_count"},
                                                         {Distribution::uniform_area, "uniform_area"}};

struct Grains {
  int count = 1228;                        // inner particles, -
  double diameter_min = 3.6e-3;            // m
  double diameter_max = 5.58e-3;           // m
  Distribution distribution = Distribution::uniform_count;
  double density = 2500;                   // kg/m^3
  double bulk_modulus = 35e9;              // Bp, Pa (mixture modulus, eq. 4)
  ContactMaterial contact{};               // grain-grain contact

  template <class V>
  void fields(V& v) {
    v.integer("count", count, between(1, 5e6), "number of inner particles");
    v.number("diameter_min", diameter_min, "m", positive(), "smallest diameter");
    v.number("diameter_max", diameter_max, "m", positive(), "largest diameter");
    enum_choice(v, "distribution", distribution, kDistributions,
             "diameters uniform by count, or by solid area (more small grains)");
    v.number("density", density, "kg/m^3", positive(), "grain density");
    v.number("bulk_modulus", bulk_modulus, "Pa", positive(), "grain bulk modulus Bp (eq. 4)");
    v.object("contact", contact, "grain-grain contact law");
  }
  // d50 as a sieve gives it, by mass (solid area here): for diameters uniform by count
  // on [a, b] the median of d^2 is at d^3 = (a^3 + b^3) / 2; uniform by area, (a + b) / 2.
  double median_diameter_by_mass() const {
    const double a = diameter_min, b = diameter_max;
    return distribution == Distribution::uniform_area ? 0.5 * (a + b) : std::cbrt(0.5 * (a * a * a + b * b * b));
  }
};

// PFC local damping F_damp = -alpha |F| sign(v) per degree of freedom, and an
// optional viscous normal dashpot: as a fraction of critical damping, or as a rate per
// unit effective mass (LAMMPS's gran/hooke gamma_n, pair granular's mass_velocity).
enum class ShearFrame { neighbours, rest };
inline constexpr Named<ShearFrame> kShearFrames[] = {{ShearFrame::neighbours, "neighbours"}, {ShearFrame::rest, "rest"}};

struct Damping {
  double local = 0.7;           // alpha, -
  double normal_viscous = 0.0;  // fraction of critical damping of the normal spring, -
  double normal_viscous_rate = 0.0;  // gamma_n: a dashpot gamma_n m_eff, 1/s
  ShearFrame shear_frame = ShearFrame::neighbours;  // velocity local damping resists in shear

  template <class V>
  void fields(V& v) {
    v.number("local", local, "-", between(0, 1), "PFC local (non-viscous) damping alpha");
    v.number("normal_viscous", normal_viscous, "-", between(0, 1),
             "viscous normal dashpot, fraction of critical damping");
    v.number_if_used("normal_viscous_rate", normal_viscous_rate, "1/s", nonnegative(),
                     "viscous normal dashpot gamma_n m_eff vn (LAMMPS's gran/hooke gamma_n, pair granular's "
                     "damping mass_velocity), beside or instead of normal_viscous");
    enum_choice(v, "shear_frame", shear_frame, kShearFrames,
             "during shear, local damping acts on a grain's velocity relative to the mean velocity of the "
             "bodies it touches (default: it damps fluctuations, not the deformation), or on its own velocity "
             "(PFC's classic form, which resists the imposed strain and makes strength rate-dependent); beads "
             "and preparation are always damped against rest");
  }
};

struct TimeStep {
  double dt = 0;        // s; 0 = from the critical time step times `safety`
  double safety = 0.2;  // fraction of the critical time step, -

  template <class V>
  void fields(V& v) {
    v.number("dt", dt, "s", nonnegative(), "time step; 0 = safety x critical time step");
    v.number("safety", safety, "-", above_up_to(0, 1), "fraction of the critical time step used when dt = 0");
  }
};

// Fig. 5: random placement with radii / shrink in a loose box, growth to full
// size with velocities damped, then the four box walls close in (servo) until the
// assembly settles under `pressure`. The friction used here sets how dense it gets.
struct Generation {
  double aspect_ratio = 2.0;        // box height / width, -
  double initial_void_ratio = 0.35; // void ratio of the loose box at full radii, -
  double shrink = 1.6;              // radii divided by this at random placement, -
  double friction = 0.1;            // grain friction while generating, -
  double rolling_friction = 0;      // grain rolling resistance mu_r while generating, -
  double pressure = 20e3;           // Pa, wall stress the box closes to
  double target_void_ratio = 0;     // -, 0 = none; else the friction is tuned toward it
  double target_tolerance = 0.003;  // -, accepted |e - target|
  double target_first_friction = 0;  // -, the search's first trial; 0 = the range's ends, 0 then 1
  double growth_time = 0.01;        // s of simulated time to grow radii
  double settle_unbalanced = 1e-2;  // settled when mean unbalanced / mean contact force below this, -
  double max_time = 0.5;            // s of simulated time before giving up (unset: scaled_max_time)

  template <class V>
  void fields(V& v) {
    v.number("aspect_ratio", aspect_ratio, "-", positive(), "generation box height / width");
    v.number("initial_void_ratio", initial_void_ratio, "-", positive(),
             "void ratio of the loose generation box at full radii (sets its size)");
    v.number("shrink", shrink, "-", at_least(1), "radii divided by this at random placement");
    v.number("friction", friction, "-", nonnegative(), "grain friction during generation");
    v.number_if_used("rolling_friction", rolling_friction, "-", nonnegative(),
                     "grain rolling resistance mu_r during generation (with grains.contact's rolling stiffness "
                     "and damping)");
    v.number("pressure", pressure, "Pa", positive(), "stress the box walls close to");
    v.number("target_void_ratio", target_void_ratio, "-", nonnegative(),
             "void ratio to tune the generation friction toward; 0 = none");
    v.number("target_tolerance", target_tolerance, "-", positive(), "accepted |e - target_void_ratio|");
    v.number(
        "target_first_friction", target_first_friction, "-", between(0, 1),
        "the tuning's first trial (a friction that reached the target on other seeds); 0 = from the ends, 0 then 1");
    v.number("growth_time", growth_time, "s", positive(), "simulated time over which radii grow");
    v.number("settle_unbalanced", settle_unbalanced, "-", positive(),
             "settled when mean unbalanced force / mean contact force is below this");
    v.number("max_time", max_time, "s", positive(),
             "simulated time allowed for settling; unset: 0.5 s x max(1, grains.count / 1228)^(2/3)");
  }

  // The settling time allowed when the scene sets none, s. The walls close at their
  // servo's speed cap over a distance that grows with the box's side (sqrt of the grain
  // count) and the packing's last compaction takes longer in a larger box: settling took
  // 0.30 s at 1228 grains and 0.71 s at 4912, time ~ count^0.62. Rounded up to 2/3 and
  // kept at 0.5 s below 1228 grains, the limit holds 1.7-1.8x the time measured at both.
  static double scaled_max_time(int grains) {
    return 0.5 * std::pow(std::max(1.0, double(grains) / 1228.0), 2.0 / 3.0);
  }
};

struct Walls {
  ContactMaterial contact{1e8, 1e8, 0.5};  // wall-grain contact (Table 4)
  double length_factor = 3.0;              // wall length / specimen width, -

  template <class V>
  void fields(V& v) {
    v.object("contact", contact, "wall-particle contact law");
    v.number("length_factor", length_factor, "-", at_least(1), "wall length as a multiple of the specimen width");
  }
};

// Rigid lateral walls in place of the membrane: the generation box's side walls kept
// through consolidation and shear, the biaxial test between four walls (PFC's). They
// consolidate with the platens at sigma3; in a drained shear a stress servo holds
// sigma3 on them, at constant volume they move so the area stays (docs/model.md).
// Frictionless by default, as PFC's biaxial example: the walls' stresses are then
// principal, and what the grains' contacts carry across.
struct LateralWalls {
  ContactMaterial contact{1e8, 1e8, 0.0};  // lateral wall-grain contact

  template <class V>
  void fields(V& v) {
    v.object("contact", contact, "lateral wall-grain contact law");
  }
};

struct Membrane {
  int beads = 300;                         // boundary particles in the ring, -
  double bead_diameter = 0;                // m; 0 = bead_fraction x link spacing
  double bead_fraction = 0.8;              // bead diameter / link spacing when bead_diameter = 0, -
  double link_slack = 0.3;                 // a link goes taut at (1 + slack) x the built spacing, -
  double density = 2500;                   // kg/m^3
  ContactMaterial contact{1e8, 1e8, 0.0};  // bead-grain and bead-bead contact
  int link_velocity_iterations = 8;        // Box2D's velocity passes over the links per step, -
  int link_position_iterations = 3;        // Box2D's position passes over the links per step, -
  bool beads_rotate = false;               // beads turn under contact torques, -

  template <class V>
  void fields(V& v) {
    v.integer("beads", beads, between(12, 1e6), "boundary particles in the ring");
    v.number("bead_diameter", bead_diameter, "m", nonnegative(), "bead diameter; 0 = bead_fraction x link spacing");
    v.number("bead_fraction", bead_fraction, "-", above_up_to(0, 1),
             "bead diameter / link spacing (the N links close the ring; gaps let the ring shorten)");
    v.number("link_slack", link_slack, "-", between(0, 1),
             "links go taut at (1 + link_slack) x the spacing they were built at, so the ring can follow the "
             "grains' surface and bulge a little before it carries hoop tension");
    v.number("density", density, "kg/m^3", positive(), "bead density");
    v.object("contact", contact, "contact law of the beads");
    v.integer("link_velocity_iterations", link_velocity_iterations, between(1, 100),
              "Box2D's velocity iterations over the links per step (Gauss-Seidel around the ring)");
    v.integer("link_position_iterations", link_position_iterations, between(0, 100),
              "Box2D's position iterations over the links per step (stretch beyond the taut length corrected)");
    v.flag("beads_rotate", beads_rotate,
           "beads turn under contact torques; default false: a membrane element does not roll (frictionless on "
           "the grains, a rolling bead on a platen is a ball bearing and the specimen slides sideways between "
           "the platens under any net lateral force)");
  }
};

struct Consolidation {
  double sigma3 = 100e3;             // Pa, isotropic confining stress
  double friction = 0.5;             // grain friction while consolidating, -
  double rolling_friction = 0;       // grain rolling resistance mu_r while consolidating, -
  double stress_tolerance = 0.01;    // relative error of wall and membrane stress, -
  double unbalanced = 1e-4;          // mean unbalanced / mean contact force, -
  double max_time = 1.0;             // s of simulated time before giving up

  template <class V>
  void fields(V& v) {
    v.number("sigma3", sigma3, "Pa", positive(), "isotropic consolidation stress");
    v.number("friction", friction, "-", nonnegative(),
             "grain friction while consolidating (the test's own, grains.contact.friction, is set for shear, "
             "so tests of different friction share one specimen)");
    v.number_if_used("rolling_friction", rolling_friction, "-", nonnegative(),
                     "grain rolling resistance mu_r while consolidating (grains.contact.rolling_friction is the "
                     "shear's)");
    v.number("stress_tolerance", stress_tolerance, "-", above_up_to(0, 1),
             "equilibrium: wall stresses within this relative error of sigma3");
    v.number("unbalanced", unbalanced, "-", positive(),
             "equilibrium: mean unbalanced force / mean contact force below this");
    v.number("max_time", max_time, "s", positive(), "simulated time allowed to reach equilibrium");
  }
};

enum class ShearMethod { drained, undrained_coupled, constant_volume };
inline constexpr Named<ShearMethod> kShearMethods[] = {{ShearMethod::drained, "drained"},
                                                       {ShearMethod::undrained_coupled, "undrained_coupled"},
                                                       {ShearMethod::constant_volume, "constant_volume"}};
inline const char* name_of(ShearMethod m) { return enum_name(m, kShearMethods); }

// Cyclic loading of an undrained test (instead of the monotonic compression to
// axial_strain_end): two-way, sinusoidal, from the consolidated state.
enum class CyclicControl { stress, strain };
inline constexpr Named<CyclicControl> kCyclicControls[] = {{CyclicControl::stress, "stress"},
                                                           {CyclicControl::strain, "strain"}};
struct Cyclic {
  CyclicControl control = CyclicControl::stress;
  double csr = 0.2;                    // -, cyclic stress ratio q_amplitude / (2 sigma3')
  double strain_amplitude = 0.005;     // -, axial strain amplitude (strain control)
  double frequency = 10;               // Hz
  double cycles = 20;                  // -, cycles to run
  bool stop_at_liquefaction = false;   // stop once both criteria are met
  double ru_liquefaction = 0.95;       // -, criterion: excess pore-pressure ratio
  double strain_liquefaction = 0.05;   // -, criterion: double-amplitude axial strain in a cycle
  double axial_strain_limit = 0.15;    // -, |axial strain| at which the test stops (platen travel)
  double servo_gain = 0.3;             // -, stress control: fraction of the deviator error removed per step
  double max_strain_rate = 2;          // 1/s, stress control: the top platen's speed limit / H0
  double end_cap_time = 1e-3;          // s, strain control: time constant of the end caps' pull
  double deviator_feedback = 0;        // -, stress control: gain of the half-cycle amplitude loop (0: open loop)
  double seating = 0.02;               // -, the platen's least load, x sigma3'
  int rows_per_cycle = 200;            // -, series rows per cycle
  std::vector<double> frames_at_cycles{};  // cycles that get a frame and a fabric rose
  double laboratory_frequency = 0;     // Hz; > 0: k scaled by frequency / this

  template <class V>
  void fields(V& v) {
    enum_choice(v, "control", control, kCyclicControls,
                "stress: the deviator q = sigma1 - sigma3 follows q_amplitude sin(2 pi f t), q_amplitude = "
                "2 csr sigma3' (the top platen's servo); strain: the axial strain follows strain_amplitude "
                "sin(2 pi f t)");
    v.number("csr", csr, "-", above_up_to(0, 2), "cyclic stress ratio q_amplitude / (2 sigma3') (stress control)");
    v.number("strain_amplitude", strain_amplitude, "-", above_up_to(0, 0.2), "axial strain amplitude (strain control)");
    v.number("frequency", frequency, "Hz", positive(), "loading frequency");
    v.number("cycles", cycles, "-", above_up_to(0, 1e6), "cycles to run (the test ends there unless it stops earlier)");
    v.flag("stop_at_liquefaction", stop_at_liquefaction,
           "stop once both liquefaction criteria are met (else run on to `cycles`)");
    v.number("ru_liquefaction", ru_liquefaction, "-", above_up_to(0, 1), "liquefaction criterion: ru = du / sigma3' reaches this");
    v.number("strain_liquefaction", strain_liquefaction, "-", above_up_to(0, 1),
             "liquefaction criterion: double-amplitude axial strain within one period reaches this");
    v.number("axial_strain_limit", axial_strain_limit, "-", above_up_to(0, 0.5),
             "|axial strain| at which the test stops (the platens' travel), status completed with stop_reason");
    v.number("servo_gain", servo_gain, "-", above_up_to(0, 1),
             "stress control: fraction of the deviator error the top platen removes per step, on the stiffness "
             "of its contacts");
    v.number("max_strain_rate", max_strain_rate, "1/s", positive(),
             "stress control: the top platen's speed limit over the initial height (keeps the servo from "
             "ringing once the skeleton has lost its stiffness)");
    v.number("end_cap_time", end_cap_time, "s", positive(),
             "strain control: time over which the end caps' pull works off a seating-load error (extension)");
    v.number("deviator_feedback", deviator_feedback, "-", between(0, 1),
             "stress control: the fraction of a half cycle's shortfall of the measured deviator's peak (the "
             "filtered q against 2 csr sigma3') added to that side's load for the next half cycle: the top "
             "platen's in compression, the end caps' pull in extension, whose own loads differ from q by the "
             "bottom platen's share and the caps' reach; 0: open loop, each load set from the target alone");
    v.number("seating", seating, "-", above_up_to(0, 0.5),
             "the top platen's least load over W, as a fraction of sigma3': it keeps touching the specimen, "
             "whose height it measures, while the end caps carry the extension");
    v.integer("rows_per_cycle", rows_per_cycle, between(8, 100000), "series rows per cycle");
    v.numbers("frames_at_cycles", frames_at_cycles, "-", between(0, 1e6), 0, 1000,
              "cycles that get a frame (with frames declared) and a fabric rose; one is also taken at "
              "liquefaction and at the end");
    v.number("laboratory_frequency", laboratory_frequency, "Hz", at_least(0),
             "the laboratory's frequency the test stands for (0 = off): with a fluid, k_initial is scaled by "
             "frequency / this, so that the drainage number is the laboratory's");
  }
};

// How a monotonic shear's critical state is found in its rows (observe/critical_state.h):
// windows of `window` axial strain over which q and p' (over the window's mean p') and e
// change per unit axial strain by less than the rates below, least-squares slopes. The
// defaults allow a change over the window of a tenth of p' and 0.01 in e: the size of
// the fluctuations a 1228-grain specimen shows at large strain (docs/critical-state.md).
struct CriticalStateCriterion {
  double window = 0.10;              // -, axial strain
  double max_stress_rate = 1.0;      // -, |dq/deps1| / p' and |dp'/deps1| / p'
  double max_void_ratio_rate = 0.1;  // -, |de/deps1|

  template <class V>
  void fields(V& v) {
    v.number("window", window, "-", above_up_to(0, 0.5), "axial strain window over which the rates are fitted");
    v.number("max_stress_rate", max_stress_rate, "-", positive(),
             "largest |dq/deps1| and |dp'/deps1| at critical state, over the window's mean p' (or over "
             "sin_phi_min_mean_stress x sigma3' when p' is below it: the stresses' noise floor)");
    v.number("max_void_ratio_rate", max_void_ratio_rate, "-", positive(), "largest |de/deps1| at critical state");
  }
};

struct Shear {
  ShearMethod method = ShearMethod::drained;
  double axial_strain_end = 0.10;  // -, stop at this axial strain
  double strain_rate = 0.5;        // 1/s, top wall velocity / initial height
  double servo_stiffness = 5e7;    // Pa, constant_volume: skeleton modulus estimate
  double servo_time = 1e-3;        // s, constant_volume: servo time constant
  std::optional<Cyclic> cyclic;    // cyclic loading instead of monotonic compression
  CriticalStateCriterion critical_state;
  double sin_phi_min_mean_stress = 0.1;  // -, x sigma3': sin phi' read only where p' is above

  template <class V>
  void fields(V& v) {
    enum_choice(v, "method", method, kShearMethods,
             "test method (Table 6): drained (no fluid), undrained_coupled (needs fluid), or constant_volume "
             "(no fluid; the membrane pressure holds the area, u = sigma3 - sigma3')");
    v.number("servo_stiffness", servo_stiffness, "Pa", positive(),
             "constant_volume: skeleton bulk modulus estimate of the area servo");
    v.number("servo_time", servo_time, "s", positive(), "constant_volume: time constant of the area servo");
    v.number("axial_strain_end", axial_strain_end, "-", above_up_to(0, 0.5), "axial strain at which shearing stops");
    v.number("strain_rate", strain_rate, "1/s", positive(), "axial strain rate (top wall velocity / height)");
    v.object("critical_state", critical_state, "how the critical state is found in a monotonic shear's rows");
    v.number("sin_phi_min_mean_stress", sin_phi_min_mean_stress, "-", between(0, 1),
             "monotonic: sin phi' (its peak, values at strains, plateaus) read only at rows where p' = "
             "(sigma1' + sigma3') / 2 is at least this fraction of sigma3'; below it the ratio is noise");
    v.component("cyclic", cyclic,
                "cyclic undrained loading to liquefaction instead of compression to axial_strain_end "
                "(undrained_coupled or constant_volume)");
  }
};

// Where a prepared (consolidated) specimen is kept, so tests share one.
struct SpecimenCache {
  std::string file;  // path (relative to the working directory); "" = prepare in the run only
  bool same_preparation = true;  // load the file only if made from this scene's preparation settings

  template <class V>
  void fields(V& v) {
    v.text("file", file,
           "prepared specimen file: loaded when it exists and was made from the same preparation "
           "settings, else prepared and saved there; \"\" = prepare in the run");
    v.flag("same_preparation", same_preparation,
           "false: shear the file's specimen even if it was prepared with other settings (one specimen "
           "sheared at several time steps, as `porebox study` does); the summary says so");
  }
};

// The pore-pressure overlay of the coupled method (docs/model.md).
enum class SolverMethod { direct, cg, fixed_point };
inline constexpr Named<SolverMethod> kSolverMethods[] = {
    {SolverMethod::direct, "direct"}, {SolverMethod::cg, "cg"}, {SolverMethod::fixed_point, "fixed_point"}};
enum class CellStrain { pore_volume, paper_eq3 };
inline constexpr Named<CellStrain> kCellStrains[] = {{CellStrain::pore_volume, "pore_volume"},
                                                     {CellStrain::paper_eq3, "paper_eq3"}};
enum class FlowBoundary { no_flow, drained };
inline constexpr Named<FlowBoundary> kFlowBoundaries[] = {{FlowBoundary::no_flow, "no_flow"},
                                                          {FlowBoundary::drained, "drained"}};
enum class DragLaw { ergun, seepage };
inline constexpr Named<DragLaw> kDragLaws[] = {{DragLaw::ergun, "ergun"}, {DragLaw::seepage, "seepage"}};
enum class PressureIncrement { after_solve, in_solve };
inline constexpr Named<PressureIncrement> kPressureIncrements[] = {{PressureIncrement::after_solve, "after_solve"},
                                                                   {PressureIncrement::in_solve, "in_solve"}};

struct Fluid {
  int cells_x = 3;                       // grid columns, -
  int cells_y = 6;                       // grid rows, -
  double water_bulk_modulus = 2e9;       // Bw, Pa
  double viscosity = 1e-3;               // mu_f, Pa s
  double density = 1000;                 // rho_f, kg/m^3
  double unit_weight = 9810;             // gamma_w, N/m^3
  double permeability = 1e-5;            // k_initial, m/s
  double laboratory_strain_rate = 0;     // 1/s; > 0: k scaled by the model's speed-up over it
  double alpha = 0.6;                    // theta scheme weight (eq 14), -
  SolverMethod solver = SolverMethod::direct;  // Eigen LDLT, conjugate gradients on its factors, the paper's fixed point
  int iterations = 3;                    // fixed-point iterations per step, -
  CellStrain strain = CellStrain::pore_volume;  // per-cell volumetric strain
  PressureIncrement increment = PressureIncrement::after_solve;  // where du = B eps_v (eq 6) enters
  FlowBoundary left = FlowBoundary::no_flow, right = FlowBoundary::no_flow;
  FlowBoundary bottom = FlowBoundary::no_flow, top = FlowBoundary::no_flow;
  bool buoyancy = true;                  // eqs (18), (19)
  bool drag = true;                      // the drag of drag_law on the grains
  DragLaw drag_law = DragLaw::ergun;     // eq (20), the paper's; or seepage, -n grad u
  double cavitation_suction = 0;         // how far u may fall below its start before the water cavitates, Pa; 0 = no limit

  template <class V>
  void fields(V& v) {
    v.integer("cells_x", cells_x, between(1, 4096), "grid columns (3 in the paper)");
    v.integer("cells_y", cells_y, between(1, 4096), "grid rows (6 in the paper)");
    v.number("water_bulk_modulus", water_bulk_modulus, "Pa", positive(), "water bulk modulus Bw (eq 4)");
    v.number("viscosity", viscosity, "Pa s", positive(), "water viscosity mu_f (eq 20)");
    v.number("density", density, "kg/m^3", positive(), "water density rho_f (eq 20)");
    v.number("unit_weight", unit_weight, "N/m^3", positive(), "water unit weight gamma_w (Darcy)");
    v.number("permeability", permeability, "m/s", positive(), "initial permeability k_initial (eq 13)");
    v.number("laboratory_strain_rate", laboratory_strain_rate, "1/s", at_least(0),
             "the laboratory's axial strain rate the test stands for (0 = off): k_initial is then scaled by "
             "shear.strain_rate / this, so that the drainage number (a cell's consolidation time against the "
             "loading time) is the laboratory's, not the sped-up model's");
    v.number("alpha", alpha, "-", between(0.5, 1), "theta-scheme weight of the new pressure (eq 14)");
    enum_choice(v, "solver", solver, kSolverMethods,
             "pressure solve: sparse Cholesky (refined on kept factors), conjugate gradients preconditioned by "
             "the kept factors (to 1e-10 of the right side; cheaper on fine grids), or the paper's fixed-point iteration");
    v.integer("iterations", iterations, between(1, 100000), "fixed-point iterations per step");
    enum_choice(v, "strain", strain, kCellStrains,
             "cell volumetric strain: pore_volume = -d(n V)/V, conserving the specimen's pore volume as grains "
             "cross cells (default); paper_eq3 = (n1 - n2)/(1 - n2) as eq (3), which is not");
    enum_choice(v, "increment", increment, kPressureIncrements,
                "where the step's pressure increment du = B eps_v (eq 6) enters: after_solve adds it to the solved "
                "pressure (eq 15, the paper's); in_solve makes it the theta scheme's source, so that a cell which "
                "drains within a step keeps only what its drainage leaves of it (docs/stability.md)");
    for (auto side : {std::pair<const char*, FlowBoundary*>{"left", &left}, {"right", &right},
                      {"bottom", &bottom}, {"top", &top}})
      enum_choice(v, side.first, *side.second, kFlowBoundaries,
                  "boundary of that side: no flow (undrained membrane) or drained (u = 0)");
    v.flag("buoyancy", buoyancy, "apply buoyancy -grad(u) Vp (eqs 18, 19)");
    v.flag("drag", drag, "apply the fluid's drag on the grains, by drag_law (Ergun, eq 20, or the seepage force)");
    enum_choice(v, "drag_law", drag_law, kDragLaws,
             "ergun: eq (20) on the Darcy velocity, the paper's (at its k far below the pressure gradient, so "
             "buoyancy and the membrane push leave a net force n grad(u) per unit volume on the solid); "
             "seepage: the drag that balances the fluid, -n grad(u) (Darcy's law as the fluid's momentum "
             "balance), with the membrane's pore pressure taken at the boundary (the bead's cell value extended "
             "by the cell's gradient), so the fluid's forces on the solid sum to zero");
    v.number_if_used("cavitation_suction", cavitation_suction, "Pa", nonnegative(),
                     "the pore water cavitates where u falls this far below its value at the start of shearing "
                     "(a laboratory test: its back pressure plus one atmosphere), and u is held there while the "
                     "cell's pore volume grows (0 = no limit; docs/model.md)");
  }
};

struct Output {
  double series_strain_interval = 1e-4;  // -, a series row per this much axial strain (shear)
  int series_every_steps = 1000;         // -, a series row at least every this many steps
  std::vector<double> fabric_strains{0.0, 0.01, 0.061, 0.10};  // -, axial strains of the fabric roses (Figs. 12-14)
  bool plots = true;                     // write plots.gp and run gnuplot on it
  bool contact_mobilisation = false;     // series and summary get the shares of contacts at their caps

  template <class V>
  void fields(V& v) {
    v.number("series_strain_interval", series_strain_interval, "-", positive(),
             "axial strain between rows of series.csv while shearing");
    v.integer("series_every_steps", series_every_steps, between(1, 1e9),
              "steps between rows of series.csv at the latest");
    v.numbers("fabric_strains", fabric_strains, "-", between(0, 0.5), 0, 100,
              "axial strains at which fabric/ gets the contact orientation and force roses (CSV and PNG)");
    v.flag("plots", plots,
           "write plots.gp next to series.csv and run gnuplot on it (curves.png); without gnuplot the script is "
           "still written");
    v.flag_if_used("contact_mobilisation", contact_mobilisation,
                   "series.csv and summary.json get the shares of grain-grain contacts sliding (|Fs| at mu Fn) "
                   "and at the rolling cap (|M| at mu_r R* Fn)");
  }
};

// Frames rendered headlessly to PNG during shear (render_frame.h). Built only when
// the scene declares `frames`.
enum class FrameField { displacement, pore_pressure, rotation, shear_strain, none };
inline constexpr Named<FrameField> kFrameFields[] = {{FrameField::displacement, "displacement"},
                                                     {FrameField::pore_pressure, "pore_pressure"},
                                                     {FrameField::rotation, "rotation"},
                                                     {FrameField::shear_strain, "shear_strain"},
                                                     {FrameField::none, "none"}};

struct Frames {
  double interval_strain = 0.0;           // -, a frame every this much axial strain; 0 = only at_strains
  std::vector<double> at_strains{0.10};   // -, axial strains that get a frame
  int width = 900;                        // px, image width (height follows the specimen)
  FrameField field = FrameField::displacement;  // colour of the grains
  bool force_network = true;              // contact force lines, width proportional to force
  bool pressure_grid = true;              // translucent heat map of the pore grid (with fluid)
  bool displacement_vectors = false;      // arrows from the start of shear
  double vector_scale = 1.0;              // -, arrow length / displacement

  template <class V>
  void fields(V& v) {
    v.number("interval_strain", interval_strain, "-", between(0, 0.5),
             "axial strain between frames; 0 = only at_strains");
    v.numbers("at_strains", at_strains, "-", between(0, 0.5), 0, 1000, "axial strains that get a frame");
    v.integer("width", width, between(200, 8000), "image width in pixels (height follows the specimen)");
    enum_choice(v, "field", field, kFrameFields,
             "grain colour: displacement magnitude since shear began, pore pressure of the grain's cell, "
             "rotation since shear began, local shear strain (shear-band indicator), or none");
    v.flag("force_network", force_network, "draw contact forces as lines of width proportional to the force");
    v.flag("pressure_grid", pressure_grid, "draw the pore grid as a translucent heat map (needs fluid)");
    v.flag("displacement_vectors", displacement_vectors, "draw displacement arrows since shear began");
    v.number("vector_scale", vector_scale, "-", positive(), "arrow length / displacement");
  }
};

// ParaView output of the shear (observe/vtk_output.h): the bodies, their contacts, the
// pore grid and the walls as VTK XML files under DIR/vtk/, binary appended, with one
// .pvd collection per kind. Built only when the scene declares `vtk`.
struct Vtk {
  int every_steps = 0;                // -, a frame every this many steps; 0 = none
  double interval_strain = 0.001;     // -, a frame every this much axial strain; 0 = none
  std::vector<double> at_strains{};   // -, axial strains that get a frame
  double every_cycles = 0;            // -, a cyclic test: a frame every this many cycles; 0 = none
  std::vector<double> at_cycles{};    // -, a cyclic test: cycles that get a frame
  bool at_liquefaction = true;        // a cyclic test: a frame when each liquefaction criterion is met
  bool contacts = true;               // the contacts as lines (contacts_*.vtp)
  bool pore_grid = true;              // the pore grid's cells (pore_grid_*.vtr), with a fluid
  bool walls = true;                  // the platens as lines (walls_*.vtp)

  template <class V>
  void fields(V& v) {
    v.integer("every_steps", every_steps, between(0, 1e9), "steps between frames; 0 = not by steps");
    v.number("interval_strain", interval_strain, "-", between(0, 0.5),
             "axial strain between frames (the first at 0); 0 = not by strain");
    v.numbers("at_strains", at_strains, "-", between(0, 0.5), 0, 1000, "axial strains that get a frame too");
    v.number("every_cycles", every_cycles, "-", between(0, 1e6),
             "a cyclic test: cycles between frames (the first at 0); 0 = not by cycles");
    v.numbers("at_cycles", at_cycles, "-", between(0, 1e6), 0, 1000, "a cyclic test: cycles that get a frame too");
    v.flag("at_liquefaction", at_liquefaction, "a cyclic test: a frame when each liquefaction criterion is first met");
    v.flag("contacts", contacts, "write the contacts as lines with their forces");
    v.flag("pore_grid", pore_grid, "write the pore grid's cells with u, porosity, permeability (needs fluid)");
    v.flag("walls", walls, "write the platens as lines");
  }
};

// Written by `porebox run` into the resolved scene.json: what produced it. Read
// back without effect, so a resolved scene runs again as it is.
struct Provenance {
  std::string version;  // porebox version
  std::string box2d;    // Box2D version and build

  template <class V>
  void fields(V& v) {
    v.text("version", version, "porebox version that wrote this resolved scene (informational)");
    v.text("box2d", box2d, "Box2D version and build that wrote it (informational)");
  }
};

struct Scene {
  std::string name = "scene";
  std::string description;
  std::int64_t seed = 1;
  std::vector<double> gravity{0.0, 0.0};  // m/s^2
  Grains grains{};
  Damping damping{};
  TimeStep time{};
  Generation generation{};
  std::optional<Walls> walls;
  std::optional<Membrane> membrane;
  std::optional<LateralWalls> lateral_walls;
  std::optional<Consolidation> consolidation;
  std::optional<Shear> shear;
  std::optional<Fluid> fluid;
  SpecimenCache specimen{};
  Output output{};
  std::optional<Frames> frames;
  std::optional<Vtk> vtk;
  std::optional<Provenance> porebox;

  template <class V>
  void fields(V& v) {
    v.text("name", name, "label used in outputs");
    v.text("description", description, "free text");
    v.integer("seed", seed, between(0, 9.0e15), "random seed of specimen generation");
    v.numbers("gravity", gravity, "m/s^2", any_number(), 2, 2, "gravity vector (none in the paper's tests)");
    v.object("grains", grains, "inner particles (Table 3)");
    v.object("damping", damping, "damping of every body");
    v.object("time", time, "time step");
    v.object("generation", generation, "specimen generation (Fig. 5)");
    v.component("walls", walls, "rigid top and bottom walls (Table 4)");
    v.component("membrane", membrane, "ring of boundary particles with tension-only links");
    v.component("lateral_walls", lateral_walls,
                "rigid vertical walls in place of the membrane (a biaxial test between four walls)");
    v.component("consolidation", consolidation, "isotropic consolidation (needs walls and membrane)");
    v.component("shear", shear, "biaxial shear (needs consolidation)");
    v.component("fluid", fluid, "pore-pressure overlay of the coupled undrained method (needs shear)");
    v.object("specimen", specimen, "sharing a prepared specimen between runs");
    v.object("output", output, "what is written and how often");
    v.component("frames", frames, "PNG frames of the specimen during shear");
    v.component("vtk", vtk, "ParaView files of the specimen, its contacts and the pore grid during shear");
    v.component("porebox", porebox, "provenance written by porebox run (informational, ignored)");
  }
};

// k_initial the scene's pore fluid runs with, m/s: fluid.permeability, scaled by the
// loading's speed-up over the laboratory's when the scene names the laboratory's rate
// (monotonic: fluid.laboratory_strain_rate; cyclic: shear.cyclic.laboratory_frequency),
// so the drainage number L^2 gamma_w rate / (k M) is the laboratory's.
inline double permeability_used(const Scene& s) {
  if (!s.fluid) return 0;
  double rate = 0, laboratory = 0;  // the model's and the laboratory's, in one unit
  if (s.shear && s.shear->cyclic) {
    rate = s.shear->cyclic->frequency;
    laboratory = s.shear->cyclic->laboratory_frequency;
  } else if (s.shear) {
    rate = s.shear->strain_rate;
    laboratory = s.fluid->laboratory_strain_rate;
  }
  return laboratory > 0 ? s.fluid->permeability * rate / laboratory : s.fluid->permeability;
}

}  // namespace porebox
