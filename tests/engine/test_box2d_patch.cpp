// The Box2D patches (third_party_patches/), each named as in its diff.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/box2d_build.h"

namespace {

// A free disk at x = 0.1 m moving at 1 mm/s: 1000 steps of dt = 2e-6 s move it 2 um.
double distance_moved(int steps) {
  b2World world(b2Vec2(0, 0));
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position.Set(0.1, 0.0);
  def.linearVelocity.Set(1e-3, 0.0);
  def.linearDamping = 0;
  b2Body* body = world.CreateBody(&def);
  b2CircleShape circle;
  circle.m_radius = 2.3e-3;
  body->CreateFixture(&circle, 2500.0);
  for (int i = 0; i < steps; ++i) world.Step(2e-6, 1, 1);
  return body->GetPosition().x - 0.1;
}

// A disk of radius 1 mm (2500 kg/m^3) at (x, 0) moving at v, undamped.
b2Body* millimetre_disk(b2World& world, double x, b2Vec2 v = b2Vec2(0, 0)) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position.Set(x, 0);
  def.linearVelocity = v;
  def.linearDamping = 0;
  b2Body* b = world.CreateBody(&def);
  b2CircleShape circle;
  circle.m_radius = 1e-3;
  b->CreateFixture(&circle, 2500.0);
  return b;
}

// Bead k of n on a ring of radius 20 mm round (cx, 0): a disk of radius 0.9 mm that
// does not turn, moving at v.
b2Body* ring_bead(b2World& world, double cx, int k, int n, b2Vec2 v = b2Vec2(0, 0)) {
  const double radius = 0.02, pi = 3.14159265358979323846;
  const double a = 2 * pi * k / n;
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.fixedRotation = true;
  def.position.Set(cx + radius * std::cos(a), radius * std::sin(a));
  def.linearVelocity = v;
  b2Body* b = world.CreateBody(&def);
  b2CircleShape circle;
  circle.m_radius = 0.9e-3;
  b->CreateFixture(&circle, 2500.0);
  return b;
}

}  // namespace

TEST_CASE("Box2D is built in double precision: a 2 nm step at 0.1 m is resolved") {
  CHECK(sizeof(b2Vec2::x) == sizeof(double));
  const double moved = distance_moved(1000);
  CHECK(std::fabs(moved - 2e-6) < 1e-12);
  // The same motion in float is lost entirely: 0.1 + 2e-9 rounds back to 0.1.
  const float x = 0.1f;
  CHECK(x + 2e-9f == x);
}

TEST_CASE("Box2D length units are millimetre-sized: broad-phase margin is a fraction of a grain") {
  CHECK(b2_aabbExtension == doctest::Approx(1e-4));
  CHECK(b2_linearSlop == doctest::Approx(5e-6));
  CHECK(b2_aabbExtension < 0.05 * 3.6e-3);  // < 5% of the smallest grain diameter
  // Two grains 1 mm apart (gap) are not paired by the broad phase; stock settings would pair
  // every grain within 0.2 m.
  b2World world(b2Vec2(0, 0));
  b2CircleShape c;
  c.m_radius = 2e-3;
  for (int i = 0; i < 2; ++i) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position.Set(i * 5e-3, 0);
    world.CreateBody(&def)->CreateFixture(&c, 1.0);
  }
  world.Step(1e-6, 1, 1);
  CHECK(world.GetContactCount() == 0);
}

