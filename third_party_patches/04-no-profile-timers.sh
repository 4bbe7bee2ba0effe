#!/bin/sh
# 04-no-profile-timers: Box2D's profiling timers compiled out.
# b2World::Step and every b2Island::Solve read the clock several times per call
# (gettimeofday) to fill b2Profile. With the rigid contact response disabled every
# body is an island of its own, so a 1228-grain step read the clock thousands of
# times: measured 35% of the run time (perf, 1228 grains, generation stage).
# b2Timer becomes a no-op and b2World::GetProfile() reports zeros; porebox times
# its phases itself.
# Usage: 04-no-profile-timers.sh BOX2D_SOURCE_DIR
set -eu
f=$1/src/common/b2_timer.cpp
grep -q 'b2Timer::GetMilliseconds' "$f"
cat > "$f" <<'EOT'
// MIT License, Copyright (c) 2019 Erin Catto (see LICENSE).
// porebox patch 04: profiling timers compiled out (third_party_patches/README.md).

#include "box2d/b2_timer.h"

#if defined(_WIN32)
double b2Timer::s_invFrequency = 0.0;
#endif

b2Timer::b2Timer() {}

void b2Timer::Reset() {}

double b2Timer::GetMilliseconds() const
{
	return 0.0;
}
EOT
