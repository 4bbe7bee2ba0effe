#include "dem_world.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>

namespace porebox {

namespace {
int id_of(b2Fixture* f) { return int(f->GetUserData().pointer) - 1; }

// Contact forces are summed per body in 64-bit fixed point (quantum 2^-32 N, or N m):
// integer addition is associative, so a body's total does not depend on the order
// Box2D lists its contacts in. That order follows the broad phase's history, which a
// world rebuilt from a checkpoint does not share; with fixed point a resumed run
// integrates the same bits as the uninterrupted one. (OpenMM sums forces the same
// way for deterministic parallel runs.) |F| beyond kFixedLimit is flagged unstable.
constexpr double kFixedScale = 4294967296.0;  // 2^32 per N
constexpr double kFixedLimit = 1e9;           // N; 2^63 / 2^32 = 2.1e9 N is the range of a sum
inline std::int64_t fixed(double f, bool& overflow) {
  if (!(std::fabs(f) < kFixedLimit)) {
    overflow = true;
    return 0;
  }
  return static_cast<std::int64_t>(f * kFixedScale);
}
inline double unfixed(std::int64_t q) { return double(q) / kFixedScale; }
}  // namespace

double critical_time_step(double m_min, double kn_max, double ks_max) {
  double dt = 2.0 * std::sqrt(m_min / kn_max);
  if (ks_max > 0) dt = std::min(dt, 2.0 * std::sqrt(m_min / (3.0 * ks_max)));
  return dt;
}

DemWorld::DemWorld(double gx, double gy)
    : world_(std::make_unique<b2World>(b2Vec2(0, 0))),
      gx_(gx), gy_(gy) {
  world_->SetAllowSleeping(false);
  world_->SetContinuousPhysics(false);  // no time-of-impact sub-steps: contacts are soft
  // Box2D's broad phase finds the pairs; its contacts stay proximity records (patch
  // 07: no manifold, no rigid response) and our spring law evaluates each of them.
  world_->SetContactEvaluation(false);
}

DemWorld::~DemWorld() = default;

int DemWorld::add_disk(Kind kind, double x, double y, double radius, double density) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position.Set(x, y);
  def.allowSleep = false;
  def.bullet = false;
  def.fixedRotation = true;  // rotation is integrated by DemWorld (see the header)
  b2Body* body = world_->CreateBody(&def);
  b2CircleShape circle;
  circle.m_radius = radius;
  b2FixtureDef fd;
  fd.shape = &circle;
  fd.density = density;
  fd.friction = 0;
  const int id = size();
  fd.userData.pointer = uintptr_t(id + 1);
  body->CreateFixture(&fd);
  const double mass = body->GetMass();
  return append_body(body, kind, radius, density, mass, mass * (0.5 * radius * radius), b2Vec2(0, 0), 0);
}

// Every per-body array grows together; the new body has no contacts yet (a body
// added since the last contact pass has none).
int DemWorld::append_body(b2Body* body, Kind kind, double radius, double density, double mass, double inertia,
                          b2Vec2 normal, double half_length) {
  body_.push_back(body);
  kind_.push_back(kind);
  BodyState st;
  st.x = body->GetPosition().x;
  st.y = body->GetPosition().y;
  st.radius = radius;
  st.mass = mass;
  const BodyState* state_was = state_.data();
  const b2Vec2* force_was = force_.data();
  state_.push_back(st);
  force_.push_back(b2Vec2(0, 0));
  if (state_.data() != state_was || force_.data() != force_was) {
    for (int i = 0; i + 1 < int(body_.size()); ++i)
      if (body_[i]) point_box2d_at_state(i);
  }
  point_box2d_at_state(int(body_.size()) - 1);
  density_.push_back(density);
  inertia_.push_back(inertia);
  inv_inertia_.push_back(inertia > 0 ? 1.0 / inertia : 0.0);
  fixed_rotation_.push_back(kind == Kind::bead && !beads_rotate_);
  for (auto* v : {&fx_, &fy_, &tq_}) v->push_back(0.0);
  q_.push_back(FixedForce());
  fixed_v_.push_back(FixedVelocity());
  wall_n_.push_back(normal);
  wall_half_.push_back(half_length);
  contact_count_.push_back(0);
  return size() - 1;
}

