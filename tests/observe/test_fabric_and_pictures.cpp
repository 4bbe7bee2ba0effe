// Fabric measures, the local shear strain and the picture primitives against closed forms.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "engine/dem_world.h"
#include "observe/fabric.h"
#include "observe/image.h"
#include "observe/local_strain.h"
#include "observe/plot_scripts.h"
#include "base/constants.h"
#include "base/parallel.h"

using namespace porebox;

namespace {

// Disks of radius r on a lattice with spacing slightly under 2r (so neighbours overlap),
// contacts found and forces computed once.
struct Lattice {
  DemWorld w{0, 0};
  Lattice(int nx, int ny, double spacing_x, double spacing_y, double r, double shear_x = 0) {
    w.set_law(Kind::grain, Kind::grain, PairLaw{1e8, 1e8, 0.5, 0.0});
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) w.add_disk(Kind::grain, i * spacing_x + j * shear_x, j * spacing_y, r, 2500);
    w.refresh_pairs();
    w.begin_step();
    w.find_pairs();
    w.compute_contact_forces(1e-7);
  }
};

}  // namespace

TEST_CASE("anisotropy of a trace-1 tensor: a = 2 (lambda1 - lambda2), direction of the major axis") {
  const Anisotropy iso = anisotropy_of(0.5, 0.5, 0.0);
  CHECK(iso.a == doctest::Approx(0.0));
  const Anisotropy vertical = anisotropy_of(0.3, 0.7, 0.0);
  CHECK(vertical.a == doctest::Approx(0.8));
  CHECK(vertical.direction_deg == doctest::Approx(90.0));
  // The tensor of n = (cos 30, sin 30) alone: eigenvalues 1 and 0, major axis at 30 deg.
  const double c = std::cos(kPi / 6), s = std::sin(kPi / 6);
  const Anisotropy one = anisotropy_of(c * c, s * s, c * s);
  CHECK(one.a == doctest::Approx(2.0));
  CHECK(one.direction_deg == doctest::Approx(30.0));
}

TEST_CASE("fabric of a row of disks: every normal at 0 deg, a = 2, of a square lattice: a = 0") {
  const double r = 2e-3;
  Lattice row(5, 1, 1.999 * r, 1.0, r);
  const Fabric f = measure_fabric(row.w);
  CHECK(f.contacts == 4);
  CHECK(f.count[0] == 4);
  CHECK(f.orientation.a == doctest::Approx(2.0));
  CHECK(f.orientation.direction_deg == doctest::Approx(0.0).epsilon(1e-9));
  CHECK(f.mean_force(0) == doctest::Approx(1e8 * 0.001 * r));  // kn x overlap

  Lattice square(4, 4, 1.999 * r, 1.999 * r, r);
  const Fabric g = measure_fabric(square.w);
  CHECK(g.contacts == 24);  // 12 horizontal + 12 vertical
  CHECK(g.count[0] == 12);
  CHECK(g.count[18] == 12);  // 90 deg: bin [90, 95)
  CHECK(g.orientation.a == doctest::Approx(0.0).epsilon(1e-12));
  CHECK(g.force.a == doctest::Approx(0.0).epsilon(1e-12));
}

TEST_CASE("local shear strain recovers an affine field: simple shear gamma, and pure shear 2 |eps_xx|") {
  const double r = 2e-3;
  Lattice lat(6, 6, 1.999 * r, 1.999 * r, r);
  const std::vector<BodyPose> ref = poses(lat.w);
  // Simple shear u = gamma y: engineering shear strain gamma. Move the disks by it
  // (no forces needed: the strain reads positions and the contact list).
  const double gamma = 1e-3;
  for (int id = 0; id < lat.w.size(); ++id)
    lat.w.set_position(id, ref[id].x + gamma * ref[id].y, ref[id].y, 0);
  const std::vector<double> g = local_shear_strain(lat.w, ref);
  int determined = 0;
  for (double v : g)
    if (std::isfinite(v)) {
      ++determined;
      CHECK(v == doctest::Approx(gamma).epsilon(1e-6));
    }
  CHECK(determined == 36);  // every disk of the lattice has an x and a y neighbour
  // Pure shear eps_xx = -eps_yy = e: gamma = 2 e.
  const double e = 2e-4;
  for (int id = 0; id < lat.w.size(); ++id)
    lat.w.set_position(id, ref[id].x * (1 + e), ref[id].y * (1 - e), 0);
  for (double v : local_shear_strain(lat.w, ref))
    if (std::isfinite(v)) CHECK(v == doctest::Approx(2 * e).epsilon(1e-6));
  // A homogeneous field: the most strained tenth carries no more than the mean.
  CHECK(localisation_index(local_shear_strain(lat.w, ref)) == doctest::Approx(1.0).epsilon(1e-6));
}

