#pragma once
// Engine-private: the bodies porebox integrates itself instead of Box2D's island (patch
// external-integration): every body without joints, the grains and walls. At scale the
// island's pass over each body's 344-byte b2Body record, its fixture and its proxy was
// most of a step; here a body's translation is integrated in the pass that damps it, on
// the contiguous state porebox already holds, with the island's arithmetic to the bit.
// Box2D's record of such a body is written only when its broad-phase proxy has to move
// (MoveProxies, in the order the island synced them, so the tree and the pairs are the
// ones the island makes) and before Box2D reads it (bring_up_to_date).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/bodies.h"
#include "engine/box2d_build.h"

namespace porebox {

class ExternalBodies : public b2ExternalBodies {
 public:
  ExternalBodies(const std::vector<b2Body*>& body, const Bodies& bodies) : body_(body), bodies_(bodies) {}

  void add_body() { resize(external_.size() + 1); }
  // n bodies, none handed over yet (a world made again).
  void reset(std::size_t n) {
    resize(0);
    resize(n);
  }
  bool external(std::size_t slot) const { return external_[slot] != 0; }
  // The slots the step treats apart, kept while no body changes hands: the bodies Box2D's
  // island integrates, and our walls (moved without damping).
  const std::vector<std::size_t>& island_slots() { return lists().island; }
  const std::vector<std::size_t>& wall_slots() { return lists().walls; }
  void body_removed() { lists_.valid = false; }  // after its b2Body is gone
  // Hands the body in `slot` to porebox (on) or back to the island (off: its record is
  // brought up to date first). Only a body without joints is handed over.
  void set_external(std::size_t slot, bool on);
  // Box2D's record of an external body with porebox's position and velocity.
  void bring_up_to_date(std::size_t slot);
  // After anything that drops the body's kept proxy box in Box2D (SetTransform, a shape
  // changed in place): read it again.
  void reread_box(std::size_t slot);

  // b2Island::IntegrateFirst on a dynamic body without joints: v += h/m (gravity (0) +
  // force), Box2D's damping (0) and its clamp of a step's travel, then c += h v. The
  // world's gravity is zero (porebox adds its own to the force) and the gravity scale one.
  void translate(std::size_t slot, HotState& st, double fx, double fy, double h) {
    const b2Vec2 c0(st.x, st.y);
    b2Vec2 v(st.vx, st.vy);
    b2Vec2 force(0.0, 0.0);  // Box2D's own applied force, which porebox never sets
    force += b2Vec2(fx, fy);
    const b2Vec2 gravity(0.0, 0.0);
    v += h * (1.0 / st.mass) * (1.0 * st.mass * gravity + force);
    // Box2D's linear damping (v *= 1 / (1 + h 0)) is not applied: for a finite h its
    // factor is exactly 1, and v * 1 is v.
    move(slot, st, c0, v, h);
  }
  // The same for a kinematic body (a wall): its velocity is not integrated.
  void translate_kinematic(std::size_t slot, HotState& st, double h) {
    move(slot, st, b2Vec2(st.x, st.y), b2Vec2(st.vx, st.vy), h);
  }

  // Called by b2World::Step where the island synced its bodies without joints: the
  // proxies of the bodies whose kept box no longer holds them, in the world's body list
  // order (the newest body first).
  void MoveProxies() override;

 private:
  struct Lists {
    std::vector<std::size_t> island, walls;
    bool valid = false;
  };
  void resize(std::size_t n) {
    external_.resize(n, 0);
    moved_.resize(n, 0);
    from_.resize(n, b2Vec2(0, 0));
    box_.resize(n, Box());
    lists_.valid = false;
  }
  const Lists& lists();
  struct Box {
    b2Vec2 lower, upper;     // the origins for which a sync would change nothing, m
    std::uint8_t valid = 0;  // 0: none kept (the next move syncs)
  };
  void move(std::size_t slot, HotState& st, b2Vec2 c0, b2Vec2 v, double h) {
    const b2Vec2 translation = h * v;
    if (b2Dot(translation, translation) > b2_maxTranslationSquared) v *= b2_maxTranslation / translation.Length();
    b2Vec2 c = c0;
    c += h * v;
    st.x = c.x;
    st.y = c.y;
    st.vx = v.x;
    st.vy = v.y;
    const Box& b = box_[slot];
    if (!(b.valid && b.lower.x <= c.x && c.x <= b.upper.x && b.lower.y <= c.y && c.y <= b.upper.y)) {
      moved_[slot] = 1;
      from_[slot] = c0;
    }
  }

  const std::vector<b2Body*>& body_;  // by slot
  const Bodies& bodies_;
  std::vector<std::uint8_t> external_;  // by slot: 1 when porebox integrates the body
  std::vector<std::uint8_t> moved_;     // by slot: left its kept box in this step
  std::vector<b2Vec2> from_;            // by slot: where a moved body was before this step, m
  std::vector<Box> box_;                // by slot: Box2D's kept proxy box, as last read
  Lists lists_;
};

}  // namespace porebox
