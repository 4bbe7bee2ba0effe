#include "studies/csr_n_curve.h"

#include <algorithm>
#include <cmath>

namespace porebox {

CsrPoint csr_point(int curve, double csr, const std::vector<CyclesTo>& runs) {
  CsrPoint p;
  p.curve = curve;
  p.csr = csr;
  p.runs = int(runs.size());
  std::vector<double> n;
  for (const CyclesTo& r : runs)
    if (!r.censored) n.push_back(r.n);
  p.liquefied = int(n.size());
  p.fraction = p.runs ? double(p.liquefied) / p.runs : NAN;
  if (p.runs > 0 && p.liquefied == p.runs) p.n = spread(n);
  if (2 * p.liquefied > p.runs) {
    // The censored runs rank above every liquefied one: the median is a liquefied run's
    // (or the mean of two) whenever more than half liquefied.
    std::sort(n.begin(), n.end());
    const std::size_t m = std::size_t(p.runs);
    p.median = m % 2 ? n[m / 2] : 0.5 * (n[m / 2 - 1] + n[m / 2]);
  }
  return p;
}

PowerFit fit_csr_n(const std::vector<CsrPoint>& points) {
  std::vector<double> x, y;
  for (const CsrPoint& p : points)
    if (p.runs > 0 && p.liquefied == p.runs && p.n.mean > 0 && p.csr > 0) {
      x.push_back(std::log(p.n.mean));
      y.push_back(std::log(p.csr));
    }
  PowerFit f;
  f.points = int(x.size());
  if (x.size() < 3) return f;
  const LineFit line = fit_line(x, y);
  f.b = -line.b;
  f.b_se = line.b_se;
  f.a = std::exp(line.a);
  f.a_se = f.a * line.a_se;
  return f;
}

double relative_spread(const std::vector<CsrPoint>& points) {
  double sum = 0;
  int k = 0;
  for (const CsrPoint& p : points)
    if (p.runs > 1 && p.liquefied == p.runs && p.n.mean > 0 && std::isfinite(p.n.sd)) {
      sum += p.n.sd / p.n.mean;
      ++k;
    }
  return k ? sum / k : NAN;
}

}  // namespace porebox
