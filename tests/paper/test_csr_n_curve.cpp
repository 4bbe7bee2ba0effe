// The seeded CSR-N curve (paper/csr_n_curve.h) against closed forms: a power law's a
// and b recovered from its own points, the spread of known scatter, censored runs
// counted as the header says.
#include <doctest/doctest.h>

#include <cmath>

#include "paper/csr_n_curve.h"

using namespace porebox;

TEST_CASE("CSR-N over seeds: points, their censoring and the power law fitted to them") {
  // CSR = 0.4 N^-0.25 at N = 2..32, each point two runs at N (1 -+ d): their mean is N.
  const double a = 0.4, b = 0.25, d = 0.1;
  std::vector<CsrPoint> points;
  for (double n : {2.0, 4.0, 8.0, 16.0, 32.0})
    points.push_back(csr_point(0, a * std::pow(n, -b), {{n * (1 - d), false}, {n * (1 + d), false}}));
  for (const CsrPoint& p : points) {
    CHECK(p.fraction == 1.0);
    CHECK(p.n.sd / p.n.mean == doctest::Approx(d * std::sqrt(2.0)).epsilon(1e-12));  // sd of +-dN over 2: dN sqrt 2
  }
  const PowerFit f = fit_csr_n(points);
  CHECK(f.points == 5);
  CHECK(f.a == doctest::Approx(a).epsilon(1e-12));
  CHECK(f.b == doctest::Approx(b).epsilon(1e-12));
  CHECK(f.b_se < 1e-12);  // exact points: no scatter about the line
  CHECK(relative_spread(points) == doctest::Approx(d * std::sqrt(2.0)).epsilon(1e-12));

  // Five runs, two not liquefied within 12 cycles: no mean; the median is the third
  // smallest (the censored rank above), the fraction 3/5. Four runs, two liquefied:
  // no median either.
  const CsrPoint c = csr_point(1, 0.2, {{4, false}, {12, true}, {3, false}, {5, false}, {12, true}});
  CHECK(c.liquefied == 3);
  CHECK(c.fraction == doctest::Approx(0.6));
  CHECK(std::isnan(c.n.mean));
  CHECK(c.median == 5);
  CHECK(std::isnan(csr_point(1, 0.2, {{4, false}, {12, true}, {3, false}, {12, true}}).median));
  // A curve with fewer than three fully liquefied points has no fit.
  CHECK(std::isnan(fit_csr_n({points[0], points[1], c}).b));
}
