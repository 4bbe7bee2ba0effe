#pragma once
// A busy world for the engine's identity tests: 9216 grains on a jittered lattice that
// overlaps (so they push apart and collide), added in a shuffled order (so their ids
// say nothing of where they are), a chain of 60 linked beads along the bottom (Box2D's
// jointed bodies), gravity, local damping relative to the neighbours, four walls with
// the top one moving: about 18,000 pairs, enough bodies for every pass to split into 2
// and 3 chunks. Stepped, it returns every bit a run reads off the world, by body id.
#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include "base/parallel.h"
#include "engine/cost_settings.h"
#include "engine/dem_world.h"

namespace porebox::testing {

struct Snapshot {
  std::vector<double> values;              // per body (by id), then the world's sums, links, histories
  std::vector<ContactRecord> contacts;     // in the list's order (the lanes' records joined in order)
  std::vector<ContactRecord> by_pair;      // sorted by (a, b)
  double elastic_energy = 0;               // J/m, summed in the list's order
  double mean_slot_gap = 0;                // mean |slot(a) - slot(b)| over touching grain pairs
  void add(double v) { values.push_back(v); }
};

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline bool same_record(const ContactRecord& x, const ContactRecord& y) {
  return x.a == y.a && x.b == y.b && same_bits(x.nx, y.nx) && same_bits(x.ny, y.ny) && same_bits(x.fn, y.fn) &&
         same_bits(x.fs, y.fs) && same_bits(x.cx, y.cx) && same_bits(x.cy, y.cy) && same_bits(x.overlap, y.overlap) &&
         same_bits(x.moment, y.moment) && x.sliding == y.sliding && x.rolling_at_cap == y.rolling_at_cap;
}

// remove_bead_at: before that step the chain's second bead is removed, so that the first
// loses its one joint (-1: none removed). rolling_friction: every law's mu_r (with a
// rolling spring of ks and a rolling dashpot of 0.3 of critical).
inline Snapshot run_busy_world(int thread_count, BodyOrder order, int steps, int remove_bead_at = -1,
                               double rolling_friction = 0) {
  set_threads(thread_count);
  const BodyOrder order_was = body_order();
  set_body_order(order);
  DemWorld w(0.0, -9.81);
  PairLaw law;
  law.rolling_friction = rolling_friction;
  law.rolling_stiffness = law.ks;
  law.rolling_damping = 0.3;
  for (Kind a : {Kind::grain, Kind::bead, Kind::wall})
    for (Kind b : {Kind::grain, Kind::bead, Kind::wall}) w.set_law(a, b, law);
  w.set_local_damping(0.7);
  w.set_damping_relative_to_neighbours(true);
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> jitter(-0.2e-3, 0.2e-3), radius(1.8e-3, 2.3e-3), speed(-0.05, 0.05);
  const int side = 96;
  const double pitch = 4e-3, width = side * pitch;
  std::vector<int> sites(side * side);
  for (int k = 0; k < side * side; ++k) sites[std::size_t(k)] = k;
  std::shuffle(sites.begin(), sites.end(), rng);
  for (int k : sites) {
    const int i = k / side, j = k % side;
    const int id = w.add_disk(Kind::grain, (i + 0.5) * pitch + jitter(rng), 6e-3 + (j + 0.5) * pitch + jitter(rng),
                              radius(rng), 2650);
    w.set_velocity(id, speed(rng), speed(rng), 100 * speed(rng));
  }
  std::vector<int> beads;
  for (int k = 0; k < 60; ++k) beads.push_back(w.add_disk(Kind::bead, 1e-3 + k * 2.1e-3, 2.5e-3, 1e-3, 2650));
  w.add_wall(width / 2, 0.0, 0, 1, width);
  const int top = w.add_wall(width / 2, 6e-3 + width + 1e-3, 0, -1, width);
  w.add_wall(0.0, width / 2, 1, 0, width);
  w.add_wall(width, width / 2, -1, 0, width);
  w.set_wall_velocity(top, 0, -0.05);
  w.renumber_along_curve();
  for (int k = 0; k + 1 < 60; ++k) w.link(beads[std::size_t(k)], beads[std::size_t(k) + 1], 2.0e-3);
  w.refresh_pairs();
  for (int s = 0; s < steps; ++s) {
    if (s == remove_bead_at) {
      w.remove_body(beads[1]);
      beads.erase(beads.begin() + 1);
    }
    w.set_recording(s + 1 == steps);
    w.begin_step();
    w.find_pairs();
    w.compute_contact_forces(1e-6);
    for (int b : beads) w.add_force(b, 0.0, 0.01);  // an external load, as the membrane's
    w.integrate(1e-6);
  }
  Snapshot out;
  for (int id = 0; id < w.size(); ++id) {
    if (!w.alive(id)) continue;
    const Vec2 p = w.position(id), v = w.velocity(id);
    for (double x : {p.x, p.y, v.x, v.y, w.spin(id), w.angle(id), w.force_x(id), w.force_y(id), w.torque(id)})
      out.add(x);
    out.add(double(w.contact_count(id)));
  }
  for (double x : {w.max_overlap_ratio(), w.work_in(), w.kinetic_energy(), w.unbalanced_ratio()}) out.add(x);
  for (int k = 0; k < w.link_count(); ++k) {
    out.add(w.link_force(k).x);
    out.add(w.link_force(k).y);
  }
  std::vector<DemWorld::History> h = w.histories();
  std::sort(h.begin(), h.end(), [](const DemWorld::History& x, const DemWorld::History& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  for (const DemWorld::History& e : h) {
    out.add(double(e.a));
    out.add(double(e.b));
    out.add(e.spring.shear);
    out.add(e.spring.rolling);
  }
  out.contacts = w.contacts();
  out.by_pair = w.contacts_in_pair_order();
  out.elastic_energy = w.elastic_energy();
  double gap = 0;
  int grain_pairs = 0;
  for (const ContactRecord& c : out.contacts)
    if (w.kind(c.a) == Kind::grain && w.kind(c.b) == Kind::grain) {
      gap += std::abs(w.slot(c.a) - w.slot(c.b));
      ++grain_pairs;
    }
  out.mean_slot_gap = grain_pairs > 0 ? gap / grain_pairs : 0.0;
  set_body_order(order_was);
  return out;
}

}  // namespace porebox::testing
