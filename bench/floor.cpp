#include "floor.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <functional>
#include <vector>

#include "engine/bodies.h"
#include "engine/contact_kernel.h"
#include "engine/contact_law.h"
#include "engine/fixed_point.h"
#include "specimen/measure.h"

namespace porebox {

namespace {

// The bodies in structure-of-arrays order (slot k = body k of the world's disks) and the
// pairs of Box2D's proximity list, as indices into them; walls as planes.
struct Flat {
  std::vector<double> x, y, vx, vy, w, r, m, inv_m, inv_i, fx, fy, tq;
  std::vector<double> nvx, nvy, count;  // the touching bodies' velocities summed, m/s, and their number
  std::vector<std::uint8_t> grain;      // 1: damped relative to its neighbours (the beads are not)
  std::vector<int> a, b;          // disk-disk pairs
  std::vector<double> shear;      // their tangential springs, N
  std::vector<int> wall, disk;    // disk-wall pairs: the wall's index in wx.., the disk's
  std::vector<double> wall_shear; // N
  std::vector<double> wx, wy, wvx, wvy, wnx, wny;  // the walls' points, velocities and normals
  PairLaw law, wall_law;
  std::vector<int> disk_ids, wall_ids;   // the world's ids of the disks and walls, in order
};

// The bodies' positions and velocities as the world has them now; the histories stay
// the floor's own.
void refresh(Flat& f, const DemWorld& w) {
  for (std::size_t k = 0; k < f.disk_ids.size(); ++k) {
    const int id = f.disk_ids[k];
    f.x[k] = w.position(id).x;
    f.y[k] = w.position(id).y;
    f.vx[k] = w.velocity(id).x;
    f.vy[k] = w.velocity(id).y;
    f.w[k] = w.spin(id);
  }
  for (std::size_t k = 0; k < f.wall_ids.size(); ++k) {
    f.wx[k] = w.position(f.wall_ids[k]).x;
    f.wy[k] = w.position(f.wall_ids[k]).y;
    f.wvx[k] = w.velocity(f.wall_ids[k]).x;
    f.wvy[k] = w.velocity(f.wall_ids[k]).y;
  }
}

// One disk as the law reads it, from either layout.
struct Disk {
  double x, y, vx, vy, w, r, m;
};
inline Disk disk_of(const Flat& f, int i) { return {f.x[i], f.y[i], f.vx[i], f.vy[i], f.w[i], f.r[i], f.m[i]}; }
inline Disk disk_of(const HotState& s) { return {s.x, s.y, s.vx, s.vy, s.w, s.radius, s.mass}; }

// The law on a pair of disks: false when apart (the history dropped), else the force on
// B (A takes its reaction) and the torques the pair takes off A and B.
struct PairForce {
  double fx, fy, ta, tb;  // N, N, N m, N m
};
inline bool pair_force(const PairLaw& law, const Disk& A, const Disk& B, double dt, double& shear, PairForce& p) {
  const double dx = B.x - A.x, dy = B.y - A.y, reach = A.r + B.r;
  const double d2 = dx * dx + dy * dy;
  if (d2 >= reach * reach) {
    shear = 0;
    return false;
  }
  const double d = std::sqrt(d2), overlap = reach - d, nx = dx / d, ny = dy / d;
  const double la = A.r - 0.5 * overlap, lb = B.r - 0.5 * overlap;
  const double rvx = (B.vx + B.w * lb * ny) - (A.vx - A.w * la * ny);
  const double rvy = (B.vy - B.w * lb * nx) - (A.vy + A.w * la * nx);
  const double m_eff = A.m * B.m / (A.m + B.m);
  const ContactForce c = contact_force(law, overlap, -(rvx * nx + rvy * ny), -rvx * ny + rvy * nx, m_eff, dt, shear);
  p = {c.fn * nx - c.fs * ny, c.fn * ny + c.fs * nx, la * c.fs, lb * c.fs};
  return true;
}

// A touching pair into the floor's sums in doubles: forces, torques, the neighbours'
// velocities and counts.
inline void add_pair(Flat& f, int i, int j, const PairForce& p, const Disk& A, const Disk& B) {
  f.fx[j] += p.fx;
  f.fy[j] += p.fy;
  f.fx[i] -= p.fx;
  f.fy[i] -= p.fy;
  f.tq[i] -= p.ta;
  f.tq[j] -= p.tb;
  f.nvx[i] += B.vx;
  f.nvy[i] += B.vy;
  f.nvx[j] += A.vx;
  f.nvy[j] += A.vy;
  f.count[i] += 1;
  f.count[j] += 1;
}

Flat flatten(const Assembly& a) {
  const DemWorld& w = *a.world;
  Flat f;
  std::vector<int> disk_of(w.size(), -1), wall_of(w.size(), -1);
  for (int id = 0; id < w.size(); ++id) {
    if (!w.alive(id)) continue;
    if (w.kind(id) == Kind::wall) {
      wall_of[id] = int(f.wx.size());
      f.wall_ids.push_back(id);
      f.wx.push_back(w.position(id).x);
      f.wy.push_back(w.position(id).y);
      f.wvx.push_back(w.velocity(id).x);
      f.wvy.push_back(w.velocity(id).y);
      f.wnx.push_back(w.wall_normal(id).x);
      f.wny.push_back(w.wall_normal(id).y);
      continue;
    }
    disk_of[id] = int(f.x.size());
    f.disk_ids.push_back(id);
    f.x.push_back(w.position(id).x);
    f.y.push_back(w.position(id).y);
    f.vx.push_back(w.velocity(id).x);
    f.vy.push_back(w.velocity(id).y);
    f.w.push_back(w.spin(id));
    f.r.push_back(w.radius(id));
    f.m.push_back(w.mass(id));
    f.inv_m.push_back(1.0 / w.mass(id));
    f.inv_i.push_back(1.0 / w.inertia(id));
    f.grain.push_back(w.kind(id) == Kind::grain);
  }
  for (auto* v : {&f.fx, &f.fy, &f.tq, &f.nvx, &f.nvy, &f.count}) v->assign(f.x.size(), 0.0);
  for (const DemWorld::History& h : w.histories()) {
    const bool wa = wall_of[h.a] >= 0, wb = wall_of[h.b] >= 0;
    if (wa && wb) continue;
    if (wa || wb) {
      f.wall.push_back(wa ? wall_of[h.a] : wall_of[h.b]);
      f.disk.push_back(wa ? disk_of[h.b] : disk_of[h.a]);
      f.wall_shear.push_back(h.spring.shear);
    } else {
      f.a.push_back(disk_of[h.a]);
      f.b.push_back(disk_of[h.b]);
      f.shear.push_back(h.spring.shear);
    }
  }
  f.law = w.law(Kind::grain, Kind::grain);
  f.wall_law = w.law(Kind::wall, Kind::grain);
  return f;
}

// The contact law on every pair, forces and torques summed in doubles, and each body's
// neighbours' velocities and number (damping relative to the neighbours reads them).
void contacts(Flat& f, double dt) {
  for (auto* v : {&f.fx, &f.fy, &f.tq, &f.nvx, &f.nvy, &f.count}) std::fill(v->begin(), v->end(), 0.0);
  const std::size_t n = f.a.size();
  for (std::size_t k = 0; k < n; ++k) {
    const int i = f.a[k], j = f.b[k];
    PairForce p;
    if (!pair_force(f.law, disk_of(f, i), disk_of(f, j), dt, f.shear[k], p)) continue;
    add_pair(f, i, j, p, disk_of(f, i), disk_of(f, j));
  }
  const std::size_t nw = f.wall.size();
  for (std::size_t k = 0; k < nw; ++k) {
    const int wl = f.wall[k], j = f.disk[k];
    const double nx = f.wnx[wl], ny = f.wny[wl];
    const double dist = (f.x[j] - f.wx[wl]) * nx + (f.y[j] - f.wy[wl]) * ny;
    if (dist >= f.r[j] || dist <= -f.r[j]) {
      f.wall_shear[k] = 0;
      continue;
    }
    const double overlap = f.r[j] - dist, lb = f.r[j] - 0.5 * overlap;
    const double rvx = f.vx[j] + f.w[j] * lb * ny, rvy = f.vy[j] - f.w[j] * lb * nx;
    const ContactForce c = contact_force(f.wall_law, overlap, -(rvx * nx + rvy * ny), -rvx * ny + rvy * nx, f.m[j], dt,
                                         f.wall_shear[k]);
    f.fx[j] += c.fn * nx - c.fs * ny;
    f.fy[j] += c.fn * ny + c.fs * nx;
    f.tq[j] -= lb * c.fs;
    f.nvx[j] += f.wvx[wl];
    f.nvy[j] += f.wvy[wl];
    f.count[j] += 1;
  }
}

// Local damping on each degree of freedom's total force (porebox's branch-free form), a
// grain's translation against its velocity relative to the mean of itself and its
// neighbours, then symplectic Euler.
void integrate(Flat& f, double alpha, double dt) {
  const std::size_t n = f.x.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double inv_n = f.grain[k] ? 1.0 / (1.0 + f.count[k]) : 0.0;
    const double ux = f.vx[k] - (f.vx[k] + f.nvx[k]) * inv_n, uy = f.vy[k] - (f.vy[k] + f.nvy[k]) * inv_n;
    const double fx = locally_damped(f.fx[k], ux, alpha), fy = locally_damped(f.fy[k], uy, alpha);
    const double tq = locally_damped(f.tq[k], f.w[k], alpha);
    f.vx[k] += fx * f.inv_m[k] * dt;
    f.vy[k] += fy * f.inv_m[k] * dt;
    f.w[k] += tq * f.inv_i[k] * dt;
    f.x[k] += f.vx[k] * dt;
    f.y[k] += f.vy[k] * dt;
  }
}

// porebox's choices added to the floor's contact pass one at a time, each on top of
// the last, so that the difference of two rungs is what that choice costs (on the disk
// pairs: the walls' few are left to the floor's own pass):
//   records  the bodies read from porebox's 64-byte HotState records
//   fixed    forces, torques, the neighbours' velocities and the contact counts summed
//            in 64-bit fixed point into 48-byte records per body (ContactKernel's sums)
//   pairs    the pairs as 32-byte records carrying their history, evaluated from the
//            end, the law looked up per pair by the bodies' kinds
struct Rungs {
  std::vector<HotState> state;
  std::vector<ContactKernel::FixedForce> sum;
  struct PairRecord {
    int a = 0, b = 0;
    SpringHistory spring;
    double* home = nullptr;
  };
  std::vector<PairRecord> pairs;
  std::vector<Kind> kind;
  PairLaw laws[kKinds][kKinds];
  bool overflow = false;
};

void refresh(Rungs& g, const Flat& f) {
  g.state.resize(f.x.size());
  for (std::size_t k = 0; k < f.x.size(); ++k) {
    HotState& s = g.state[k];
    s.x = f.x[k], s.y = f.y[k], s.vx = f.vx[k], s.vy = f.vy[k], s.w = f.w[k], s.radius = f.r[k], s.mass = f.m[k];
  }
}

Rungs rungs_of(const Flat& f) {
  Rungs g;
  refresh(g, f);
  g.sum.resize(f.x.size());
  for (std::size_t k = 0; k < f.a.size(); ++k) g.pairs.push_back({f.a[k], f.b[k], {f.shear[k], 0.0}, nullptr});
  g.kind.assign(f.x.size(), Kind::grain);
  for (auto& row : g.laws)
    for (PairLaw& l : row) l = f.law;
  return g;
}

// The floor's disk-pair law on records (rung "records"; forces still in doubles).
void contacts_records(Flat& f, Rungs& g, double dt) {
  for (auto* v : {&f.fx, &f.fy, &f.tq, &f.nvx, &f.nvy, &f.count}) std::fill(v->begin(), v->end(), 0.0);
  const std::size_t n = f.a.size();
  for (std::size_t k = 0; k < n; ++k) {
    const int i = f.a[k], j = f.b[k];
    const HotState &A = g.state[i], &B = g.state[j];
    PairForce p;
    if (!pair_force(f.law, disk_of(A), disk_of(B), dt, f.shear[k], p)) continue;
    add_pair(f, i, j, p, disk_of(A), disk_of(B));
  }
}

// Rungs "fixed" (pairs = false) and "pairs" (true).
template <bool kPairRecords>
void contacts_fixed(Flat& f, Rungs& g, double dt) {
  using fixed_point::fixed;
  std::fill(g.sum.begin(), g.sum.end(), ContactKernel::FixedForce());
  const std::size_t n = f.a.size();
  for (std::size_t m = 0; m < n; ++m) {
    const std::size_t k = kPairRecords ? n - 1 - m : m;
    const int i = kPairRecords ? g.pairs[k].a : f.a[k], j = kPairRecords ? g.pairs[k].b : f.b[k];
    double& shear = kPairRecords ? g.pairs[k].spring.shear : f.shear[k];
    const HotState &A = g.state[i], &B = g.state[j];
    const PairLaw& law = kPairRecords ? g.laws[int(g.kind[i])][int(g.kind[j])] : f.law;
    PairForce p;
    if (!pair_force(law, disk_of(A), disk_of(B), dt, shear, p)) continue;
    const std::int64_t qx = fixed(p.fx, g.overflow), qy = fixed(p.fy, g.overflow);
    ContactKernel::FixedForce &sa = g.sum[i], &sb = g.sum[j];
    sb.x += qx;
    sb.y += qy;
    sa.x -= qx;
    sa.y -= qy;
    sa.torque -= fixed(p.ta, g.overflow);
    sb.torque -= fixed(p.tb, g.overflow);
    const ContactKernel::FixedVelocity va = ContactKernel::fixed_velocity(A), vb = ContactKernel::fixed_velocity(B);
    sa.vx += vb.x;
    sa.vy += vb.y;
    sb.vx += va.x;
    sb.vy += va.y;
    ++sa.count;
    ++sb.count;
  }
}

}  // namespace

