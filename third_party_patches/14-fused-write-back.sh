#!/bin/sh
# 14-fused-write-back: in proximity mode without sleeping, b2Island::Solve's loop that
# copies the solved positions and velocities back into the bodies also does what
# SolveProximity (patch 09) did in a loop of its own right after: the broad-phase sync
# (patch 11's kept box) and clearing the forces, body by body in the same island order,
# so the broad phase sees the same moves in the same order. One pass over the bodies
# (300-byte records, out of cache on a large specimen) instead of two.
# With sleeping allowed the island decides on sleep after the copy, before the sync,
# so the separate loop stays (stock order).
# Usage: 14-fused-write-back.sh BOX2D_SOURCE_DIR
set -eu
dir=$1
island_h=$dir/src/dynamics/b2_island.h
island_cpp=$dir/src/dynamics/b2_island.cpp
world_cpp=$dir/src/dynamics/b2_world.cpp

perl -0pi -e 's|(\tint32 m_jointCapacity;\n)|$1\tbool m_fusedSync = false;    // porebox patch 14: sync fixtures in the copy back\n\tbool m_fusedClear = false;   // porebox patch 14: and clear the forces there\n|' "$island_h"
perl -0pi -e 's|(\t\tbody->m_angularVelocity = m_velocities\[i\].w;\n\t\tbody->SynchronizeTransform\(\);\n)|$1\t\tif (m_fusedSync) // porebox patch 14\n\t\t{\n\t\t\tif (body->GetType() == b2_staticBody)\n\t\t\t{\n\t\t\t\tbody->m_flags \&= ~b2Body::e_islandFlag;\n\t\t\t\tcontinue;\n\t\t\t}\n\t\t\tbody->SynchronizeProximity();\n\t\t\tif (m_fusedClear)\n\t\t\t{\n\t\t\t\tbody->m_force.SetZero();\n\t\t\t\tbody->m_torque = 0.0;\n\t\t\t}\n\t\t}\n|' "$island_cpp"
perl -0pi -e 's|(\tb2Profile profile;\n\tisland.Solve\(&profile, step, m_gravity, m_allowSleep\);\n\n)(\tfor \(int32 i = 0; i < island.m_bodyCount; \+\+i\)\n)|\tisland.m_fusedSync = m_allowSleep == false; // porebox patch 14\n\tisland.m_fusedClear = m_clearForces;\n$1\tfor (int32 i = 0; island.m_fusedSync == false \&\& i < island.m_bodyCount; ++i)\n|' "$world_cpp"
grep -q 'bool m_fusedSync = false;' "$island_h"
grep -q 'if (m_fusedSync) // porebox patch 14' "$island_cpp"
grep -q 'island.m_fusedSync = m_allowSleep == false; // porebox patch 14' "$world_cpp"
grep -q 'island.m_fusedSync == false && i < island.m_bodyCount' "$world_cpp"
