#include "sim/cyclic_loading.h"

#include <algorithm>
#include <cmath>

#include "base/constants.h"
#include "observe/fabric.h"
#include "specimen/measure.h"
#include "specimen/membrane.h"
#include "specimen/servo.h"

namespace porebox {

namespace {

double finite_or_nan(double v) { return std::isfinite(v) ? v : NAN; }
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }


}  // namespace

CyclicLoading::CyclicLoading(const Cyclic& c, double sigma3, double H0, double kn_wall)
    : c_(c), sigma3_eff0_(sigma3), H0_(H0), kn_wall_(kn_wall), seating_(c.seating * sigma3) {
  s_.end_pull = -seating_;
}

CyclicLoading::CyclicLoading(const Cyclic& c, double sigma3, double H0, double kn_wall, const std::string& saved)
    : CyclicLoading(c, sigma3, H0, kn_wall) {
  const json j = json::parse(saved);
  s_.end_pull = j.at("end_pull").get<double>();
  s_.top_force = j.at("top_force").get<double>();
  s_.top_extent = j.at("top_extent").get<double>();
  s_.platen_stress = j.at("platen_stress").get<double>();
  s_.platen_contacts = j.at("platen_contacts").get<int>();
  s_.ru_filtered = j.at("ru_filtered").get<double>();
  s_.p_filtered = j.at("p_filtered").get<double>();
  s_.last_time = j.at("last_time").get<double>();
  s_.cycle = j.at("cycle").get<int>();
  auto num = [&](const char* k) { return j.at(k).is_null() ? NAN : j.at(k).get<double>(); };
  s_.strain_min = j.at("strain_min").is_null() ? INFINITY : num("strain_min");
  s_.strain_max = j.at("strain_max").is_null() ? -INFINITY : num("strain_max");
  s_.cycle_ru_max = j.at("cycle_ru_max").is_null() ? -INFINITY : num("cycle_ru_max");
  s_.cycle_p_min = j.at("cycle_p_min").is_null() ? INFINITY : num("cycle_p_min");
  s_.ru_max = j.at("ru_max").is_null() ? -INFINITY : num("ru_max");
  s_.p_min = j.at("p_min").is_null() ? INFINITY : num("p_min");
  s_.n_ru = num("n_ru");
  s_.n_strain = num("n_strain");
  s_.pending_ru = j.at("pending_ru").get<bool>();
  s_.pending_strain = j.at("pending_strain").get<bool>();
  s_.state_ru = j.at("state_ru");
  s_.state_strain = j.at("state_strain");
  s_.per_cycle = j.at("per_cycle");
  s_.stop_reason = j.at("stop_reason").get<std::string>();
}

std::string CyclicLoading::state() const {
  // Infinite extremes (nothing seen yet) are written as null; JSON has no infinity.
  json j = {{"end_pull", s_.end_pull},
            {"top_force", s_.top_force},
            {"top_extent", s_.top_extent},
            {"platen_stress", s_.platen_stress},
            {"platen_contacts", s_.platen_contacts},
            {"ru_filtered", s_.ru_filtered},
            {"p_filtered", s_.p_filtered},
            {"last_time", s_.last_time},
            {"cycle", s_.cycle},
            {"strain_min", number_or_null(s_.strain_min)},
            {"strain_max", number_or_null(s_.strain_max)},
            {"cycle_ru_max", number_or_null(s_.cycle_ru_max)},
            {"cycle_p_min", number_or_null(s_.cycle_p_min)},
            {"ru_max", number_or_null(s_.ru_max)},
            {"p_min", number_or_null(s_.p_min)},
            {"n_ru", number_or_null(s_.n_ru)},
            {"n_strain", number_or_null(s_.n_strain)},
            {"pending_ru", s_.pending_ru},
            {"pending_strain", s_.pending_strain},
            {"state_ru", s_.state_ru},
            {"state_strain", s_.state_strain},
            {"per_cycle", s_.per_cycle},
            {"stop_reason", s_.stop_reason}};
  return j.dump(-1, ' ', false, json::error_handler_t::strict);
}

double CyclicLoading::deviator_target(double t) const {
  return 2.0 * c_.csr * sigma3_eff0_ * std::sin(2.0 * kPi * c_.frequency * t);
}

void CyclicLoading::drive(Assembly& a, double dt) {
  DemWorld& w = *a.world;
  // The specimen's height and area for this step's measures: nothing moves before the
  // step integrates.
  height_ = specimen_height(a);
  area_ = specimen_area(a);
  const Vec2 n = w.wall_normal(a.top);  // into the specimen
  double v = 0;                         // along n
  if (c_.control == CyclicControl::strain) {
    // The platen to where the imposed strain is at the end of this step.
    const double strain_now = (H0_ - height_) / H0_;
    const double target = c_.strain_amplitude * std::sin(2.0 * kPi * c_.frequency * (a.time + dt));
    v = (target - strain_now) * H0_ / dt;
  } else {
    // The platen carries the compression and the seating load: q_target - end pull.
    const double q = deviator_target(a.time + dt);
    const double target = std::max(q, 0.0) + seating_;
    const double width = area_ / height_;
    const WallServo servo{c_.servo_gain, kn_wall_, c_.max_strain_rate * H0_};
    v = servo.speed(target - s_.platen_stress, width, s_.platen_contacts, dt);
  }
  w.set_wall_velocity(a.top, v * n.x, v * n.y);
  w.set_wall_velocity(a.bottom, 0, 0);
}

