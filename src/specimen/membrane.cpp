#include "specimen/membrane.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include "base/constants.h"

namespace porebox {

namespace {
}

double membrane_bead_radius(const Membrane& params, double width, double height) {
  if (params.bead_diameter > 0) return 0.5 * params.bead_diameter;
  // r = f s / 2 with N s = 2 (W + H) + 2 pi r (the path of the bead centres).
  const double f = params.bead_fraction;
  return f * (width + height) / (params.beads - kPi * f);
}

namespace {

// The bead-centre path: the rectangle offset outwards by r, quarter-circle corners,
// by arc length u counter-clockwise from the middle of the bottom side. Also gives
// the outward normal.
struct RingPath {
  double x0, y0, x1, y1, r;
  double length() const { return 2.0 * ((x1 - x0) + (y1 - y0)) + 2.0 * kPi * r; }
  void at(double u, double& x, double& y, double& nx, double& ny) const {
    const double W = x1 - x0, H = y1 - y0, q = 0.5 * kPi * r;
    const double lens[9] = {W / 2, q, H, q, W, q, H, q, W / 2};
    u = std::fmod(u, length());
    if (u < 0) u += length();
    int k = 0;
    while (k < 8 && u > lens[k]) u -= lens[k++];
    auto arc = [&](double cx, double cy, double a0) {
      const double a = a0 + u / r;
      nx = std::cos(a);
      ny = std::sin(a);
      x = cx + r * nx;
      y = cy + r * ny;
    };
    switch (k) {
      case 0: x = x0 + W / 2 + u; y = y0 - r; nx = 0; ny = -1; break;
      case 1: arc(x1, y0, -0.5 * kPi); break;
      case 2: x = x1 + r; y = y0 + u; nx = 1; ny = 0; break;
      case 3: arc(x1, y1, 0.0); break;
      case 4: x = x1 - u; y = y1 + r; nx = 0; ny = 1; break;
      case 5: arc(x0, y1, 0.5 * kPi); break;
      case 6: x = x0 - r; y = y1 - u; nx = -1; ny = 0; break;
      case 7: arc(x0, y0, kPi); break;
      default: x = x0 + u; y = y0 - r; nx = 0; ny = -1; break;
    }
  }
  double chord(double u, double v) const {
    double ax, ay, bx, by, n1, n2;
    at(u, ax, ay, n1, n2);
    at(v, bx, by, n1, n2);
    return std::hypot(bx - ax, by - ay);
  }
  // The next bead along the path at straight distance s from the bead at u.
  double next(double u, double s) const {
    double lo = u, hi = u + 2.0 * s;  // the chord reaches s within twice its arc length
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (chord(u, mid) < s ? lo : hi) = mid;
    }
    return hi;
  }
};

}  // namespace

// Beads are placed at equal straight-line spacing s (not equal arc length), so
// neighbours around a corner do not overlap; s is found so that N beads close the
// ring with the last spacing equal to the others.
MembraneRing build_membrane(DemWorld& world, const Membrane& params, double x0, double y0, double x1,
                            double y1) {
  MembraneRing ring;
  const int n = params.beads;
  double r = membrane_bead_radius(params, x1 - x0, y1 - y0);
  double s = 0, u0 = 0;
  // With the default size the bead diameter is bead_fraction x spacing: iterate
  // r = f s(r) / 2, a contraction that settles in a few rounds.
  for (int round = 0; round < (params.bead_diameter > 0 ? 1 : 50); ++round) {
    const RingPath path{x0, y0, x1, y1, r};
    u0 = 0.5 * path.length() / n;
    auto end_of = [&](double spacing) {  // arc position of bead n (bead 0 again when right)
      double u = u0;
      for (int i = 0; i < n; ++i) u = path.next(u, spacing);
      return u;
    };
    double lo = 0.5 * path.length() / n, hi = path.length() / n;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (end_of(mid) < u0 + path.length() ? lo : hi) = mid;
    }
    s = 0.5 * (lo + hi);
    const double next_r = 0.5 * params.bead_fraction * s;
    if (params.bead_diameter > 0 || std::fabs(next_r - r) < 1e-12 * r) break;
    r = next_r;
  }
  if (s < 2.0 * r * (1.0 - 1e-9))
    throw std::invalid_argument("membrane.bead_diameter " + std::to_string(2 * r) +
                                " m: beads would overlap their neighbours (spacing " + std::to_string(s) + " m)");
  const RingPath path{x0, y0, x1, y1, r};
  ring.bead_radius = r;
  ring.spacing = s;
  ring.link_length = (1.0 + params.link_slack) * s;
  double u = u0;
  for (int i = 0; i < n; ++i) {
    double x, y, nx, ny;
    path.at(u, x, y, nx, ny);
    ring.beads.push_back(world.add_disk(Kind::bead, x, y, r, params.density));
    u = path.next(u, s);
  }
  for (int i = 0; i < n; ++i) world.link(ring.beads[i], ring.beads[(i + 1) % n], ring.link_length);
  return ring;
}

