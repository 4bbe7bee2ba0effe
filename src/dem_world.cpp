#include "dem_world.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace porebox {

// Box2D finds the pairs and calls PreSolve for each touching one; its rigid
// response is switched off there, every step, so only our springs act.
struct DemWorld::DisableContacts : b2ContactListener {
  void PreSolve(b2Contact* contact, const b2Manifold*) override { contact->SetEnabled(false); }
};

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
      gx_(gx), gy_(gy),
      listener_(std::make_unique<DisableContacts>()) {
  world_->SetAllowSleeping(false);
  world_->SetContinuousPhysics(false);  // no time-of-impact sub-steps: contacts are soft
  world_->SetContactListener(listener_.get());
}

DemWorld::~DemWorld() {
  world_->SetContactListener(nullptr);
}

int DemWorld::add_disk(Kind kind, double x, double y, double radius, double density) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position.Set(x, y);
  def.allowSleep = false;
  def.bullet = false;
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
  return append_body(body, kind, radius, density, body->GetMass(), b2Vec2(0, 0), 0);
}

// Every per-body array grows together; the new body has no contacts yet (a body
// added since the last contact pass has none).
int DemWorld::append_body(b2Body* body, Kind kind, double radius, double density, double mass, b2Vec2 normal,
                          double half_length) {
  body_.push_back(body);
  kind_.push_back(kind);
  radius_.push_back(radius);
  density_.push_back(density);
  mass_.push_back(mass);
  for (auto* v : {&fx_, &fy_, &tq_}) v->push_back(0.0);
  for (auto* v : {&qx_, &qy_, &qt_}) v->push_back(0);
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
  return append_body(body, Kind::wall, 0, 0, 0, n, half_length);
}

void DemWorld::remove_body(int id) {
  if (!body_[id]) return;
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
  radius_[id] = radius;
  body_[id]->ResetMassData();
  mass_[id] = body_[id]->GetMass();
}

void DemWorld::set_radius_keep_mass(int id, double radius) {
  b2MassData md;
  body_[id]->GetMassData(&md);
  static_cast<b2CircleShape*>(body_[id]->GetFixtureList()->GetShape())->m_radius = radius;
  radius_[id] = radius;
  body_[id]->SetMassData(&md);
}

void DemWorld::set_mass(int id, double mass, double inertia) {
  b2MassData md;
  md.mass = mass;
  md.center.SetZero();
  md.I = inertia;
  body_[id]->SetMassData(&md);
  mass_[id] = mass;
}

void DemWorld::set_velocity(int id, double vx, double vy, double w) {
  body_[id]->SetLinearVelocity(b2Vec2(vx, vy));
  body_[id]->SetAngularVelocity(w);
}

void DemWorld::set_position(int id, double x, double y, double angle) {
  body_[id]->SetTransform(b2Vec2(x, y), angle);
}

void DemWorld::set_wall_velocity(int id, double vx, double vy) {
  body_[id]->SetLinearVelocity(b2Vec2(vx, vy));
}

void DemWorld::refresh_pairs() { world_->Step(0.0, 0, 0); }

void DemWorld::begin_step() {
  std::fill(fx_.begin(), fx_.end(), 0.0);
  std::fill(fy_.begin(), fy_.end(), 0.0);
  std::fill(tq_.begin(), tq_.end(), 0.0);
  if (gx_ != 0.0 || gy_ != 0.0) {
    for (int i = 0, n = size(); i < n; ++i) {
      if (!body_[i] || kind_[i] == Kind::wall) continue;
      fx_[i] += mass_[i] * gx_;
      fy_[i] += mass_[i] * gy_;
    }
  }
  std::fill(qx_.begin(), qx_.end(), 0);
  std::fill(qy_.begin(), qy_.end(), 0);
  std::fill(qt_.begin(), qt_.end(), 0);
  contact_magnitude_ = 0;
  contacts_.clear();
  contact_count_.assign(body_.size(), 0);
  max_overlap_ratio_ = 0.0;
}

