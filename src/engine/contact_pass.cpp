// DemWorld's contact pass: every proximity record Box2D's broad phase keeps, evaluated
// by the contact kernel, and the contact histories kept with them.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <stdexcept>
#include <utility>

#include "base/parallel.h"
#include "engine/box2d_world.h"
#include "engine/dem_world.h"
#include "engine/fixed_point.h"

namespace porebox {

using fixed_point::fixed;
using fixed_point::unfixed;

DemWorld::Pair DemWorld::Box2D::pair_of(b2Contact* c, const Bodies& bodies) {
  b2ContactUserData& u = c->GetUserData();
  if (u.index[0] == 0) {
    int a = slot_of(c->GetFixtureA()), b = slot_of(c->GetFixtureB());
    if (bodies.kind[b] == Kind::wall || (bodies.kind[a] != Kind::wall && bodies.id[a] > bodies.id[b])) std::swap(a, b);
    u.index[0] = a + 1;
    u.index[1] = b + 1;
  }
  return {u.index[0] - 1, u.index[1] - 1, {u.value[0], u.value[1]}, &u.value[0]};
}

void DemWorld::flush_histories() const {
  if (!pairs_live_) return;
  if (b2_->world->GetContactListEdits() != pairs_edits_)
    throw std::logic_error("DemWorld: Box2D destroyed contacts while their histories were held in pairs_");
  for (const Pair& p : pairs_) {
    p.home[0] = p.spring.shear;
    p.home[1] = p.spring.rolling;
  }
}

bool DemWorld::evaluate_contact(Pair p, double dt) {
  const bool touching = evaluate(p, dt);
  p.home[0] = p.spring.shear;
  p.home[1] = p.spring.rolling;
  // A pair that does not touch is kept without Box2D's AABB test except every
  // kProximityTestEvery steps: the test reads two fixtures and two tree nodes, four
  // cache misses on a large specimen, and a pair kept a few steps after its boxes
  // parted costs only its evaluation (its force is zero and its history already
  // dropped). Which pairs exist, and when they go, changes no force (the sums are in
  // fixed point, the histories reset on parting); grains in a shear need some 10^4
  // steps to move their boxes apart.
  return touching || proximity_pass_ % kProximityTestEvery != 0;
}

void DemWorld::rebuild_pairs() {
  pairs_.clear();
  for (b2Contact* c = b2_->world->GetContactList(); c; c = c->GetNext()) pairs_.push_back(Box2D::pair_of(c, bodies_));
  std::reverse(pairs_.begin(), pairs_.end());
  pairs_created_ = b2_->world->GetContactsCreated();
  pairs_edits_ = b2_->world->GetContactListEdits();
  pairs_live_ = true;
}

void DemWorld::append_new_pairs() {
  const unsigned long long created = b2_->world->GetContactsCreated();
  const std::size_t old_size = pairs_.size();
  b2Contact* c = b2_->world->GetContactList();
  for (unsigned long long k = pairs_created_; k < created; ++k, c = c->GetNext())
    pairs_.push_back(Box2D::pair_of(c, bodies_));
  std::reverse(pairs_.begin() + old_size, pairs_.end());  // oldest of the new first
  pairs_created_ = created;
}

void DemWorld::find_pairs() { b2_->world->FindPendingContacts(); }

// The contact pass. On the steps that test parted pairs' boxes, or after Box2D edited
// its list, it walks Box2D's list (patch proximity-contacts' callback) and rebuilds
// pairs_; on the others it evaluates pairs_, a contiguous array in the list's order: no
// virtual call and no pointer chase per contact (patch proximity-contacts tells when
// the array is still the list). Both ways evaluate the same pairs in the same order.
void DemWorld::compute_contact_forces(double dt, const std::function<void()>& beside) {
  kernel_.start(steps_);
  std::exception_ptr failed;  // from `beside`: rethrown once the pass is whole
  if (proximity_pass_ % kProximityTestEvery == 0 || b2_->world->GetContactListEdits() != pairs_edits_ || !pairs_live_) {
    flush_histories();  // the walk evaluates the contacts' own copies
    struct Pass : b2ProximityCallback {
      DemWorld* world;
      double dt;
      bool Evaluate(b2Contact* c) override {
        return world->evaluate_contact(Box2D::pair_of(c, world->bodies_), dt);
      }
    } pass;
    pass.world = this;
    pass.dt = dt;
    b2_->world->UpdateProximity(&pass);
    rebuild_pairs();
    kernel_.join(1, bodies_);
    try {
      if (beside) beside();  // after the walk, which is one thread's
    } catch (...) {
      failed = std::current_exception();
    }
  } else {
    append_new_pairs();
    // Split into contiguous shares of the list's order, each evaluated in a lane of its
    // own (records joined in order) adding to its thread's exact sums: the same bits for
    // any number of lanes and threads.
    // With work beside, job 0 is that work and the lanes are twice the threads, so the
    // thread back from it takes the lanes still left.
    constexpr std::size_t kPairsPerChunk = 1024;
    const std::size_t n = pairs_.size();
    const int lanes = std::max(1, chunk_count(n, kPairsPerChunk) * (beside && threads() > 1 ? 2 : 1));
    const int first = beside ? 1 : 0;
    kernel_.open_lanes(lanes, threads());
    try {
      parallel_jobs(first + lanes, [&](int job, std::size_t, std::size_t) {
        if (job < first) {
          beside();
          return;
        }
        const std::size_t lane = std::size_t(job - first);
        evaluate_pairs(n - n * (lane + 1) / std::size_t(lanes), n - n * lane / std::size_t(lanes), dt, int(lane));
      });
    } catch (...) {
      failed = std::current_exception();
    }
    kernel_.join(lanes, bodies_);
  }
  ++proximity_pass_;
  ++record_generation_;  // after the join: a measure asking during the pass sorts again after it
  if (failed) std::rethrow_exception(failed);
}

// pairs_[begin, end) from the end, as the list runs. The pairs' bodies a few pairs ahead
// asked for while this one is evaluated: on a large specimen their state is out of cache.
void DemWorld::evaluate_pairs(std::size_t begin, std::size_t end, double dt, int lane) {
  constexpr std::size_t ahead = 8;
  const HotState* state = bodies_.state.data();
  ContactKernel::Lane& l = kernel_.lane(lane, pass_slot());
  const ContactKernel::FixedForce* sums = l.q;
  for (std::size_t k = end; k-- > begin;) {
    if (k >= begin + ahead) {
      const Pair& next = pairs_[k - ahead];
      __builtin_prefetch(state + next.a);
      __builtin_prefetch(state + next.b);
      __builtin_prefetch(sums + next.a, 1);
      __builtin_prefetch(sums + next.b, 1);
    }
    Pair& p = pairs_[k];
    kernel_.evaluate(p.spring, p.a, p.b, bodies_, dt, l);
  }
}

// The records' keys (a, b, place) sorted, then the records gathered: sorting the
// 72-byte records themselves moved each one some log n times. Keys are unique, so the
// order is the one a sort of the records by (a, b) gives.
const std::vector<ContactRecord>& DemWorld::contacts_in_pair_order() const {
  const std::vector<ContactRecord>& records = kernel_.records();
  if (sorted_generation_ == record_generation_) return sorted_records_;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys(records.size());
  for (std::size_t k = 0; k < records.size(); ++k)
    keys[k] = {(std::uint64_t(std::uint32_t(records[k].a)) << 32) | std::uint32_t(records[k].b), std::uint32_t(k)};
  std::sort(keys.begin(), keys.end());
  sorted_records_.resize(records.size());
  for (std::size_t k = 0; k < keys.size(); ++k) sorted_records_[k] = records[keys[k].second];
  sorted_generation_ = record_generation_;
  return sorted_records_;
}

double DemWorld::elastic_energy() const {
  double e = 0;
  for (const ContactRecord& c : kernel_.records()) {
    const PairLaw& l = kernel_.law(bodies_.kind[c.a], bodies_.kind[c.b]);
    if (l.kn > 0) e += 0.5 * c.fn * c.fn / l.kn;
    if (l.ks > 0) e += 0.5 * c.fs * c.fs / l.ks;
    if (l.rolling_friction > 0 && l.rolling_stiffness > 0) {
      const double r_eff = rolling_radius(radius(c.a), radius(c.b));
      e += 0.5 * c.moment * c.moment / (l.rolling_stiffness * r_eff * r_eff);
    }
  }
  return e;
}

double DemWorld::unbalanced_ratio() const {
  double net = 0, contact = 0;
  int grains = 0;
  for (int id = 0, n = size(); id < n; ++id) {  // in id order: the sum is the same for any layout
    const int i = slot(id);
    if (!bodies_.alive[i] || bodies_.kind[i] != Kind::grain) continue;
    net += std::sqrt(bodies_.fx[i] * bodies_.fx[i] + bodies_.fy[i] * bodies_.fy[i]);
    ++grains;
  }
  // Summed in fixed point from this step's records: independent of the contacts' order.
  // (Here, not in the contact pass: only the preparation's settling checks ask.)
  std::int64_t magnitude = 0;
  bool overflow = false;
  const std::vector<ContactRecord>& records = kernel_.records();
  for (const ContactRecord& c : records) magnitude += fixed(std::sqrt(c.fn * c.fn + c.fs * c.fs), overflow);
  contact = unfixed(magnitude);
  if (grains == 0 || records.empty() || contact == 0) return records.empty() ? 1.0 : 0.0;
  return (net / grains) / (contact / double(records.size()));
}

std::vector<DemWorld::History> DemWorld::histories() const {
  flush_histories();
  std::vector<History> out;
  for (b2Contact* c = b2_->world->GetContactList(); c; c = c->GetNext()) {
    const int a = bodies_.id[Box2D::slot_of(c->GetFixtureA())], b = bodies_.id[Box2D::slot_of(c->GetFixtureB())];
    const b2ContactUserData& u = c->GetUserData();
    out.push_back({std::min(a, b), std::max(a, b), {u.value[0], u.value[1]}});
  }
  return out;
}

void DemWorld::restore_histories(const std::function<SpringHistory(int, int)>& history_of) {
  flush_histories();
  pairs_live_ = false;  // the contacts' values are the ones now: pairs_ is rebuilt from them
  for (b2Contact* c = b2_->world->GetContactList(); c; c = c->GetNext()) {
    const SpringHistory h =
        history_of(bodies_.id[Box2D::slot_of(c->GetFixtureA())], bodies_.id[Box2D::slot_of(c->GetFixtureB())]);
    c->GetUserData().value[0] = h.shear;
    c->GetUserData().value[1] = h.rolling;
  }
}

}  // namespace porebox
