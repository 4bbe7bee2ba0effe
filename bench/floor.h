#pragma once
// The step's floor (issue 50, bench_dem's `floor` case): the contact law on the pairs of
// Box2D's proximity list and the damping-and-integration of the same bodies, done the
// plainest way that still computes what porebox's phases compute (the forces, and the
// neighbours' velocities that the shear's damping is relative to): flat arrays in
// structure-of-arrays order, sums in doubles (no fixed point), no Box2D (so no membrane
// links and no broad phase), one thread. ns per particle-step of each, the fastest of
// the repeats.
#include <functional>

#include "specimen/assembly.h"

namespace porebox {

struct FloorTimes {
  double contact_ns = 0;      // the contact law on every pair, per particle-step
  double integration_ns = 0;  // local damping and symplectic Euler, per particle-step
  // The contact law with porebox's choices added one by one (floor.cpp: rungs):
  double records_ns = 0;  // + bodies from 64-byte records
  double fixed_ns = 0;    // + sums in fixed point with the neighbours' velocities and counts
  double pairs_ns = 0;    // + pairs as records with their history, from the end, the law by kinds
};

// `a` as built for the case (its pairs found: one step taken); alpha the local damping;
// advance() steps `a` as porebox's own case does. Each step the floor's passes run on a
// copy of the bodies' state as porebox has them then (each pass keeping its own
// histories): porebox's trajectory, held together by its membrane, which the floor
// alone has not (run on their own, the floor's bodies fly apart and its pairs part).
FloorTimes measure_floor(const Assembly& a, double alpha, double dt, int steps, int repeats,
                         const std::function<void()>& advance);

}  // namespace porebox
