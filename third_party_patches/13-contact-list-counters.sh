#!/bin/sh
# 13-contact-list-counters: the contact manager counts the contacts it creates and the
# edits that can reorder, remove or re-filter the ones it has (destruction, flagging for
# filtering), and b2World::FindPendingContacts() runs the pair search a SetTransform or
# CreateFixture left pending (what UpdateProximity does first). With them an application
# keeping its own array of the proximity records (patch 07) knows when that array is
# still the list: no edits since it was built, and the contacts created since are the
# first (created-now - created-then) of the list (AddPair puts new ones at its head).
# porebox then evaluates its contiguous array instead of walking the linked list
# through a virtual callback (src/dem_world.cpp), and walks the list only on the
# steps it tests parted pairs' boxes.
# No behaviour change: two counters and one public function.
# Usage: 13-contact-list-counters.sh BOX2D_SOURCE_DIR
set -eu
dir=$1
cm_h=$dir/include/box2d/b2_contact_manager.h
cm_cpp=$dir/src/dynamics/b2_contact_manager.cpp
world_h=$dir/include/box2d/b2_world.h
world_cpp=$dir/src/dynamics/b2_world.cpp
fixture_cpp=$dir/src/dynamics/b2_fixture.cpp

perl -0pi -e 's|(\tint32 m_contactCount;\n)|$1\tunsigned long long m_contactsCreated = 0;  // porebox patch 13: contacts ever created\n\tunsigned long long m_contactListEdits = 0; // porebox patch 13: destructions and filter flags\n|' "$cm_h"
# Destroy: one edit. AddPair: one creation, counted where the new contact is linked in.
perl -0pi -e 's|(void b2ContactManager::Destroy\(b2Contact\* c\)\n\{\n)|$1\t++m_contactListEdits; // porebox patch 13\n|' "$cm_cpp"
perl -0pi -e 's|(\tm_contactList = c;\n)|$1\t++m_contactsCreated; // porebox patch 13\n|' "$cm_cpp"
perl -0pi -e 's|(\t+)edge->contact->FlagForFiltering\(\);|$1edge->contact->FlagForFiltering();\n$1++m_contactManager.m_contactListEdits; // porebox patch 13|g' "$world_cpp"
perl -0pi -e 's|(\t+)contact->FlagForFiltering\(\);|$1contact->FlagForFiltering();\n$1++m_body->GetWorld()->m_contactManager.m_contactListEdits; // porebox patch 13|' "$fixture_cpp"

perl -0pi -e 's|(\tvoid UpdateProximity\(b2ProximityCallback\* callback\)\n)|\t/// porebox patch 13: run the pair search a SetTransform or CreateFixture left pending.\n\tvoid FindPendingContacts()\n\t{\n\t\tif (m_newContacts)\n\t\t{\n\t\t\tm_contactManager.FindNewContacts();\n\t\t\tm_newContacts = false;\n\t\t}\n\t}\n\t/// porebox patch 13: contacts ever created, and edits of the list (destructions,\n\t/// filter flags). New contacts go to the head of the list.\n\tunsigned long long GetContactsCreated() const { return m_contactManager.m_contactsCreated; }\n\tunsigned long long GetContactListEdits() const { return m_contactManager.m_contactListEdits; }\n$1|' "$world_h"

grep -q 'unsigned long long m_contactsCreated = 0;' "$cm_h"
[ "$(grep -c 'porebox patch 13' "$cm_cpp")" = 2 ]
[ "$(grep -c 'porebox patch 13' "$world_cpp")" = 2 ]
grep -q 'm_contactManager.m_contactListEdits; // porebox patch 13' "$fixture_cpp"
grep -q 'void FindPendingContacts()' "$world_h"
