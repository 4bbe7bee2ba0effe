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
