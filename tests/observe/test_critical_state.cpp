// The critical state's criterion, the undrained response and the dilatancy, on
// synthetic series whose answers are known in closed form.
#include <doctest/doctest.h>

#include <cmath>

#include "base/constants.h"
#include "base/curve.h"
#include "observe/critical_state.h"
#include "observe/dilatancy.h"
#include "observe/shear_band.h"
#include "observe/undrained_response.h"

using namespace porebox;

namespace {

// Rows every 1e-4 of axial strain to `end`, q and p' and e from functions of strain.
template <class Q, class P, class E>
StatePath path_of(double end, Q q, P p, E e) {
  StatePath s;
  for (int i = 0; i * 1e-4 <= end + 1e-12; ++i) {
    const double x = i * 1e-4;
    s.strain.push_back(x);
    s.q.push_back(q(x));
    s.p.push_back(p(x));
    s.e.push_back(e(x));
  }
  return s;
}

}  // namespace

TEST_CASE("critical state: a series steady from 0.2 on is found steady from there - its means the steady values") {
  // q and p' rise steeply to 0.2 (a slope 1e4 p' per unit strain, 1e4 times the
  // criterion's), then hold, with a wobble whose slope over any window is far below it.
  const double p0 = 100e3, eps_c = 0.2, end = 0.4;
  const CriticalStateCriterion c;  // window 0.1, rates 1.0 and 0.1
  const StatePath s = path_of(
      end, [&](double x) { return 1.2 * p0 - 1e4 * p0 * std::max(0.0, eps_c - x) + 10 * std::sin(300 * x); },
      [&](double x) { return p0 - 1e4 * p0 * std::max(0.0, eps_c - x); },
      [&](double x) { return 0.23 - 10 * std::max(0.0, eps_c - x); });
  const CriticalStateWindow w = find_critical_state(s, c, 10e3);
  REQUIRE(w.reached);
  CHECK(w.to == doctest::Approx(end));
  // A window with a ramp of length L at its start has a least-squares slope of about
  // 3 k L^2 / W^2 (k the ramp's slope, L << W): steady for L < W / sqrt(3e4) = 5.8e-4.
  // The window ends are W/10 apart, so `from` lies within [eps_c - 5.8e-4, eps_c + W/10].
  CHECK(w.from >= eps_c - 5.8e-4);
  CHECK(w.from <= eps_c + 0.1 * c.window + 1e-9);
  CHECK_FALSE(steady_window(s, eps_c + 0.05, c, 10e3));  // half its window on the ramp
  CHECK(steady_window(s, eps_c + c.window, c, 10e3));
}

TEST_CASE("critical state: a void ratio still drifting at twice the allowed rate is not reached - the window is the last one") {
  const CriticalStateCriterion c;
  const StatePath s = path_of(
      0.3, [](double) { return 120e3; }, [](double) { return 100e3; },
      [&](double x) { return 0.2 + 2 * c.max_void_ratio_rate * x; });
  const CriticalStateWindow w = find_critical_state(s, c, 10e3);
  CHECK_FALSE(w.reached);
  CHECK(w.from == doctest::Approx(0.3 - c.window));
  CHECK(w.to == doctest::Approx(0.3));
  // Half the allowed rate: steady throughout, so the window runs from the first
  // window's start (0) to the end.
  const StatePath slow = path_of(
      0.3, [](double) { return 120e3; }, [](double) { return 100e3; },
      [&](double x) { return 0.2 + 0.5 * c.max_void_ratio_rate * x; });
  const CriticalStateWindow all = find_critical_state(slow, c, 10e3);
  CHECK(all.reached);
  CHECK(all.from == doctest::Approx(0.0).epsilon(1e-9));
  // Shorter than a window: no window at all.
  CHECK(std::isnan(find_critical_state(path_of(0.05, [](double) { return 1.0; }, [](double) { return 1.0; },
                                               [](double) { return 0.2; }),
                                       c, 10e3)
                       .from));
}

TEST_CASE("critical state: a p' of a few kPa is steady against the noise floor - not against itself") {
  const CriticalStateCriterion c;
  // p' of 4-6.4 kPa rising 8 kPa per unit strain: 1.33 times the last window's mean p'
  // (6 kPa), over the rate; 0.8 times a floor of 10 kPa, within it.
  const StatePath s = path_of(
      0.3, [](double) { return 4e3; }, [](double x) { return 4e3 + 8e3 * x; }, [](double) { return 0.26; });
  CHECK_FALSE(find_critical_state(s, c, 0.0).reached);
  CHECK(find_critical_state(s, c, 10e3).reached);
}

