// Rolling resistance at the contacts (engine/contact_law.h: rolling_moment) against
// closed forms: the law alone, and one or two disks through the engine, where the
// capped moment, the rolling spring and the moment passed between disks each have an
// answer of their own.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "base/constants.h"
#include "engine/dem_world.h"

using namespace porebox;

namespace {

constexpr double kR = 2e-3, kDensity = 2500, kN = 100.0;  // m, kg/m^3, N

PairLaw rolling_law(double mu, double mu_r, double k_roll = 1e8, double beta_r = 0) {
  PairLaw l{1e8, 1e8, mu, 0.0};
  l.rolling_friction = mu_r;
  l.rolling_stiffness = k_roll;
  l.rolling_damping = beta_r;
  return l;
}

// A disk of radius kR pressed on a horizontal wall by kN (at the spring's equilibrium
// overlap), spinning at w0, no gravity unless given.
struct DiskOnWall {
  DemWorld w;
  int disk = -1;
  double force_x = 0;  // N, held on the disk each step
  DiskOnWall(const PairLaw& law, double w0, double gx = 0, double gy = 0, double alpha = 0) : w(gx, gy) {
    w.set_law(Kind::wall, Kind::grain, law);
    w.set_local_damping(alpha);
    w.add_wall(0, 0, 0, 1, 1.0);
    const double load = gy == 0 ? kN : -gy * kDensity * kPi * kR * kR;
    disk = w.add_disk(Kind::grain, 0, kR - load / law.kn, kR, kDensity);
    w.set_velocity(disk, 0, 0, w0);
    w.refresh_pairs();
  }
  void run(int steps, double dt, bool press = true) {
    for (int i = 0; i < steps; ++i) {
      w.begin_step();
      if (press) w.add_force(disk, force_x, -kN);
      w.find_pairs();
      w.compute_contact_forces(dt);
      w.integrate(dt);
    }
  }
};

}  // namespace

TEST_CASE("rolling law: the spring's moment -k_r R*^2 theta, capped at mu_r R* Fn, damped below the cap only") {
  const PairLaw law = rolling_law(0.5, 0.2, 1e7, 0.5);
  const double r_eff = 1e-3, fn = 100, dt = 1e-6, spin = 10, inertia = 1e-9;  // cap 0.02 N m
  const double kr = 1e7 * r_eff * r_eff;                                      // 10 N m/rad
  double rolling = 0;
  RollingMoment m = rolling_moment(law, fn, spin, r_eff, inertia, dt, rolling);
  CHECK(rolling == doctest::Approx(-kr * spin * dt));
  CHECK(m.moment == doctest::Approx(-kr * spin * dt - 2 * 0.5 * std::sqrt(inertia * kr) * spin));
  CHECK_FALSE(m.at_cap);
  for (int i = 0; i < 1000; ++i) m = rolling_moment(law, fn, spin, r_eff, inertia, dt, rolling);
  CHECK(m.at_cap);  // 1001 x 1e-4 N m > 0.02
  CHECK(rolling == doctest::Approx(-0.2 * r_eff * fn));
  CHECK(m.moment == rolling);  // no dashpot at the cap
  m = rolling_moment(law, fn, -spin, r_eff, inertia, dt, rolling);  // reversal: elastic at once
  CHECK_FALSE(m.at_cap);
  CHECK(rolling == doctest::Approx(-0.2 * r_eff * fn + kr * spin * dt));
}

TEST_CASE("a spinning disk on a platen: decelerates at mu_r R N / I and stops where I w0^2 / (2 mu_r R N) says") {
  // Frictionless sliding (mu = 0), so the rolling moment alone turns the disk; R* = R
  // on a wall. A rolling dashpot settles the spring once the disk stops.
  const double mu_r = 0.1, w0 = 200, dt = 1e-7;
  DiskOnWall d(rolling_law(0.0, mu_r, 1e8, 0.5), w0);
  const double I = d.w.inertia(d.disk), M = mu_r * kR * kN;
  const double t_stop = I * w0 / M, angle_stop = I * w0 * w0 / (2 * M);
  const int half = int(0.5 * t_stop / dt);
  d.run(half, dt);
  CHECK(d.w.spin(d.disk) == doctest::Approx(w0 - M / I * half * dt).epsilon(0.01));
  d.run(3 * half, dt);
  CHECK(std::fabs(d.w.spin(d.disk)) < 1e-3 * w0);
  // Stopped within the spring's elastic give-back (M / k_r) of the closed form.
  const double give = M / (1e8 * kR * kR);
  CHECK(std::fabs(d.w.angle(d.disk) - angle_stop) < give + 0.01 * angle_stop);
  CHECK(d.w.position(d.disk).x == 0.0);  // no tangential force: it spins in place
}

TEST_CASE("a disk on a tilted platen: at rest while tan(theta) < mu_r, else rolls at 2/3 g (sin - mu_r cos)") {
  const double mu_r = 0.1, g = 9.81, dt = 1e-6;
  for (double ratio : {0.8, 1.5}) {
    CAPTURE(ratio);
    const double theta = std::atan(ratio * mu_r);
    const bool rest = ratio < 1;
    // Gravity tilted instead of the platen. Damped while it should stay (the springs
    // load from zero and would overshoot), free while it rolls (the closed form's case).
    DiskOnWall d(rolling_law(0.5, mu_r, 1e8, rest ? 0.5 : 0.0), 0.0, g * std::sin(theta), -g * std::cos(theta),
                 rest ? 0.7 : 0.0);
    const int steps = 50000;
    d.run(steps, dt, false);
    const double v = d.w.velocity(d.disk).x;
    if (rest) {
      CHECK(std::fabs(v) < 1e-5);
      CHECK(std::fabs(d.w.position(d.disk).x) < 1e-6);  // the springs' deflection only
    } else {
      const double a = 2.0 / 3.0 * g * (std::sin(theta) - mu_r * std::cos(theta));
      CHECK(v == doctest::Approx(a * steps * dt).epsilon(0.02));
      CHECK(d.w.spin(d.disk) == doctest::Approx(-v / kR).epsilon(0.02));  // rolling without slip
    }
  }
}