void CyclicLoading::pull_end_caps(Assembly& a, double dt) {
  const double width = area_ / height_;
  if (c_.control == CyclicControl::stress) {
    // The pull the target asks for over W, on the length of the upper end the caps
    // act on (their 45-degree limits; the last step's, W at first).
    const double extent = s_.top_extent > 0 ? s_.top_extent : width;
    s_.end_pull = (std::min(deviator_target(a.time + dt), 0.0) - seating_) * width / extent;
  } else {
    // Integral control of the platen's seating load: pull harder while the specimen
    // leaves the platen, let go while the platen pushes; never a push, never more than
    // the cell pressure (the beads would leave the grains).
    s_.end_pull += dt / c_.end_cap_time * (wall_load(*a.world, a.top) * height_ / area_ - seating_);
    s_.end_pull = std::clamp(s_.end_pull, -sigma3_eff0_, -seating_);
  }
  const DemWorld& w = *a.world;
  const double y_mid = 0.5 * (w.position(a.top).y + w.position(a.bottom).y);
  s_.top_force = apply_end_cap_pressure(*a.world, a.ring, s_.end_pull, y_mid);
  if (s_.end_pull != 0) s_.top_extent = -s_.top_force / s_.end_pull;
}

double CyclicLoading::deviator(const Assembly& a) const {
  // The caps' force on the top end is upward (> 0) for a pull: it takes from the axial load.
  const double load = 0.5 * (wall_load(*a.world, a.top) + wall_load(*a.world, a.bottom));
  return load * height_ / area_ - s_.top_force * height_ / area_;
}

void CyclicLoading::observe(const Assembly& a, double strain, double u, double p_eff) {
  // What the platen's servo reads at the next step (kept, so a resumed run reads it too).
  s_.platen_stress = wall_load(*a.world, a.top) * height_ / area_;
  s_.platen_contacts = wall_contacts(*a.world, a.top);
  const double n = cycles(a.time);
  const int cycle = int(std::floor(n));
  if (cycle > s_.cycle) {
    s_.per_cycle.push_back({{"cycle", s_.cycle + 1},
                            {"double_amplitude_strain", double_amplitude()},
                            {"ru_max", s_.cycle_ru_max},
                            {"mean_effective_stress_min_Pa", s_.cycle_p_min},
                            {"contacts_at_end", double(a.world->contacts().size())}});
    s_.cycle = cycle;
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
  s_.last_time = a.time;
  const double r = s_.ru_filtered;
  p_eff = s_.p_filtered;
  s_.strain_min = std::min(s_.strain_min, strain);
  s_.strain_max = std::max(s_.strain_max, strain);
  s_.cycle_ru_max = std::max(s_.cycle_ru_max, r);
  s_.cycle_p_min = std::min(s_.cycle_p_min, p_eff);
  s_.ru_max = std::max(s_.ru_max, r);
  s_.p_min = std::min(s_.p_min, p_eff);
  if (std::isnan(s_.n_ru) && r >= c_.ru_liquefaction) {
    s_.n_ru = n;
    s_.pending_ru = true;
  }
  if (std::isnan(s_.n_strain) && double_amplitude() >= c_.strain_liquefaction) {
    s_.n_strain = n;
    s_.pending_strain = true;
  }
}

std::vector<std::string> CyclicLoading::capture(const Assembly& a, double strain, double u, double p_eff) {
  const Fabric f = measure_fabric(*a.world);
  const json state = {{"cycles", cycles(a.time)},
                      {"time_s", a.time},
                      {"axial_strain", strain},
                      {"ru", ru(u)},
                      {"mean_effective_stress_Pa", p_eff},
                      {"deviator_Pa", deviator(a)},
                      {"contacts", f.contacts},
                      {"coordination_number", coordination_number(a)},
                      {"fabric_anisotropy", f.orientation.a},
                      {"force_anisotropy", f.force.a}};
  std::vector<std::string> moments;
  if (s_.pending_ru) {
    s_.state_ru = state;
    moments.push_back("liquefaction_ru");
  }
  if (s_.pending_strain) {
    s_.state_strain = state;
    moments.push_back("liquefaction_strain");
  }
  s_.pending_ru = s_.pending_strain = false;
  return moments;
}

const char* CyclicLoading::end_reason(const Assembly& a, double strain) const {
  if (capture_due()) return nullptr;  // the moment's state first
  if (cycles(a.time) >= c_.cycles - 1e-12) return "cycles";
  if (std::fabs(strain) >= c_.axial_strain_limit) return "axial_strain_limit";
  if (c_.stop_at_liquefaction && liquefied()) return "liquefaction";
  return nullptr;
}

void CyclicLoading::summarise(Summary& s, double time) const {
  s.cyclic_control = c_.control == CyclicControl::stress ? "stress" : "strain";
  s.stop_reason = s_.stop_reason;
  if (c_.control == CyclicControl::stress) s.cyclic_stress_ratio = c_.csr;
  else s.cyclic_strain_amplitude = c_.strain_amplitude;
  s.frequency_Hz = c_.frequency;
  s.cycles_completed = cycles(time);
  s.cycles_to_liquefaction_ru = s_.n_ru;  // NaN: written as null
  s.cycles_to_liquefaction_strain = s_.n_strain;
  s.pore_pressure_ratio_max = finite_or_nan(s_.ru_max);
  s.mean_effective_stress_min_Pa = finite_or_nan(s_.p_min);
  s.state_at_liquefaction_ru = s_.state_ru;
  s.state_at_liquefaction_strain = s_.state_strain;
  s.per_cycle = s_.per_cycle;
}

}  // namespace porebox