TEST_CASE("undrained response: brittleness, the least q after the peak, p''s minimum and the phase transformation") {
  // q: up to 60 kPa at 1%, down to 15 kPa at 3%, flat after; p': down from 100 kPa to
  // 20 kPa at 4%, then up 30 kPa by 10% (a turn: more than 5% of sigma3').
  const auto q = [](double x) { return x < 0.01 ? 6e6 * x : std::max(15e3, 60e3 - 2.25e6 * (x - 0.01)); };
  const auto p = [](double x) { return x < 0.04 ? 100e3 - 2e6 * x : 20e3 + 5e5 * (x - 0.04); };
  const StatePath s = path_of(0.1, q, p, [](double) { return 0.26; });
  const UndrainedResponse r = undrained_response(s, 100e3);
  // Smoothing over kPeakWindow rounds the corners: the smoothed peak of a tent of
  // slopes a and b over a window w is a b w / (2 (a + b)) below the corner, and the
  // smoothed minimum of a V lies h (a - b) / (a + b) past its corner (h = w / 2, where
  // the window's ends are level), at most (a + b) h / 4 above it.
  // The rows sample the window 1e-4 apart: the peak may miss the continuous one by up
  // to the steeper slope over a row.
  const double drop = 6e6 * 2.25e6 * kPeakWindow / (2 * (6e6 + 2.25e6)) + 6e6 * 1e-4;
  const double h = 0.5 * kPeakWindow;
  CHECK(r.deviator_min_after_peak == doctest::Approx(15e3).epsilon(1e-6));
  CHECK(r.brittleness_index >= (60e3 - drop - 15e3) / (60e3 - drop) - 1e-9);
  CHECK(r.brittleness_index <= (60e3 - 15e3) / 60e3 + 1e-9);
  CHECK(r.mean_effective_stress_min >= 20e3);
  CHECK(r.mean_effective_stress_min <= 20e3 + (2e6 + 5e5) * h / 4 + 1e-6);
  CHECK(r.phase_transformation_strain == doctest::Approx(0.04 + h * (2e6 - 5e5) / (2e6 + 5e5)).epsilon(3e-4 / 0.0415));
  // p' still falling at the end: no phase transformation; q rising: no brittleness.
  const StatePath flow = path_of(0.1, [](double x) { return 1e5 * x; }, [](double x) { return 100e3 - 5e5 * x; },
                                 [](double) { return 0.26; });
  const UndrainedResponse f = undrained_response(flow, 100e3);
  CHECK(std::isnan(f.phase_transformation_strain));
  CHECK(f.brittleness_index == doctest::Approx(0.0));
}

TEST_CASE("dilatancy: a void ratio rising at a known rate gives d = (de/deps1) / (1 + e0) and sin psi = d / (2 + d)") {
  // e = 0.2 flat to 2%, then rising at 0.6 per unit strain: d = 0.6 / 1.2 = 0.5 once the
  // whole fitting window lies on the rise.
  std::vector<double> x, e;
  for (int i = 0; i <= 1000; ++i) {
    x.push_back(i * 1e-4);
    e.push_back(0.2 + 0.6 * std::max(0.0, x.back() - 0.02));
  }
  const Dilatancy d = dilatancy(x, e);
  CHECK(d.rate_max == doctest::Approx(0.5).epsilon(1e-9));
  CHECK(d.angle_max_deg == doctest::Approx(std::asin(0.5 / 2.5) * 180 / kPi).epsilon(1e-9));
  CHECK(d.strain_at_max >= 0.02 + 0.5 * kDilatancyWindow - 1e-9);
}

TEST_CASE("shear band: Otsu's threshold splits two clusters between them - whatever their weights") {
  const double t = otsu_threshold({0.01, 0.02, 0.015, 0.3, 0.32, 0.31}, {1, 1, 1, 1, 1, 1});
  CHECK(t > 0.02);
  CHECK(t < 0.3);
  CHECK(std::isnan(otsu_threshold({0.1, 0.1}, {1, 1})));
}
