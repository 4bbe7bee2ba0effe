#!/bin/sh
# 05-one-island: b2World::Solve gathers every awake island into one b2Island and
# solves it once per step, instead of once per island.
# With the rigid contact response disabled (porebox's springs act as forces) every
# grain is an island of its own, so stock Box2D set up and solved ~1500 islands a
# step (contact solver construction, stack allocations, profile bookkeeping): 33%
# of a 1228-grain step after patch 04 (perf). Islands are independent, so solving
# them together is the same integration and the same joint solve (the membrane's
# links still form their own chain of constraints); only sleeping, which porebox
# turns off, was per island.
# Usage: 05-one-island.sh BOX2D_SOURCE_DIR
set -eu
f=$1/src/dynamics/b2_world.cpp
perl -0pi -e '
  s/(\t\t\/\/ Reset island and stack\.\n)\t\tisland\.Clear\(\);\n/$1/ or die "05: no island.Clear in the seed loop\n";
  s/(\tb2Body\*\* stack = \(b2Body\*\*\)m_stackAllocator\.Allocate\(stackSize \* sizeof\(b2Body\*\)\);\n)/$1\t\/\/ porebox patch 05: every awake island is gathered into one, solved once below.\n\tisland.Clear();\n/ or die "05: no stack allocation\n";
  s/\n\t\tb2Profile profile;\n\t\tisland\.Solve\(&profile, step, m_gravity, m_allowSleep\);\n(.*?)\n\t}\n\n\tm_stackAllocator\.Free\(stack\);/\n\t}\n\n\t{\n\t\tb2Profile profile;\n\t\tisland.Solve(&profile, step, m_gravity, m_allowSleep);\n$1\n\t}\n\n\tm_stackAllocator.Free(stack);/s or die "05: no island solve\n";
' "$f"
grep -q 'porebox patch 05' "$f"
