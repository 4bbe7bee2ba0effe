#pragma once
// Engine-private: forces summed in fixed point (contact_kernel.cpp, integrator.cpp).
#include <cmath>
#include <cstdint>

namespace porebox {
namespace fixed_point {

// Contact forces are summed per body in 64-bit fixed point (quantum 2^-32 N, or N m):
// integer addition is associative, so a body's total does not depend on the order
// Box2D lists its contacts in. That order follows the broad phase's history, which a
// world rebuilt from a checkpoint does not share; with fixed point a resumed run
// integrates the same bits as the uninterrupted one. (OpenMM sums forces the same
// way for deterministic parallel runs.) |F| beyond kFixedLimit is flagged unstable.
constexpr double kFixedScale = 4294967296.0;  // 2^32 per N
constexpr double kFixedLimit = 1e9;           // N; 2^63 / 2^32 = 2.1e9 N is the range of a sum
inline std::int64_t fixed(double f, bool& overflow) {
  if (!(std::fabs(f) < kFixedLimit)) {
    overflow = true;
    return 0;
  }
  return static_cast<std::int64_t>(f * kFixedScale);
}
inline double unfixed(std::int64_t q) { return double(q) / kFixedScale; }

}  // namespace fixed_point
}  // namespace porebox