int DemWorld::add_wall(double x, double y, double nx, double ny, double half_length) {
  b2BodyDef def;
  def.type = b2_kinematicBody;
  def.position.Set(x, y);
  b2Body* body = world_->CreateBody(&def);
  const double len = std::hypot(nx, ny);
  const b2Vec2 n(nx / len, ny / len), t(-n.y, n.x);
  b2EdgeShape edge;
  edge.SetTwoSided(-half_length * t, half_length * t);
  b2FixtureDef fd;
  fd.shape = &edge;
  const int id = size();
  fd.userData.pointer = uintptr_t(id + 1);
  body->CreateFixture(&fd);
  return append_body(body, Kind::wall, 0, 0, 0, 0, n, half_length);
}

void DemWorld::remove_body(int id) {
  if (!body_[id]) return;
  flush_histories();  // before its contacts go: pairs_ points into them
  pairs_live_ = false;
  world_->DestroyBody(body_[id]);  // destroys its contacts and joints too
  body_[id] = nullptr;
}

b2Joint* DemWorld::link(int a, int b, double length) {
  b2DistanceJointDef def;
  def.Initialize(body_[a], body_[b], body_[a]->GetPosition(), body_[b]->GetPosition());
  def.length = length;
  def.maxLength = length;       // taut at `length`: resists separation
  def.minLength = 0.0;          // slack below it: approach is left to the bead contact
  def.stiffness = 0.0;          // no spring: a rigid upper limit only
  def.damping = 0.0;
  def.collideConnected = true;  // neighbouring beads still touch through our contact law
  b2Joint* j = world_->CreateJoint(&def);
  links_.push_back(j);
  link_a_.push_back(a);
  link_b_.push_back(b);
  // A new joint's reaction is undefined until a Step has solved it (Box2D leaves its
  // axis m_u unset): no reactions are read before the next Step.
  link_force_.clear();
  return j;
}

void DemWorld::set_law(Kind a, Kind b, const PairLaw& law) {
  laws_[int(a)][int(b)] = law;
  laws_[int(b)][int(a)] = law;
}

void DemWorld::set_radius(int id, double radius) {
  b2Fixture* f = body_[id]->GetFixtureList();
  static_cast<b2CircleShape*>(f->GetShape())->m_radius = radius;
  body_[id]->ResetProxyBox();  // patch 11: the broad phase must see the new radius
  state_[id].radius = radius;
  body_[id]->ResetMassData();
  state_[id].mass = body_[id]->GetMass();
  inertia_[id] = state_[id].mass * (0.5 * radius * radius);
  inv_inertia_[id] = inertia_[id] > 0 ? 1.0 / inertia_[id] : 0.0;
}

void DemWorld::set_radius_keep_mass(int id, double radius) {
  // Only the shape changes: Box2D's mass data (mass, centre) stays as it is, and the
  // broad phase picks the new radius up when it syncs the fixture after the next step
  // (patch 11: told to, rather than skipping the sync while the body stays put).
  static_cast<b2CircleShape*>(body_[id]->GetFixtureList()->GetShape())->m_radius = radius;
  body_[id]->ResetProxyBox();
  state_[id].radius = radius;
}

void DemWorld::set_mass(int id, double mass, double inertia) {
  b2MassData md;
  md.mass = mass;
  md.center.SetZero();
  md.I = 0;  // Box2D does not turn disks (fixed rotation); the inertia is ours
  body_[id]->SetMassData(&md);
  state_[id].mass = mass;
  inertia_[id] = inertia;
  inv_inertia_[id] = inertia > 0 ? 1.0 / inertia : 0.0;
}

void DemWorld::set_beads_rotate(bool on) {
  beads_rotate_ = on;
  for (int id = 0, n = size(); id < n; ++id)
    if (kind_[id] == Kind::bead) set_fixed_rotation(id, !on);
}

