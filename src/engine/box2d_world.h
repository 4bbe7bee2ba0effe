#pragma once
// Engine-private: Box2D's side of DemWorld (the world, its bodies and joints, the
// force each body's island reads, the bodies porebox integrates itself). Only the
// engine's own sources include it, so no Box2D type reaches the rest of porebox.
#include <cstddef>
#include <memory>
#include <vector>

#include "base/parallel.h"
#include "engine/box2d_build.h"
#include "engine/dem_world.h"
#include "engine/box2d_external_bodies.h"

namespace porebox {

// porebox's threads as Box2D's island sees them (patch parallel-island).
struct ThreadsForBox2D : b2ParallelFor {
  static constexpr std::size_t kBodiesPerRange = 512;  // the least a thread takes (about 10 us of work)
  int32 Ranges(int32 count) override { return chunk_count(std::size_t(count), kBodiesPerRange); }
  void For(int32 count, b2RangeTask* task) override {
    parallel_chunks(std::size_t(count), kBodiesPerRange,
                    [task](int, std::size_t begin, std::size_t end) { task->Run(int32(begin), int32(end)); });
  }
};

struct DemWorld::Box2D {
  explicit Box2D(const Bodies& bodies) : external(body, bodies) {}
  ThreadsForBox2D threads;      // before world: it outlives the world's use of it
  std::vector<b2Body*> body;    // by slot; nullptr once removed
  std::vector<b2Vec2> force;    // by slot: applied force of this step, N, read by Box2D's island
  std::vector<b2Joint*> links;  // by link index
  ExternalBodies external;      // the bodies porebox integrates (patch external-integration); before world too
  std::unique_ptr<b2World> world;

  static int slot_of(b2Fixture* f) { return int(f->GetUserData().pointer) - 1; }
  // The record's bodies' slots, cached in the contact (patch proximity-contacts) on its
  // first evaluation, ordered as the law wants them: the wall first, else the smaller id
  // first (ids, not slots: a pair's roles do not depend on the layout).
  static Pair pair_of(b2Contact* c, const Bodies& bodies);
};

inline b2Vec2 to_b2(Vec2 v) { return b2Vec2(v.x, v.y); }
inline Vec2 from_b2(b2Vec2 v) { return Vec2(v.x, v.y); }

}  // namespace porebox
