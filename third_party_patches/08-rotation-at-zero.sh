#!/bin/sh
# 08-rotation-at-zero: b2Rot(angle) and b2Rot::Set(angle) skip sin and cos when the
# angle is exactly 0 (s = 0, c = 1, the values sin and cos give there).
# porebox integrates the disks' rotation itself (a circle centred on its body does not
# depend on it) and creates them with fixed rotation, so every Box2D angle stays 0;
# Box2D still builds a b2Rot from it twice per body per step (transform and swept
# AABB) and twice per distance joint per solver pass: ~5400 libm sincos calls a step
# on the 1228-grain specimen, 12% of the step (perf).
# The sin/cos branch calls an out-of-line function (b2_math.cpp): with both inline,
# GCC evaluates sincos unconditionally and selects the result, so nothing is saved.
# Applied after 01 (which turns the float calls into sin and cos).
# Usage: 08-rotation-at-zero.sh BOX2D_SOURCE_DIR
set -eu
f=$1/include/box2d/b2_math.h
cpp=$1/src/common/b2_math.cpp
perl -0pi -e '
  s|(explicit b2Rot\(double angle\)\n\t\{\n)\t\t/// TODO_ERIN optimize\n\t\ts = sin\(angle\);\n\t\tc = cos\(angle\);\n|$1\t\tSet(angle); // porebox patch 08\n| or die "08: no b2Rot(double) constructor\n";
  s|(void Set\(double angle\)\n\t\{\n)\t\t/// TODO_ERIN optimize\n\t\ts = sin\(angle\);\n\t\tc = cos\(angle\);\n\t\}\n|$1\t\tif (angle == 0.0) // porebox patch 08: fixed-rotation bodies\n\t\t{\n\t\t\ts = 0.0;\n\t\t\tc = 1.0;\n\t\t}\n\t\telse\n\t\t{\n\t\t\tSetTurned(angle);\n\t\t}\n\t}\n\n\t/// porebox patch 08: sin and cos, out of line (b2_math.cpp).\n\tvoid SetTurned(double angle);\n| or die "08: no b2Rot::Set\n";
' "$f"
cat >> "$cpp" <<'EOC'

// porebox patch 08: see b2Rot::Set.
void b2Rot::SetTurned(double angle)
{
	s = sin(angle);
	c = cos(angle);
}
EOC
[ "$(grep -c 'porebox patch 08' "$f")" = 3 ]
