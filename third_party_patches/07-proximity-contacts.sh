#!/bin/sh
# 07-proximity-contacts: b2World::SetContactEvaluation(false) turns Box2D's contacts
# into proximity records that the application evaluates itself.
#  - They are still created by the broad phase when two fattened AABBs start to
#    overlap, filtered as before, and destroyed when the AABBs stop overlapping, so
#    their user data (patch 03) lives exactly as long as in stock Box2D.
#  - Step no longer runs Collide (manifolds, warm-start matching, listener calls) on
#    them, and the island search no longer walks their edges: they never touch.
#  - b2World::UpdateProximity(callback) walks them once: it calls
#    callback->Evaluate(contact) for each, and tests the fattened AABBs (destroying
#    the contact if they are apart) only when Evaluate says the shapes do not touch,
#    since shapes that touch have overlapping AABBs.
# porebox evaluates every pair with its own spring law; before this patch Box2D built
# each manifold and porebox disabled the contact in PreSolve, every step, and the
# contact list was walked twice. Default (true) is stock behaviour.
# Usage: 07-proximity-contacts.sh BOX2D_SOURCE_DIR
set -eu
dir=$1
cb_h=$dir/include/box2d/b2_world_callbacks.h
cm_h=$dir/include/box2d/b2_contact_manager.h
cm_cpp=$dir/src/dynamics/b2_contact_manager.cpp
world_h=$dir/include/box2d/b2_world.h
world_cpp=$dir/src/dynamics/b2_world.cpp
perl -0pi -e 's|(/// Callback class for AABB queries\.)|/// porebox patch 07: evaluates a contact kept as a proximity record\n/// (b2World::SetContactEvaluation(false)). Return true if the shapes touch; false\n/// lets Box2D test the fattened AABBs and destroy the contact if they are apart.\nclass B2_API b2ProximityCallback\n{\npublic:\n\tvirtual ~b2ProximityCallback() {}\n\tvirtual bool Evaluate(b2Contact* contact) = 0;\n};\n\n$1|' "$cb_h"
perl -0pi -e 's|(class b2ContactFilter;\n)|$1class b2ProximityCallback;\n|' "$cm_h"
perl -0pi -e 's|(\tvoid Collide\(\);\n)|$1\tvoid UpdateProximity(b2ProximityCallback* callback); // porebox patch 07\n|' "$cm_h"
perl -0pi -e 's|(\tb2ContactListener\* m_contactListener;\n)|$1\tbool m_evaluateContacts; // porebox patch 07: false = proximity records only\n|' "$cm_h"
perl -0pi -e 's|(\tm_contactListener = &b2_defaultListener;\n)|$1\tm_evaluateContacts = true;\n|' "$cm_cpp"
perl -0pi -e 's|(void b2ContactManager::Collide\(\)\n\{\n)|$1\tif (m_evaluateContacts == false) // porebox patch 07: see UpdateProximity\n\t{\n\t\treturn;\n\t}\n\n|' "$cm_cpp"
cat >> "$cm_cpp" <<'EOC'

// porebox patch 07: one walk over the proximity records, see b2ProximityCallback.
void b2ContactManager::UpdateProximity(b2ProximityCallback* callback)
{
	b2Contact* c = m_contactList;
	while (c)
	{
		if (c->m_flags & b2Contact::e_filterFlag)
		{
			b2Fixture* fixtureA = c->GetFixtureA();
			b2Fixture* fixtureB = c->GetFixtureB();
			if (fixtureB->GetBody()->ShouldCollide(fixtureA->GetBody()) == false ||
				(m_contactFilter && m_contactFilter->ShouldCollide(fixtureA, fixtureB) == false))
			{
				b2Contact* cNuke = c;
				c = cNuke->GetNext();
				Destroy(cNuke);
				continue;
			}
			c->m_flags &= ~b2Contact::e_filterFlag;
		}

		if (callback->Evaluate(c) == false)
		{
			int32 proxyIdA = c->GetFixtureA()->m_proxies[c->GetChildIndexA()].proxyId;
			int32 proxyIdB = c->GetFixtureB()->m_proxies[c->GetChildIndexB()].proxyId;
			if (m_broadPhase.TestOverlap(proxyIdA, proxyIdB) == false)
			{
				b2Contact* cNuke = c;
				c = cNuke->GetNext();
				Destroy(cNuke);
				continue;
			}
		}
		c = c->GetNext();
	}
}
EOC
perl -0pi -e 's|(\tvoid SetContinuousPhysics\(bool flag\) \{ m_continuousPhysics = flag; \}\n)|$1\n\t/// porebox patch 07: false keeps contacts as proximity records (no manifold, no\n\t/// listener calls, never touching); the application walks them with UpdateProximity.\n\tvoid SetContactEvaluation(bool flag) { m_contactManager.m_evaluateContacts = flag; }\n\tvoid UpdateProximity(b2ProximityCallback* callback)\n\t{\n\t\tb2Assert(IsLocked() == false);\n\t\tif (m_newContacts)\n\t\t{\n\t\t\tm_contactManager.FindNewContacts();\n\t\t\tm_newContacts = false;\n\t\t}\n\t\tm_contactManager.UpdateProximity(callback);\n\t}\n|' "$world_h"
perl -0pi -e 's|(\t// Clear all the island flags\.\n.*?\n)\tfor \(b2Contact\* c = m_contactManager\.m_contactList; c; c = c->m_next\)\n|$1\tfor (b2Contact* c = m_contactManager.m_evaluateContacts ? m_contactManager.m_contactList : nullptr; c; c = c->m_next) // porebox patch 07\n|s' "$world_cpp"
perl -0pi -e 's|\t\t\tfor \(b2ContactEdge\* ce = b->m_contactList; ce; ce = ce->next\)\n|\t\t\tfor (b2ContactEdge* ce = m_contactManager.m_evaluateContacts ? b->m_contactList : nullptr; ce; ce = ce->next) // porebox patch 07\n|' "$world_cpp"
grep -q 'class B2_API b2ProximityCallback' "$cb_h"
grep -q 'class b2ProximityCallback;' "$cm_h"
grep -q 'UpdateProximity(b2ProximityCallback\* callback); // porebox patch 07' "$cm_h"
grep -q 'bool m_evaluateContacts;' "$cm_h"
grep -q 'm_evaluateContacts = true;' "$cm_cpp"
grep -q 'if (m_evaluateContacts == false)' "$cm_cpp"
grep -q 'SetContactEvaluation' "$world_h"
[ "$(grep -c 'porebox patch 07' "$world_cpp")" = 2 ]