// Patch proximity-island: in proximity mode a disk that stays inside its kept box skips its
// broad-phase sync. The tree must then hold exactly the fat box stock Box2D gives it.
// One disk in each of two worlds, the same motion: fast (the fat box stretched by the
// predicted displacement), stopped (stock shrinks a box grown too large), slow back and
// forth, and a radius changed in place. World A steps in proximity mode (SolveProximity,
// the kept box), world B the stock way; a world's only proxy is its tree's node 0.
TEST_CASE("patch proximity-island: a disk that skips its broad-phase sync leaves the tree as stock Box2D does") {
  b2World a(b2Vec2(0, 0)), b(b2Vec2(0, 0));
  a.SetContactEvaluation(false);
  b2Body* body[2];
  b2World* world[2] = {&a, &b};
  for (int k = 0; k < 2; ++k) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.fixedRotation = true;
    def.position.Set(0.05, -0.02);
    body[k] = world[k]->CreateBody(&def);
    b2CircleShape circle;
    circle.m_radius = 2e-3;
    body[k]->CreateFixture(&circle, 2500.0);
  }
  const double dt = 1e-4;
  int differing = 0, steps = 0, skipped = 0;
  auto run = [&](double vx, double vy, int n) {
    for (int s = 0; s < n; ++s) {
      for (int k = 0; k < 2; ++k) {
        body[k]->SetLinearVelocity(b2Vec2(vx, vy));
        world[k]->Step(dt, 1, 1);
      }
      const b2AABB fa = a.GetContactManager().m_broadPhase.GetFatAABB(0);
      const b2AABB fb = b.GetContactManager().m_broadPhase.GetFatAABB(0);
      differing += !(fa.lowerBound == fb.lowerBound && fa.upperBound == fb.upperBound);
      // A skipped sync leaves the fixture's own box (GetAABB, documented as possibly
      // stale) as it was; the stock world refreshes it every step.
      const b2AABB pa = body[0]->GetFixtureList()->GetAABB(0), pb = body[1]->GetFixtureList()->GetAABB(0);
      skipped += !(pa.lowerBound == pb.lowerBound && pa.upperBound == pb.upperBound);
      ++steps;
    }
  };
  run(2.0, -1.0, 20);      // 0.2 mm per step: the box is stretched 0.8 mm ahead
  run(0.0, 0.0, 5);        // stopped: stock shrinks it
  run(1e-3, 2e-3, 2000);   // 0.1-0.2 um per step: crosses the 0.1 mm margin a few times
  run(-1e-3, 0.0, 2000);
  for (int k = 0; k < 2; ++k) {  // grown in place, as porebox grows its grains
    static_cast<b2CircleShape*>(body[k]->GetFixtureList()->GetShape())->m_radius = 2.5e-3;
    body[k]->ResetProxyBox();
  }
  run(1e-3, 0.0, 100);
  CHECK(differing == 0);
  CHECK(skipped > steps / 2);  // and the kept box was used
  const b2AABB fa = a.GetContactManager().m_broadPhase.GetFatAABB(0);
  CHECK(fa.upperBound.x - fa.lowerBound.x >= 2 * 2.5e-3);  // the new radius is in the tree
  CHECK(body[0]->GetPosition() == body[1]->GetPosition());
}

// Patches tension-only-links, tension-rows and island-passes: the velocity iterations leave out
// tension-only links that cannot tauten within the step, solve the rest as rows, and the
// position iterations run on rows. Exact: a ring of beads, half its links slack by 0.1 mm, the
// others taut and pulled (stretched past their length, so the position iterations correct
// them), is stepped in two worlds; in one a weld joint between two far-off disks makes the
// island ineligible, so every link is iterated the stock way. The ring's beads must end at
// the same positions and velocities, bit for bit.
namespace {
struct Ring {
  b2World world{b2Vec2(0, 0)};
  std::vector<b2Body*> beads;
  explicit Ring(bool with_weld) {
    world.SetContactEvaluation(false);
    const int n = 40;
    const double pi = 3.14159265358979323846;
    for (int k = 0; k < n; ++k) {
      // outward on even beads, inward on odd: links pull and go slack
      const double v = (k % 2 ? -0.3 : 0.5) * (1 + 0.1 * std::sin(7.0 * k)), a = 2 * pi * k / n;
      beads.push_back(ring_bead(world, 0.0, k, n, b2Vec2(v * std::cos(a), v * std::sin(a))));
    }
    for (int k = 0; k < n; ++k) {
      b2Body* a = beads[k];
      b2Body* b = beads[(k + 1) % n];
      b2DistanceJointDef jd;
      jd.Initialize(a, b, a->GetPosition(), b->GetPosition());
      const double d = (b->GetPosition() - a->GetPosition()).Length();
      jd.maxLength = k % 2 ? d + 1e-4 : d;  // every other link slack by 0.1 mm
      jd.minLength = b2_linearSlop;
      jd.stiffness = 0;
      jd.damping = 0;
      world.CreateJoint(&jd);
    }
    if (with_weld) {
      b2CircleShape circle;
      circle.m_radius = 0.9e-3;
      b2Body* far[2];
      for (int k = 0; k < 2; ++k) {
        b2BodyDef def;
        def.type = b2_dynamicBody;
        def.position.Set(1.0 + 0.01 * k, 1.0);
        far[k] = world.CreateBody(&def);
        far[k]->CreateFixture(&circle, 2500.0);
      }
      b2WeldJointDef wd;
      wd.Initialize(far[0], far[1], far[0]->GetPosition());
      world.CreateJoint(&wd);
    }
  }
};
}  // namespace

