#pragma once
// Engine-private: Box2D's side of DemWorld (the world, its bodies and joints, the
// force each body's island reads). Only the engine's own sources include it, so no
// Box2D type reaches the rest of porebox.
#include <memory>
#include <vector>

#include "engine/box2d_build.h"
#include "engine/dem_world.h"

namespace porebox {

struct DemWorld::Box2D {
  std::unique_ptr<b2World> world;
  std::vector<b2Body*> body;    // by body id; nullptr once removed
  std::vector<b2Vec2> force;    // applied force of this step, N, read by Box2D's island
  std::vector<b2Joint*> links;  // by link index

  static int id_of(b2Fixture* f) { return int(f->GetUserData().pointer) - 1; }
  // The record's body ids, cached in the contact (patch proximity-contacts) on its first
  // evaluation, ordered as the law wants them: the wall first, else the smaller id first.
  static Pair pair_of(b2Contact* c, const std::vector<Kind>& kind);
};

inline b2Vec2 to_b2(Vec2 v) { return b2Vec2(v.x, v.y); }
inline Vec2 from_b2(b2Vec2 v) { return Vec2(v.x, v.y); }

}  // namespace porebox
