// Grains laid out along a Hilbert curve: the curve itself (every cell once, each step
// to a neighbour), and a renumbered world that gives the bits of the world as built,
// body by body by id, while the bodies that touch now lie near each other in memory.
#include <doctest/doctest.h>

#include <cstdlib>
#include <vector>

#include "engine/hilbert_curve.h"
#include "support/busy_world.h"

using namespace porebox;
using namespace porebox::testing;

TEST_CASE("hilbert curve: each cell of a 2^b grid once and each step along it to an edge neighbour") {
  for (int bits : {1, 2, 5}) {
    CAPTURE(bits);
    const int n = 1 << bits;
    std::vector<int> x_at(std::size_t(n) * n, -1), y_at(std::size_t(n) * n, -1);
    int repeated = 0;
    for (int x = 0; x < n; ++x)
      for (int y = 0; y < n; ++y) {
        const std::uint64_t d = hilbert_index(std::uint32_t(x), std::uint32_t(y), bits);
        REQUIRE(d < std::uint64_t(n) * n);
        repeated += x_at[d] >= 0;
        x_at[d] = x;
        y_at[d] = y;
      }
    CHECK(repeated == 0);
    int jumps = 0;
    for (std::size_t d = 1; d < x_at.size(); ++d)
      jumps += std::abs(x_at[d] - x_at[d - 1]) + std::abs(y_at[d] - y_at[d - 1]) != 1;
    CHECK(jumps == 0);
    CHECK(x_at[0] == 0);  // the curve starts in a corner and ends in the next one along an edge
    CHECK(y_at[0] == 0);
    CHECK(y_at.back() == 0);
    CHECK(x_at.back() == n - 1);
  }
}

TEST_CASE("body order: grains renumbered along the curve give the as-built world's bits by id and touching grains lie near in memory") {
  const int before = threads();
  const int steps = 150;
  const Snapshot built = run_busy_world(1, BodyOrder::as_built, steps);
  const Snapshot curve = run_busy_world(1, BodyOrder::along_curve, steps);
  REQUIRE(curve.values.size() == built.values.size());
  int differ = 0;
  for (std::size_t k = 0; k < built.values.size(); ++k) differ += !same_bits(built.values[k], curve.values[k]);
  CHECK(differ == 0);
  REQUIRE(curve.by_pair.size() == built.by_pair.size());
  int records_differ = 0;
  for (std::size_t k = 0; k < built.by_pair.size(); ++k) records_differ += !same_record(built.by_pair[k], curve.by_pair[k]);
  CHECK(records_differ == 0);
  // Summed in the list's order, which follows the layout (only the run guard reads it):
  // equal to rounding, 1e-12 relative over ~18,000 terms of one sign.
  CHECK(curve.elastic_energy == doctest::Approx(built.elastic_energy).epsilon(1e-12));
  // Ids in a shuffled order put two touching grains n/3 slots apart on average (n =
  // 9216: 3072); along the curve, neighbours lie within a patch of the curve, of order
  // sqrt(n) = 96 slots apart: a tenth of the shuffled gap separates the two with room.
  const double n = 96.0 * 96.0;
  CHECK(built.mean_slot_gap > 0.8 * n / 3);
  CHECK(curve.mean_slot_gap < 0.1 * n / 3);
  set_threads(before);
}
