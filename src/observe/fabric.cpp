#include "observe/fabric.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include "base/constants.h"

namespace porebox {

namespace {
}

Anisotropy anisotropy_of(double xx, double yy, double xy) {
  Anisotropy r;
  r.xx = xx;
  r.yy = yy;
  r.xy = xy;
  const double half_diff = 0.5 * (xx - yy);
  const double radius = std::sqrt(half_diff * half_diff + xy * xy);  // (lambda_1 - lambda_2) / 2
  r.a = 4.0 * radius / std::max(xx + yy, 1e-300);
  double deg = 0.5 * std::atan2(2.0 * xy, xx - yy) * 180.0 / kPi;
  if (deg < 0) deg += 180.0;
  if (deg >= 180.0) deg -= 180.0;
  r.direction_deg = deg;
  return r;
}

Fabric measure_fabric(const DemWorld& w) {
  Fabric f;
  double pxx = 0, pyy = 0, pxy = 0, cxx = 0, cyy = 0, cxy = 0, fsum = 0;
  for (const ContactRecord& c : w.contacts_in_pair_order()) {
    if (w.kind(c.a) != Kind::grain || w.kind(c.b) != Kind::grain || !(c.fn > 0)) continue;
    double deg = std::atan2(c.ny, c.nx) * 180.0 / kPi;
    if (deg < 0) deg += 180.0;
    if (deg >= 180.0) deg -= 180.0;
    const int bin = std::min(Fabric::kBins - 1, int(deg / (180.0 / Fabric::kBins)));
    ++f.count[bin];
    f.force_sum[bin] += c.fn;
    ++f.contacts;
    pxx += c.nx * c.nx;
    pyy += c.ny * c.ny;
    pxy += c.nx * c.ny;
    cxx += c.fn * c.nx * c.nx;
    cyy += c.fn * c.ny * c.ny;
    cxy += c.fn * c.nx * c.ny;
    fsum += c.fn;
  }
  if (f.contacts > 0) {
    const double n = f.contacts;
    f.orientation = anisotropy_of(pxx / n, pyy / n, pxy / n);
    f.force = anisotropy_of(cxx / fsum, cyy / fsum, cxy / fsum);
  }
  return f;
}

std::string fabric_csv(const Fabric& f) {
  double fmax = 0;
  for (int i = 0; i < Fabric::kBins; ++i) fmax = std::max(fmax, f.mean_force(i));
  std::ostringstream s;
  s.precision(10);
  s << "bin_lo_deg,bin_hi_deg,contacts,fraction,mean_normal_force_N,mean_force_normalised\n";
  const double width = 180.0 / Fabric::kBins;
  for (int i = 0; i < Fabric::kBins; ++i)
    s << i * width << "," << (i + 1) * width << "," << f.count[i] << ","
      << (f.contacts ? double(f.count[i]) / f.contacts : 0.0) << "," << f.mean_force(i) << ","
      << (fmax > 0 ? f.mean_force(i) / fmax : 0.0) << "\n";
  return s.str();
}

}  // namespace porebox
