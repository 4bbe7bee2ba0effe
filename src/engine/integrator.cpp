#include "engine/integrator.h"

#include <cmath>

namespace porebox {

void Integrator::gather_link_reactions(const Bodies& bodies, const std::vector<int>& link_a,
                                       const std::vector<int>& link_b, const std::vector<Vec2>& link_force) {
  if (alpha_ <= 0) return;
  if (link_a.empty()) {
    jx_.clear(), jy_.clear(), ends_.clear();
    return;
  }
  // Only the bodies the last step's links ended on carry a reaction: zero those, not every
  // body (at 36,000 links among 183,000 bodies the full clear was a pass over 2.9 MB a step).
  if (jx_.size() != bodies.kind.size()) {
    jx_.assign(bodies.kind.size(), 0.0);
    jy_.assign(bodies.kind.size(), 0.0);
  } else {
    for (int i : ends_) jx_[i] = jy_[i] = 0.0;
  }
  ends_.clear();
  if (link_force.size() != link_a.size()) return;  // no reactions yet (a new link)
  for (std::size_t k = 0; k < link_a.size(); ++k) {
    if (!bodies.alive[link_a[k]] || !bodies.alive[link_b[k]]) continue;
    const Vec2 f = link_force[k];  // on body b
    jx_[link_b[k]] += f.x;
    jy_[link_b[k]] += f.y;
    jx_[link_a[k]] -= f.x;
    jy_[link_a[k]] -= f.y;
    ends_.push_back(link_a[k]);
    ends_.push_back(link_b[k]);
  }
}

void Integrator::end_step(const Bodies& b, double dt) {
  double power = 0;  // summed in id order: the same for any layout of the bodies
  for (int i : b.slot)
    if (b.alive[i] && b.kind[i] != Kind::wall) power += power_[i];
  for (int i : b.slot)  // moving walls: their contact force times their velocity
    if (b.alive[i] && b.kind[i] == Kind::wall) power += std::fabs(b.fx[i] * b.state[i].vx + b.fy[i] * b.state[i].vy);
  work_in_ += power * dt;
}

}  // namespace porebox
