// What a record costs when the other core wrote it last: the bound on porebox's phases
// on two threads at paper scale. Each pass updates HotState records (engine/bodies.h,
// one 64-byte line each) as the translation does: read, integrate, write. Four ways,
// N records (default 1528, test 1's bodies), ns per record and thread:
//   one thread alone;  two threads, each on records of its own;  two threads on the two
//   halves of one array, each keeping its half from pass to pass (a spin barrier
//   between passes, as the step's passes have);  the same with the halves swapped each
//   pass, so every record was last written by the other core (as when one core's pass
//   writes what the other's pass reads next).
// Usage: bench_cross_core [N] [PASSES]
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

#include "engine/bodies.h"

using porebox::HotState;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A translation step on records [begin, end): the loads and stores of the damping pass.
void translate(HotState* s, std::size_t begin, std::size_t end) {
  constexpr double h = 1e-6;
  for (std::size_t i = begin; i < end; ++i) {
    HotState& b = s[i];
    const double fx = -1e3 * b.x + b.vy, fy = -1e3 * b.y - b.vx;
    b.vx += h * fx / b.mass;
    b.vy += h * fy / b.mass;
    b.x += h * b.vx;
    b.y += h * b.vy;
    b.angle += h * b.w;
  }
}

std::vector<HotState> records(std::size_t n) {
  HotState one;
  one.x = one.y = 1e-3;
  one.mass = 1e-3;
  one.radius = 1e-3;
  return std::vector<HotState>(n, one);
}

// Two threads, `passes` passes over the halves of one array with a barrier after each;
// `swap`: thread t takes half (t + pass) % 2, else half t throughout.
double halves(std::size_t n, int passes, bool swap) {
  std::vector<HotState> s = records(n);
  std::atomic<int> arrived{0};
  auto work = [&](int me) {
    for (int p = 0; p < passes; ++p) {
      const std::size_t half = swap ? std::size_t((me + p) % 2) : std::size_t(me);
      translate(s.data(), half * n / 2, (half + 1) * n / 2);
      arrived.fetch_add(1, std::memory_order_acq_rel);
      while (arrived.load(std::memory_order_acquire) < 2 * (p + 1)) {}
    }
  };
  const Clock::time_point t0 = Clock::now();
  std::thread other(work, 1);
  work(0);
  other.join();
  return 1e9 * seconds_since(t0) / (double(n / 2) * passes);
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::size_t(std::atol(argv[1])) : 1528;
  const int passes = argc > 2 ? std::atoi(argv[2]) : 20000;
  if (n < 2 || passes < 1) {
    std::fprintf(stderr, "usage: bench_cross_core [N >= 2] [PASSES >= 1]\n");
    return 2;
  }
  std::vector<HotState> a = records(n), b = records(n);
  Clock::time_point t0 = Clock::now();
  for (int p = 0; p < passes; ++p) translate(a.data(), 0, n);
  const double one = 1e9 * seconds_since(t0) / (double(n) * passes);
  t0 = Clock::now();
  std::thread other([&] {
    for (int p = 0; p < passes; ++p) translate(b.data(), 0, n);
  });
  for (int p = 0; p < passes; ++p) translate(a.data(), 0, n);
  other.join();
  const double two = 1e9 * seconds_since(t0) / (double(n) * passes);
  const double kept = halves(n, passes, false), swapped = halves(n, passes, true);
  std::printf(
      "cross_core records=%zu passes=%d one_thread=%.2f two_private=%.2f halves_kept=%.2f halves_swapped=%.2f\n", n,
      passes, one, two, kept, swapped);
  std::printf("cross_core_ns_per_record_written_by_the_other_core=%.2f\n", swapped - kept);
  return 0;
}
