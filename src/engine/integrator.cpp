// DemWorld's integration: local damping on each body's total force, the disks'
// rotation, and Box2D's step (translation, the membrane's links).
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "engine/box2d_world.h"
#include "engine/dem_world.h"
#include "engine/fixed_point.h"

namespace porebox {

using fixed_point::fixed;
using fixed_point::unfixed;

void DemWorld::set_fixed_velocity(int id) {
  bool overflow = false;  // |v| beyond 1e9 m/s: the energy and overlap guards stop such a run
  fixed_v_[id].x = fixed(state_[id].vx, overflow);
  fixed_v_[id].y = fixed(state_[id].vy, overflow);
}

void DemWorld::begin_step() {
  std::fill(fx_.begin(), fx_.end(), 0.0);
  std::fill(fy_.begin(), fy_.end(), 0.0);
  std::fill(tq_.begin(), tq_.end(), 0.0);
  if (gx_ != 0.0 || gy_ != 0.0) {
    for (int i = 0, n = size(); i < n; ++i) {
      if (!alive_[i] || kind_[i] == Kind::wall) continue;
      fx_[i] += state_[i].mass * gx_;
      fy_[i] += state_[i].mass * gy_;
    }
  }
  std::fill(q_.begin(), q_.end(), FixedForce());
  contacts_.clear();
  contact_count_.assign(kind_.size(), 0);
}

void DemWorld::integrate(double dt) {
  ++steps_;
  if (!b2_->links.empty() && alpha_ > 0) {
    jx_.assign(kind_.size(), 0.0);
    jy_.assign(kind_.size(), 0.0);
    if (link_force_.size() == b2_->links.size()) {
      for (std::size_t k = 0; k < b2_->links.size(); ++k) {
        if (!alive_[link_a_[k]] || !alive_[link_b_[k]]) continue;
        const Vec2 f = link_force_[k];  // on body b
        jx_[link_b_[k]] += f.x;
        jy_[link_b_[k]] += f.y;
        jx_[link_a_[k]] -= f.x;
        jy_[link_a_[k]] -= f.y;
      }
    }
  }
  const bool joints = !jx_.empty();
  // damp_relative_: the mean velocity of each grain with the bodies it touches (walls
  // included) is (own + q_.vx) / (1 + contacts), the neighbours' velocities summed in
  // fixed point by the contact pass (so the order of the contact list does not matter).
  double power = 0;  // |P| of the non-contact forces, W per metre
  for (int i = 0, n = size(); i < n; ++i) {
    if (!alive_[i] || kind_[i] == Kind::wall) continue;
    HotState& st = state_[i];
    double fx = fx_[i], fy = fy_[i], tq = tq_[i];
    if (alpha_ > 0) {
      Vec2 v(st.vx, st.vy);
      if (damp_relative_ && kind_[i] == Kind::grain) {
        const double inv_n = 1.0 / (1.0 + contact_count_[i]);
        v.x -= unfixed(fixed_v_[i].x + q_[i].vx) * inv_n;
        v.y -= unfixed(fixed_v_[i].y + q_[i].vy) * inv_n;
      }
      // Damping -alpha |F_total| sign(v) with F_total = ours + the links' (last step).
      const double tx = joints ? fx + jx_[i] : fx, ty = joints ? fy + jy_[i] : fy;
      fx += locally_damped(tx, v.x, alpha_) - tx;
      fy += locally_damped(ty, v.y, alpha_) - ty;
      tq = locally_damped(tq, st.w, alpha_);
    }
    power += std::fabs((fx - unfixed(q_[i].x)) * st.vx + (fy - unfixed(q_[i].y)) * st.vy) +
             std::fabs((tq - unfixed(q_[i].torque)) * st.w);
    b2_->force[i] = b2Vec2(fx, fy);  // Box2D's island reads it (patch external-state)
    // Rotation, as Box2D would integrate it (symplectic Euler, b2Island::Solve):
    // w += dt tq / I, then angle += dt w.
    if (!fixed_rotation_[i]) st.w += dt * inv_inertia_[i] * tq;
    st.angle += dt * st.w;
  }
  for (int i = 0, n = size(); i < n; ++i)  // moving walls: their contact force times their velocity
    if (alive_[i] && kind_[i] == Kind::wall) power += std::fabs(fx_[i] * state_[i].vx + fy_[i] * state_[i].vy);
  work_in_ += power * dt;
  // Box2D's contacts are proximity records, so iterations only serve the membrane's joints.
  b2_->world->Step(dt, link_velocity_iterations_, link_position_iterations_);  // writes state_ (patch external-state)
  for (int i = 0, n = size(); i < n; ++i)
    if (alive_[i]) set_fixed_velocity(i);
  if (!b2_->links.empty()) {
    link_force_.resize(b2_->links.size());
    for (std::size_t k = 0; k < b2_->links.size(); ++k)
      link_force_[k] = alive_[link_a_[k]] && alive_[link_b_[k]] ? from_b2(b2_->links[k]->GetReactionForce(1.0 / dt)) : Vec2(0, 0);
  }
}

}  // namespace porebox