// Disk-disk contact on the current positions. n from A to B, lever arms to the
// middle of the overlap, l = r - delta/2.
void DemWorld::disk_contact(b2Contact* c, int a, int b, double dt) {
  const b2Vec2 pa = body_[a]->GetPosition(), pb = body_[b]->GetPosition();
  const b2Vec2 d = pb - pa;
  const double ra = radius_[a], rb = radius_[b];
  const double dist2 = d.LengthSquared(), reach = ra + rb;
  double& shear = c->GetUserData().value[0];
  if (dist2 >= reach * reach || dist2 == 0.0) {
    shear = 0.0;  // apart: history dropped
    return;
  }
  const double dist = std::sqrt(dist2);
  const double overlap = reach - dist;
  const b2Vec2 n = (1.0 / dist) * d, t(-n.y, n.x);
  const double la = ra - 0.5 * overlap, lb = rb - 0.5 * overlap;
  const b2Vec2 va = body_[a]->GetLinearVelocity(), vb = body_[b]->GetLinearVelocity();
  const double wa = body_[a]->GetAngularVelocity(), wb = body_[b]->GetAngularVelocity();
  // Velocity of each body's material point at the contact: v + w x r.
  const b2Vec2 ua = va + b2Vec2(-wa * la * n.y, wa * la * n.x);
  const b2Vec2 ub = vb + b2Vec2(wb * lb * n.y, -wb * lb * n.x);
  const b2Vec2 rel = ub - ua;
  const double ma = mass_[a], mb = mass_[b];
  const ContactForce f =
      contact_force(laws_[int(kind_[a])][int(kind_[b])], overlap, -b2Dot(rel, n), b2Dot(rel, t),
                    ma * mb / (ma + mb), dt, shear);
  const b2Vec2 F = f.fn * n + f.fs * t;  // on b
  const std::int64_t qx = fixed(F.x, force_overflow_), qy = fixed(F.y, force_overflow_);
  qx_[b] += qx;
  qy_[b] += qy;
  qx_[a] -= qx;
  qy_[a] -= qy;
  qt_[a] -= fixed(la * f.fs, force_overflow_);
  qt_[b] -= fixed(lb * f.fs, force_overflow_);
  contact_magnitude_ += fixed(std::hypot(f.fn, f.fs), force_overflow_);
  const b2Vec2 cp = pa + la * n;
  contacts_.push_back({a, b, n.x, n.y, cp.x, cp.y, f.fn, f.fs, overlap, f.sliding});
  ++contact_count_[a];
  ++contact_count_[b];
  max_overlap_ratio_ = std::max(max_overlap_ratio_, overlap / std::min(ra, rb));
}

// Disk-wall contact: the wall is a line through its body position with a fixed
// normal pointing at the disks it holds.
void DemWorld::wall_contact(b2Contact* c, int w, int b, double dt) {
  const b2Vec2 pw = body_[w]->GetPosition(), pb = body_[b]->GetPosition();
  const b2Vec2 n = wall_n_[w], t(-n.y, n.x);
  const double rb = radius_[b];
  const double dist = b2Dot(pb - pw, n);
  double& shear = c->GetUserData().value[0];
  if (dist >= rb || dist <= -rb || std::fabs(b2Dot(pb - pw, t)) > wall_half_[w]) {
    shear = 0.0;
    return;
  }
  const double overlap = rb - dist;
  const double lb = rb - 0.5 * overlap;
  const b2Vec2 vb = body_[b]->GetLinearVelocity();
  const double wb = body_[b]->GetAngularVelocity();
  const b2Vec2 ub = vb + b2Vec2(wb * lb * n.y, -wb * lb * n.x);
  const b2Vec2 rel = ub - body_[w]->GetLinearVelocity();
  const ContactForce f = contact_force(laws_[int(Kind::wall)][int(kind_[b])], overlap, -b2Dot(rel, n),
                                       b2Dot(rel, t), mass_[b], dt, shear);
  const b2Vec2 F = f.fn * n + f.fs * t;
  const std::int64_t qx = fixed(F.x, force_overflow_), qy = fixed(F.y, force_overflow_);
  qx_[b] += qx;
  qy_[b] += qy;
  qx_[w] -= qx;  // the reaction: what the wall carries
  qy_[w] -= qy;
  qt_[b] -= fixed(lb * f.fs, force_overflow_);
  contact_magnitude_ += fixed(std::hypot(f.fn, f.fs), force_overflow_);
  const b2Vec2 cp = pb - lb * n;
  contacts_.push_back({w, b, n.x, n.y, cp.x, cp.y, f.fn, f.fs, overlap, f.sliding});
  ++contact_count_[w];
  ++contact_count_[b];
  max_overlap_ratio_ = std::max(max_overlap_ratio_, overlap / rb);
}

void DemWorld::compute_contact_forces(double dt) {
  for (b2Contact* c = world_->GetContactList(); c; c = c->GetNext()) {
    int a = id_of(c->GetFixtureA()), b = id_of(c->GetFixtureB());
    if (kind_[b] == Kind::wall) std::swap(a, b);
    if (kind_[a] == Kind::wall) {
      if (kind_[b] != Kind::wall) wall_contact(c, a, b, dt);
      continue;
    }
    if (a > b) std::swap(a, b);
    disk_contact(c, a, b, dt);
  }
  for (std::size_t i = 0; i < fx_.size(); ++i) {
    fx_[i] += unfixed(qx_[i]);
    fy_[i] += unfixed(qy_[i]);
    tq_[i] += unfixed(qt_[i]);
  }
}

