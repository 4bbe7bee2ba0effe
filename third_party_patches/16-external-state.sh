#!/bin/sh
# 16-external-state: a body can keep its applied force, and a copy of its position and
# velocity, in the application's own arrays. b2Body::SetExternalState(force, mirror):
# the island adds *force to m_force when it integrates the body's velocity (a dynamic
# body only, as ApplyForce), and writes the solved position (m_xf.p, what GetPosition
# returns) and linear velocity into mirror[0..3] (x, y, vx, vy) when it copies them
# back into the body, while the body's record is in cache anyway.
# porebox keeps its body state (positions, velocities, forces) contiguous: it wrote
# each force into the 300-byte b2Body before the step (ApplyForceToCenter: two cache
# lines) and read each position and velocity back after it, two more passes over the
# bodies that missed the caches on a large specimen (15% of the step at 183k bodies,
# perf). With both pointers null (the default) nothing changes; with them, a force
# applied once from zero (0 + f) and read back from the mirror is bit for bit the same.
# Usage: 16-external-state.sh BOX2D_SOURCE_DIR
set -eu
dir=$1
body_h=$dir/include/box2d/b2_body.h
island_cpp=$dir/src/dynamics/b2_island.cpp

perl -0pi -e 's|(\tvoid ResetProxyBox\(\) \{ m_flags &= ~e_proxyBoxFlag; \}\n)|$1\n\t/// porebox patch 16: the island adds *force to the applied force of this (dynamic)\n\t/// body, and writes its position and linear velocity into mirror[0..3] after solving.\n\t/// Either may be null (the default: neither). The pointers must stay valid.\n\tvoid SetExternalState(const b2Vec2* force, double* mirror) { m_externalForce = force; m_mirror = mirror; }\n|' "$body_h"
perl -0pi -e 's|(\tb2Vec2 m_force;\n\tdouble m_torque;\n)|$1\tconst b2Vec2* m_externalForce = nullptr; // porebox patch 16\n\tdouble* m_mirror = nullptr;\n|' "$body_h"
perl -0pi -e 's|\t\t\tv \+= h \* b->m_invMass \* \(b->m_gravityScale \* b->m_mass \* gravity \+ b->m_force\);\n|\t\t\tb2Vec2 force = b->m_force;\n\t\t\tif (b->m_externalForce) // porebox patch 16\n\t\t\t{\n\t\t\t\tforce += *b->m_externalForce;\n\t\t\t}\n\t\t\tv += h * b->m_invMass * (b->m_gravityScale * b->m_mass * gravity + force);\n|' "$island_cpp"
mirror='\t\tif (body->m_mirror) // porebox patch 16\n\t\t{\n\t\t\tbody->m_mirror[0] = body->m_xf.p.x;\n\t\t\tbody->m_mirror[1] = body->m_xf.p.y;\n\t\t\tbody->m_mirror[2] = body->m_linearVelocity.x;\n\t\t\tbody->m_mirror[3] = body->m_linearVelocity.y;\n\t\t}\n'
perl -0pi -e "s|(\t\tbody->SynchronizeTransform\(\);\n)(\t\tif \(m_fusedSync\))|\$1$mirror\$2|" "$island_cpp"
perl -0pi -e "s|(\t\tbody->m_angularVelocity = w;\n\t\tbody->SynchronizeTransform\(\);\n)|\$1$mirror|" "$island_cpp"

grep -q 'void SetExternalState(const b2Vec2\* force, double\* mirror)' "$body_h"
grep -q 'const b2Vec2\* m_externalForce = nullptr; // porebox patch 16' "$body_h"
[ "$(grep -c 'porebox patch 16' "$island_cpp")" = 3 ]
