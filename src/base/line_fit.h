#pragma once
// Least-squares lines with their standard errors, as the studies fit them: y = a + b x
// and y = b x through the origin, the errors from the residuals' scatter (the usual
// estimates for independent errors of one variance).
#include <cmath>
#include <vector>

namespace porebox {

struct LineFit {
  double a = NAN, b = NAN;        // intercept, slope
  double a_se = NAN, b_se = NAN;  // their standard errors
  double scatter = NAN;           // residual standard deviation (n - 2 degrees of freedom; n - 1 through 0)
  int n = 0;
};

// Needs 3 points with two distinct x (else all NaN but n).
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);
// y = b x; a = 0. Needs 2 points.
LineFit fit_through_origin(const std::vector<double>& x, const std::vector<double>& y);

// Mean, sample standard deviation and standard error of the mean (NaN below 2 values).
struct Spread {
  double mean = NAN, sd = NAN, se = NAN;
  int n = 0;
};
Spread spread(const std::vector<double>& v);

}  // namespace porebox