TEST_CASE("image: a disk covers pi r^2 pixels, a line w L, text draws ink, PNG written atomically") {
  Image img(200, 200, {1, 1, 1});
  img.disk(100.3, 99.7, 40.0, {0, 0, 0});
  auto ink = [&]() {
    double s = 0;
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) s += 1.0 - img.pixel(x, y).r;
    return s;
  };
  CHECK(ink() == doctest::Approx(kPi * 40 * 40).epsilon(0.002));
  Image l(200, 200, {1, 1, 1});
  l.line(20, 50, 180, 50, 6.0, {0, 0, 0});
  img = l;
  CHECK(ink() == doctest::Approx(160 * 6 + kPi * 9).epsilon(0.01));  // with its round caps
  Image t(200, 40, {1, 1, 1});
  t.text(2, 2, "porebox 1.0", 2.0, {0, 0, 0});
  img = t;
  CHECK(ink() > 100);
  const std::string path = (std::filesystem::temp_directory_path() / "porebox_test_image.png").string();
  t.save_png(path);
  CHECK(std::filesystem::file_size(path) > 100);
  CHECK_FALSE(std::filesystem::exists(path + ".tmp"));
  std::filesystem::remove(path);
}

// A 4 x 4 sampled pixel misjudges at most the area within a sample spacing (1/4 pixel)
// of the edge, so the ink of a polygon is its area (shoelace) within perimeter / 4.
TEST_CASE("image: a polygon's ink is its area within a quarter pixel of its outline and none lies far outside") {
  auto check = [](const std::vector<double>& xy) {
    Image img(400, 400, {1, 1, 1});
    img.polygon(xy, {0, 0, 0});
    const std::size_t n = xy.size() / 2;
    double area = 0, perimeter = 0;
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      area += xy[2 * j] * xy[2 * i + 1] - xy[2 * i] * xy[2 * j + 1];
      perimeter += std::hypot(xy[2 * i] - xy[2 * j], xy[2 * i + 1] - xy[2 * j + 1]);
    }
    area = std::fabs(area) / 2;
    double ink = 0, far_ink = 0;
    for (int y = 0; y < img.height(); ++y)
      for (int x = 0; x < img.width(); ++x) {
        const double v = 1.0 - img.pixel(x, y).r;
        ink += v;
        // Beyond the polygon's box by more than a pixel: nothing may be drawn.
        double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
        for (std::size_t i = 0; i < n; ++i) {
          x0 = std::min(x0, xy[2 * i]);
          x1 = std::max(x1, xy[2 * i]);
          y0 = std::min(y0, xy[2 * i + 1]);
          y1 = std::max(y1, xy[2 * i + 1]);
        }
        if (x + 1 < x0 - 1 || x > x1 + 1 || y + 1 < y0 - 1 || y > y1 + 1) far_ink += v;
      }
    CHECK(std::fabs(ink - area) <= perimeter / 4);
    CHECK(far_ink == 0.0);
  };
  // A rose's wedge: 10 degrees at radius 150, its arc in four chords (render_rose.cpp).
  std::vector<double> wedge{200.3, 200.7};
  for (int s = 0; s <= 4; ++s) {
    const double t = 0.3 + (10 * kPi / 180) * s / 4.0;
    wedge.push_back(200.3 + 150 * std::cos(t));
    wedge.push_back(200.7 - 150 * std::sin(t));
  }
  check(wedge);
  check({10.2, 10.1, 390.5, 30.3, 20.7, 385.9});               // a large triangle
  check({50, 50, 350, 50, 350, 350, 200.5, 120.25, 50, 350});  // concave
  check({100.1, 100.1, 300.2, 101.3, 100.4, 102.6});           // a sliver 2.5 px thick
  // Thinner than a pixel (0.4 px at its wide end): most of its pixels have all four
  // corners outside and only their samples see it. Sampling a slanted edge is unbiased
  // over its 360 pixels, so the ink is the area (72 px) within a quarter of it.
  Image thin(400, 400, {1, 1, 1});
  thin.polygon({20.1, 100.3, 380.2, 140.6, 380.2, 141.0}, {0, 0, 0});
  double ink = 0;
  for (int y = 0; y < thin.height(); ++y)
    for (int x = 0; x < thin.width(); ++x) ink += 1.0 - thin.pixel(x, y).r;
  CHECK(ink == doctest::Approx(0.5 * (380.2 - 20.1) * 0.4).epsilon(0.25));
}