TEST_CASE(
    "patches tension-only-links, tension-rows and island-passes: leaving slack links out of the velocity iterations "
    "and solving the rest and the positions as rows changes no bit") {
  Ring left_out(false), stock(true);
  for (int s = 0; s < 500; ++s) {
    for (Ring* r : {&left_out, &stock}) {
      for (std::size_t k = 0; k < r->beads.size(); ++k) {  // a steady outward pull on every bead
        const b2Vec2 p = r->beads[k]->GetPosition();
        r->beads[k]->ApplyForceToCenter(20.0 / p.Length() * p, false);
      }
      r->world.Step(2e-6, 8, 3);
    }
  }
  int differing = 0, taut = 0;
  for (std::size_t k = 0; k < left_out.beads.size(); ++k) {
    differing += !(left_out.beads[k]->GetPosition() == stock.beads[k]->GetPosition() &&
                   left_out.beads[k]->GetLinearVelocity() == stock.beads[k]->GetLinearVelocity());
  }
  for (b2Joint* j = left_out.world.GetJointList(); j; j = j->GetNext()) {
    double s[3];
    static_cast<b2DistanceJoint*>(j)->GetSolverState(s);
    taut += s[2] > 0;
  }
  CHECK(differing == 0);
  CHECK(taut > 0);  // some links did pull (the test exercises both kinds)
}

TEST_CASE("patch tension-only-links: a slack link closing its gap within the step is still solved") {
  // Two beads 10 um short of their link's length, parting at 20 m/s: the link goes
  // taut in 0.5 us, within the 2 us step, and must hold them.
  b2World world(b2Vec2(0, 0));
  world.SetContactEvaluation(false);
  b2CircleShape circle;
  circle.m_radius = 0.9e-3;
  b2Body* bead[2];
  for (int k = 0; k < 2; ++k) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.fixedRotation = true;
    def.position.Set(3e-3 * k, 0);
    def.linearVelocity.Set(k ? 10.0 : -10.0, 0);
    bead[k] = world.CreateBody(&def);
    bead[k]->CreateFixture(&circle, 2500.0);
  }
  b2DistanceJointDef jd;
  jd.Initialize(bead[0], bead[1], bead[0]->GetPosition(), bead[1]->GetPosition());
  jd.maxLength = 3e-3 + 1e-5;
  jd.minLength = b2_linearSlop;
  jd.stiffness = 0;
  world.CreateJoint(&jd);
  world.Step(2e-6, 8, 3);
  const double d = (bead[1]->GetPosition() - bead[0]->GetPosition()).Length();
  CHECK(d <= 3e-3 + 1e-5 + 1e-9);  // free flight would part them to 3.03 mm
  // Box2D's speculative limit: they may still part at the speed that closes the gap, 5 m/s.
  CHECK(bead[1]->GetLinearVelocity().x - bead[0]->GetLinearVelocity().x <= 1e-5 / 2e-6 + 1e-9);
}

// Patch proximity-contacts: the counters that tell DemWorld its array of proximity records is still
// Box2D's list. New contacts are counted and put at the head of the list; destroying
// one, or flagging one for filtering, is an edit.
TEST_CASE(
    "patch proximity-contacts: contacts created go to the list's head and are counted and destructions are edits") {
  b2World world(b2Vec2(0, 0));
  world.SetContactEvaluation(false);
  auto disk = [&](double x) { return millimetre_disk(world, x); };
  b2Body* a = disk(0);
  b2Body* b = disk(1.9e-3);
  world.Step(1e-6, 1, 1);
  CHECK(world.GetContactCount() == 1);
  CHECK(world.GetContactsCreated() == 1);
  const unsigned long long edits = world.GetContactListEdits();
  b2Body* c = disk(-1.9e-3);  // pairs with a at the next search
  world.FindPendingContacts();
  CHECK(world.GetContactsCreated() == 2);
  CHECK(world.GetContactListEdits() == edits);
  const b2Contact* head = world.GetContactList();
  CHECK((head->GetFixtureA()->GetBody() == c || head->GetFixtureB()->GetBody() == c));
  world.DestroyBody(b);  // destroys its contact with a
  CHECK(world.GetContactListEdits() == edits + 1);
  CHECK(world.GetContactCount() == 1);
  b2Filter filter;
  filter.groupIndex = -1;
  a->GetFixtureList()->SetFilterData(filter);  // flags a's contact for filtering
  CHECK(world.GetContactListEdits() == edits + 2);
}

