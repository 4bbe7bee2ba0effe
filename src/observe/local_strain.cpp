#include "observe/local_strain.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace porebox {

std::vector<BodyPose> poses(const DemWorld& w) {
  std::vector<BodyPose> p(w.size());
  for (int id = 0; id < w.size(); ++id)
    if (w.alive(id)) p[id] = {w.position(id).x, w.position(id).y, w.angle(id)};
  return p;
}

std::vector<double> local_shear_strain(const DemWorld& w, const std::vector<BodyPose>& ref) {
  const int n = w.size();
  // Per body: sums of dX dX^T (a, b, c = xx, xy, yy) and du dX^T (4 entries).
  struct Sums {
    double xx = 0, xy = 0, yy = 0, ux = 0, uy = 0, vx = 0, vy = 0;
    int count = 0;
  };
  std::vector<Sums> s(n);
  auto add = [&](int i, int j) {
    if (w.kind(i) != Kind::grain) return;
    const double dX = ref[j].x - ref[i].x, dY = ref[j].y - ref[i].y;
    const Vec2 pi = w.position(i), pj = w.position(j);
    const double du = (pj.x - ref[j].x) - (pi.x - ref[i].x), dv = (pj.y - ref[j].y) - (pi.y - ref[i].y);
    Sums& t = s[i];
    t.xx += dX * dX;
    t.xy += dX * dY;
    t.yy += dY * dY;
    t.ux += du * dX;
    t.uy += du * dY;
    t.vx += dv * dX;
    t.vy += dv * dY;
    ++t.count;
  };
  for (const ContactRecord& c : w.contacts_in_pair_order()) {
    if (w.kind(c.a) == Kind::wall || w.kind(c.b) == Kind::wall) continue;
    if (c.a >= int(ref.size()) || c.b >= int(ref.size())) continue;
    add(c.a, c.b);
    add(c.b, c.a);
  }
  std::vector<double> gamma(n, NAN);
  for (int i = 0; i < n; ++i) {
    const Sums& t = s[i];
    const double det = t.xx * t.yy - t.xy * t.xy;
    // Collinear neighbours: det small against the squared trace.
    if (t.count < 2 || !(det > 1e-6 * (t.xx + t.yy) * (t.xx + t.yy))) continue;
    // inverse of [[xx, xy], [xy, yy]]
    const double ixx = t.yy / det, ixy = -t.xy / det, iyy = t.xx / det;
    const double gxx = t.ux * ixx + t.uy * ixy, gxy = t.ux * ixy + t.uy * iyy;
    const double gyx = t.vx * ixx + t.vy * ixy, gyy = t.vx * ixy + t.vy * iyy;
    const double exx = gxx, eyy = gyy, exy = 0.5 * (gxy + gyx);
    gamma[i] = 2.0 * std::sqrt(0.25 * (exx - eyy) * (exx - eyy) + exy * exy);
  }
  return gamma;
}

double localisation_index(const std::vector<double>& gamma) {
  std::vector<double> g;
  for (double v : gamma)
    if (std::isfinite(v)) g.push_back(v);
  if (g.size() < 10) return NAN;
  std::sort(g.begin(), g.end(), std::greater<double>());
  const std::size_t top = g.size() / 10;
  double sum_top = 0, sum = 0;
  for (std::size_t i = 0; i < g.size(); ++i) (i < top ? sum_top : sum) += g[i];
  sum += sum_top;
  return sum > 0 ? (sum_top / double(top)) / (sum / double(g.size())) : NAN;
}

}  // namespace porebox