void DemWorld::set_fixed_rotation(int id, bool fixed) {
  fixed_rotation_[id] = fixed;
  if (fixed) state_[id].w = 0;
}

void DemWorld::set_velocity(int id, double vx, double vy, double w) {
  body_[id]->SetLinearVelocity(b2Vec2(vx, vy));
  state_[id].vx = vx;
  state_[id].vy = vy;
  set_fixed_velocity(id);
  if (!fixed_rotation_[id] && kind_[id] != Kind::wall) state_[id].w = w;
}

void DemWorld::set_position(int id, double x, double y, double angle) {
  body_[id]->SetTransform(b2Vec2(x, y), 0.0);  // Box2D's angle stays 0 (ours is in state_)
  state_[id].x = x;
  state_[id].y = y;
  state_[id].angle = angle;
}

void DemWorld::set_wall_velocity(int id, double vx, double vy) {
  body_[id]->SetLinearVelocity(b2Vec2(vx, vy));
  state_[id].vx = vx;
  state_[id].vy = vy;
  set_fixed_velocity(id);
}

void DemWorld::refresh_pairs() { world_->Step(0.0, 0, 0); }

// Patch 16: the island adds force_[id] to the body's applied force and copies the
// solved position and velocity into state_[id].x, y, vx, vy (BodyState's first four
// doubles), in the pass that already holds the body's record: porebox's own passes
// over the 300-byte bodies before and after the step (ApplyForceToCenter, and the
// read back) missed the caches on a large specimen, 15% of the step at 183k bodies.
void DemWorld::point_box2d_at_state(int id) {
  static_assert(offsetof(BodyState, y) == offsetof(BodyState, x) + sizeof(double) &&
                    offsetof(BodyState, vx) == offsetof(BodyState, x) + 2 * sizeof(double) &&
                    offsetof(BodyState, vy) == offsetof(BodyState, x) + 3 * sizeof(double),
                "patch 16 writes x, y, vx, vy as four consecutive doubles");
  body_[id]->SetExternalState(&force_[id], &state_[id].x);
}

void DemWorld::set_fixed_velocity(int id) {
  bool overflow = false;  // |v| beyond 1e9 m/s: the energy and overlap guards stop such a run
  fixed_v_[id].x = fixed(state_[id].vx, overflow);
  fixed_v_[id].y = fixed(state_[id].vy, overflow);
}

void DemWorld::begin_step() {
  std::fill(fx_.begin(), fx_.end(), 0.0);
  std::fill(fy_.begin(), fy_.end(), 0.0);
  std::fill(tq_.begin(), tq_.end(), 0.0);
  if (gx_ != 0.0 || gy_ != 0.0) {
    for (int i = 0, n = size(); i < n; ++i) {
      if (!body_[i] || kind_[i] == Kind::wall) continue;
      fx_[i] += state_[i].mass * gx_;
      fy_[i] += state_[i].mass * gy_;
    }
  }
  std::fill(q_.begin(), q_.end(), FixedForce());
  contacts_.clear();
  contact_count_.assign(body_.size(), 0);
}

// A new deepest overlap.
void DemWorld::note_deepest(double ratio, int a, int b, double x, double y) { deepest_ = {ratio, a, b, x, y, steps_}; }

const std::vector<ContactRecord>& DemWorld::records() const {
  if (!recorded_)
    throw std::logic_error("DemWorld: contact records read after a contact pass that made none (set_recording(false))");
  return contacts_;
}

