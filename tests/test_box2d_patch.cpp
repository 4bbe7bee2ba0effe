// The Box2D patches: double precision and millimetre length units (third_party_patches/).
#include <doctest/doctest.h>

#include <cmath>

#include "box2d_build.h"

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

// Patch 11: in proximity mode a disk that stays inside its kept box skips its
// broad-phase sync. The tree must then hold exactly the fat box stock Box2D gives it.
// One disk in each of two worlds, the same motion: fast (the fat box stretched by the
// predicted displacement), stopped (stock shrinks a box grown too large), slow back and
// forth, and a radius changed in place. World A steps in proximity mode (SolveProximity,
// the kept box), world B the stock way; a world's only proxy is its tree's node 0.
TEST_CASE("patch 11: a disk that skips its broad-phase sync leaves the tree as stock Box2D does") {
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