// Patch proximity-island: SolveProximity reuses the island it gathered. Whatever changes who is in
// it (a body created, destroyed, put to sleep, woken, disabled) must reach the next
// step: a disk in the island moves v dt, one out of it does not move.
TEST_CASE(
    "patch proximity-island: the kept island follows bodies created, destroyed, put to sleep, woken and disabled") {
  b2World world(b2Vec2(0, 0));
  world.SetContactEvaluation(false);
  world.SetAllowSleeping(false);
  auto disk = [&](double x) { return millimetre_disk(world, x, b2Vec2(0, 1e-3)); };
  const double dt = 1e-3;
  // Steps the world and tells whether `b` moved by v dt in it.
  auto moved = [&](b2Body* b) {
    const double y = b->GetPosition().y;
    world.Step(dt, 1, 1);
    return std::fabs(b->GetPosition().y - y - b->GetLinearVelocity().y * dt) < 1e-15 && b->GetPosition().y != y;
  };
  b2Body* a = disk(0);
  b2Body* b = disk(0.01);
  for (int i = 0; i < 3; ++i) world.Step(dt, 1, 1);  // the island is kept from here
  CHECK(moved(a));
  b2Body* c = disk(0.02);  // created: joins at the next step
  CHECK(moved(c));
  CHECK(moved(a));
  world.DestroyBody(b);  // destroyed: leaves (ASan: no stale pointer stepped)
  CHECK(moved(a));
  CHECK(moved(c));
  const double y = a->GetPosition().y;
  a->SetAwake(false);  // asleep: not stepped, and the island is not kept while it sleeps
  world.Step(dt, 1, 1);
  world.Step(dt, 1, 1);
  CHECK(a->GetPosition().y == y);
  CHECK(moved(c));
  a->SetLinearVelocity(b2Vec2(0, 2e-3));  // wakes it
  CHECK(moved(a));
  CHECK(moved(a));
  c->SetEnabled(false);
  const double yc = c->GetPosition().y;
  world.Step(dt, 1, 1);
  CHECK(c->GetPosition().y == yc);
  CHECK(moved(a));
  c->SetEnabled(true);
  CHECK(moved(c));
  // A joint created after the island was kept is solved: it holds its two disks.
  b2Body* d = disk(0.03);
  world.Step(dt, 1, 1);
  world.Step(dt, 1, 1);
  d->SetLinearVelocity(b2Vec2(1, 0));  // away from c: 20 mm apart in 20 steps unless held
  b2DistanceJointDef jd;
  jd.Initialize(c, d, c->GetPosition(), d->GetPosition());
  jd.minLength = jd.maxLength = jd.length;
  world.CreateJoint(&jd);
  const double length = jd.length;
  for (int i = 0; i < 20; ++i) world.Step(dt, 8, 3);
  CHECK(std::fabs((d->GetPosition() - c->GetPosition()).Length() - length) < 1e-5);
  CHECK(c->GetLinearVelocity().x == doctest::Approx(d->GetLinearVelocity().x));  // they move as one
}

