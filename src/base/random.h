#pragma once
// Deterministic random numbers: the same seed gives the same specimen on every
// machine and standard library (std::uniform_real_distribution is not specified
// bit for bit, so we map the 64-bit engine output ourselves).
#include <cstdint>
#include <random>

namespace porebox {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1): the top 53 bits of one engine draw.
  double uniform() { return double(engine_() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace porebox
