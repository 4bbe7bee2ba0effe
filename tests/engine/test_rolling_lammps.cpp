// Rolling resistance against the peer: the same two disks in porebox and in LAMMPS
// (Debian's `lmp`, `pair_style granular ... rolling sds`, which with k_roll = ks and
// R* = RA RB / (RA + RB) is the law porebox uses), the spin of the driven disk and the
// moment the other one receives compared step by step. Suite "peer": it needs `lmp`
// (tools/bootstrap installs Debian's lammps).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "base/constants.h"
#include "engine/dem_world.h"
#include "support/temp_files.h"

using namespace porebox;

namespace {

// Disk A (radius ra) spinning at w0, pressed by n against disk B (radius rb), which
// neither moves nor turns; no sliding friction, so the rolling moment alone acts.
struct TwoDisks {
  double ra = 2e-3, rb = 3e-3, density = 2500, n = 100, w0 = 200;  // m, m, kg/m^3, N, rad/s
  double mu_r = 0.1, k_roll = 1e8, kn = 1e8, dt = 1e-7;             // -, N/m, N/m, s
  int steps = 8000, every = 250;
  double mass(double r) const { return density * kPi * r * r; }
};

struct Series {
  std::vector<double> spin, moment;  // A's spin (rad/s) and B's torque (N m) after each `every` steps
};

Series porebox_run(const TwoDisks& c) {
  DemWorld w(0, 0);
  PairLaw law{c.kn, c.kn, 0.0, 0.0};
  law.rolling_friction = c.mu_r;
  law.rolling_stiffness = c.k_roll;
  w.set_law(Kind::grain, Kind::grain, law);
  const int a = w.add_disk(Kind::grain, 0, 0, c.ra, c.density);
  const int b = w.add_disk(Kind::grain, c.ra + c.rb - c.n / c.kn, 0, c.rb, c.density);
  w.set_fixed_rotation(b, true);
  w.set_velocity(a, 0, 0, c.w0);
  w.refresh_pairs();
  Series s;
  for (int i = 1; i <= c.steps; ++i) {
    w.begin_step();
    w.add_force(a, c.n, 0);
    w.add_force(b, -c.n, 0);  // B held in place: the pair's forces balance
    w.find_pairs();
    w.compute_contact_forces(c.dt);
    w.integrate(c.dt);
    if (i % c.every == 0) {
      s.spin.push_back(w.spin(a));
      s.moment.push_back(w.torque(b));
    }
  }
  return s;
}

bool lammps_installed() { return std::system("command -v lmp > /dev/null 2>&1") == 0; }

Series lammps_run(const TwoDisks& c, const std::string& dir) {
  std::ofstream in(dir + "/in.rolling");
  in.precision(17);
  in << "units si\ndimension 2\nboundary f f p\natom_style sphere\natom_modify map array\ncomm_modify vel yes\n"
     << "region box block -0.01 0.02 -0.01 0.01 -0.001 0.001\ncreate_box 1 box\n"
     << "create_atoms 1 single 0 0 0\ncreate_atoms 1 single " << c.ra + c.rb - c.n / c.kn << " 0 0\n"
     << "set atom 1 diameter " << 2 * c.ra << " mass " << c.mass(c.ra) << "\n"
     << "set atom 2 diameter " << 2 * c.rb << " mass " << c.mass(c.rb) << "\n"
     << "set atom 1 omega 0 0 " << c.w0 << "\ngroup a id 1\n"
     << "pair_style granular\npair_coeff * * hooke " << c.kn << " 0.0 tangential linear_history " << c.kn
     << " 0.0 0.0 rolling sds " << c.k_roll << " 0.0 " << c.mu_r << "\n"
     << "neighbor 0.001 bin\ntimestep " << c.dt << "\n"
     << "fix move a nve/sphere disc\nfix press a addforce " << c.n << " 0 0\nfix plane all enforce2d\n"
     << "compute spin all property/atom omegaz\ncompute turn all property/atom tqz\n"
     << "variable w equal c_spin[1]\nvariable m equal c_turn[2]\n"
     << "fix out all print " << c.every << " \"${w} ${m}\" file " << dir << "/series.txt screen no\n"
     << "run " << c.steps << "\n";
  in.close();
  const std::string cmd = "cd " + dir + " && OMP_NUM_THREADS=1 lmp -in in.rolling -log log.lammps -screen none";
  REQUIRE_MESSAGE(std::system(cmd.c_str()) == 0, "LAMMPS failed: see " << dir << "/log.lammps");
  std::ifstream out(dir + "/series.txt");
  Series s;
  std::string line;
  bool first = true;
  while (std::getline(out, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (first) {  // step 0, before any step
      first = false;
      continue;
    }
    std::istringstream row(line);
    double w = 0, m = 0;
    row >> w >> m;
    s.spin.push_back(w);
    s.moment.push_back(m);
  }
  return s;
}

// The largest difference of the two series, point by point.
double largest_difference(const std::vector<double>& x, const std::vector<double>& y) {
  REQUIRE(x.size() == y.size());
  double d = 0;
  for (std::size_t k = 0; k < x.size(); ++k) d = std::max(d, std::fabs(x[k] - y[k]));
  return d;
}

}  // namespace

TEST_SUITE("peer") {

TEST_CASE("against LAMMPS: a disk spun against another decelerates at the capped moment and the other receives it") {
  REQUIRE_MESSAGE(lammps_installed(), "lmp not found (tools/bootstrap installs Debian's lammps)");
  const TwoDisks c;
  const std::string dir = testing::temp_dir("peer", "rolling_cap");
  const Series p = porebox_run(c), l = lammps_run(c, dir);
  const double ia = 0.5 * c.mass(c.ra) * c.ra * c.ra, cap = c.mu_r * c.ra * c.rb / (c.ra + c.rb) * c.n;
  // Both integrate the same constant moment; porebox's symplectic Euler and LAMMPS's
  // velocity Verlet differ by where in the step the spin is read, at most one step's
  // change (cap / I dt). porebox's torques are summed in fixed point: the moment B
  // receives is within two quanta (2^-32 N m each: the couple's and the tangential
  // torque's truncation) of LAMMPS's.
  CHECK(largest_difference(p.spin, l.spin) <= cap / ia * c.dt);
  CHECK(largest_difference(p.moment, l.moment) <= 2.0 / 4294967296.0);
  CHECK(l.moment.back() == doctest::Approx(cap).epsilon(1e-9));
  std::filesystem::remove_all(dir);
}

TEST_CASE("against LAMMPS: below the cap the rolling spring oscillates step for step as LAMMPS") {
  REQUIRE_MESSAGE(lammps_installed(), "lmp not found (tools/bootstrap installs Debian's lammps)");
  TwoDisks c;
  c.mu_r = 50;  // the cap far above the moment: the spring alone
  c.w0 = 1;
  c.steps = 6000;
  c.every = 20;
  const std::string dir = testing::temp_dir("peer", "rolling_spring");
  const Series p = porebox_run(c), l = lammps_run(c, dir);
  const double ia = 0.5 * c.mass(c.ra) * c.ra * c.ra, r_eff = c.ra * c.rb / (c.ra + c.rb);
  const double kr = c.k_roll * r_eff * r_eff, omega = std::sqrt(kr / ia);  // 4.8e4 rad/s: 4.6 periods
  // Read half a step apart, the spins differ by at most w0 omega dt / 2 (the spin's
  // largest change in half a step); twice that is allowed. The moments (k_r times the
  // same rotation, read at the same positions) by the rotation's change in half a step.
  CHECK(largest_difference(p.spin, l.spin) <= c.w0 * omega * c.dt);
  CHECK(largest_difference(p.moment, l.moment) <= kr * c.w0 * c.dt);
  double amplitude = 0;
  for (double m : l.moment) amplitude = std::max(amplitude, std::fabs(m));
  CHECK(amplitude == doctest::Approx(kr * c.w0 / omega).epsilon(0.01));  // w0 / omega of rotation
  std::filesystem::remove_all(dir);
}

}  // TEST_SUITE