// Patch external-state: a force kept outside the body and a mirror of its state. Two worlds, one
// disk each, the same force: applied with ApplyForceToCenter in one, held outside in
// the other; the motion must be bit for bit the same and the mirror must read what
// GetPosition and GetLinearVelocity return.
TEST_CASE(
    "patch external-state: an external force moves a body as ApplyForceToCenter does, and the mirror follows it") {
  b2World stock(b2Vec2(0, 0)), external(b2Vec2(0, 0));
  b2CircleShape circle;
  circle.m_radius = 1e-3;
  auto disk = [&](b2World& world) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position.Set(0.1, 0.2);
    def.linearDamping = 0;
    b2Body* b = world.CreateBody(&def);
    b->CreateFixture(&circle, 2500.0);
    return b;
  };
  b2Body* a = disk(stock);
  b2Body* b = disk(external);
  b2Vec2 force(0, 0);
  double mirror[4] = {NAN, NAN, NAN, NAN};
  b->SetExternalState(&force, mirror);
  for (int i = 0; i < 100; ++i) {
    const b2Vec2 f(1e-3 * std::sin(0.1 * i), -2e-3 + 1e-5 * i);
    a->ApplyForceToCenter(f, true);
    force = f;
    stock.Step(1e-4, 1, 1);
    external.Step(1e-4, 1, 1);
    REQUIRE(a->GetPosition().x == b->GetPosition().x);
    REQUIRE(a->GetPosition().y == b->GetPosition().y);
    REQUIRE(a->GetLinearVelocity().x == b->GetLinearVelocity().x);
    REQUIRE(a->GetLinearVelocity().y == b->GetLinearVelocity().y);
    CHECK(mirror[0] == b->GetPosition().x);
    CHECK(mirror[1] == b->GetPosition().y);
    CHECK(mirror[2] == b->GetLinearVelocity().x);
    CHECK(mirror[3] == b->GetLinearVelocity().y);
  }
  CHECK(b->GetLinearVelocity().y < 0);  // the force did act
}

// Patch external-state: with no sleeping, a body without joints is integrated and copied back in
// the island's first loop. Against the same world with sleeping allowed (which keeps
// stock Box2D's loops; no body may sleep, so nothing else differs): free disks under
// forces and a chain of disks held by distance joints, every position and velocity bit
// for bit the same after every step.
TEST_CASE("patch external-state: bodies without joints integrated in one pass move exactly as in Box2D's loops") {
  b2World split(b2Vec2(0, -9.81)), stock(b2Vec2(0, -9.81));
  std::vector<b2Body*> a, b;
  for (b2World* world : {&split, &stock}) {
    world->SetContactEvaluation(false);
    world->SetAllowSleeping(world == &stock);
    std::vector<b2Body*>& bodies = world == &split ? a : b;
    b2CircleShape circle;
    circle.m_radius = 1e-3;
    for (int i = 0; i < 8; ++i) {
      b2BodyDef def;
      def.type = b2_dynamicBody;
      def.allowSleep = false;
      def.position.Set(3e-3 * i, 1e-3 * (i % 3));
      def.linearVelocity.Set(1e-2 * (i - 4), 5e-3 * i);
      def.angularVelocity = 0.3 * i;
      b2Body* body = world->CreateBody(&def);
      body->CreateFixture(&circle, 2500.0);
      bodies.push_back(body);
    }
    for (int i = 4; i + 1 < 8; ++i) {  // disks 4..7 form a chain
      b2DistanceJointDef jd;
      jd.Initialize(bodies[i], bodies[i + 1], bodies[i]->GetPosition(), bodies[i + 1]->GetPosition());
      world->CreateJoint(&jd);
    }
  }
  for (int s = 0; s < 200; ++s) {
    for (int i = 0; i < 8; ++i) {
      const b2Vec2 f(1e-3 * std::cos(0.05 * s + i), 1e-3 * std::sin(0.07 * s - i));
      a[i]->ApplyForceToCenter(f, false);
      b[i]->ApplyForceToCenter(f, false);
    }
    split.Step(1e-4, 8, 3);
    stock.Step(1e-4, 8, 3);
    for (int i = 0; i < 8; ++i) {
      INFO("step " << s << " body " << i);
      REQUIRE(a[i]->GetPosition().x == b[i]->GetPosition().x);
      REQUIRE(a[i]->GetPosition().y == b[i]->GetPosition().y);
      REQUIRE(a[i]->GetAngle() == b[i]->GetAngle());
      REQUIRE(a[i]->GetLinearVelocity().x == b[i]->GetLinearVelocity().x);
      REQUIRE(a[i]->GetLinearVelocity().y == b[i]->GetLinearVelocity().y);
      REQUIRE(a[i]->GetAngularVelocity() == b[i]->GetAngularVelocity());
    }
  }
  CHECK(b[0]->GetPosition().y < -1e-3);  // gravity and the forces did act
  CHECK(b[0]->IsAwake());
}

