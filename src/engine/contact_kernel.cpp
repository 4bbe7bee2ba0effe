// DemWorld's contact pass: the spring law (contact_law.h) on every pair Box2D's broad
// phase keeps, forces summed per body in fixed point (order-free).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "engine/box2d_world.h"
#include "engine/dem_world.h"
#include "engine/fixed_point.h"

namespace porebox {

using fixed_point::fixed;
using fixed_point::unfixed;

// A new deepest overlap.
void DemWorld::note_deepest(double ratio, int a, int b, double x, double y) { deepest_ = {ratio, a, b, x, y, steps_}; }

const std::vector<ContactRecord>& DemWorld::records() const {
  if (!recorded_)
    throw std::logic_error("DemWorld: contact records read after a contact pass that made none (set_recording(false))");
  return contacts_;
}

// Written field by field into the vector's own storage: a record built on the stack
// and copied in stalls the store-to-load forwarding (its bool is a narrow store read
// back as part of a wide copy).
void DemWorld::record_contact(int a, int b, Vec2 n, Vec2 point, const ContactForce& f, double overlap) {
  ContactRecord& r = contacts_.emplace_back();
  r.a = a;
  r.b = b;
  r.nx = n.x;
  r.ny = n.y;
  r.cx = point.x;
  r.cy = point.y;
  r.fn = f.fn;
  r.fs = f.fs;
  r.overlap = overlap;
  r.sliding = f.sliding;
}

// Disk-disk contact on the current positions. n from A to B, lever arms to the
// middle of the overlap, l = r - delta/2.
bool DemWorld::disk_contact(double& shear, int a, int b, double dt) {
  const HotState& A = state_[a];
  const HotState& B = state_[b];
  const double dx = B.x - A.x, dy = B.y - A.y;
  const double ra = A.radius, rb = B.radius;
  const double dist2 = dx * dx + dy * dy, reach = ra + rb;
  if (dist2 >= reach * reach || dist2 == 0.0) {
    shear = 0.0;  // apart: history dropped
    return false;
  }
  const double dist = std::sqrt(dist2);
  const double overlap = reach - dist;
  const Vec2 n(dx / dist, dy / dist), t(-n.y, n.x);
  const double la = ra - 0.5 * overlap, lb = rb - 0.5 * overlap;
  // Velocity of each body's material point at the contact: v + w x r.
  const Vec2 ua(A.vx - A.w * la * n.y, A.vy + A.w * la * n.x);
  const Vec2 ub(B.vx + B.w * lb * n.y, B.vy - B.w * lb * n.x);
  const Vec2 rel = ub - ua;
  const double ma = A.mass, mb = B.mass;
  const ContactForce f =
      contact_force(laws_[int(kind_[a])][int(kind_[b])], overlap, -dot(rel, n), dot(rel, t),
                    ma * mb / (ma + mb), dt, shear);
  const Vec2 F = f.fn * n + f.fs * t;  // on b
  const std::int64_t qx = fixed(F.x, force_overflow_), qy = fixed(F.y, force_overflow_);
  FixedForce& qa = q_[a];
  FixedForce& qb = q_[b];
  qb.x += qx;
  qb.y += qy;
  qa.x -= qx;
  qa.y -= qy;
  qa.torque -= fixed(la * f.fs, force_overflow_);
  qb.torque -= fixed(lb * f.fs, force_overflow_);
  if (damp_relative_) {
    qa.vx += fixed_v_[b].x;
    qa.vy += fixed_v_[b].y;
    qb.vx += fixed_v_[a].x;
    qb.vy += fixed_v_[a].y;
  }
  const Vec2 point(A.x + la * n.x, A.y + la * n.y);
  if (recorded_) record_contact(a, b, n, point, f, overlap);
  ++contact_count_[a];
  ++contact_count_[b];
  const double r_min = std::min(ra, rb);
  if (overlap > deepest_.ratio * r_min) note_deepest(overlap / r_min, a, b, point.x, point.y);  // (divides on a new maximum only)
  return true;
}

// Disk-wall contact: the wall is a line through its body position with a fixed
// normal pointing at the disks it holds.
bool DemWorld::wall_contact(double& shear, int w, int b, double dt) {
  const HotState& W = state_[w];
  const HotState& B = state_[b];
  const Vec2 n = wall_n_[w], t(-n.y, n.x);
  const Vec2 d(B.x - W.x, B.y - W.y);
  const double rb = B.radius;
  const double dist = dot(d, n);
  if (dist >= rb || dist <= -rb || std::fabs(dot(d, t)) > wall_half_[w]) {
    shear = 0.0;
    return false;
  }
  const double overlap = rb - dist;
  const double lb = rb - 0.5 * overlap;
  const Vec2 ub(B.vx + B.w * lb * n.y, B.vy - B.w * lb * n.x);
  const Vec2 rel = ub - Vec2(W.vx, W.vy);
  const ContactForce f = contact_force(laws_[int(Kind::wall)][int(kind_[b])], overlap, -dot(rel, n),
                                       dot(rel, t), B.mass, dt, shear);
  const Vec2 F = f.fn * n + f.fs * t;
  const std::int64_t qx = fixed(F.x, force_overflow_), qy = fixed(F.y, force_overflow_);
  q_[b].x += qx;
  q_[b].y += qy;
  q_[w].x -= qx;  // the reaction: what the wall carries
  q_[w].y -= qy;
  q_[b].torque -= fixed(lb * f.fs, force_overflow_);
  if (damp_relative_) {
    q_[b].vx += fixed_v_[w].x;
    q_[b].vy += fixed_v_[w].y;
    q_[w].vx += fixed_v_[b].x;
    q_[w].vy += fixed_v_[b].y;
  }
  const Vec2 point(B.x - lb * n.x, B.y - lb * n.y);
  if (recorded_) record_contact(w, b, n, point, f, overlap);
  ++contact_count_[w];
  ++contact_count_[b];
  if (overlap > deepest_.ratio * rb) note_deepest(overlap / rb, w, b, point.x, point.y);
  return true;
}

DemWorld::Pair DemWorld::Box2D::pair_of(b2Contact* c, const std::vector<Kind>& kind_) {
  b2ContactUserData& u = c->GetUserData();
  if (u.index[0] == 0) {
    int a = id_of(c->GetFixtureA()), b = id_of(c->GetFixtureB());
    if (kind_[b] == Kind::wall || (kind_[a] != Kind::wall && a > b)) std::swap(a, b);
    u.index[0] = a + 1;
    u.index[1] = b + 1;
  }
  return {u.index[0] - 1, u.index[1] - 1, u.value[0], &u.value[0]};
}

void DemWorld::flush_histories() const {
  if (!pairs_live_) return;
  if (b2_->world->GetContactListEdits() != pairs_edits_)
    throw std::logic_error("DemWorld: Box2D destroyed contacts while their histories were held in pairs_");
  for (const Pair& p : pairs_) *p.home = p.shear;
}

bool DemWorld::evaluate_contact(Pair p, double dt) {
  const bool touching = evaluate(p, dt);
  *p.home = p.shear;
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
  for (b2Contact* c = b2_->world->GetContactList(); c; c = c->GetNext()) pairs_.push_back(Box2D::pair_of(c, kind_));
  std::reverse(pairs_.begin(), pairs_.end());
  pairs_created_ = b2_->world->GetContactsCreated();
  pairs_edits_ = b2_->world->GetContactListEdits();
  pairs_live_ = true;
}

void DemWorld::append_new_pairs() {
  const unsigned long long created = b2_->world->GetContactsCreated();
  const std::size_t old_size = pairs_.size();
  b2Contact* c = b2_->world->GetContactList();
  for (unsigned long long k = pairs_created_; k < created; ++k, c = c->GetNext()) pairs_.push_back(Box2D::pair_of(c, kind_));
  std::reverse(pairs_.begin() + old_size, pairs_.end());  // oldest of the new first
  pairs_created_ = created;
}

// The contact pass. On the steps that test parted pairs' boxes, or after Box2D edited
// its list, it walks Box2D's list (patch proximity-contacts' callback) and rebuilds pairs_; on the
// others it evaluates pairs_, a contiguous array in the list's order: no virtual call
// and no pointer chase per contact (patch proximity-contacts tells when the array is still the list).
// Both ways evaluate the same pairs in the same order.
void DemWorld::find_pairs() { b2_->world->FindPendingContacts(); }

void DemWorld::compute_contact_forces(double dt) {
  recorded_ = record_next_;
  if (proximity_pass_ % kProximityTestEvery == 0 || b2_->world->GetContactListEdits() != pairs_edits_ || !pairs_live_) {
    flush_histories();  // the walk evaluates the contacts' own copies
    struct Pass : b2ProximityCallback {
      DemWorld* world;
      double dt;
      bool Evaluate(b2Contact* c) override { return world->evaluate_contact(Box2D::pair_of(c, world->kind_), dt); }
    } pass;
    pass.world = this;
    pass.dt = dt;
    b2_->world->UpdateProximity(&pass);
    rebuild_pairs();
  } else {
    append_new_pairs();
    // The pairs' bodies a few pairs ahead asked for while this one is evaluated: on a
    // large specimen their state is out of cache.
    constexpr std::size_t ahead = 8;
    for (std::size_t k = pairs_.size(); k-- > 0;) {
      if (k >= ahead) {
        const Pair& next = pairs_[k - ahead];
        __builtin_prefetch(&state_[next.a]);
        __builtin_prefetch(&state_[next.b]);
        __builtin_prefetch(&q_[next.a], 1);
        __builtin_prefetch(&q_[next.b], 1);
      }
      evaluate(pairs_[k], dt);
    }
  }
  ++proximity_pass_;
  for (std::size_t i = 0; i < fx_.size(); ++i) {
    fx_[i] += unfixed(q_[i].x);
    fy_[i] += unfixed(q_[i].y);
    tq_[i] += unfixed(q_[i].torque);
  }
}

std::vector<ContactRecord> DemWorld::contacts_in_pair_order() const {
  std::vector<ContactRecord> c = records();
  std::sort(c.begin(), c.end(), [](const ContactRecord& x, const ContactRecord& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  return c;
}

double DemWorld::elastic_energy() const {
  double e = 0;
  for (const ContactRecord& c : records()) {
    const PairLaw& l = laws_[int(kind_[c.a])][int(kind_[c.b])];
    if (l.kn > 0) e += 0.5 * c.fn * c.fn / l.kn;
    if (l.ks > 0) e += 0.5 * c.fs * c.fs / l.ks;
  }
  return e;
}

double DemWorld::unbalanced_ratio() const {
  double net = 0, contact = 0;
  int grains = 0;
  for (int i = 0, n = size(); i < n; ++i) {
    if (!alive_[i] || kind_[i] != Kind::grain) continue;
    net += std::sqrt(fx_[i] * fx_[i] + fy_[i] * fy_[i]);
    ++grains;
  }
  // Summed in fixed point from this step's records: independent of the contacts' order.
  // (Here, not in the contact pass: only the preparation's settling checks ask.)
  std::int64_t magnitude = 0;
  bool overflow = false;
  const std::vector<ContactRecord>& records = this->records();
  for (const ContactRecord& c : records) magnitude += fixed(std::sqrt(c.fn * c.fn + c.fs * c.fs), overflow);
  contact = unfixed(magnitude);
  if (grains == 0 || records.empty() || contact == 0) return records.empty() ? 1.0 : 0.0;
  return (net / grains) / (contact / double(records.size()));
}

}  // namespace porebox