// Many shapes of every kind over a picture (the large ones' rows split over the threads
// inside one call; the whole drawing in bands with draw_in_bands): on 2 and 3 threads the
// pixels of the drawing made on one thread, bit for bit.
TEST_CASE("image: drawn on 2 and 3 threads, in bands and in large shapes' rows, the pixels of one thread") {
  auto draw = [](Image& img) {
    for (int k = 0; k < 300; ++k) {
      const double x = 7.3 + 2.9 * (k % 97), y = 5.1 + 1.7 * (k % 113);
      img.disk(x, y, 3.0 + (k % 7), {0.1 * (k % 10), 0.5, 0.9}, 0.8);
      img.ring(x, y, 3.0 + (k % 7), 1.2, {0.2, 0.2, 0.2}, 0.6);
      img.line(x, y, x + 11.5, y + 3.25 * (k % 5 - 2), 1.0 + 0.3 * (k % 4), {0.9, 0.1, 0.1}, 0.85);
    }
    img.arrow(10, 190, 250, 20, 2.0, {0, 0, 0});
    img.rect(20.5, 30.25, 280.75, 170.5, {0.3, 0.6, 0.3}, 0.35);  // large: its rows split
    img.ring(150.2, 100.6, 90.0, 1.0, {0.7, 0.7, 0.7});           // large too
    img.polygon({150.3, 100.7, 290.1, 60.2, 260.4, 190.9, 120.8, 180.1}, {0.75, 0.3, 0.15}, 0.9);
    img.text(12, 4, "porebox 1.0: a frame", 1.6, {0, 0, 0});
  };
  struct ThreadsKept {
    int before = threads();
    ~ThreadsKept() { set_threads(before); }
  } kept;
  set_threads(1);
  Image one(300, 200, {1, 1, 1});
  one.draw_in_bands(draw);
  for (int t : {2, 3}) {
    set_threads(t);
    Image bands(300, 200, {1, 1, 1}), whole(300, 200, {1, 1, 1});
    bands.draw_in_bands(draw);
    draw(whole);
    int differ_bands = 0, differ_whole = 0;
    for (int y = 0; y < one.height(); ++y)
      for (int x = 0; x < one.width(); ++x) {
        const Rgb a = one.pixel(x, y), b = bands.pixel(x, y), c = whole.pixel(x, y);
        differ_bands += a.r != b.r || a.g != b.g || a.b != b.b;
        differ_whole += a.r != c.r || a.g != c.g || a.b != c.b;
      }
    CHECK(differ_bands == 0);
    CHECK(differ_whole == 0);
  }
}

TEST_CASE("plots without gnuplot: the script is written and the message says how to get the PNG") {
  const std::string dir = (std::filesystem::temp_directory_path() / "porebox_test_plots").string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  setenv("PATH", "/nonexistent", 1);
  const std::string note = write_and_plot(dir, "plots.gp", curves_script("t", 0, 0));
  setenv("PATH", saved.c_str(), 1);
  CHECK(note.find("gnuplot not found: " + dir + "/plots.gp is written") == 0);
  CHECK(note.find("apt-get install gnuplot-nox, then cd " + dir + " && gnuplot plots.gp") != std::string::npos);
  CHECK(std::filesystem::exists(dir + "/plots.gp"));
  CHECK_FALSE(std::filesystem::exists(dir + "/curves.png"));
  std::filesystem::remove_all(dir);
}
