// The membrane ring against the hoop-stress closed form.
#include <doctest/doctest.h>

#include <cmath>

#include "specimen/membrane.h"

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
    w.find_pairs();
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
  for (int k = 0; k < w.link_count(); ++k) tension += w.link_force(k).Length() / w.link_count();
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
  w.find_pairs();
  w.compute_contact_forces(1e-6);
  CHECK(w.contacts().empty());
  CHECK(enclosed_area(w, ring) == doctest::Approx(0.1 * 0.2).epsilon(0.002));
  double x0, x1;
  lateral_extent(w, ring, x0, x1);
  CHECK(x0 == doctest::Approx(-0.05).epsilon(1e-9));
  CHECK(x1 == doctest::Approx(0.05).epsilon(1e-9));
}

// A bead on a platen, pressed down by N and pushed sideways at its centre by T < mu N.
// Returns its displacement after `t` seconds and its spin.
static void push_bead_on_platen(bool rotate, double t, double& dx, double& spin, double& mass) {
  DemWorld w(0, 0);
  w.set_law(Kind::wall, Kind::bead, {1e8, 1e8, 0.5, 0.0});
  w.set_local_damping(0.0);
  w.set_beads_rotate(rotate);
  const double r = 0.8e-3, N = 100, T = 10;
  const int wall = w.add_wall(0, 0, 0, 1, 1.0);
  const int b = w.add_disk(Kind::bead, 0, r - N / 1e8, r, 2500);  // at its static overlap
  (void)wall;
  w.refresh_pairs();
  const double dt = 5e-7;
  const int steps = int(std::lround(t / dt));
  for (int s = 0; s < steps; ++s) {
    w.begin_step();
    w.find_pairs();
    w.compute_contact_forces(dt);
    w.add_force(b, T, -N);
    w.integrate(dt);
  }
  dx = w.position(b).x;
  spin = w.spin(b);
  mass = w.mass(b);
}

TEST_CASE("a bead pushed along a platen below mu N stays put (static friction), a turning bead would roll at 2T/3m") {
  const double t = 0.01, T = 10;
  double dx, spin, m;
  push_bead_on_platen(false, t, dx, spin, m);
  // The tangential spring takes T: the bead moves by T/ks (twice that at the
  // undamped spring's turning points), not along the platen.
  CHECK(std::fabs(dx) <= 2.0 * T / 1e8 * (1 + 1e-6));
  CHECK(spin == 0.0);
  // Turning (membrane.beads_rotate): a disk (I = m r^2 / 2) pushed at its centre rolls
  // without slipping when T < 3 mu N, x = T t^2 / (3 m), whatever the friction: the
  // ball bearing that let specimens slide between the platens.
  push_bead_on_platen(true, t, dx, spin, m);
  CHECK(dx == doctest::Approx(T * t * t / (3 * m)).epsilon(0.02));
  CHECK(spin < 0);
}
