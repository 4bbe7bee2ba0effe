// porebox's own phases on threads (the contact pass in lanes, damping, Box2D's first
// island loop, the passes over bodies) give the bits of one thread: the same world
// stepped on 1, 2 and 3 threads, compared body by body and contact by contact.
#include <doctest/doctest.h>

#include <algorithm>

#include "support/busy_world.h"

using namespace porebox;
using namespace porebox::testing;

TEST_CASE("threads: a world stepped on 2 and 3 threads is the bits of one thread's, contacts in the same order") {
  const int before = threads();
  const int steps = 150;
  for (double mu_r : {0.0, 0.3}) {  // smooth disks, and rolling resistance (its moments summed in fixed point)
    CAPTURE(mu_r);
    const Snapshot one = run_busy_world(1, BodyOrder::along_curve, steps, -1, mu_r);
    REQUIRE(one.contacts.size() > 8000);  // enough pairs that the pass splits (1024 a lane at least)
    const auto turning = std::count_if(one.contacts.begin(), one.contacts.end(),
                                       [](const ContactRecord& c) { return c.moment != 0.0; });
    CHECK((mu_r > 0) == (turning > 100));
    for (int t : {2, 3}) {
      CAPTURE(t);
      const Snapshot many = run_busy_world(t, BodyOrder::along_curve, steps, -1, mu_r);
      REQUIRE(many.values.size() == one.values.size());
      int differ = 0;
      for (std::size_t k = 0; k < one.values.size(); ++k) differ += !same_bits(one.values[k], many.values[k]);
      CHECK(differ == 0);
      CHECK(same_bits(one.elastic_energy, many.elastic_energy));
      REQUIRE(many.contacts.size() == one.contacts.size());
      int records_differ = 0;
      for (std::size_t k = 0; k < one.contacts.size(); ++k)
        records_differ += !same_record(one.contacts[k], many.contacts[k]);
      CHECK(records_differ == 0);
    }
  }
  set_threads(before);
}
