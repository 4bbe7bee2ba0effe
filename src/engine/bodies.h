#pragma once
// The engine's per-body data, by body id: what each body is, its hot state (the one
// cache line the contact pass reads, which Box2D's island writes after each step), its
// inertia, and this step's total force. Walls are bodies too (kinematic, no mass).
#include <cstdint>
#include <vector>

#include "engine/vec2.h"

namespace porebox {

enum class Kind : std::uint8_t { grain = 0, bead = 1, wall = 2 };
constexpr int kKinds = 3;
inline const char* kind_name(Kind k) { return k == Kind::grain ? "grain" : k == Kind::bead ? "bead" : "wall"; }

// What the contact pass reads of a body: one cache line.
struct HotState {
  double x = 0, y = 0;    // position, m
  double vx = 0, vy = 0;  // velocity, m/s
  double w = 0;           // angular velocity, rad/s (integrated by porebox, not Box2D)
  double angle = 0;       // rad (integrated by porebox)
  double radius = 0;      // m (0 for walls)
  double mass = 0;        // kg (0 for walls)
};

struct Bodies {
  std::vector<std::uint8_t> alive;  // 0 once removed
  std::vector<Kind> kind;
  std::vector<HotState> state;      // x, y, vx, vy written by Box2D's island (patch external-state)
  std::vector<double> density, inertia, inv_inertia;  // kg/m^3, kg m^2, 1/(kg m^2) (0: does not turn)
  std::vector<std::uint8_t> fixed_rotation;           // 1: the body does not turn
  std::vector<Vec2> wall_normal;    // unit, towards the disks it holds (walls only)
  std::vector<double> wall_half;    // half length, m (walls only)
  std::vector<double> fx, fy, tq;   // this step's total force before damping, N, N, N m

  int size() const { return int(kind.size()); }
};

}  // namespace porebox