// Patch deferred-sync: a Step that leaves the broad phase to FinishStep gives the tree
// and the pairs of a plain Step. Two worlds of a chain of linked disks (the island's
// constrained bodies, synced in its copy back), free disks in the island (synced in its
// first loop) and disks the application integrates (moved in MoveProxies), all
// crossing one another's boxes: one world steps plainly, the other deferred, the
// application moving its disks between Step and FinishStep.
namespace {
struct Moved : b2ExternalBodies {
  std::vector<b2Body*> bodies;  // in creation order
  std::vector<b2Vec2> from, to, velocity;
  void MoveProxies() override {
    for (std::size_t k = bodies.size(); k-- > 0;) bodies[k]->MoveExternal(from[k], to[k], velocity[k]);
  }
};
struct Crowd {
  b2World world{b2Vec2(0, 0)};
  Moved moved;
  std::vector<b2Body*> all;  // in creation order
  explicit Crowd(bool deferred) {
    world.SetContactEvaluation(false);
    world.SetAllowSleeping(false);
    world.SetExternalBodies(&moved);
    world.SetDeferredSync(deferred);
    b2CircleShape circle;
    circle.m_radius = 1e-3;
    for (int i = 0; i < 24; ++i) {
      b2BodyDef def;
      def.type = b2_dynamicBody;
      def.fixedRotation = true;
      def.position.Set(2.5e-3 * (i % 8), 4e-3 * (i / 8));
      // rows 0 and 2 drift towards each other through row 1
      def.linearVelocity.Set(0.2 * std::sin(1.3 * i), i / 8 == 0 ? 0.3 : i / 8 == 2 ? -0.3 : 0.0);
      b2Body* b = world.CreateBody(&def);
      b->CreateFixture(&circle, 2500.0);
      b->GetUserData().pointer = uintptr_t(i + 1);
      all.push_back(b);
    }
    for (int i = 8; i + 1 < 16; ++i) {  // row 1: a chain
      b2DistanceJointDef jd;
      jd.Initialize(all[i], all[i + 1], all[i]->GetPosition(), all[i + 1]->GetPosition());
      world.CreateJoint(&jd);
    }
    for (int i = 16; i < 24; ++i) {  // row 2: the application's
      all[i]->SetExternallyIntegrated(true);
      moved.bodies.push_back(all[i]);
    }
    moved.from.resize(8);
    moved.to.resize(8);
    moved.velocity.resize(8);
  }
  // The application's disks: c += h v from where Box2D last saw them (no force).
  void move_ours(double h) {
    for (std::size_t k = 0; k < 8; ++k) {
      b2Body* b = moved.bodies[k];
      moved.from[k] = b->GetPosition();
      moved.velocity[k] = b->GetLinearVelocity();
      moved.to[k] = moved.from[k] + h * moved.velocity[k];
    }
  }
  // The box the fixture's last sync gave its proxy.
  b2AABB box(int i) { return all[std::size_t(i)]->GetFixtureList()->GetAABB(0); }
  std::vector<std::pair<int, int>> pairs() {
    std::vector<std::pair<int, int>> p;
    for (b2Contact* c = world.GetContactList(); c; c = c->GetNext())
      p.emplace_back(int(c->GetFixtureA()->GetBody()->GetUserData().pointer),
                     int(c->GetFixtureB()->GetBody()->GetUserData().pointer));
    return p;
  }
  // The disks in the order a query walks the tree: the same only for the same tree.
  std::vector<int> tree_order() {
    struct Walk : b2QueryCallback {
      std::vector<int> order;
      bool ReportFixture(b2Fixture* f) override {
        order.push_back(int(f->GetBody()->GetUserData().pointer));
        return true;
      }
    } walk;
    b2AABB everything;
    everything.lowerBound.Set(-1, -1);
    everything.upperBound.Set(1, 1);
    world.QueryAABB(&walk, everything);
    return walk.order;
  }
};
}  // namespace

