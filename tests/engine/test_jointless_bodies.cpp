// The bodies without joints integrated by porebox (engine/box2d_external_bodies.h, patch
// external-integration) against the same world with Box2D's island integrating them:
// every bit a run reads, the contacts in the same list order (so the broad phase's
// proxies moved in the island's order and the tree is the same), on one thread and two,
// through a bead whose last joint goes when its neighbour is removed.
#include <doctest/doctest.h>

#include "engine/cost_settings.h"
#include "support/busy_world.h"

using namespace porebox;
using namespace porebox::testing;

namespace {
Snapshot run(JointlessBodies who, int thread_count) {
  const JointlessBodies was = jointless_bodies();
  set_jointless_bodies(who);
  const Snapshot s = run_busy_world(thread_count, BodyOrder::along_curve, 150, 70);
  set_jointless_bodies(was);
  return s;
}
}  // namespace

TEST_CASE(
    "jointless bodies: integrated by porebox they move as in Box2D's island, bit for bit, contacts in the same order") {
  const int before = threads();
  const Snapshot island = run(JointlessBodies::island, 1);
  REQUIRE(island.contacts.size() > 8000);
  for (int t : {1, 2}) {
    CAPTURE(t);
    const Snapshot engine = run(JointlessBodies::engine, t);
    REQUIRE(engine.values.size() == island.values.size());
    int differ = 0;
    for (std::size_t k = 0; k < island.values.size(); ++k) differ += !same_bits(island.values[k], engine.values[k]);
    CHECK(differ == 0);
    CHECK(same_bits(island.elastic_energy, engine.elastic_energy));  // summed in the list's order
    REQUIRE(engine.contacts.size() == island.contacts.size());
    int records_differ = 0;
    for (std::size_t k = 0; k < island.contacts.size(); ++k)
      records_differ += !same_record(island.contacts[k], engine.contacts[k]);
    CHECK(records_differ == 0);
  }
  set_threads(before);
}
