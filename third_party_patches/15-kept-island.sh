#!/bin/sh
# 15-kept-island: SolveProximity (patch 09) keeps the island it gathered, and the next
# step reuses it instead of walking the body list again, for as long as nothing can
# change who is in it: no body or joint created or destroyed, no body's type or
# enabled state changed, no body put to sleep (SetAwake(false)), sleeping not allowed,
# no stock Solve or time-of-impact pass in between (they rewrite the island indices
# and flags), and at the last gather every non-static body was in the island (none
# asleep or disabled, whose forces the gather would have cleared). The island is then
# the same bodies and joints in the same order as the walk would give, with the same
# island indices, so every result is bit for bit the same.
# On 183k bodies the walk was 15% of the step (perf): two cache misses per 300-byte
# body (its flags and its m_next pointer, a dependent load), every step.
# Usage: 15-kept-island.sh BOX2D_SOURCE_DIR
set -eu
dir=$1
world_h=$dir/include/box2d/b2_world.h
world_cpp=$dir/src/dynamics/b2_world.cpp
body_h=$dir/include/box2d/b2_body.h
body_cpp=$dir/src/dynamics/b2_body.cpp

perl -0pi -e 's|(\tbool m_forcesCleared; // porebox patch 09[^\n]*\n)|$1\t// porebox patch 15: the island SolveProximity gathered, kept while m_keptIsland\n\tb2Body** m_keptBodies;\n\tb2Joint** m_keptJoints;\n\tint32 m_keptBodyCount, m_keptJointCount, m_keptBodyCapacity, m_keptJointCapacity;\n\tbool m_keptIsland;\n|' "$world_h"
perl -0pi -e 's|(\tm_forcesCleared = false;\n)|$1\tm_keptBodies = nullptr; // porebox patch 15\n\tm_keptJoints = nullptr;\n\tm_keptBodyCount = m_keptJointCount = m_keptBodyCapacity = m_keptJointCapacity = 0;\n\tm_keptIsland = false;\n|' "$world_cpp"
perl -0pi -e 's|(b2World::~b2World\(\)\n\{\n)|$1\tb2Free(m_keptBodies); // porebox patch 15\n\tb2Free(m_keptJoints);\n|' "$world_cpp"
for f in 'b2Body\* b2World::CreateBody\(const b2BodyDef\* def\)' 'void b2World::DestroyBody\(b2Body\* b\)' \
         'b2Joint\* b2World::CreateJoint\(const b2JointDef\* def\)' 'void b2World::DestroyJoint\(b2Joint\* j\)' \
         'void b2World::SolveTOI\(const b2TimeStep& step\)'; do
  perl -0pi -e "s|(\n$f\n\\{\n)|\$1\tm_keptIsland = false; // porebox patch 15\n|" "$world_cpp"
done
perl -0pi -e 's|(\t\tSolveProximity\(step\);\n\t\treturn;\n\t\}\n)|$1\tm_keptIsland = false; // porebox patch 15\n|' "$world_cpp"
for f in 'void b2Body::SetType\(b2BodyType type\)' 'void b2Body::SetEnabled\(bool flag\)'; do
  perl -0pi -e "s|(\n$f\n\\{\n)|\$1\tm_world->m_keptIsland = false; // porebox patch 15\n|" "$body_cpp"
done
# SetAwake is inline in the header, where b2World is incomplete: it calls out.
perl -0pi -e 's|(\tfriend class b2World;\n)|\tvoid ForgetKeptIsland(); // porebox patch 15\n\n$1|' "$body_h"
perl -0pi -e 's|(\telse\n\t\{\n\t\tm_flags &= ~e_awakeFlag;\n)|$1\t\tForgetKeptIsland(); // porebox patch 15\n|' "$body_h"
cat >> "$body_cpp" <<'EOC'

// porebox patch 15: a body put to sleep leaves the kept island.
void b2Body::ForgetKeptIsland()
{
	m_world->m_keptIsland = false;
}
EOC

# SolveProximity: the walks only when nothing is kept, and what they found kept.
perl -0pi -e 's|(\tb2Island island\(m_bodyCount, 0, m_jointCount, &m_stackAllocator, m_contactManager.m_contactListener\);\n\n)(\tfor \(b2Body\* b = m_bodyList; b; b = b->m_next\)\n.*?\n\t\tisland.Add\(j\);\n\t\}\n)|$1\tif (m_keptIsland \&\& m_allowSleep == false) // porebox patch 15\n\t{\n\t\tif (m_keptBodyCount > 0) memcpy(island.m_bodies, m_keptBodies, m_keptBodyCount * sizeof(b2Body*));\n\t\tif (m_keptJointCount > 0) memcpy(island.m_joints, m_keptJoints, m_keptJointCount * sizeof(b2Joint*));\n\t\tisland.m_bodyCount = m_keptBodyCount;\n\t\tisland.m_jointCount = m_keptJointCount;\n\t}\n\telse\n\t{\n\tbool everyBody = true; // porebox patch 15: no non-static body left out\n$2\tif (everyBody \&\& m_allowSleep == false)\n\t{\n\t\tif (m_keptBodyCapacity < island.m_bodyCount)\n\t\t{\n\t\t\tb2Free(m_keptBodies);\n\t\t\tm_keptBodyCapacity = island.m_bodyCount;\n\t\t\tm_keptBodies = (b2Body**)b2Alloc(m_keptBodyCapacity * sizeof(b2Body*));\n\t\t}\n\t\tif (m_keptJointCapacity < island.m_jointCount)\n\t\t{\n\t\t\tb2Free(m_keptJoints);\n\t\t\tm_keptJointCapacity = island.m_jointCount;\n\t\t\tm_keptJoints = (b2Joint**)b2Alloc(m_keptJointCapacity * sizeof(b2Joint*));\n\t\t}\n\t\tif (island.m_bodyCount > 0) memcpy(m_keptBodies, island.m_bodies, island.m_bodyCount * sizeof(b2Body*));\n\t\tif (island.m_jointCount > 0) memcpy(m_keptJoints, island.m_joints, island.m_jointCount * sizeof(b2Joint*));\n\t\tm_keptBodyCount = island.m_bodyCount;\n\t\tm_keptJointCount = island.m_jointCount;\n\t\tm_keptIsland = true;\n\t}\n\t}\n|s' "$world_cpp"
perl -0pi -e 's{(\t\tif \(b->IsAwake\(\) == false \|\| b->IsEnabled\(\) == false \|\| b->GetType\(\) == b2_staticBody\)\n\t\t\{\n)}{$1\t\t\teveryBody = everyBody && b->GetType() == b2_staticBody; // porebox patch 15\n}' "$world_cpp"

grep -q 'bool m_keptIsland;' "$world_h"
grep -q 'void ForgetKeptIsland(); // porebox patch 15' "$body_h"
grep -q 'ForgetKeptIsland(); // porebox patch 15' "$body_h"
[ "$(grep -c 'porebox patch 15' "$world_cpp")" = 11 ]
[ "$(grep -c 'porebox patch 15' "$body_cpp")" = 3 ]
grep -q 'if (m_keptIsland && m_allowSleep == false) // porebox patch 15' "$world_cpp"
grep -q 'if (m_keptJointCount > 0) memcpy' "$world_cpp"
grep -q 'everyBody = everyBody && b->GetType() == b2_staticBody; // porebox patch 15' "$world_cpp"
