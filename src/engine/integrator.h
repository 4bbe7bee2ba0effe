#pragma once
// Local damping on each body's total force and the disks' rotation, before the
// translation (engine/box2d_external_bodies.h; Box2D's island for the jointed beads,
// whose links it solves). A disk's rotation, which no Box2D shape sees (circles centred
// on their bodies), is integrated here with Box2D's own scheme, so Box2D does not
// evaluate sin and cos of every body's angle twice a step.
// A bead's total force includes its links' tension, which Box2D solves inside its step;
// damping sees it through the links' reactions of the previous step.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/bodies.h"
#include "engine/contact_kernel.h"
#include "engine/contact_law.h"
#include "engine/fixed_point.h"

namespace porebox {

class Integrator {
 public:
  void set_local_damping(double alpha) { alpha_ = alpha; }
  double local_damping() const { return alpha_; }
  // During shear: damping acts on a grain's velocity relative to the mean of itself and
  // the bodies it touches (ContactKernel sums their velocities).
  void set_damping_relative_to_neighbours(bool on) { damp_relative_ = on; }
  // Running sum of |power| of every force that is not a contact between bodies, J/m.
  double work_in() const { return work_in_; }

  // The links' reactions of the last step summed on their bodies, N (link k joins
  // link_a[k] to link_b[k]; link_force[k] acts on link_b[k]). Only while damping is on.
  void gather_link_reactions(const Bodies& bodies, const std::vector<int>& link_a, const std::vector<int>& link_b,
                             const std::vector<Vec2>& link_force);

  // A step's damping and rotation, body by body: begin_step, then damp_and_rotate once
  // for each slot (in any order, on any thread: it reads and writes that body only), then
  // end_step. apply(slot, fx, fy) hands the body's damped force to the integration of its
  // translation. `linked`: the body may have links (false for the bodies porebox
  // integrates, which have none: their reaction is read as 0 without loading it). Walls
  // and removed bodies are left alone.
  void begin_step(const Bodies& b) { power_.resize(b.state.size()); }
  template <class Apply>
  void damp_and_rotate(Bodies& b, const ContactKernel& k, double dt, std::size_t i, Apply& apply, bool linked);
  // The work of the step's non-contact forces, summed in id order.
  void end_step(const Bodies& b, double dt);

 private:
  double alpha_ = 0.0;
  bool damp_relative_ = false;
  double work_in_ = 0.0;
  std::vector<double> jx_, jy_;  // the links' reactions on each body in the last step, N
  std::vector<int> ends_;        // the slots jx_ and jy_ may be non-zero at (the links' ends)
  std::vector<double> power_;    // each body's |power| of the non-contact forces this step, W/m
  // 1 / (1 + n) for the contact counts n a grain has, made once by the same division
  // the damping would make each step.
  static constexpr int kInverseCounts = 64;
  struct InverseCounts {
    double v[kInverseCounts];
    InverseCounts() {
      for (int n = 0; n < kInverseCounts; ++n) v[n] = 1.0 / (1.0 + double(n));
    }
    double operator[](std::int64_t n) const { return v[n]; }
  };
  InverseCounts inverse_count_;
};

template <class Apply>
void Integrator::damp_and_rotate(Bodies& b, const ContactKernel& k, double dt, std::size_t i, Apply& apply,
                                 bool linked) {
  using fixed_point::unfixed;
  if (!b.alive[i] || b.kind[i] == Kind::wall) return;
  HotState& st = b.state[i];
  double fx = b.fx[i], fy = b.fy[i], tq = b.tq[i];
  const ContactKernel::FixedForce& q = k.sums(int(i));
  if (alpha_ > 0) {
    Vec2 v(st.vx, st.vy);
    // damp_relative_: the mean velocity of the grain with the bodies it touches (walls
    // included) is (own + the neighbours' sum) / (1 + contacts), summed in fixed point by
    // the contact pass (so the order of the contact list does not matter).
    if (damp_relative_ && b.kind[i] == Kind::grain) {
      const double inv_n = q.count < kInverseCounts ? inverse_count_[q.count] : 1.0 / (1.0 + double(q.count));
      const ContactKernel::FixedVelocity own = ContactKernel::fixed_velocity(st);
      v.x -= unfixed(own.x + q.vx) * inv_n;
      v.y -= unfixed(own.y + q.vy) * inv_n;
    }
    // Damping -alpha |F_total| sign(v) with F_total = ours + the links' (last step).
    const bool joints = !jx_.empty();
    const double jx = linked ? jx_[i] : 0.0, jy = linked ? jy_[i] : 0.0;  // exactly jx_[i] then
    const double tx = joints ? fx + jx : fx, ty = joints ? fy + jy : fy;
    fx += locally_damped(tx, v.x, alpha_) - tx;
    fy += locally_damped(ty, v.y, alpha_) - ty;
    tq = locally_damped(tq, st.w, alpha_);
  }
  // |P| of the non-contact forces, W per metre; summed in id order by end_step.
  power_[i] =
      std::fabs((fx - unfixed(q.x)) * st.vx + (fy - unfixed(q.y)) * st.vy) + std::fabs((tq - unfixed(q.torque)) * st.w);
  apply(int(i), fx, fy);
  // Rotation, as Box2D would integrate it (symplectic Euler, b2Island::Solve):
  // w += dt tq / I, then angle += dt w.
  if (!b.fixed_rotation[i]) st.w += dt * b.inv_inertia[i] * tq;
  st.angle += dt * st.w;
}

}  // namespace porebox
