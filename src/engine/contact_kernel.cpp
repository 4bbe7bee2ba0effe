#include "engine/contact_kernel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/fixed_point.h"

namespace porebox {

using fixed_point::fixed;
using fixed_point::unfixed;

void ContactKernel::set_law(Kind a, Kind b, const PairLaw& law) {
  laws_[int(a)][int(b)] = law;
  laws_[int(b)][int(a)] = law;
}

void ContactKernel::add_body() {
  q_.push_back(FixedForce());
  fixed_v_.push_back(FixedVelocity());
  contact_count_.push_back(0);
}

void ContactKernel::set_velocity(int id, const HotState& s) {
  bool overflow = false;  // |v| beyond 1e9 m/s: the energy and overlap guards stop such a run
  fixed_v_[id].x = fixed(s.vx, overflow);
  fixed_v_[id].y = fixed(s.vy, overflow);
}

void ContactKernel::clear(std::size_t bodies) {
  std::fill(q_.begin(), q_.end(), FixedForce());
  contacts_.clear();
  contact_count_.assign(bodies, 0);
}

void ContactKernel::add_totals(Bodies& bodies) const {
  for (std::size_t i = 0; i < bodies.fx.size(); ++i) {
    bodies.fx[i] += unfixed(q_[i].x);
    bodies.fy[i] += unfixed(q_[i].y);
    bodies.tq[i] += unfixed(q_[i].torque);
  }
}

const std::vector<ContactRecord>& ContactKernel::records() const {
  if (!recorded_)
    throw std::logic_error("DemWorld: contact records read after a contact pass that made none (set_recording(false))");
  return contacts_;
}

// Written field by field into the vector's own storage: a record built on the stack
// and copied in stalls the store-to-load forwarding (its bool is a narrow store read
// back as part of a wide copy).
void ContactKernel::record_contact(int a, int b, Vec2 n, Vec2 point, const ContactForce& f, double overlap) {
  ContactRecord& r = contacts_.emplace_back();
  r.a = a;
  r.b = b;
  r.nx = n.x;
  r.ny = n.y;
  r.cx = point.x;
  r.cy = point.y;
  r.fn = f.fn;
  r.fs = f.fs;
  r.overlap = overlap;
  r.sliding = f.sliding;
}

// Disk-disk contact on the current positions. n from A to B, lever arms to the
// middle of the overlap, l = r - delta/2.
bool ContactKernel::disk_contact(double& shear, int a, int b, const Bodies& bodies, double dt) {
  const HotState& A = bodies.state[a];
  const HotState& B = bodies.state[b];
  const double dx = B.x - A.x, dy = B.y - A.y;
  const double ra = A.radius, rb = B.radius;
  const double dist2 = dx * dx + dy * dy, reach = ra + rb;
  if (dist2 >= reach * reach || dist2 == 0.0) {
    shear = 0.0;  // apart: history dropped
    return false;
  }
  const double dist = std::sqrt(dist2);
  const double overlap = reach - dist;
  const Vec2 n(dx / dist, dy / dist), t(-n.y, n.x);
  const double la = ra - 0.5 * overlap, lb = rb - 0.5 * overlap;
  // Velocity of each body's material point at the contact: v + w x r.
  const Vec2 ua(A.vx - A.w * la * n.y, A.vy + A.w * la * n.x);
  const Vec2 ub(B.vx + B.w * lb * n.y, B.vy - B.w * lb * n.x);
  const Vec2 rel = ub - ua;
  const double ma = A.mass, mb = B.mass;
  const ContactForce f = contact_force(laws_[int(bodies.kind[a])][int(bodies.kind[b])], overlap, -dot(rel, n),
                                       dot(rel, t), ma * mb / (ma + mb), dt, shear);
  const Vec2 F = f.fn * n + f.fs * t;  // on b
  const std::int64_t qx = fixed(F.x, force_overflow_), qy = fixed(F.y, force_overflow_);
  FixedForce& qa = q_[a];
  FixedForce& qb = q_[b];
  qb.x += qx;
  qb.y += qy;
  qa.x -= qx;
  qa.y -= qy;
  qa.torque -= fixed(la * f.fs, force_overflow_);
  qb.torque -= fixed(lb * f.fs, force_overflow_);
  if (damp_relative_) {
    qa.vx += fixed_v_[b].x;
    qa.vy += fixed_v_[b].y;
    qb.vx += fixed_v_[a].x;
    qb.vy += fixed_v_[a].y;
  }
  const Vec2 point(A.x + la * n.x, A.y + la * n.y);
  if (recorded_) record_contact(a, b, n, point, f, overlap);
  ++contact_count_[a];
  ++contact_count_[b];
  const double r_min = std::min(ra, rb);
  if (overlap > deepest_.ratio * r_min) note_deepest(overlap / r_min, a, b, point.x, point.y);  // (divides on a new maximum only)
  return true;
}

// Disk-wall contact: the wall is a line through its body position with a fixed
// normal pointing at the disks it holds.
bool ContactKernel::wall_contact(double& shear, int w, int b, const Bodies& bodies, double dt) {
  const HotState& W = bodies.state[w];
  const HotState& B = bodies.state[b];
  const Vec2 n = bodies.wall_normal[w], t(-n.y, n.x);
  const Vec2 d(B.x - W.x, B.y - W.y);
  const double rb = B.radius;
  const double dist = dot(d, n);
  if (dist >= rb || dist <= -rb || std::fabs(dot(d, t)) > bodies.wall_half[w]) {
    shear = 0.0;
    return false;
  }
  const double overlap = rb - dist;
  const double lb = rb - 0.5 * overlap;
  const Vec2 ub(B.vx + B.w * lb * n.y, B.vy - B.w * lb * n.x);
  const Vec2 rel = ub - Vec2(W.vx, W.vy);
  const ContactForce f = contact_force(laws_[int(Kind::wall)][int(bodies.kind[b])], overlap, -dot(rel, n),
                                       dot(rel, t), B.mass, dt, shear);
  const Vec2 F = f.fn * n + f.fs * t;
  const std::int64_t qx = fixed(F.x, force_overflow_), qy = fixed(F.y, force_overflow_);
  q_[b].x += qx;
  q_[b].y += qy;
  q_[w].x -= qx;  // the reaction: what the wall carries
  q_[w].y -= qy;
  q_[b].torque -= fixed(lb * f.fs, force_overflow_);
  if (damp_relative_) {
    q_[b].vx += fixed_v_[w].x;
    q_[b].vy += fixed_v_[w].y;
    q_[w].vx += fixed_v_[b].x;
    q_[w].vy += fixed_v_[b].y;
  }
  const Vec2 point(B.x - lb * n.x, B.y - lb * n.y);
  if (recorded_) record_contact(w, b, n, point, f, overlap);
  ++contact_count_[w];
  ++contact_count_[b];
  if (overlap > deepest_.ratio * rb) note_deepest(overlap / rb, w, b, point.x, point.y);
  return true;
}

}  // namespace porebox
