// The specimen file's contact histories: the rolling moments travel after the last
// field only when a contact carries one, so a specimen of smooth disks keeps the
// layout it had before rolling resistance existed.
#include <doctest/doctest.h>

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
    s.bodies.push_back(b);
  }
  s.grains = {0, 1};
  s.history.push_back({0, 1, 1.5, rolling});
  s.preparation_key = "{}";
  return s;
}

}  // namespace

TEST_CASE("specimen file: rolling moments read back exactly, and none written when every moment is zero") {
  const std::string smooth = encode_specimen(two_grains(0.0)), rolling = encode_specimen(two_grains(-2.5e-4));
  CHECK(rolling.size() == smooth.size() + sizeof(double));  // one moment per history, nothing else
  const SpecimenState back = decode_specimen(rolling, "rolling.specimen");
  REQUIRE(back.history.size() == 1);
  CHECK(back.history[0].shear == 1.5);
  CHECK(back.history[0].rolling == -2.5e-4);
  CHECK(decode_specimen(smooth, "smooth.specimen").history[0].rolling == 0.0);
  CHECK(encode_specimen(back) == rolling);
}
