#include "engine/box2d_external_bodies.h"

namespace porebox {

void ExternalBodies::set_external(std::size_t slot, bool on) {
  if (external(slot) == on) return;
  b2Body* b = body_[slot];
  if (!on) bring_up_to_date(slot);
  b->SetExternallyIntegrated(on);
  external_[slot] = on;
  lists_.valid = false;
  moved_[slot] = 0;
  reread_box(slot);
}

void ExternalBodies::bring_up_to_date(std::size_t slot) {
  if (!external(slot)) return;
  const HotState& st = bodies_.state[slot];
  body_[slot]->WriteExternal(b2Vec2(st.x, st.y), b2Vec2(st.vx, st.vy));
}

void ExternalBodies::reread_box(std::size_t slot) {
  Box& b = box_[slot];
  b.valid = body_[slot]->GetProxyBox(&b.lower, &b.upper);
}

const ExternalBodies::Lists& ExternalBodies::lists() {
  if (!lists_.valid) {
    lists_.island.clear();
    lists_.walls.clear();
    for (std::size_t s = 0; s < external_.size(); ++s) {
      if (body_[s] == nullptr) continue;  // removed
      if (!external_[s]) lists_.island.push_back(s);
      else if (bodies_.kind[s] == Kind::wall) lists_.walls.push_back(s);
    }
    lists_.valid = true;
  }
  return lists_;
}

void ExternalBodies::MoveProxies() {
  for (std::size_t slot = moved_.size(); slot-- > 0;) {
    if (!moved_[slot]) continue;
    moved_[slot] = 0;
    const HotState& st = bodies_.state[slot];
    body_[slot]->MoveExternal(from_[slot], b2Vec2(st.x, st.y), b2Vec2(st.vx, st.vy));
    reread_box(slot);
  }
}

}  // namespace porebox