std::vector<ContactRecord> DemWorld::contacts_in_pair_order() const {
  std::vector<ContactRecord> c = contacts_;
  std::sort(c.begin(), c.end(), [](const ContactRecord& x, const ContactRecord& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  return c;
}

void DemWorld::integrate(double dt) {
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
  if (damp_relative_) {
    // Mean velocity of each grain with the bodies it touches (walls included), summed
    // in fixed point so that the order of the contact list does not matter.
    const std::size_t nb = body_.size();
    nvx_.assign(nb, 0);
    nvy_.assign(nb, 0);
    nn_.assign(nb, 1);
    bool overflow = false;
    for (int i = 0, n = size(); i < n; ++i)
      if (body_[i]) {
        const b2Vec2 v = body_[i]->GetLinearVelocity();
        nvx_[i] = fixed(v.x, overflow);
        nvy_[i] = fixed(v.y, overflow);
      }
    own_vx_ = nvx_;  // (assign into kept capacity: no allocation per step)
    own_vy_ = nvy_;
    for (const ContactRecord& c : contacts_) {
      nvx_[c.a] += own_vx_[c.b];
      nvy_[c.a] += own_vy_[c.b];
      nvx_[c.b] += own_vx_[c.a];
      nvy_[c.b] += own_vy_[c.a];
      ++nn_[c.a];
      ++nn_[c.b];
    }
  }
  double power = 0;  // |P| of the non-contact forces, W per metre
  for (int i = 0, n = size(); i < n; ++i) {
    b2Body* body = body_[i];
    if (!body || kind_[i] == Kind::wall) continue;
    double fx = fx_[i], fy = fy_[i], tq = tq_[i];
    if (alpha_ > 0) {
      b2Vec2 v = body->GetLinearVelocity();
      if (damp_relative_ && kind_[i] == Kind::grain) {
        v.x -= unfixed(nvx_[i]) / nn_[i];
        v.y -= unfixed(nvy_[i]) / nn_[i];
      }
      // Damping -alpha |F_total| sign(v) with F_total = ours + the links' (last step).
      const double tx = joints ? fx + jx_[i] : fx, ty = joints ? fy + jy_[i] : fy;
      fx += locally_damped(tx, v.x, alpha_) - tx;
      fy += locally_damped(ty, v.y, alpha_) - ty;
      tq = locally_damped(tq, body->GetAngularVelocity(), alpha_);
    }
    const b2Vec2 v = body->GetLinearVelocity();
    power += std::fabs((fx - unfixed(qx_[i])) * v.x + (fy - unfixed(qy_[i])) * v.y) +
             std::fabs((tq - unfixed(qt_[i])) * body->GetAngularVelocity());
    body->ApplyForceToCenter(b2Vec2(fx, fy), false);
    body->ApplyTorque(tq, false);
  }
  for (int i = 0, n = size(); i < n; ++i)  // moving walls: their contact force times their velocity
    if (body_[i] && kind_[i] == Kind::wall) {
      const b2Vec2 v = body_[i]->GetLinearVelocity();
      power += std::fabs(fx_[i] * v.x + fy_[i] * v.y);
    }
  work_in_ += power * dt;
  // Contacts are disabled, so iterations only serve the membrane's joints.
  world_->Step(dt, 8, 3);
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
    const b2Vec2 v = body_[i]->GetLinearVelocity();
    const double w = body_[i]->GetAngularVelocity();
    e += 0.5 * (body_[i]->GetMass() * (v.x * v.x + v.y * v.y) + body_[i]->GetInertia() * w * w);
  }
  return e;
}

double DemWorld::elastic_energy() const {
  double e = 0;
  for (const ContactRecord& c : contacts_) {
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

const ContactRecord* DemWorld::deepest_contact() const {
  const ContactRecord* best = nullptr;
  double worst = -1;
  for (const auto& c : contacts_) {
    const double r = kind_[c.a] == Kind::wall ? radius_[c.b] : std::min(radius_[c.a], radius_[c.b]);
    if (c.overlap / r > worst) {
      worst = c.overlap / r;
      best = &c;
    }
  }
  return best;
}

std::vector<DemWorld::History> DemWorld::histories() const {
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
    net += std::hypot(fx_[i], fy_[i]);
    ++grains;
  }
  contact = unfixed(contact_magnitude_);  // the sum in fixed point: independent of the contacts' order
  if (grains == 0 || contacts_.empty() || contact == 0) return contacts_.empty() ? 1.0 : 0.0;
  return (net / grains) / (contact / double(contacts_.size()));
}

}  // namespace porebox
