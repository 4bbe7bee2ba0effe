#!/bin/sh
# 09-proximity-island: with contacts as proximity records (patch 07) nothing but joints
# ties bodies together, so b2World::Solve gathers its one island (patch 05) in one pass
# over the body list and one over the joint list instead of clearing every flag and
# searching the constraint graph, syncs the fixtures of the island's bodies in island
# order, and clears their forces there (Step then skips its own ClearForces walk).
# The island holds the same bodies and joints as the search would (every awake,
# enabled, non-static body; every joint between enabled bodies with one of them in it,
# the joint's other body joining as the search adds it); only the order of the joints,
# and so of the Gauss-Seidel passes over them, follows the joint list.
# On 183k bodies the list walks were a third of the step (perf): a body is a 300-byte
# object in a linked list, and every walk misses the caches.
# Stock behaviour is unchanged while contacts are evaluated (the default).
# Usage: 09-proximity-island.sh BOX2D_SOURCE_DIR
set -eu
dir=$1
world_h=$dir/include/box2d/b2_world.h
world_cpp=$dir/src/dynamics/b2_world.cpp
perl -0pi -e 's|(\tvoid Solve\(const b2TimeStep& step\);\n)|$1\tvoid SolveProximity(const b2TimeStep& step); // porebox patch 09\n|' "$world_h"
perl -0pi -e 's|(\tbool m_clearForces;\n)|$1\tbool m_forcesCleared; // porebox patch 09: SolveProximity cleared them this step\n|' "$world_h"
perl -0pi -e 's|(\tm_clearForces = true;\n)|$1\tm_forcesCleared = false;\n|' "$world_cpp"
perl -0pi -e 's|(void b2World::Solve\(const b2TimeStep& step\)\n\{\n)|$1\tif (m_contactManager.m_evaluateContacts == false) // porebox patch 09\n\t{\n\t\tSolveProximity(step);\n\t\treturn;\n\t}\n\n|' "$world_cpp"
perl -0pi -e 's|\tif \(m_clearForces\)\n\t\{\n\t\tClearForces\(\);\n\t\}\n|\tif (m_clearForces && m_forcesCleared == false) // porebox patch 09\n\t{\n\t\tClearForces();\n\t}\n\tm_forcesCleared = false;\n|' "$world_cpp"
cat >> "$world_cpp" <<'EOC'

// porebox patch 09: the island of a world whose contacts are proximity records.
void b2World::SolveProximity(const b2TimeStep& step)
{
	b2Island island(m_bodyCount, 0, m_jointCount, &m_stackAllocator, m_contactManager.m_contactListener);

	for (b2Body* b = m_bodyList; b; b = b->m_next)
	{
		b->m_flags &= ~b2Body::e_islandFlag;
		if (b->IsAwake() == false || b->IsEnabled() == false || b->GetType() == b2_staticBody)
		{
			if (m_clearForces)
			{
				b->m_force.SetZero();
				b->m_torque = 0.0;
			}
			continue;
		}
		b->m_flags |= b2Body::e_islandFlag;
		island.Add(b);
	}

	for (b2Joint* j = m_jointList; j; j = j->m_next)
	{
		j->m_islandFlag = false;
		b2Body* bodies[2] = {j->m_bodyA, j->m_bodyB};
		if (bodies[0]->IsEnabled() == false || bodies[1]->IsEnabled() == false)
		{
			continue;
		}
		if (((bodies[0]->m_flags | bodies[1]->m_flags) & b2Body::e_islandFlag) == 0)
		{
			continue;
		}
		for (int32 k = 0; k < 2; ++k)
		{
			b2Body* b = bodies[k];
			if ((b->m_flags & b2Body::e_islandFlag) == 0)
			{
				// A static body, or a sleeping one the search would wake.
				b->m_flags |= b2Body::e_islandFlag;
				if (b->GetType() != b2_staticBody)
				{
					b->m_flags |= b2Body::e_awakeFlag;
				}
				island.Add(b);
			}
		}
		j->m_islandFlag = true;
		island.Add(j);
	}

	b2Profile profile;
	island.Solve(&profile, step, m_gravity, m_allowSleep);

	for (int32 i = 0; i < island.m_bodyCount; ++i)
	{
		b2Body* b = island.m_bodies[i];
		if (b->GetType() == b2_staticBody)
		{
			b->m_flags &= ~b2Body::e_islandFlag;
			continue;
		}
		b->SynchronizeFixtures();
		if (m_clearForces)
		{
			b->m_force.SetZero();
			b->m_torque = 0.0;
		}
	}
	m_forcesCleared = m_clearForces;

	m_contactManager.FindNewContacts();
}
EOC
grep -q 'SolveProximity(const b2TimeStep& step); // porebox patch 09' "$world_h"
grep -q 'bool m_forcesCleared;' "$world_h"
grep -q 'm_forcesCleared = false;' "$world_cpp"
[ "$(grep -c 'porebox patch 09' "$world_cpp")" = 3 ]
