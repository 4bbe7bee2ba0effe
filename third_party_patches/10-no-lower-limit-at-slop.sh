#!/bin/sh
# 10-no-lower-limit-at-slop: the velocity solve of a distance joint skips its lower
# limit when the minimum length is at the floor Box2D clamps it to (b2_linearSlop,
# 5 um after patch 02), i.e. when the joint was made with no minimum length.
# Such a limit can only act when the bodies close faster than
# (length - slop) / dt in one step (500 m/s for porebox's beads 1 mm apart at
# dt = 2e-6 s); below that its impulse stays 0 and the block changes nothing, so
# skipping it is exact there. porebox's membrane links are tension-only (approach is
# the bead contacts' business): the block was 40% of the links' velocity solve, which
# is 14% of a dry step (perf). The position solve keeps the limit.
# Usage: 10-no-lower-limit-at-slop.sh BOX2D_SOURCE_DIR
set -eu
f=$1/src/dynamics/b2_distance_joint.cpp
perl -0pi -e 's|\t\t// lower\n\t\t\{\n|\t\t// lower (porebox patch 10: none when the minimum length is at the slop)\n\t\tif (m_minLength > b2_linearSlop)\n\t\t{\n| or die "10: no lower-limit block\n"' "$f"
grep -q 'porebox patch 10' "$f"