// Written field by field into the vector's own storage: a record built on the stack
// and copied in stalled the store-to-load forwarding (its bool is a narrow store read
// back as part of a wide copy), 17% of the contact pass (perf annotate).
void DemWorld::record_contact(int a, int b, b2Vec2 n, b2Vec2 point, const ContactForce& f, double overlap) {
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
  const BodyState& A = state_[a];
  const BodyState& B = state_[b];
  const double dx = B.x - A.x, dy = B.y - A.y;
  const double ra = A.radius, rb = B.radius;
  const double dist2 = dx * dx + dy * dy, reach = ra + rb;
  if (dist2 >= reach * reach || dist2 == 0.0) {
    shear = 0.0;  // apart: history dropped
    return false;
  }
  const double dist = std::sqrt(dist2);
  const double overlap = reach - dist;
  const b2Vec2 n(dx / dist, dy / dist), t(-n.y, n.x);
  const double la = ra - 0.5 * overlap, lb = rb - 0.5 * overlap;
  // Velocity of each body's material point at the contact: v + w x r.
  const b2Vec2 ua(A.vx - A.w * la * n.y, A.vy + A.w * la * n.x);
  const b2Vec2 ub(B.vx + B.w * lb * n.y, B.vy - B.w * lb * n.x);
  const b2Vec2 rel = ub - ua;
  const double ma = A.mass, mb = B.mass;
  const ContactForce f =
      contact_force(laws_[int(kind_[a])][int(kind_[b])], overlap, -b2Dot(rel, n), b2Dot(rel, t),
                    ma * mb / (ma + mb), dt, shear);
  const b2Vec2 F = f.fn * n + f.fs * t;  // on b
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
  const b2Vec2 point(A.x + la * n.x, A.y + la * n.y);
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
  const BodyState& W = state_[w];
  const BodyState& B = state_[b];
  const b2Vec2 n = wall_n_[w], t(-n.y, n.x);
  const b2Vec2 d(B.x - W.x, B.y - W.y);
  const double rb = B.radius;
  const double dist = b2Dot(d, n);
  if (dist >= rb || dist <= -rb || std::fabs(b2Dot(d, t)) > wall_half_[w]) {
    shear = 0.0;
    return false;
  }
  const double overlap = rb - dist;
  const double lb = rb - 0.5 * overlap;
  const b2Vec2 ub(B.vx + B.w * lb * n.y, B.vy - B.w * lb * n.x);
  const b2Vec2 rel = ub - b2Vec2(W.vx, W.vy);
  const ContactForce f = contact_force(laws_[int(Kind::wall)][int(kind_[b])], overlap, -b2Dot(rel, n),
                                       b2Dot(rel, t), B.mass, dt, shear);
  const b2Vec2 F = f.fn * n + f.fs * t;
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
  const b2Vec2 point(B.x - lb * n.x, B.y - lb * n.y);
  if (recorded_) record_contact(w, b, n, point, f, overlap);
  ++contact_count_[w];
  ++contact_count_[b];
  if (overlap > deepest_.ratio * rb) note_deepest(overlap / rb, w, b, point.x, point.y);
  return true;
}

// The pair's body ids are cached in the contact (patch 03) on its first evaluation,
// ordered as the law wants them: the wall first, else the smaller id first.
DemWorld::Pair DemWorld::pair_of(b2Contact* c) {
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
  if (world_->GetContactListEdits() != pairs_edits_)
    throw std::logic_error("DemWorld: Box2D destroyed contacts while their histories were held in pairs_");
  for (const Pair& p : pairs_) *p.home = p.shear;
}

bool DemWorld::evaluate_contact(b2Contact* c, double dt) {
  Pair p = pair_of(c);
  const bool touching = evaluate(p, dt);
  *p.home = p.shear;
  // A pair that does not touch is kept without Box2D's AABB test except every
  // kProximityTestEvery steps: the test reads two fixtures and two tree nodes, four
  // cache misses on a large specimen (27% of a step with 183k bodies, perf), and a
  // pair kept a few steps after its boxes parted costs only its evaluation (its force
  // is zero and its history already dropped). Which pairs exist, and when they go,
  // changes no force (the sums are in fixed point, the histories reset on parting):
  // at 64 steps rather than 16 the list walk is 4x rarer (about 2% of a step, session 6),
  // and grains in a shear need some 10^4 steps to move their boxes apart.
  return touching || proximity_pass_ % kProximityTestEvery != 0;
}

