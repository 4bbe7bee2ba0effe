// The specimen file through the SpecimenState's field list: every value read back
// exactly, the tables' columns named in the file, and a file of another layout or
// version refused naming what it met.
#include <doctest/doctest.h>

#include <string>

#include "base/binary_file.h"
#include "specimen/specimen_file.h"

using namespace porebox;

namespace {

SpecimenState two_grains(double rolling) {
  SpecimenState s;
  for (double x : {0.0, 3.9e-3}) {
    BodyState b;
    b.radius = 2e-3;
    b.density = 2500;
    b.mass = 0.03;
    b.inertia = 6e-8;
    b.x = x;
    b.w = -0.1 + x;
    s.bodies.push_back(b);
  }
  BodyState wall;
  wall.kind = Kind::wall;
  wall.ny = 1;
  wall.half_length = 0.05;
  s.bodies.push_back(wall);
  s.grains = {0, 1};
  s.bottom = 2;
  s.history.push_back({0, 1, 1.5, rolling});
  s.void_ratio = 0.21;
  s.preparation_key = "{\"seed\":1}";
  return s;
}

// The bytes with the first occurrence of `from` replaced by `to` (same length), the
// container's checksum left as it was: a layout change the reader must name before
// the checksum is ever the reason.
std::string renamed(std::string bytes, const std::string& from, const std::string& to) {
  const std::size_t at = bytes.find(from);
  REQUIRE(at != std::string::npos);
  bytes.replace(at, from.size(), to);
  return bytes;
}

}  // namespace

TEST_CASE("specimen file: every body, index and contact value read back exactly, written again the same bytes") {
  const SpecimenState s = two_grains(-2.5e-4);
  const std::string bytes = encode_specimen(s);
  const SpecimenState back = decode_specimen(bytes, "two.specimen");
  REQUIRE(back.bodies.size() == 3);
  CHECK(back.bodies[1].x == s.bodies[1].x);
  CHECK(back.bodies[1].w == s.bodies[1].w);
  CHECK(back.bodies[2].kind == Kind::wall);
  CHECK(back.bodies[2].half_length == 0.05);
  CHECK(back.grains == s.grains);
  CHECK(back.bottom == 2);
  CHECK(back.top == -1);
  REQUIRE(back.history.size() == 1);
  CHECK(back.history[0].shear == 1.5);
  CHECK(back.history[0].rolling == -2.5e-4);
  CHECK(back.void_ratio == 0.21);
  CHECK(back.preparation_key == s.preparation_key);
  CHECK(encode_specimen(back) == bytes);
  // The columns are named once per table, not per row: a hundred more bodies add their
  // values alone (a kind as 4 bytes, 13 numbers of 8).
  SpecimenState more = s;
  for (int k = 0; k < 100; ++k) more.bodies.push_back(s.bodies[0]);
  CHECK(encode_specimen(more).size() - bytes.size() == 100 * (4 + 13 * 8));
}

TEST_CASE("specimen file: a table of other columns, another version, a bad index or kind are refused naming it") {
  // The payload's checksum is checked first, so each change is made on a payload and
  // wrapped again as the writer would: the reader itself must name what is wrong.
  const std::string payload = encode_specimen_payload(two_grains(0.0));
  auto refused = [&](const std::string& changed) -> std::string {
    try {
      decode_specimen(wrap_state("PBOXSPEC", kSpecimenFormatVersion, changed), "bad.specimen");
    } catch (const StateFileError& e) {
      return e.what();
    }
    return "";
  };
  const std::string column = refused(renamed(payload, "half_length", "half_lenght"));
  CHECK(column.find("bad.specimen") != std::string::npos);
  CHECK(column.find("table 'bodies': column 'half_lenght' where 'half_length' belongs") != std::string::npos);
  CHECK(refused(renamed(payload, "rolling", "rollinG")).find("table 'history'") != std::string::npos);
  CHECK(refused(renamed(payload, "bead_radius", "bead_radiu_")).find("'bead_radiu_' where 'bead_radius' belongs") !=
        std::string::npos);
  // Another format version: refused before anything is read, asking for a new preparation.
  std::string v1;
  try {
    decode_specimen(wrap_state("PBOXSPEC", kSpecimenFormatVersion - 1, payload), "old.specimen");
  } catch (const StateFileError& e) {
    v1 = e.what();
  }
  CHECK(v1.find("old.specimen") != std::string::npos);
  CHECK(v1.find("prepare the specimen again") != std::string::npos);
  // A contact naming a body past the list, a kind none of grain, bead, wall.
  SpecimenState far = two_grains(0.0);
  far.history[0].b = 3;
  CHECK(refused(encode_specimen_payload(far)).find("a contact's body index out of range") != std::string::npos);
  SpecimenState odd = two_grains(0.0);
  odd.bodies[0].kind = Kind(7);
  CHECK(refused(encode_specimen_payload(odd)).find("an unknown body kind") != std::string::npos);
}
