#pragma once
// The generation friction whose specimen has the target void ratio after consolidation.
// Void ratio grows with the generation friction, steeply below about 0.1 and saturating
// by 1 (docs/critical-state.md), and each trial is a whole preparation, so the search
// spends as few trials as it can: it brackets the target and then interpolates within
// the bracket (regula falsi with the Illinois step), each trial kept within the bracket's
// middle 80% so that a noisy e(friction) cannot stall it at one end. From the range's
// ends the paper's medium and loose void ratios took 4-10 trials; a first trial near the
// answer (`first`, a friction measured on other seeds) skips the ends.
#include <algorithm>
#include <cmath>

namespace porebox {

struct FrictionSearch {
  double target = 0;     // void ratio sought, -
  double tolerance = 0;  // accepted |e - target|, -
  double first = 0;      // the first trial's friction, -; 0: the range's ends, 0 then 1
};

// trial(friction) prepares a specimen and returns it (anything with a void_ratio). When
// the target lies beyond the densest (friction 0) or the loosest (friction 1) specimen,
// the search stops there; it returns the first trial within the tolerance, else the
// trial nearest the target (after at most 8 interpolations).
template <class Trial>
auto search_friction(const FrictionSearch& p, Trial trial) -> decltype(trial(0.0)) {
  using Specimen = decltype(trial(0.0));
  const double target = p.target, tol = p.tolerance;
  auto off = [&](const Specimen& s) { return std::fabs(s.void_ratio - target); };
  double f_lo = 0.0, f_hi = 1.0, e_lo = 0.0, e_hi = 0.0;
  Specimen best;
  if (p.first <= 0) {
    Specimen lo = trial(0.0);
    if (lo.void_ratio >= target - tol) return lo;  // the densest this generation gets
    Specimen hi = trial(1.0);
    if (hi.void_ratio <= target + tol) return hi;  // the loosest
    e_lo = lo.void_ratio;
    e_hi = hi.void_ratio;
    best = off(lo) < off(hi) ? lo : hi;
  } else {
    // From the first trial outward: twice (or half) its friction, then the range's end,
    // until the target is bracketed.
    best = trial(p.first);
    if (off(best) <= tol) return best;
    const bool below = best.void_ratio < target;
    (below ? f_lo : f_hi) = p.first;
    (below ? e_lo : e_hi) = best.void_ratio;
    double probes[2] = {0.5 * p.first, 0.0};
    if (below) {
      probes[0] = std::min(1.0, 2.0 * p.first);
      probes[1] = 1.0;
    }
    bool bracketed = false;
    for (int k = 0; k < 2; ++k) {
      const double f = probes[k];
      if (f == p.first || (k == 1 && f == probes[0])) continue;  // tried already
      Specimen s = trial(f);
      if (off(s) < off(best)) best = s;
      if (off(s) <= tol) return s;
      (s.void_ratio < target ? f_lo : f_hi) = f;
      (s.void_ratio < target ? e_lo : e_hi) = s.void_ratio;
      bracketed = (s.void_ratio < target) != below;
      if (bracketed) break;
    }
    if (!bracketed) return best;  // the range's end is still on the first trial's side
  }
  // Regula falsi in g = e - target; where one end is kept twice running, its g is halved
  // (the Illinois step), so that a bracket on the flat, saturated part of e(friction)
  // closes from both ends instead of creeping in from one.
  double g_lo = e_lo - target, g_hi = e_hi - target;
  int kept = 0;  // which end the last trial kept: +1 the low, -1 the high
  for (int it = 0; it < 8; ++it) {
    const double span = f_hi - f_lo;
    double f = g_hi > g_lo ? f_lo - g_lo / (g_hi - g_lo) * span : f_lo + 0.5 * span;
    f = std::clamp(f, f_lo + 0.1 * span, f_hi - 0.1 * span);
    Specimen s = trial(f);
    if (off(s) < off(best)) best = s;
    if (off(s) <= tol) break;
    if (s.void_ratio < target) {
      f_lo = f;
      g_lo = s.void_ratio - target;
      if (kept == -1) g_hi *= 0.5;
      kept = -1;
    } else {
      f_hi = f;
      g_hi = s.void_ratio - target;
      if (kept == 1) g_lo *= 0.5;
      kept = 1;
    }
  }
  return best;
}

}  // namespace porebox