void inner_points(const DemWorld& world, const MembraneRing& ring, std::vector<Vec2>& q) {
  const int n = int(ring.beads.size());
  q.resize(n);
  const double r = ring.bead_radius;
  for (int i = 0; i < n; ++i) {
    const Vec2 prev = world.position(ring.beads[(i + n - 1) % n]);
    const Vec2 next = world.position(ring.beads[(i + 1) % n]);
    const Vec2 chord = next - prev;
    const double len = chord.Length();
    const Vec2 out(chord.y / len, -chord.x / len);  // outward for a counter-clockwise ring
    q[i] = world.position(ring.beads[i]) - r * out;
  }
}

void apply_confining_pressure(DemWorld& world, const MembraneRing& ring, const std::vector<Vec2>& q, double p) {
  const int n = int(ring.beads.size());
  for (int i = 0; i < n; ++i) {
    const Vec2 chord = q[(i + 1) % n] - q[(i + n - 1) % n];
    world.add_force(ring.beads[i], -0.5 * p * chord.y, 0.5 * p * chord.x);
  }
}

void apply_confining_pressure(DemWorld& world, const MembraneRing& ring, double p) {
  std::vector<Vec2> q;
  inner_points(world, ring, q);
  apply_confining_pressure(world, ring, q, p);
}

void apply_membrane_pressures(DemWorld& world, const MembraneRing& ring, const std::vector<Vec2>& q,
                              const std::vector<double>& p) {
  const int n = int(ring.beads.size());
  for (int i = 0; i < n; ++i) {
    const Vec2 chord = q[(i + 1) % n] - q[(i + n - 1) % n];
    world.add_force(ring.beads[i], -0.5 * p[i] * chord.y, 0.5 * p[i] * chord.x);
  }
}

double apply_end_cap_pressure(DemWorld& world, const MembraneRing& ring, const std::vector<Vec2>& q, double dp,
                              double y_mid) {
  const int n = int(ring.beads.size());
  double top = 0;
  for (int i = 0; i < n; ++i) {
    const Vec2 chord = q[(i + 1) % n] - q[(i + n - 1) % n];
    if (std::fabs(chord.x) <= std::fabs(chord.y)) continue;  // a side bead
    const double fy = 0.5 * dp * chord.x;
    world.add_force(ring.beads[i], -0.5 * dp * chord.y, fy);
    if (q[i].y > y_mid) top += fy;
  }
  return top;
}

double boundary_area(const DemWorld& world, const MembraneRing& ring) {
  const int n = int(ring.beads.size());
  std::vector<Vec2> q;
  inner_points(world, ring, q);
  double twice_area = 0;
  for (int i = 0; i < n; ++i) twice_area += q[i].x * q[(i + 1) % n].y - q[i].y * q[(i + 1) % n].x;
  return 0.5 * twice_area;
}

double enclosed_area(const DemWorld& world, const MembraneRing& ring) {
  const int n = int(ring.beads.size());
  double twice_area = 0;
  for (int i = 0; i < n; ++i) {
    const Vec2 a = world.position(ring.beads[i]), b = world.position(ring.beads[(i + 1) % n]);
    twice_area += a.x * b.y - a.y * b.x;
  }
  const double r = ring.bead_radius;
  return 0.5 * twice_area - 0.5 * n * kPi * r * r;
}

void lateral_extent(const DemWorld& world, const MembraneRing& ring, double& x_min, double& x_max) {
  x_min = INFINITY;
  x_max = -INFINITY;
  for (int id : ring.beads) {
    const double x = world.position(id).x;
    x_min = std::min(x_min, x);
    x_max = std::max(x_max, x);
  }
  x_min += ring.bead_radius;
  x_max -= ring.bead_radius;
}

}  // namespace porebox
