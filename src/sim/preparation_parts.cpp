#include "sim/preparation_parts.h"

#include "specimen/measure.h"

namespace porebox {

void drive_wall(DemWorld& w, int wall, const WallServo& servo, double target, double length, double dt) {
  const double stress = wall_load(w, wall) / length;
  const double v = servo.speed(target - stress, length, wall_contacts(w, wall), dt);
  const Vec2 n = w.wall_normal(wall);
  w.set_wall_velocity(wall, v * n.x, v * n.y);
}

void RadiusGrowth::on_motion(StepContext& ctx) {
  Assembly& a = ctx.a;
  f_ = 1.0 / shrink_ + (1.0 - 1.0 / shrink_) * double(k_ + 1) / double(steps_);
  for (std::size_t g = 0; g < radii_.size(); ++g) a.world->set_radius_keep_mass(a.grains[g], f_ * radii_[g]);
}

void BoxServo::on_motion(StepContext& ctx) {
  Assembly& a = ctx.a;
  DemWorld& w = *a.world;
  const double width = w.position(a.right).x - w.position(a.left).x;
  const double height = w.position(a.top).y - w.position(a.bottom).y;
  for (int wall : {a.left, a.right, a.bottom, a.top})
    drive_wall(w, wall, servo_, pressure_, (wall == a.left || wall == a.right) ? height : width, a.dt);
}

void PlatenTouch::on_motion(StepContext& ctx) {
  Assembly& a = ctx.a;
  for (int wall : {a.bottom, a.top}) drive_wall(*a.world, wall, servo_, touch_, ctx.m.width, a.dt);
}

}  // namespace porebox
