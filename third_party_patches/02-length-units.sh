#!/bin/sh
# 02-length-units: Box2D's length tolerances sized for millimetre grains, SI kept.
# porebox works in metres, so a 4.6 mm grain is 0.0046 world units. Stock Box2D
# fattens every broad-phase box by b2_aabbExtension = 0.1 m: with that margin every
# grain of a 0.1 m specimen pairs with every other. Setting b2_lengthUnitsPerMeter
# to 0.001 scales every length tolerance by 1/1000, as if a millimetre were
# Box2D's "metre": AABB margin 0.1 mm (2% of a grain), linear slop 5 um, polygon
# skin 10 um, max translation 2 mm per step (1000 m/s at dt = 2e-6 s).
# Usage: 02-length-units.sh BOX2D_SOURCE_DIR
set -eu
f=$1/include/box2d/b2_settings.h
perl -pi -e 's/^#define b2_lengthUnitsPerMeter .*$/#define b2_lengthUnitsPerMeter 0.001/' "$f"
grep -q '^#define b2_lengthUnitsPerMeter 0.001$' "$f"
