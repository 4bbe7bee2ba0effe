#include "sim/cyclic_loading.h"

#include <algorithm>
#include <cmath>

#include "base/constants.h"
#include "base/state_fields.h"
#include "observe/fabric.h"
#include "sim/fluid_coupling.h"
#include "specimen/measure.h"
#include "specimen/membrane.h"
#include "specimen/servo.h"

namespace porebox {

namespace {

double finite_or_nan(double v) { return std::isfinite(v) ? v : NAN; }

}  // namespace

CyclicLoading::CyclicLoading(const Cyclic& c, double sigma3, double H0, double kn_wall, double d50, double density)
    : c_(c), sigma3_eff0_(sigma3), H0_(H0), kn_wall_(kn_wall), d50_(d50), density_(density),
      seating_(c.seating * sigma3) {
  s_.end_pull = -seating_;
}

std::string CyclicLoading::state() const { return encode_fields(s_); }

void CyclicLoading::restore(const std::string& bytes, const std::string& file) {
  decode_fields(bytes, s_, file, "checkpoint (cyclic loading)");
}

double CyclicLoading::deviator_target(double t) const { return amplitude() * std::sin(2.0 * kPi * c_.frequency * t); }

void CyclicLoading::on_motion(StepContext& ctx) {
  Assembly& a = ctx.a;
  DemWorld& w = *a.world;
  const double dt = a.dt;
  const Vec2 n = w.wall_normal(a.top);  // into the specimen
  double v = 0;                         // along n
  if (c_.control == CyclicControl::strain) {
    // The platen to where the imposed strain is at the end of this step.
    const double strain_now = (H0_ - ctx.m.height) / H0_;
    const double target = c_.strain_amplitude * std::sin(2.0 * kPi * c_.frequency * (a.time + dt));
    v = (target - strain_now) * H0_ / dt;
  } else {
    // The platen carries the compression and the seating load: q_target - end pull.
    const double q = deviator_target(a.time + dt);
    const double target = std::max(q, 0.0) * (1.0 + s_.push_correction / amplitude()) + seating_;
    const double width = ctx.m.area / ctx.m.height;
    const WallServo servo{c_.servo_gain, kn_wall_, c_.max_strain_rate * H0_};
    v = servo.speed(target - s_.platen_stress, width, s_.platen_contacts, dt);
  }
  w.set_wall_velocity(a.top, v * n.x, v * n.y);
  w.set_wall_velocity(a.bottom, 0, 0);
}

void CyclicLoading::on_boundary(StepContext& ctx) {
  Assembly& a = ctx.a;
  const double dt = a.dt;
  const double width = ctx.m.area / ctx.m.height;
  if (c_.control == CyclicControl::stress) {
    // The pull the target asks for over W, on the length of the upper end the caps
    // act on (their 45-degree limits; the last step's, W at first).
    const double extent = s_.top_extent > 0 ? s_.top_extent : width;
    const double q = std::min(deviator_target(a.time + dt), 0.0);
    s_.end_pull = std::min(0.0, q * (1.0 - s_.pull_correction / amplitude()) - seating_) * width / extent;
  } else {
    // Integral control of the platen's seating load: pull harder while the specimen
    // leaves the platen, let go while the platen pushes; never a push, never more than
    // the cell pressure (the beads would leave the grains).
    s_.end_pull += dt / c_.end_cap_time * (wall_load(*a.world, a.top) * ctx.m.height / ctx.m.area - seating_);
    s_.end_pull = std::clamp(s_.end_pull, -sigma3_eff0_, -seating_);
  }
  const DemWorld& w = *a.world;
  const double y_mid = 0.5 * (w.position(a.top).y + w.position(a.bottom).y);
  s_.top_force = apply_end_cap_pressure(*a.world, a.ring, ctx.m.boundary, s_.end_pull, y_mid);
  if (s_.end_pull != 0) s_.top_extent = -s_.top_force / s_.end_pull;
}

double CyclicLoading::deviator(const StepContext& ctx) const {
  // The caps' force on the top end is upward (> 0) for a pull: it takes from the axial load.
  const Assembly& a = ctx.a;
  const double load = 0.5 * (wall_load(*a.world, a.top) + wall_load(*a.world, a.bottom));
  return load * ctx.m.height / ctx.m.area - s_.top_force * ctx.m.height / ctx.m.area;
}

void CyclicLoading::on_observe(StepContext& ctx) {
  const Assembly& a = ctx.a;
  const double strain = ctx.strain;
  const double u = mean_pore_pressure(ctx), q = deviator(ctx);
  double p_eff = ctx.sigma3 + 0.5 * q - u;
  if (capture_due()) capture(ctx, u, p_eff);  // this step kept its contact records
  // What the platen's servo reads at the next step (kept, so a resumed run reads it too).
  s_.platen_stress = wall_load(*a.world, a.top) * ctx.m.height / ctx.m.area;
  s_.platen_contacts = wall_contacts(*a.world, a.top);
  const double n = cycles(a.time);
  const int cycle = int(std::floor(n));
  if (c_.control == CyclicControl::stress && c_.deviator_feedback > 0) feed_back(n);
  if (cycle > s_.cycle) {
    s_.per_cycle.push_back({s_.cycle + 1, double_amplitude(), s_.cycle_ru_max, s_.cycle_p_min,
                            double(a.world->contacts().size()), s_.cycle_inertial_max,
                            0.5 * (s_.cycle_q_max - s_.cycle_q_min)});
    s_.cycle_q_min = INFINITY;
    s_.cycle_q_max = -INFINITY;
    s_.cycle = cycle;
    s_.cycle_inertial_max = 0;
    s_.strain_min = INFINITY;
    s_.strain_max = -INFINITY;
    s_.cycle_ru_max = -INFINITY;
    s_.cycle_p_min = INFINITY;
  }
  // ru filtered over a hundredth of a period (exponential average): the stiff pore
  // water rings at the grains' time scale, and a one-step spike is not liquefaction.
  const double tau = 0.01 / c_.frequency, dt = a.time - s_.last_time;
  const double w = s_.last_time < 0 ? 1.0 : std::min(1.0, dt / tau);
  s_.ru_filtered += w * (ru(u) - s_.ru_filtered);
  s_.p_filtered += w * (p_eff - s_.p_filtered);
  s_.q_filtered += w * (q - s_.q_filtered);
  s_.cycle_q_min = std::min(s_.cycle_q_min, s_.q_filtered);
  s_.cycle_q_max = std::max(s_.cycle_q_max, s_.q_filtered);
  s_.last_time = a.time;
  const double r = s_.ru_filtered;
  p_eff = s_.p_filtered;
  s_.strain_min = std::min(s_.strain_min, strain);
  s_.strain_max = std::max(s_.strain_max, strain);
  s_.cycle_ru_max = std::max(s_.cycle_ru_max, r);
  s_.cycle_p_min = std::min(s_.cycle_p_min, p_eff);
  s_.ru_max = std::max(s_.ru_max, r);
  s_.p_min = std::min(s_.p_min, p_eff);
  const double inertial = inertial_number(ctx);
  s_.cycle_inertial_max = std::max(s_.cycle_inertial_max, inertial);
  s_.inertial_max = std::max(s_.inertial_max, inertial);
  if (std::isnan(s_.n_ru) && r >= c_.ru_liquefaction) {
    s_.n_ru = n;
    s_.pending_ru = true;
  }
  if (std::isnan(s_.n_strain) && double_amplitude() >= c_.strain_liquefaction) {
    s_.n_strain = n;
    s_.pending_strain = true;
  }
  auto first = [n](double& at, bool met) {
    if (std::isnan(at) && met) at = n;
  };
  first(s_.n_ru_90, r >= kOtherCriteria.ru);
  first(s_.n_strain_2p5, double_amplitude() >= kOtherCriteria.double_amplitude);
  first(s_.n_p_5pct, p_eff <= kOtherCriteria.mean_effective_stress * sigma3_eff0_);
  const char* why = end_reason(ctx);
  if (why) {
    s_.stop_reason = why;
    ctx.last = ctx.stop = true;
  }
  ctx.cycle = StepContext::Cycle{n,
                                 q,
                                 c_.control == CyclicControl::stress ? deviator_target(a.time) : 0.0,
                                 ru(u),
                                 s_.ru_filtered,
                                 double_amplitude(),
                                 s_.end_pull,
                                 why};
}

void CyclicLoading::feed_back(double n) {
  // Each correction is held to the amplitude: a specimen that cannot carry the target
  // (liquefied) does not wind the loop up without bound.
  const double g = c_.deviator_feedback;
  const int cycle = int(std::floor(n));
  if (cycle > s_.cycle) {  // an extension half ended
    s_.pull_correction = std::clamp(s_.pull_correction + g * (-amplitude() - s_.cycle_q_min), -amplitude(), amplitude());
    s_.compression_fed_back = false;
  } else if (!s_.compression_fed_back && n - cycle >= 0.5) {  // the compression half ended
    s_.push_correction = std::clamp(s_.push_correction + g * (amplitude() - s_.cycle_q_max), -amplitude(), amplitude());
    s_.compression_fed_back = true;
  }
}

void CyclicLoading::capture(StepContext& ctx, double u, double p_eff) {
  const Assembly& a = ctx.a;
  const Fabric f = measure_fabric(*a.world);
  const MomentRecord state{true,
                           cycles(a.time),
                           a.time,
                           ctx.strain,
                           ru(u),
                           p_eff,
                           deviator(ctx),
                           f.contacts,
                           coordination_number(a),
                           f.orientation.a,
                           f.force.a};
  if (s_.pending_ru) {
    s_.state_ru = state;
    ctx.moments[std::size_t(ctx.moment_count++)] = "liquefaction_ru";
  }
  if (s_.pending_strain) {
    s_.state_strain = state;
    ctx.moments[std::size_t(ctx.moment_count++)] = "liquefaction_strain";
  }
  s_.pending_ru = s_.pending_strain = false;
}

// I = |d eps1 / dt| d50 sqrt(rho_s / p'): the platen's speed into the specimen over H0 is
// the strain rate this step moves at.
double CyclicLoading::inertial_number(const StepContext& ctx) const {
  const Assembly& a = ctx.a;
  const DemWorld& w = *a.world;
  const Vec2 n = w.wall_normal(a.top), v = w.velocity(a.top);
  const double rate = std::fabs(v.x * n.x + v.y * n.y) / H0_;
  const double p = std::max(s_.p_filtered, kOtherCriteria.mean_effective_stress * sigma3_eff0_);
  return rate * d50_ * std::sqrt(density_ / p);
}

const char* CyclicLoading::end_reason(const StepContext& ctx) const {
  if (capture_due()) return nullptr;  // the moment's state first
  if (cycles(ctx.a.time) >= c_.cycles - 1e-12) return "cycles";
  if (std::fabs(ctx.strain) >= c_.axial_strain_limit) return "axial_strain_limit";
  if (c_.stop_at_liquefaction && liquefied()) return "liquefaction";
  return nullptr;
}

void CyclicLoading::summarise(const StepContext& ctx, Summary& s) const {
  const double time = ctx.a.time;
  s.cyclic_control = c_.control == CyclicControl::stress ? "stress" : "strain";
  s.stop_reason = s_.stop_reason;
  if (c_.control == CyclicControl::stress) s.cyclic_stress_ratio = c_.csr;
  else s.cyclic_strain_amplitude = c_.strain_amplitude;
  s.frequency_Hz = c_.frequency;
  s.cycles_completed = cycles(time);
  s.cycles_to_liquefaction_ru = s_.n_ru;  // NaN: written as null
  s.cycles_to_liquefaction_strain = s_.n_strain;
  s.cycles_to_ru_0p90 = s_.n_ru_90;
  s.cycles_to_double_amplitude_2p5pct = s_.n_strain_2p5;
  s.cycles_to_mean_effective_stress_5pct = s_.n_p_5pct;
  s.pore_pressure_ratio_max = finite_or_nan(s_.ru_max);
  s.mean_effective_stress_min_Pa = finite_or_nan(s_.p_min);
  s.state_at_liquefaction_ru = s_.state_ru;
  s.state_at_liquefaction_strain = s_.state_strain;
  s.per_cycle = s_.per_cycle;
  s.inertial_number_max = s_.inertial_max;
}

}  // namespace porebox
