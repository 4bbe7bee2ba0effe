#!/bin/sh
# 11-kept-proxy-box: in proximity mode (patch 07) a body with one circle fixture and
# fixed rotation keeps, beside its transform, the box of origin positions for which
# re-synchronising its fixture would change nothing in the broad phase; while the body
# stays in that box, b2World::SolveProximity skips b2Body::SynchronizeFixtures (two
# virtual AABB computations, the fixture, its shape, its proxy and the tree node: four
# cache lines per body per step) with a compare of the position it already has.
#
# The box, per axis, is where stock b2DynamicTree::MoveProxy returns false (no tree
# update, no pair search) for the body's new AABB, taken from the tree's fat AABB F
# when the body last synchronised:
#   contained:       F.lower + r <= c <= F.upper - r
#   not too large:   F.upper - r - 5 e <= c <= F.lower + r + 5 e   (e = b2_aabbExtension)
# (c the circle's centre, r its radius). The second is MoveProxy's "huge AABB" test
# made sufficient for any predicted displacement, which only enlarges that box; the
# swept box's other end, the start of the step, was inside F already (the last sync
# either kept F or rebuilt it around that position). So skipping is exact: the tree,
# its pairs and its move buffer are what stock Box2D would have. Only the fixture's own
# b2Fixture::GetAABB, documented as possibly stale, is not refreshed while skipping.
# The box is dropped whenever F or the shape can change otherwise: SetTransform,
# SetType, SetEnabled, SetFixedRotation, Create/DestroyFixture, ShiftOrigin, and
# b2Body::ResetProxyBox(), which a caller changing a shape in place (porebox's growing
# disks) must call.
# Usage: 11-kept-proxy-box.sh BOX2D_SOURCE_DIR
set -eu
dir=$1
body_h=$dir/include/box2d/b2_body.h
body_cpp=$dir/src/dynamics/b2_body.cpp
world_cpp=$dir/src/dynamics/b2_world.cpp

perl -0pi -e 's|(\tvoid SetFixedRotation\(bool flag\);\n)|$1\n\t/// porebox patch 11: drop the kept proxy box; call after changing a fixture'"'"'s shape in place.\n\tvoid ResetProxyBox() { m_flags \&= ~e_proxyBoxFlag; }\n|' "$body_h"
perl -0pi -e 's|(\t\te_toiFlag\t\t\t= 0x0040)\n|$1,\n\t\te_proxyBoxFlag\t\t= 0x0080 // porebox patch 11: m_proxyLower/Upper hold\n|' "$body_h"
perl -0pi -e 's|(\tvoid SynchronizeFixtures\(\);\n)|$1\tvoid SynchronizeProximity(); // porebox patch 11\n|' "$body_h"
perl -0pi -e 's|(\tb2Sweep m_sweep;\t\t// the swept motion for CCD\n)|$1\tb2Vec2 m_proxyLower, m_proxyUpper; // porebox patch 11: origins needing no broad-phase update\n|' "$body_h"

# Drop the box wherever the tree's box or the shape may change.
for f in 'void b2Body::SetTransform(const b2Vec2& position, double angle)' \
         'void b2Body::SetType(b2BodyType type)' \
         'b2Fixture* b2Body::CreateFixture(const b2FixtureDef* def)' \
         'void b2Body::DestroyFixture(b2Fixture* fixture)' \
         'void b2Body::SetEnabled(bool flag)' \
         'void b2Body::SetFixedRotation(bool flag)'; do
  F="$f" perl -0pi -e 's|(\Q$ENV{F}\E\n\{\n)|$1\tm_flags \&= ~e_proxyBoxFlag; // porebox patch 11\n|' "$body_cpp"
done
perl -0pi -e 's|(\t\tb->m_sweep.c -= newOrigin;\n)|$1\t\tb->m_flags \&= ~b2Body::e_proxyBoxFlag; // porebox patch 11\n|' "$world_cpp"

# SolveProximity (patch 09) synchronises through the kept box.
perl -0pi -e 's|(\t\t\tcontinue;\n\t\t\}\n\t\tb->)SynchronizeFixtures\(\);|$1SynchronizeProximity();|' "$world_cpp"

cat >> "$body_cpp" <<'EOC'

// porebox patch 11: SynchronizeFixtures, skipped while the origin stays in the kept box.
void b2Body::SynchronizeProximity()
{
	if (m_flags & e_proxyBoxFlag)
	{
		const b2Vec2 p = m_xf.p;
		if (m_proxyLower.x <= p.x && p.x <= m_proxyUpper.x && m_proxyLower.y <= p.y && p.y <= m_proxyUpper.y)
		{
			return;
		}
	}
	SynchronizeFixtures();
	m_flags &= ~e_proxyBoxFlag;

	const b2Fixture* f = m_fixtureList;
	if (f == nullptr || f->m_next != nullptr || f->m_proxyCount != 1 || f->m_shape->m_type != b2Shape::e_circle ||
		(m_flags & e_fixedRotationFlag) == 0 || (m_flags & e_awakeFlag) == 0)
	{
		return;
	}
	const b2CircleShape* circle = static_cast<const b2CircleShape*>(f->m_shape);
	const b2AABB& fat = m_world->m_contactManager.m_broadPhase.GetFatAABB(f->m_proxies[0].proxyId);
	const b2Vec2 offset = b2Mul(m_xf.q, circle->m_p);  // origin to circle centre
	const double r = circle->m_radius, huge = 5.0 * b2_aabbExtension;
	m_proxyLower.x = b2Max(fat.lowerBound.x + r, fat.upperBound.x - r - huge) - offset.x;
	m_proxyLower.y = b2Max(fat.lowerBound.y + r, fat.upperBound.y - r - huge) - offset.y;
	m_proxyUpper.x = b2Min(fat.upperBound.x - r, fat.lowerBound.x + r + huge) - offset.x;
	m_proxyUpper.y = b2Min(fat.upperBound.y - r, fat.lowerBound.y + r + huge) - offset.y;
	m_flags |= e_proxyBoxFlag;
}
EOC

grep -q 'void ResetProxyBox()' "$body_h"
grep -q 'e_proxyBoxFlag		= 0x0080' "$body_h"
grep -q 'void SynchronizeProximity(); // porebox patch 11' "$body_h"
grep -q 'b2Vec2 m_proxyLower, m_proxyUpper;' "$body_h"
[ "$(grep -c 'm_flags &= ~e_proxyBoxFlag; // porebox patch 11' "$body_cpp")" = 6 ]
grep -q 'b->m_flags &= ~b2Body::e_proxyBoxFlag; // porebox patch 11' "$world_cpp"
grep -q 'b->SynchronizeProximity();' "$world_cpp"
grep -q 'include "box2d/b2_circle_shape.h"' "$body_cpp" || sed -i 's|#include "box2d/b2_body.h"|#include "box2d/b2_body.h"\n#include "box2d/b2_circle_shape.h"|' "$body_cpp"
grep -q 'include "box2d/b2_circle_shape.h"' "$body_cpp"
