#include "base/line_fit.h"

namespace porebox {

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  LineFit f;
  f.n = int(x.size());
  if (f.n < 3) return f;
  double mx = 0, my = 0;
  for (int i = 0; i < f.n; ++i) mx += x[std::size_t(i)] / f.n, my += y[std::size_t(i)] / f.n;
  double sxx = 0, sxy = 0;
  for (int i = 0; i < f.n; ++i) {
    sxx += (x[std::size_t(i)] - mx) * (x[std::size_t(i)] - mx);
    sxy += (x[std::size_t(i)] - mx) * (y[std::size_t(i)] - my);
  }
  if (!(sxx > 0)) return f;
  f.b = sxy / sxx;
  f.a = my - f.b * mx;
  double rss = 0;
  for (int i = 0; i < f.n; ++i) {
    const double r = y[std::size_t(i)] - f.a - f.b * x[std::size_t(i)];
    rss += r * r;
  }
  f.scatter = std::sqrt(rss / (f.n - 2));
  f.b_se = f.scatter / std::sqrt(sxx);
  f.a_se = f.scatter * std::sqrt(1.0 / f.n + mx * mx / sxx);
  return f;
}

LineFit fit_through_origin(const std::vector<double>& x, const std::vector<double>& y) {
  LineFit f;
  f.n = int(x.size());
  if (f.n < 2) return f;
  double sxx = 0, sxy = 0;
  for (int i = 0; i < f.n; ++i) sxx += x[std::size_t(i)] * x[std::size_t(i)], sxy += x[std::size_t(i)] * y[std::size_t(i)];
  if (!(sxx > 0)) return f;
  f.a = 0;
  f.a_se = 0;
  f.b = sxy / sxx;
  double rss = 0;
  for (int i = 0; i < f.n; ++i) {
    const double r = y[std::size_t(i)] - f.b * x[std::size_t(i)];
    rss += r * r;
  }
  f.scatter = std::sqrt(rss / (f.n - 1));
  f.b_se = f.scatter / std::sqrt(sxx);
  return f;
}

Spread spread(const std::vector<double>& v) {
  Spread s;
  s.n = int(v.size());
  if (s.n == 0) return s;
  double m = 0;
  for (double x : v) m += x / s.n;
  s.mean = m;
  if (s.n < 2) return s;
  double ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  s.sd = std::sqrt(ss / (s.n - 1));
  s.se = s.sd / std::sqrt(double(s.n));
  return s;
}

}  // namespace porebox
