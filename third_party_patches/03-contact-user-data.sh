#!/bin/sh
# 03-contact-user-data: a slot of application state inside every b2Contact.
# porebox keeps each contact's history (the tangential spring force of the
# contact law) in the contact itself: no hash lookup per contact per step, and the
# history lives exactly as long as Box2D's contact, which exists while the two
# shapes' fattened AABBs overlap, so it is dropped only when the grains have
# really separated. Box2D 2.4.1 has user data on bodies, fixtures and joints, not
# on contacts; this adds `b2ContactUserData` (two doubles and two ints, zeroed on
# creation) and b2Contact::GetUserData(). It sits right after the contact's list
# pointers, in the cache line a walk of the contact list reads anyway (porebox keeps
# the two bodies' ids in the ints, so its contact pass reads nothing else there).
# Usage: 03-contact-user-data.sh BOX2D_SOURCE_DIR
set -eu
dir=$1
settings=$dir/include/box2d/b2_settings.h
contact_h=$dir/include/box2d/b2_contact.h
contact_cpp=$dir/src/dynamics/b2_contact.cpp
perl -0pi -e 's|(// Memory Allocation)|/// porebox patch 03: application state kept inside each contact, zeroed when\n/// Box2D creates the contact.\nstruct B2_API b2ContactUserData\n{\n\tdouble value[2];\n\tint32 index[2];\n};\n\n$1|' "$settings"
perl -0pi -e 's|(\tbool IsEnabled\(\) const;\n)|$1\n\t/// porebox patch 03: application state of this contact.\n\tb2ContactUserData& GetUserData() { return m_userData; }\n\tconst b2ContactUserData& GetUserData() const { return m_userData; }\n|' "$contact_h"
perl -0pi -e 's|(\tb2Contact\* m_next;\n)|$1\n\tb2ContactUserData m_userData;\n|' "$contact_h"
perl -0pi -e 's|(\tm_tangentSpeed = 0(?:\.0f?)?;\n)|$1\tm_userData = b2ContactUserData();\n|' "$contact_cpp"
grep -q 'struct B2_API b2ContactUserData' "$settings"
grep -q 'GetUserData() { return m_userData; }' "$contact_h"
grep -q 'b2ContactUserData m_userData;' "$contact_h"
grep -q 'm_userData = b2ContactUserData();' "$contact_cpp"
