#pragma once
// A live assembly (the DEM world and what each body is) and its saved form.
//
// SpecimenState is plain data: every body, the membrane ring, the walls' roles and
// every contact's history. Stages hand specimens to each other in this form: the
// shear test always starts from a SpecimenState built into a fresh world, whether
// it was prepared a moment ago or read from a file, so both give the same bits.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "engine/dem_world.h"
#include "specimen/membrane.h"
#include "scene/scene.h"

namespace porebox {

struct Assembly {
  std::unique_ptr<DemWorld> world;
  std::vector<int> grains;  // body ids of the inner particles
  MembraneRing ring;        // empty before the membrane is built
  int bottom = -1, top = -1, left = -1, right = -1;  // wall ids, -1 = none
  double dt = 0;            // s
  double time = 0;          // s of simulated time in the current stage
  long long steps = 0;      // steps taken in the current stage
};

struct BodyState {
  Kind kind = Kind::grain;
  double radius = 0, density = 0, mass = 0, inertia = 0;  // m, kg/m^3, kg, kg m^2
  double x = 0, y = 0, angle = 0, vx = 0, vy = 0, w = 0;  // m, rad, m/s, rad/s
  double nx = 0, ny = 0, half_length = 0;                 // walls: normal, half length (m)
  // A table row (base/state_fields.h); a kind read that names none is kept as 255,
  // which the specimen's check refuses.
  template <class V, class Tag>
  void fields(V& v, Tag t) {
    int k = int(kind);
    t(v, "kind", k);
    kind = k >= 0 && k <= int(Kind::wall) ? Kind(k) : Kind(255);
    t(v, "radius", radius);
    t(v, "density", density);
    t(v, "mass", mass);
    t(v, "inertia", inertia);
    t(v, "x", x);
    t(v, "y", y);
    t(v, "angle", angle);
    t(v, "vx", vx);
    t(v, "vy", vy);
    t(v, "w", w);
    t(v, "nx", nx);
    t(v, "ny", ny);
    t(v, "half_length", half_length);
  }
};

struct ContactHistory {
  int a = 0, b = 0;    // body indices in SpecimenState::bodies
  double shear = 0;    // tangential spring force, N
  double rolling = 0;  // rolling spring's moment on b, N m
  template <class V, class Tag>
  void fields(V& v, Tag t) {
    t(v, "a", a);
    t(v, "b", b);
    t(v, "shear", shear);
    t(v, "rolling", rolling);
  }
};

struct SpecimenState {
  std::vector<BodyState> bodies;
  std::vector<int> grains, beads;        // indices into bodies; beads counter-clockwise
  double bead_radius = 0, spacing = 0, link_length = 0;  // m
  int bottom = -1, top = -1;             // wall indices
  std::vector<ContactHistory> history;
  // What the preparation reached (written to summary.json).
  double void_ratio = 0;           // -
  double sigma3 = 0;               // Pa, consolidation stress
  double generation_friction = 0;  // -
  double generation_void_ratio = 0;  // - (before consolidation)
  std::string preparation_key;     // resolved preparation settings it was made from

  // The specimen file's and the checkpoint's one layout (base/state_fields.h).
  template <class V>
  void fields(V& v) {
    v.table("bodies", bodies);
    v("grains", grains);
    v("beads", beads);
    v("bead_radius", bead_radius);
    v("spacing", spacing);
    v("link_length", link_length);
    v("bottom", bottom);
    v("top", top);
    v.table("history", history);
    v("void_ratio", void_ratio);
    v("sigma3", sigma3);
    v("generation_friction", generation_friction);
    v("generation_void_ratio", generation_void_ratio);
    v("preparation_key", preparation_key);
  }
};

// The grain-grain friction of a stage: the preparation's stages set their own, the
// shear the grains' contact law's.
struct GrainFriction {
  double sliding = 0;  // Coulomb mu, -
  double rolling = 0;  // rolling mu_r, -
};

// The shear's: the grains' contact law's.
inline GrainFriction shear_friction(const Scene& scene) {
  return {scene.grains.contact.friction, scene.grains.contact.rolling_friction};
}

// Contact laws of every pair of kinds from the scene; grains get `grain`'s friction.
void configure_laws(DemWorld& world, const Scene& scene, GrainFriction grain);

// The indices of the walls with horizontal normals, the lateral ones (-1: none): the
// left one faces +x, the right one -x.
struct SideWalls {
  int left = -1, right = -1;
};
SideWalls side_walls(const SpecimenState& s);

SpecimenState capture(const Assembly& a);
Assembly build(const SpecimenState& s, const Scene& scene, GrainFriction grain, double dt);

}  // namespace porebox
