#!/bin/sh
# 17-unconstrained-in-one-pass: in an island with no contacts solved (proximity mode,
# patch 07) and the write-back fused (patch 14, no sleeping), a body with no joint has
# nothing to wait for after its velocity is integrated: b2Island::Solve integrates its
# position and copies it back (with patch 14's broad-phase sync and force clearing, and
# patch 16's mirror) right there, in the first loop, while its record is in cache.
# The position integration and the copy back then run over the bodies with joints
# only (their island indices listed in the first loop). Same arithmetic for every body
# (the velocity and rotation clamps included), so every position and velocity is bit
# for bit the same; only the order of the broad-phase moves changes (unconstrained
# bodies first), which orders new contacts differently, never a force in porebox (its
# sums are in fixed point, src/dem_world.cpp).
# A grain is then read and written once a step instead of twice: the second pass over
# the 300-byte bodies missed the caches on a large specimen (b2Island::Solve 28% of
# the step at 183k bodies, perf; 80% of porebox's bodies are grains without joints).
# Usage: 17-unconstrained-in-one-pass.sh BOX2D_SOURCE_DIR
set -eu
dir=$1
island_h=$dir/src/dynamics/b2_island.h
island_cpp=$dir/src/dynamics/b2_island.cpp

perl -0pi -e 's|(\tbool m_fusedSync = false;[^\n]*\n)|$1\tint32* m_constrained;          // porebox patch 17: island indices of the bodies with joints\n\tint32 m_constrainedCount = 0;\n|' "$island_h"
perl -0pi -e 's|(\tm_positions = \(b2Position\*\)m_allocator->Allocate\(m_bodyCapacity \* sizeof\(b2Position\)\);\n)|$1\tm_constrained = (int32*)m_allocator->Allocate(((m_bodyCapacity + 1) / 2) * 2 * sizeof(int32)); // porebox patch 17: a multiple of 8 bytes, so the stack allocator keeps later blocks aligned\n|' "$island_cpp"
perl -0pi -e 's|(\t// Warning: the order should reverse the constructor order.\n)|$1\tm_allocator->Free(m_constrained); // porebox patch 17\n|' "$island_cpp"

# The first loop: split when nothing but joints is solved.
perl -0pi -e 's|(\tdouble h = step.dt;\n\n\t// Integrate velocities and apply damping. Initialize the body state.\n)|\tdouble h = step.dt;\n\tconst bool split = m_fusedSync \&\& m_contactCount == 0; // porebox patch 17\n\tm_constrainedCount = 0;\n\n\t// Integrate velocities and apply damping. Initialize the body state.\n|' "$island_cpp"
perl -0pi -e 's{(\t\t\tw \*= 1.0 / \(1.0 \+ h \* b->m_angularDamping\);\n\t\t\}\n)(\n\t\tm_positions\[i\].c = c;\n\t\tm_positions\[i\].a = a;\n\t\tm_velocities\[i\].v = v;\n\t\tm_velocities\[i\].w = w;\n\t\}\n)}{$1\n\t\tif (split \&\& b->m_jointList != nullptr) // porebox patch 17\n\t\t{\n\t\t\tm_constrained[m_constrainedCount++] = i;\n\t\t}\n\t\telse if (split)\n\t\t{\n\t\t\t// No constraint acts on it: the position loop and the copy back, now.\n\t\t\tb2Vec2 translation = h * v;\n\t\t\tif (b2Dot(translation, translation) > b2_maxTranslationSquared)\n\t\t\t{\n\t\t\t\tdouble ratio = b2_maxTranslation / translation.Length();\n\t\t\t\tv *= ratio;\n\t\t\t}\n\n\t\t\tdouble rotation = h * w;\n\t\t\tif (rotation * rotation > b2_maxRotationSquared)\n\t\t\t{\n\t\t\t\tdouble ratio = b2_maxRotation / b2Abs(rotation);\n\t\t\t\tw *= ratio;\n\t\t\t}\n\n\t\t\tc += h * v;\n\t\t\ta += h * w;\n\n\t\t\tb->m_sweep.c = c;\n\t\t\tb->m_sweep.a = a;\n\t\t\tb->m_linearVelocity = v;\n\t\t\tb->m_angularVelocity = w;\n\t\t\tb->SynchronizeTransform();\n\t\t\tif (b->m_mirror) // porebox patch 16\n\t\t\t{\n\t\t\t\tb->m_mirror[0] = b->m_xf.p.x;\n\t\t\t\tb->m_mirror[1] = b->m_xf.p.y;\n\t\t\t\tb->m_mirror[2] = b->m_linearVelocity.x;\n\t\t\t\tb->m_mirror[3] = b->m_linearVelocity.y;\n\t\t\t}\n\t\t\tb->SynchronizeProximity(); // the sync and clear of patch 14 (a static body here has a joint)\n\t\t\tif (m_fusedClear)\n\t\t\t{\n\t\t\t\tb->m_force.SetZero();\n\t\t\t\tb->m_torque = 0.0;\n\t\t\t}\n\t\t}\n$2}s' "$island_cpp"
# The position loop and the copy back: the constrained bodies only, when split.
perl -0pi -e 's|(\t// Integrate positions\n)\tfor \(int32 i = 0; i < m_bodyCount; \+\+i\)\n\t\{\n|$1\tfor (int32 k = 0; k < (split ? m_constrainedCount : m_bodyCount); ++k) // porebox patch 17\n\t{\n\t\tconst int32 i = split ? m_constrained[k] : k;\n|' "$island_cpp"
perl -0pi -e 's|(\t// Copy state buffers back to the bodies\n)\tfor \(int32 i = 0; i < m_bodyCount; \+\+i\)\n\t\{\n|$1\tfor (int32 k = 0; k < (split ? m_constrainedCount : m_bodyCount); ++k) // porebox patch 17\n\t{\n\t\tconst int32 i = split ? m_constrained[k] : k;\n|' "$island_cpp"

grep -q 'int32\* m_constrained;' "$island_h"
[ "$(grep -c 'porebox patch 17' "$island_cpp")" = 6 ]
grep -q 'No constraint acts on it' "$island_cpp"
