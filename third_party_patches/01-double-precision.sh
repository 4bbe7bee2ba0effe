#!/bin/sh
# 01-double-precision: make Box2D 2.4.1 compute in double throughout.
# Every `float` in the library (b2Vec2, b2Rot, b2Transform, b2Sweep, the solvers)
# becomes `double`; float literals (0.5f), float math calls (sqrtf, sinf, ...) and
# FLT_ limits follow. Why: a disk at x = 0.1 m moving 2 nm per step (1 mm/s,
# dt = 2e-6 s) does not move at all in float, whose spacing at 0.1 m is 7.5 nm.
# Usage: 01-double-precision.sh BOX2D_SOURCE_DIR
set -eu
dir=$1
find "$dir/include/box2d" "$dir/src" -name '*.h' -o -name '*.cpp' | while read -r f; do
  perl -pi -e '
    s/\bfloat\b(?!\.h)/double/g;
    s/\b(\d+\.\d*(?:[eE][-+]?\d+)?|\d+[eE][-+]?\d+)f\b/$1/g;
    s/\b(sqrt|atan2|sin|cos|exp|floor)f\(/$1(/g;
    s/\bFLT_MAX\b/DBL_MAX/g;
    s/\bFLT_EPSILON\b/DBL_EPSILON/g;
  ' "$f"
done
# A marker our code checks at compile time (src/engine/box2d_build.h).
perl -pi -e 's|^(#define B2_SETTINGS_H)$|$1\n/// porebox patch double-precision: Box2D is built in double precision.\n#define B2_POREBOX_DOUBLE 1|' \
  "$dir/include/box2d/b2_settings.h"
grep -q B2_POREBOX_DOUBLE "$dir/include/box2d/b2_settings.h"