void DemWorld::rebuild_pairs() {
  pairs_.clear();
  for (b2Contact* c = world_->GetContactList(); c; c = c->GetNext()) pairs_.push_back(pair_of(c));
  std::reverse(pairs_.begin(), pairs_.end());
  pairs_created_ = world_->GetContactsCreated();
  pairs_edits_ = world_->GetContactListEdits();
  pairs_live_ = true;
}

void DemWorld::append_new_pairs() {
  const unsigned long long created = world_->GetContactsCreated();
  const std::size_t old_size = pairs_.size();
  b2Contact* c = world_->GetContactList();
  for (unsigned long long k = pairs_created_; k < created; ++k, c = c->GetNext()) pairs_.push_back(pair_of(c));
  std::reverse(pairs_.begin() + old_size, pairs_.end());  // oldest of the new first
  pairs_created_ = created;
}

// The contact pass. On the steps that test parted pairs' boxes, or after Box2D edited
// its list, it walks Box2D's list (patch 07's callback) and rebuilds pairs_; on the
// others it evaluates pairs_, a contiguous array in the list's order: no virtual call
// and no pointer chase per contact (patch 13 tells when the array is still the list).
// Both ways evaluate the same pairs in the same order.
void DemWorld::compute_contact_forces(double dt) {
  recorded_ = record_next_;
  world_->FindPendingContacts();
  if (proximity_pass_ % kProximityTestEvery == 0 || world_->GetContactListEdits() != pairs_edits_ || !pairs_live_) {
    flush_histories();  // the walk evaluates the contacts' own copies
    struct Pass : b2ProximityCallback {
      DemWorld* world;
      double dt;
      bool Evaluate(b2Contact* c) override { return world->evaluate_contact(c, dt); }
    } pass;
    pass.world = this;
    pass.dt = dt;
    world_->UpdateProximity(&pass);
    rebuild_pairs();
  } else {
    append_new_pairs();
    // The pairs' bodies a few pairs ahead asked for while this one is evaluated: on a
    // large specimen their state is out of cache (perf, 183k bodies).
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

void DemWorld::integrate(double dt) {
  ++steps_;
  if (!links_.empty() && alpha_ > 0) {
    jx_.assign(body_.size(), 0.0);
    jy_.assign(body_.size(), 0.0);
    if (link_force_.size() == links_.size()) {
      for (std::size_t k = 0; k < links_.size(); ++k) {
        if (!body_[link_a_[k]] || !body_[link_b_[k]]) continue;
        const b2Vec2 f = link_force_[k];  // on body b
        jx_[link_b_[k]] += f.x;
        jy_[link_b_[k]] += f.y;
        jx_[link_a_[k]] -= f.x;
        jy_[link_a_[k]] -= f.y;
      }
    }
  }
  const bool joints = !jx_.empty();
  // damp_relative_: the mean velocity of each grain with the bodies it touches (walls
  // included) is (own + q_.vx) / (1 + contacts), the neighbours' velocities summed in
  // fixed point by the contact pass (so the order of the contact list does not matter).
  double power = 0;  // |P| of the non-contact forces, W per metre
  for (int i = 0, n = size(); i < n; ++i) {
    b2Body* body = body_[i];
    if (!body || kind_[i] == Kind::wall) continue;
    BodyState& st = state_[i];
    double fx = fx_[i], fy = fy_[i], tq = tq_[i];
    if (alpha_ > 0) {
      b2Vec2 v(st.vx, st.vy);
      if (damp_relative_ && kind_[i] == Kind::grain) {
        const double inv_n = 1.0 / (1.0 + contact_count_[i]);
        v.x -= unfixed(fixed_v_[i].x + q_[i].vx) * inv_n;
        v.y -= unfixed(fixed_v_[i].y + q_[i].vy) * inv_n;
      }
      // Damping -alpha |F_total| sign(v) with F_total = ours + the links' (last step).
      const double tx = joints ? fx + jx_[i] : fx, ty = joints ? fy + jy_[i] : fy;
      fx += locally_damped(tx, v.x, alpha_) - tx;
      fy += locally_damped(ty, v.y, alpha_) - ty;
      tq = locally_damped(tq, st.w, alpha_);
    }
    power += std::fabs((fx - unfixed(q_[i].x)) * st.vx + (fy - unfixed(q_[i].y)) * st.vy) +
             std::fabs((tq - unfixed(q_[i].torque)) * st.w);
    force_[i] = b2Vec2(fx, fy);  // Box2D's island reads it (patch 16)
    // Rotation, as Box2D would integrate it (symplectic Euler, b2Island::Solve):
    // w += dt tq / I, then angle += dt w.
    if (!fixed_rotation_[i]) st.w += dt * inv_inertia_[i] * tq;
    st.angle += dt * st.w;
  }
  for (int i = 0, n = size(); i < n; ++i)  // moving walls: their contact force times their velocity
    if (body_[i] && kind_[i] == Kind::wall) power += std::fabs(fx_[i] * state_[i].vx + fy_[i] * state_[i].vy);
  work_in_ += power * dt;
  // Box2D's contacts are proximity records, so iterations only serve the membrane's joints.
  world_->Step(dt, link_velocity_iterations_, link_position_iterations_);  // writes state_ (patch 16)
  for (int i = 0, n = size(); i < n; ++i)
    if (body_[i]) set_fixed_velocity(i);
  if (!links_.empty()) {
    link_force_.resize(links_.size());
    for (std::size_t k = 0; k < links_.size(); ++k)
      link_force_[k] = body_[link_a_[k]] && body_[link_b_[k]] ? links_[k]->GetReactionForce(1.0 / dt) : b2Vec2(0, 0);
  }
}

double DemWorld::kinetic_energy() const {
  double e = 0;
  for (int i = 0, n = size(); i < n; ++i) {
    if (!body_[i] || kind_[i] == Kind::wall) continue;
    const BodyState& b = state_[i];
    e += 0.5 * (b.mass * (b.vx * b.vx + b.vy * b.vy) + inertia_[i] * b.w * b.w);
  }
  return e;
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

DemWorld::SolverState DemWorld::solver_state() const {
  SolverState s;
  s.inv_dt0 = world_->GetInverseDt0();
  for (b2Joint* j : links_) {
    double imp[3];
    static_cast<b2DistanceJoint*>(j)->GetSolverState(imp);
    s.link_impulses.insert(s.link_impulses.end(), imp, imp + 3);
  }
  for (const b2Vec2& f : link_force_) {
    s.link_forces.push_back(f.x);
    s.link_forces.push_back(f.y);
  }
  return s;
}

void DemWorld::set_solver_state(const SolverState& s) {
  if (s.link_impulses.size() != 3 * links_.size() || (!s.link_forces.empty() && s.link_forces.size() != 2 * links_.size()))
    throw std::runtime_error("solver state for " + std::to_string(s.link_impulses.size() / 3) + " links; the world has " +
                             std::to_string(links_.size()));
  world_->SetInverseDt0(s.inv_dt0);
  for (std::size_t k = 0; k < links_.size(); ++k) static_cast<b2DistanceJoint*>(links_[k])->SetSolverState(&s.link_impulses[3 * k]);
  link_force_.clear();
  for (std::size_t k = 0; k < s.link_forces.size() / 2; ++k) link_force_.push_back(b2Vec2(s.link_forces[2 * k], s.link_forces[2 * k + 1]));
}

std::vector<DemWorld::History> DemWorld::histories() const {
  flush_histories();
  std::vector<History> out;
  for (b2Contact* c = world_->GetContactList(); c; c = c->GetNext()) {
    const int a = id_of(c->GetFixtureA()), b = id_of(c->GetFixtureB());
    out.push_back({std::min(a, b), std::max(a, b), c->GetUserData().value[0]});
  }
  return out;
}

double DemWorld::unbalanced_ratio() const {
  double net = 0, contact = 0;
  int grains = 0;
  for (int i = 0, n = size(); i < n; ++i) {
    if (!body_[i] || kind_[i] != Kind::grain) continue;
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
