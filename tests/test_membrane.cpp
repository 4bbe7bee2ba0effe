// The membrane ring against the hoop-stress closed form.
#include <doctest/doctest.h>

#include <cmath>

#include "membrane.h"

using namespace porebox;

TEST_CASE("membrane ring loaded from inside by p rounds out, link tension = p R (hoop) within 1%") {
  DemWorld w(0, 0);
  w.set_law(Kind::bead, Kind::bead, {1e8, 1e8, 0.0, 0.0});
  w.set_local_damping(0.7);
  Membrane m;
  m.beads = 60;
  m.bead_fraction = 1.0;  // touching beads, taut links
  m.link_slack = 0.0;
  MembraneRing ring = build_membrane(w, m, -0.02, -0.04, 0.02, 0.04);
  w.refresh_pairs();
  const double p = 50e3, dt = 2e-6;
  for (int step = 0; step < 40000; ++step) {
    w.begin_step();
    w.compute_contact_forces(dt);
    apply_confining_pressure(w, ring, -p);  // negative: pushes outwards
    w.integrate(dt);
  }
  // Round: every bead at the same distance from the centroid.
  double cx = 0, cy = 0;
  for (int id : ring.beads) {
    cx += w.position(id).x / ring.beads.size();
    cy += w.position(id).y / ring.beads.size();
  }
  double r_min = 1, r_max = 0;
  for (int id : ring.beads) {
    const double r = std::hypot(w.position(id).x - cx, w.position(id).y - cy);
    r_min = std::min(r_min, r);
    r_max = std::max(r_max, r);
  }
  const double R = ring.beads.size() * ring.link_length / (2 * 3.14159265358979323846);
  CHECK((r_max - r_min) / R < 0.01);
  CHECK(r_max == doctest::Approx(R).epsilon(0.01));
  double tension = 0;
  for (b2Joint* j : w.links()) tension += j->GetReactionForce(1.0 / dt).Length() / w.links().size();
  // The pressure acts on the specimen's boundary, the beads' inner edges, at radius
  // R - r: the hoop tension is p times that radius.
  CHECK(tension == doctest::Approx(p * (R - ring.bead_radius)).epsilon(0.01));
}

TEST_CASE("300 links close the ring around 0.1 x 0.2 m at about 2 mm, beads 0.8 of that") {
  Membrane m;
  DemWorld w(0, 0);
  MembraneRing ring = build_membrane(w, m, -0.05, -0.1, 0.05, 0.1);
  const double r = ring.bead_radius;
  CHECK(ring.spacing == doctest::Approx(2.0e-3).epsilon(0.01));
  CHECK(2 * r == doctest::Approx(0.8 * ring.spacing).epsilon(1e-9));
  CHECK(ring.link_length == doctest::Approx(1.3 * ring.spacing));
  CHECK(membrane_bead_radius(m, 0.1, 0.2) == doctest::Approx(r).epsilon(0.01));  // the a-priori estimate
  // No overlap anywhere, corners included.
  w.refresh_pairs();
  w.begin_step();
  w.compute_contact_forces(1e-6);
  CHECK(w.contacts().empty());
  CHECK(enclosed_area(w, ring) == doctest::Approx(0.1 * 0.2).epsilon(0.002));
  double x0, x1;
  lateral_extent(w, ring, x0, x1);
  CHECK(x0 == doctest::Approx(-0.05).epsilon(1e-9));
  CHECK(x1 == doctest::Approx(0.05).epsilon(1e-9));
}
