// The critical state line's fit and the stress-dilatancy line against end states made
// on known lines: exact points give the lines back, scattered ones their errors.
#include <doctest/doctest.h>

#include <cmath>

#include "base/constants.h"
#include "observe/critical_state_line.h"

using namespace porebox;

TEST_SUITE("observe") {
  TEST_CASE("critical state line: end states on e = 0.9 - 0.03 ln(p'/1 kPa) and q = 1.1 p' give the line back") {
    std::vector<EndState> ends;
    for (double p : {20e3, 50e3, 100e3, 200e3, 400e3}) ends.push_back({p, 1.1 * p, 0.9 - 0.03 * std::log(p / 1e3)});
    const CriticalStateLine csl = fit_critical_state_line(ends);
    CHECK(csl.gamma() == doctest::Approx(0.9).epsilon(1e-12));
    CHECK(csl.lambda() == doctest::Approx(0.03).epsilon(1e-12));
    CHECK(csl.M() == doctest::Approx(1.1).epsilon(1e-12));
    CHECK(csl.line.scatter == doctest::Approx(0).epsilon(1e-9));
    // psi: looser than the line at the same p' is positive, by the offset.
    CHECK(csl.state_parameter(0.9 - 0.03 * std::log(80.0) + 0.02, 80e3) == doctest::Approx(0.02).epsilon(1e-9));
    CHECK(csl.e_at(1e3) == doctest::Approx(0.9).epsilon(1e-12));
  }

  TEST_CASE("critical state line: +-d about the line at each p' leaves it in place with scatter d sqrt(n / (n - 2))") {
    // Pairs e_cs +- d at five pressures: the mean at each p' is the line; the residuals
    // are all d, so the residual sd over n - 2 degrees of freedom is d sqrt(n / (n - 2)).
    std::vector<EndState> ends;
    const double d = 0.004;
    for (double p : {20e3, 50e3, 100e3, 200e3, 400e3})
      for (double sign : {-1.0, 1.0}) ends.push_back({p, 1.1 * p, 0.8 - 0.05 * std::log(p / 1e3) + sign * d});
    const CriticalStateLine csl = fit_critical_state_line(ends);
    CHECK(csl.gamma() == doctest::Approx(0.8).epsilon(1e-12));
    CHECK(csl.lambda() == doctest::Approx(0.05).epsilon(1e-12));
    CHECK(csl.line.scatter == doctest::Approx(d * std::sqrt(10.0 / 8.0)).epsilon(1e-9));
    CHECK(csl.line.b_se > 0);
  }

  TEST_CASE("critical state line: too few states give NaN and no line") {
    const CriticalStateLine csl = fit_critical_state_line({{100e3, 110e3, 0.7}, {200e3, 220e3, 0.68}});
    CHECK(std::isnan(csl.gamma()));
    CHECK(csl.M() == doctest::Approx(1.1).epsilon(1e-12));  // two points fix a line through the origin
  }

  TEST_CASE("critical state line: phi'_cs of M = 2 sin 30 deg is 30 deg and a stress-dilatancy slope of 0.8 comes back") {
    const double M = 2 * std::sin(30 * kPi / 180);
    CHECK(critical_friction_angle_deg(M) == doctest::Approx(30).epsilon(1e-12));
    std::vector<double> psi, peak;
    for (double a : {2.0, 5.0, 8.0, 12.0}) psi.push_back(a), peak.push_back(std::sin((30 + 0.8 * a) * kPi / 180));
    psi.push_back(NAN), peak.push_back(0.7);  // a pair with no angle is left out
    const LineFit f = stress_dilatancy_fit(psi, peak, 30);
    CHECK(f.n == 4);
    CHECK(f.b == doctest::Approx(0.8).epsilon(1e-9));
    CHECK(f.a == doctest::Approx(0).scale(1).epsilon(1e-9));
  }
}