FloorTimes measure_floor(const Assembly& a, double alpha, double dt, int steps, int repeats,
                         const std::function<void()>& advance) {
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::time_point t0, Clock::time_point t1) { return std::chrono::duration<double>(t1 - t0).count(); };
  FloorTimes best{INFINITY, INFINITY, INFINITY, INFINITY, INFINITY};
  // Each pass has its own histories; rungs[k] for rung k (0: the floor's own pass).
  Flat f = flatten(a);
  std::vector<Flat> rung_flat(3, f);
  std::vector<Rungs> rungs;
  for (const Flat& r : rung_flat) rungs.push_back(rungs_of(r));
  const double per = 1e9 / (double(steps) * double(f.x.size()));
  for (int r = 0; r < repeats; ++r) {
    double c = 0, i = 0, t[3] = {0, 0, 0};
    for (int s = 0; s < steps; ++s) {
      advance();
      refresh(f, *a.world);
      const auto t0 = Clock::now();
      contacts(f, dt);
      const auto t1 = Clock::now();
      integrate(f, alpha, dt);
      const auto t2 = Clock::now();
      c += seconds(t0, t1);
      i += seconds(t1, t2);
      auto rung = [&](int k, auto pass) {
        refresh(rung_flat[k], *a.world);
        refresh(rungs[k], rung_flat[k]);
        const auto r0 = Clock::now();
        pass(rung_flat[k], rungs[k], dt);
        t[k] += seconds(r0, Clock::now());
      };
      rung(0, contacts_records);
      rung(1, contacts_fixed<false>);
      rung(2, contacts_fixed<true>);
    }
    best.contact_ns = std::min(best.contact_ns, c * per);
    best.integration_ns = std::min(best.integration_ns, i * per);
    best.records_ns = std::min(best.records_ns, t[0] * per);
    best.fixed_ns = std::min(best.fixed_ns, t[1] * per);
    best.pairs_ns = std::min(best.pairs_ns, t[2] * per);
  }
  return best;
}

}  // namespace porebox
