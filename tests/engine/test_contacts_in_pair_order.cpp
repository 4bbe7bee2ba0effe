// contacts_in_pair_order() is kept between calls: after every contact pass it is the
// pass's records sorted by (a, b), made here by a sort of its own; a second call gives
// the same, and records that changed (grains settling onto a floor, their contacts
// made and lost) are never answered with an earlier pass's.
#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "engine/dem_world.h"
#include "support/busy_world.h"

using namespace porebox;
using porebox::testing::same_record;

TEST_CASE("contacts_in_pair_order: each pass's records sorted by (a, b), never an earlier pass's") {
  DemWorld w(0.0, -9.81);
  PairLaw law;
  for (Kind a : {Kind::grain, Kind::wall})
    for (Kind b : {Kind::grain, Kind::wall}) w.set_law(a, b, law);
  w.set_local_damping(0.7);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-0.3e-3, 0.3e-3), radius(1.6e-3, 2.2e-3);
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j)
      w.add_disk(Kind::grain, 3e-3 + i * 3.9e-3 + jitter(rng), 3e-3 + j * 3.9e-3 + jitter(rng), radius(rng), 2650);
  w.add_wall(0.045, 0.0, 0, 1, 0.05);
  w.add_wall(0.0, 0.03, 1, 0, 0.05);
  w.add_wall(0.088, 0.03, -1, 0, 0.05);
  w.refresh_pairs();
  int changed = 0, nonempty = 0;
  std::vector<ContactRecord> before;
  for (int s = 0; s < 6000; ++s) {
    w.begin_step();
    w.find_pairs();
    w.compute_contact_forces(5e-6);
    w.integrate(5e-6);
    if (s % 100 != 0) continue;
    std::vector<ContactRecord> want = w.contacts();
    std::sort(want.begin(), want.end(),
              [](const ContactRecord& x, const ContactRecord& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
    for (int call = 0; call < 2; ++call) {
      const std::vector<ContactRecord>& got = w.contacts_in_pair_order();
      REQUIRE(got.size() == want.size());
      for (std::size_t k = 0; k < want.size(); ++k) CHECK(same_record(got[k], want[k]));
    }
    nonempty += !want.empty();
    changed += before.size() != want.size() ||
               !std::equal(before.begin(), before.end(), want.begin(),
                           [](const ContactRecord& x, const ContactRecord& y) { return same_record(x, y); });
    before = want;
  }
  // The grains fall, touch and settle: the records change between most of the checks.
  CHECK(nonempty >= 30);
  CHECK(changed >= 30);
}