TEST_CASE("patch deferred-sync: Step then FinishStep leaves the tree and the pairs of a plain Step") {
  Crowd plain(false), deferred(true);
  const double h = 1e-4;
  int moved_late = 0, moved_in_step = 0, most_pairs = 0;
  std::vector<b2AABB> last(24), before(24);
  for (int i = 0; i < 24; ++i) last[std::size_t(i)] = deferred.box(i);
  for (int s = 0; s < 150; ++s) {
    plain.move_ours(h);
    plain.world.Step(h, 8, 3);
    deferred.world.Step(h, 8, 3);
    for (int i = 0; i < 24; ++i) {
      before[std::size_t(i)] = deferred.box(i);
      moved_in_step += !(before[std::size_t(i)].lowerBound == last[std::size_t(i)].lowerBound &&
                         before[std::size_t(i)].upperBound == last[std::size_t(i)].upperBound);
    }
    deferred.move_ours(h);  // as porebox does: its own disks while (or after) the island runs
    deferred.world.FinishStep();
    for (int i = 0; i < 24; ++i) {
      INFO("step " << s << " body " << i);
      const b2AABB a = plain.box(i), b = deferred.box(i), was = before[std::size_t(i)];
      REQUIRE(a.lowerBound == b.lowerBound);
      REQUIRE(a.upperBound == b.upperBound);
      REQUIRE(plain.all[std::size_t(i)]->GetPosition() == deferred.all[std::size_t(i)]->GetPosition());
      moved_late += !(was.lowerBound == b.lowerBound && was.upperBound == b.upperBound);
      last[std::size_t(i)] = b;
    }
    const auto p = plain.pairs();
    REQUIRE(p == deferred.pairs());  // the same pairs in the same order
    REQUIRE(plain.tree_order() == deferred.tree_order());
    most_pairs = std::max(most_pairs, int(p.size()));
  }
  CHECK(moved_late > 100);      // proxies did move,
  CHECK(moved_in_step == 0);    // and only in FinishStep
  CHECK(most_pairs > 5);        // the rows did cross
  deferred.world.FinishStep();  // nothing pending: changes nothing
  for (int i = 0; i < 24; ++i) CHECK(deferred.box(i).lowerBound == plain.box(i).lowerBound);
}

// Patch island-components: a kept island of several rings is solved ring by ring, each as an
// island of its own. Exact: two rings stepped in one world end bit for bit where each ends
// stepped in a world of its own. The rings' links are taut and stretched by different amounts
// (one within Box2D's slop, one past it), so their position iterations stop at different
// counts: solved as one island, the first ring would be corrected until the second is.
namespace {
struct StretchedRing {
  std::vector<b2Body*> beads;
  // n beads round (cx, 0), every link shorter than its beads' distance by `stretch`, m.
  StretchedRing(b2World& world, double cx, int n, double stretch) {
    for (int k = 0; k < n; ++k) beads.push_back(ring_bead(world, cx, k, n));
    for (int k = 0; k < n; ++k) {
      b2Body* a = beads[std::size_t(k)];
      b2Body* b = beads[std::size_t((k + 1) % n)];
      b2DistanceJointDef jd;
      jd.Initialize(a, b, a->GetPosition(), b->GetPosition());
      jd.maxLength = (b->GetPosition() - a->GetPosition()).Length() - stretch;
      jd.minLength = b2_linearSlop;
      jd.stiffness = 0;
      jd.damping = 0;
      world.CreateJoint(&jd);
    }
  }
  void pull(double cx) const {  // outward, on every bead, more on some: the links stay taut
    for (std::size_t k = 0; k < beads.size(); ++k) {
      const b2Vec2 d = beads[k]->GetPosition() - b2Vec2(cx, 0);
      beads[k]->ApplyForceToCenter((5.0 + 3.0 * std::sin(3.0 * double(k))) / d.Length() * d, false);
    }
  }
};
void proximity_world(b2World& w) {
  w.SetContactEvaluation(false);
  w.SetAllowSleeping(false);  // the island is kept
}
}  // namespace