TEST_CASE("the rolling spring: small rotations oscillate with period 2 pi sqrt(I / (k_roll R^2))") {
  const double dt = 1e-7, k_roll = 2e7;
  DiskOnWall d(rolling_law(0.0, 10.0, k_roll), 1.0);  // a cap far above the motion's moment
  const double I = d.w.inertia(d.disk), period = 2 * kPi * std::sqrt(I / (k_roll * kR * kR));
  std::vector<double> crossings;  // of the spin through zero, downward and upward
  double last = d.w.spin(d.disk);
  for (int i = 0; i < int(3.2 * period / dt); ++i) {
    d.run(1, dt);
    const double s = d.w.spin(d.disk);
    if ((s < 0) != (last < 0)) crossings.push_back((i + 1) * dt);
    last = s;
  }
  REQUIRE(crossings.size() >= 6);
  CHECK(crossings[5] - crossings[1] == doctest::Approx(2 * period).epsilon(0.005));
  // Undamped, the spin's energy is kept in the rolling spring and back (the normal
  // spring's kN^2 / 2 kn set aside: it holds its load throughout).
  const double rolling_energy = d.w.elastic_energy() - 0.5 * kN * kN / 1e8;
  CHECK(rolling_energy + d.w.kinetic_energy() == doctest::Approx(0.5 * I * 1.0).epsilon(0.01));
}

TEST_CASE("a moment passed from disk to disk: the torque up to mu_r R* N, the excess spins the driven disk") {
  // Disk A (2 mm) driven by a torque T against disk B (3 mm), which does not turn;
  // frictionless sliding, so the couple alone joins them: R* = 1.2 mm.
  const double ra = 2e-3, rb = 3e-3, mu_r = 0.2, dt = 1e-7, r_eff = ra * rb / (ra + rb);
  const double cap = mu_r * r_eff * kN;
  for (double share : {0.6, 1.5}) {
    CAPTURE(share);
    const bool held = share < 1;
    DemWorld w(0, 0);
    w.set_law(Kind::grain, Kind::grain, rolling_law(0.0, mu_r, 1e8, held ? 0.5 : 0.0));
    const int a = w.add_disk(Kind::grain, 0, 0, ra, kDensity);
    const int b = w.add_disk(Kind::grain, ra + rb - kN / 1e8, 0, rb, kDensity);
    w.set_fixed_rotation(b, true);
    w.refresh_pairs();
    const double T = share * cap;
    const int steps = 40000;
    for (int i = 0; i < steps; ++i) {
      w.begin_step();
      w.add_force(a, kN, 0);  // the pair held together at N, the spring's overlap
      w.add_force(b, -kN, 0);
      w.add_torque(a, T);
      w.find_pairs();
      w.compute_contact_forces(dt);
      w.integrate(dt);
    }
    if (held) {
      CHECK(w.torque(b) == doctest::Approx(T).epsilon(0.01));  // passed whole
      CHECK(std::fabs(w.spin(a)) < 1e-3);
    } else {
      CHECK(w.torque(b) == doctest::Approx(cap).epsilon(1e-6));  // no more than the cap
      CHECK(w.spin(a) == doctest::Approx((T - cap) / w.inertia(a) * steps * dt).epsilon(0.01));
    }
  }
}

TEST_CASE("rolling time step: the coupled mode's closed forms, and a disk stable just below it and not above") {
  const double m = 1e-2;
  CHECK(rolling_time_step(m, 1e8, 0) == doctest::Approx(2 * std::sqrt(m / 3e8)));          // 2 sqrt(m / 3 ks)
  CHECK(rolling_time_step(m, 0, 1e8) == doctest::Approx(2 * std::sqrt(m / 2e8)));          // 2 sqrt(I / k_r)
  CHECK(rolling_time_step(m, 1e8, 1e8) == doctest::Approx(2 / std::sqrt((5 + std::sqrt(17.0)) / 2 * 1e8 / m)));
  // The disk on a wall, sticking (mu, mu_r far above the motion's), kicked: bounded at
  // 0.98 of the bound, growing without limit at 1.02 (the normal spring's own bound is
  // 2.1x higher, so the coupled mode is the one tested). Below the bound the
  // symplectic Euler step keeps a modified energy that bounds the kinetic energy by
  // 1 / (1 - 0.98^2) = 25 times the start; above it the mode grows 1.49x a step.
  auto largest_energy = [&](double fraction) {
    DiskOnWall d(rolling_law(100.0, 100.0, 1e8), 0.0);
    const double bound = rolling_time_step(d.w.mass(d.disk), 1e8, 1e8);
    d.w.set_velocity(d.disk, 1e-3, 0, 0.5);
    const double start = d.w.kinetic_energy();
    double largest = 0;
    for (int i = 0; i < 2000 && largest < 1e6; ++i) {
      d.run(1, fraction * bound);
      largest = std::max(largest, d.w.kinetic_energy() / start);
    }
    return largest;
  };
  CHECK(largest_energy(0.98) < 50);
  CHECK(largest_energy(1.02) > 1e6);
}
