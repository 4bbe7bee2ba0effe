// A small packing through the whole preparation: the boundary stress and the stress
// from contact forces (Love-Weber) agree; the prepared specimen file round-trips.
#include <doctest/doctest.h>

#include <cmath>

#include "specimen/measure.h"
#include "sim/membrane_load.h"
#include "sim/preparation.h"
#include "sim/step.h"
#include "scene/scene_load.h"
#include "support/small_specimen.h"
#include "specimen/specimen_file.h"

using namespace porebox;

using namespace porebox::testing;

TEST_CASE("isotropic compression of a small packing: Love-Weber stress = boundary stress within 2%") {
  const Scene& scene = small_scene();
  const SpecimenState& spec = small_specimen();
  Assembly a = build(spec, scene, {scene.consolidation->friction, 0}, small_dt());
  // One step of contact forces on the prepared positions.
  a.world->begin_step();
  a.world->find_pairs();
  a.world->compute_contact_forces(a.dt);
  double sxx, syy, sxy;
  love_weber_stress(a, sxx, syy, sxy);
  const double sigma3 = scene.consolidation->sigma3;
  // Boundary: the cell pressure laterally, cell pressure + the walls' deviator vertically.
  const double boundary_mean = sigma3 + 0.5 * wall_deviator(a);
  INFO("sxx = " << sxx << ", syy = " << syy << ", boundary mean = " << boundary_mean);
  CHECK(0.5 * (sxx + syy) == doctest::Approx(boundary_mean).epsilon(0.02));
  CHECK(std::fabs(wall_deviator(a)) < 0.02 * sigma3);  // isotropic: walls carry ~no deviator
  CHECK(sxx == doctest::Approx(sigma3).epsilon(0.05));
  CHECK(syy == doctest::Approx(sigma3).epsilon(0.05));
}

TEST_CASE("a prepared specimen is consolidated, and its void ratio is the measured one") {
  const SpecimenState& spec = small_specimen();
  CHECK(spec.sigma3 == 100e3);
  CHECK(spec.void_ratio > kHexagonalVoidRatio);
  CHECK(spec.void_ratio < 0.4);
  Assembly a = build(spec, small_scene(), {0.5, 0}, 1e-6);
  CHECK(void_ratio(a) == doctest::Approx(spec.void_ratio).epsilon(1e-12));
  CHECK(a.ring.beads.size() == 80);
  CHECK(a.grains.size() == 150);
}

TEST_CASE("specimen file: exact round trip, truncated, foreign and other-version files are clear errors") {
  const SpecimenState& spec = small_specimen();
  const std::string bytes = encode_specimen(spec);
  const SpecimenState back = decode_specimen(bytes, "s.specimen");
  CHECK(encode_specimen(back) == bytes);  // every double exact
  CHECK(back.history.size() == spec.history.size());
  CHECK(back.preparation_key == spec.preparation_key);
  auto error_of = [](const std::string& b) {
    try {
      decode_specimen(b, "s.specimen");
    } catch (const SpecimenFileError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(error_of(bytes.substr(0, bytes.size() / 2)).find("s.specimen: truncated specimen file") == 0);
  CHECK(error_of("hello") == "s.specimen: not a porebox specimen file (no PBOXSPEC header)");
  std::string v1 = bytes;  // the positional format before the field list
  v1[8] = 1;
  CHECK(error_of(v1) == "s.specimen: specimen file format version 1; this porebox reads version 2 (prepare the specimen again)");
  std::string flipped = bytes;
  flipped[100] ^= 1;
  CHECK(error_of(flipped) == "s.specimen: corrupted specimen file (checksum mismatch)");
}

TEST_CASE("the shear stage starts from the specimen bit for bit, prepared now or loaded") {
  // Building twice from the same state gives the same world: same positions and the
  // same contact histories restored.
  const Scene& scene = small_scene();
  const SpecimenState& spec = small_specimen();
  Assembly a = build(spec, scene, {0.5, 0}, 1e-6);
  Assembly b = build(decode_specimen(encode_specimen(spec), "x"), scene, {0.5, 0}, 1e-6);
  MembraneLoad membrane;
  Stage stage;
  stage.name = "test";
  stage.parts.push_back(&membrane);
  stage.sigma3 = stage.cell_pressure = 100e3;
  StepContext ca(a), cb(b);
  for (int k = 0; k < 50; ++k) {
    step(stage, ca);
    step(stage, cb);
  }
  bool same = true;
  for (int id = 0; id < a.world->size(); ++id)
    same = same && a.world->position(id).x == b.world->position(id).x && a.world->position(id).y == b.world->position(id).y;
  CHECK(same);
}