TEST_CASE("patch island-components: rings in one world move bit for bit as each does in a world of its own") {
  b2World both(b2Vec2(0, 0)), alone_a(b2Vec2(0, 0)), alone_b(b2Vec2(0, 0));
  for (b2World* w : {&both, &alone_a, &alone_b}) proximity_world(*w);
  const double xa = 0.0, xb = 0.1;
  const StretchedRing a(both, xa, 40, 2e-6), b(both, xb, 30, 40e-6);
  const StretchedRing a1(alone_a, xa, 40, 2e-6), b1(alone_b, xb, 30, 40e-6);
  for (int s = 0; s < 200; ++s) {
    for (const StretchedRing* r : {&a, &a1}) r->pull(xa);
    for (const StretchedRing* r : {&b, &b1}) r->pull(xb);
    for (b2World* w : {&both, &alone_a, &alone_b}) w->Step(2e-6, 8, 3);
    for (const auto& [in_both, alone] : {std::make_pair(&a, &a1), std::make_pair(&b, &b1)}) {
      for (std::size_t k = 0; k < alone->beads.size(); ++k) {
        INFO("step " << s << " bead " << k);
        REQUIRE(in_both->beads[k]->GetPosition() == alone->beads[k]->GetPosition());
        REQUIRE(in_both->beads[k]->GetLinearVelocity() == alone->beads[k]->GetLinearVelocity());
      }
    }
  }
  // The links held: each ring's beads stay within a link's stretch of their length.
  double worst = 0;
  for (b2Joint* j = both.GetJointList(); j; j = j->GetNext()) {
    const b2DistanceJoint* d = static_cast<const b2DistanceJoint*>(j);
    worst = std::max(worst, (j->GetBodyB()->GetPosition() - j->GetBodyA()->GetPosition()).Length() - d->GetMaxLength());
  }
  CHECK(worst < 40e-6);
}

// Patch contact-proxy-ids: each contact's kept proxy ids name its own fixtures' proxies,
// through bodies disabled and enabled again (their proxies made anew), destroyed and made
// (their ids given to others), and moved; and UpdateProximity, testing the boxes through
// them, destroys exactly the pairs whose fat boxes parted.
TEST_CASE("patch contact-proxy-ids: a contact's proxy ids are its fixtures' and the walk destroys parted pairs") {
  b2World world(b2Vec2(0, 0));
  world.SetContactEvaluation(false);
  std::vector<b2Body*> disks;
  for (int k = 0; k < 12; ++k) disks.push_back(millimetre_disk(world, 1.95e-3 * k));  // a row, each near the next
  struct KeepNone : b2ProximityCallback {
    bool Evaluate(b2Contact*) override { return false; }  // every pair to the box test
  } walk;
  const b2BroadPhase& bp = world.GetContactManager().m_broadPhase;
  auto names_its_fixtures = [&] {
    int wrong = 0, n = 0;
    for (b2Contact* c = world.GetContactList(); c; c = c->GetNext(), ++n) {
      const b2FixtureProxy* a = static_cast<const b2FixtureProxy*>(bp.GetUserData(c->GetProxyIdA()));
      const b2FixtureProxy* b = static_cast<const b2FixtureProxy*>(bp.GetUserData(c->GetProxyIdB()));
      wrong += !(a->fixture == c->GetFixtureA() && a->childIndex == c->GetChildIndexA() &&
                 b->fixture == c->GetFixtureB() && b->childIndex == c->GetChildIndexB());
    }
    CHECK(n > 0);
    return wrong;
  };
  world.Step(1e-6, 1, 1);
  CHECK(names_its_fixtures() == 0);
  disks[3]->SetEnabled(false);  // its proxies go, with its contacts
  world.DestroyBody(disks[7]);
  disks[7] = millimetre_disk(world, 1.95e-3 * 7);  // takes a freed proxy id
  disks[3]->SetEnabled(true);                      // a new proxy, a new id
  world.Step(1e-6, 1, 1);
  CHECK(names_its_fixtures() == 0);
  // Pull disk 11 away from the row: its pair with disk 10 parts; the others stay.
  disks[11]->SetTransform(b2Vec2(0.05, 0), 0);
  world.Step(1e-6, 1, 1);
  int fat_overlaps = 0, contacts = 0;
  for (b2Contact* c = world.GetContactList(); c; c = c->GetNext())
    fat_overlaps += bp.TestOverlap(c->GetProxyIdA(), c->GetProxyIdB());
  world.UpdateProximity(&walk);
  for (b2Contact* c = world.GetContactList(); c; c = c->GetNext(), ++contacts) {
    CHECK(c->GetFixtureA()->GetBody() != disks[11]);
    CHECK(c->GetFixtureB()->GetBody() != disks[11]);
  }
  CHECK(contacts == fat_overlaps);  // every pair still overlapping kept, no other
  CHECK(contacts >= 10);
  CHECK(names_its_fixtures() == 0);
}
