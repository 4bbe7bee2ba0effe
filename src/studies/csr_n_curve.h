#pragma once
// A CSR-N curve decided over seeds: at each (curve, CSR) point the cycles to
// liquefaction of its realisations by one criterion, and per curve the power law
// CSR = a N^-b fitted to the points.
//
// Runs that did not liquefy within the cycles they ran are censored: N > cycles run.
// A point whose every run liquefied gives N's mean, sd and standard error; a point
// with censored runs gives the fraction liquefied and, when more than half liquefied,
// the median (the censored runs counted above every liquefied one), never a mean of
// lower bounds. The fit takes the points whose every run liquefied: log CSR against
// log of mean N by least squares (base/line_fit.h), b the negated slope, a = exp of
// the intercept with a_se = a x the intercept's se (to first order).
#include <vector>

#include "base/line_fit.h"

namespace porebox {

// One run by one criterion: the cycles at liquefaction, or the cycles run when censored.
struct CyclesTo {
  double n = 0;
  bool censored = false;
};

struct CsrPoint {
  int curve = 0;
  double csr = 0;        // -
  int runs = 0, liquefied = 0;
  double fraction = 0;   // liquefied / runs
  Spread n;              // over the runs, when every one liquefied (else NaN)
  double median = NAN;   // when more than half liquefied
};

CsrPoint csr_point(int curve, double csr, const std::vector<CyclesTo>& runs);

struct PowerFit {
  double a = NAN, a_se = NAN, b = NAN, b_se = NAN;  // CSR = a N^-b
  int points = 0;                                   // points fitted
};

// Needs 3 points of the curve whose every run liquefied.
PowerFit fit_csr_n(const std::vector<CsrPoint>& points);

// The mean over points whose every run liquefied of sd / mean of N: how well a
// criterion is conditioned on a curve (the smaller, the better); NaN without any.
double relative_spread(const std::vector<CsrPoint>& points);

}  // namespace porebox
