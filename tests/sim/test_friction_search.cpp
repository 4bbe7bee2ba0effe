// The generation friction's search on a closed-form e(friction) of the measured shape
// (steep below 0.1, saturating by 1: docs/critical-state.md), where the friction that
// reaches each target is known exactly.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "sim/friction_search.h"

using namespace porebox;

namespace {

struct Trial {
  double void_ratio = 0;
  double friction = 0;
};

// e(f) = e0 + (e1 - e0) (1 - exp(-f / f0)), the seed-1 trials' shape (e0 0.2003, e1
// 0.2496, f0 about 0.12); noise adds a deterministic wobble of that amplitude.
struct Packing {
  double e0 = 0.2003, e1 = 0.2496, f0 = 0.12, noise = 0;
  std::vector<double> tried;
  Trial operator()(double f) {
    tried.push_back(f);
    return {e0 + (e1 - e0) * (1 - std::exp(-f / f0)) + noise * std::sin(1e3 * f), f};
  }
  double friction_for(double e) const { return -f0 * std::log(1 - (e - e0) / (e1 - e0)); }
};

}  // namespace

TEST_CASE("friction search: from the ends the first trials are 0 and 1 and the result is within the tolerance") {
  for (const double target : {0.205, 0.212, 0.218, 0.235, 0.245}) {
    Packing p;
    const Trial t = search_friction(FrictionSearch{target, 0.002, 0}, std::ref(p));
    CAPTURE(target);
    REQUIRE(p.tried.size() >= 2);
    CHECK(p.tried[0] == 0.0);
    CHECK(p.tried[1] == 1.0);
    CHECK(std::fabs(t.void_ratio - target) <= 0.002);
    CHECK(p.tried.size() <= 10);
  }
}

TEST_CASE(
    "friction search: a first trial near the answer takes fewer trials than the ends and ends within the tolerance") {
  for (const double target : {0.212, 0.218, 0.235}) {
    Packing ends, near;
    search_friction(FrictionSearch{target, 0.002, 0}, std::ref(ends));
    // Another seed's answer: 20% off the exact friction either way.
    for (const double factor : {0.8, 1.0, 1.2}) {
      near.tried.clear();
      const double first = factor * near.friction_for(target);
      const Trial t = search_friction(FrictionSearch{target, 0.002, first}, std::ref(near));
      CAPTURE(target);
      CAPTURE(factor);
      CHECK(near.tried[0] == first);
      CHECK(std::fabs(t.void_ratio - target) <= 0.002);
      CHECK(near.tried.size() < ends.tried.size());
      for (const double f : near.tried) CHECK(f != 1.0);  // the loosest, the dearest trial, not needed
    }
  }
}

TEST_CASE("friction search: a target beyond either end stops at that end") {
  Packing loose, dense, loose_first, dense_first;
  CHECK(search_friction(FrictionSearch{0.30, 0.002, 0}, std::ref(loose)).friction == 1.0);
  CHECK(loose.tried.size() == 2);
  CHECK(search_friction(FrictionSearch{0.19, 0.002, 0}, std::ref(dense)).friction == 0.0);
  CHECK(dense.tried.size() == 1);
  // From a first trial: out by doubling (halving), then the end.
  CHECK(search_friction(FrictionSearch{0.30, 0.002, 0.2}, std::ref(loose_first)).friction == 1.0);
  CHECK(loose_first.tried == std::vector<double>{0.2, 0.4, 1.0});
  CHECK(search_friction(FrictionSearch{0.19, 0.002, 0.2}, std::ref(dense_first)).friction == 0.0);
  CHECK(dense_first.tried == std::vector<double>{0.2, 0.1, 0.0});
}

TEST_CASE("friction search: a noisy e(friction) still ends at the trial nearest the target") {
  Packing p;
  p.noise = 0.003;  // beyond the tolerance: e(f) is not monotone on the scale of the search
  const Trial t = search_friction(FrictionSearch{0.218, 0.001, 0.05}, std::ref(p));
  CHECK(p.tried.size() <= 11);  // the first, two probes, 8 interpolations
  Packing again = p;
  double nearest = 1;
  for (const double f : p.tried) nearest = std::min(nearest, std::fabs(again(f).void_ratio - 0.218));
  CHECK(std::fabs(t.void_ratio - 0.218) == doctest::Approx(nearest));
}
