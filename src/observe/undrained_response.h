#pragma once
// What an undrained (constant-volume or coupled) monotonic shear's path says of its
// state: loose specimens contract, their p' falls and their strength can collapse
// (static liquefaction, measured by Bishop's brittleness index); dense ones turn to
// dilate at the phase transformation, where p' stops falling. Read on q and p' smoothed
// over kPeakWindow of axial strain (base/curve.h), as the peak is.
#include <cmath>

#include "observe/critical_state.h"

namespace porebox {

// p' must climb this far (x sigma3') above its minimum for the minimum to be a phase
// transformation and not a stall or the noise of the smoothed curve (a few kPa at
// 100 kPa), -.
constexpr double kPhaseTransformationRise = 0.05;

struct UndrainedResponse {
  double brittleness_index = NAN;            // -, I_B = (q_peak - q_min after it) / q_peak
  double deviator_min_after_peak = NAN;      // Pa
  double mean_effective_stress_min = NAN;    // Pa
  double phase_transformation_strain = NAN;  // -, at p''s minimum (NaN: p' never turns)
};

UndrainedResponse undrained_response(const StatePath& path, double sigma3_eff);

}  // namespace porebox
