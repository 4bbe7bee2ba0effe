#include "observe/render_rose.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include "base/constants.h"
#include "base/number_text.h"

namespace porebox {

namespace {

// One rose of bin values (already scaled to [0, 1] of the radius) centred at (cx, cy).
void rose(Image& img, double cx, double cy, double radius, const double* v, Rgb fill, const std::string& title,
          const std::string& ring_label) {
  for (int k = 1; k <= 4; ++k) img.ring(cx, cy, radius * k / 4.0, 1.0, {0.7, 0.7, 0.7});
  img.line(cx - radius, cy, cx + radius, cy, 1.0, {0.7, 0.7, 0.7});
  img.line(cx, cy - radius, cx, cy + radius, 1.0, {0.7, 0.7, 0.7});
  const double width = kPi / Fabric::kBins;
  for (int half = 0; half < 2; ++half)
    for (int i = 0; i < Fabric::kBins; ++i) {
      const double r = radius * std::clamp(v[i], 0.0, 1.0);
      const double t0 = i * width + half * kPi, t1 = t0 + width;
      std::vector<double> xy{cx, cy};
      for (int s = 0; s <= 4; ++s) {
        const double t = t0 + (t1 - t0) * s / 4.0;
        xy.push_back(cx + r * std::cos(t));
        xy.push_back(cy - r * std::sin(t));  // y down
      }
      img.polygon(xy, fill, 0.9);
    }
  img.text(cx - Image::text_width(title, 2.0) / 2, cy - radius - 44, title, 2.0, {0, 0, 0});
  img.text(cx + radius + 6, cy - 6, "0", 1.6, {0.3, 0.3, 0.3});
  img.text(cx - 8, cy - radius - 16, "90", 1.6, {0.3, 0.3, 0.3});
  img.text(cx + radius * 0.72, cy - radius * 0.72 - 12, ring_label, 1.4, {0.4, 0.4, 0.4});
}

}  // namespace

Image render_rose(const Fabric& f, const std::string& caption) {
  const double radius = 230;
  Image img(1200, 700);
  double frac[Fabric::kBins], force[Fabric::kBins];
  double fmax = 0, nmax = 0;
  for (int i = 0; i < Fabric::kBins; ++i) {
    frac[i] = f.contacts ? double(f.count[i]) / f.contacts : 0.0;
    force[i] = f.mean_force(i);
    fmax = std::max(fmax, force[i]);
    nmax = std::max(nmax, frac[i]);
  }
  // Orientation: the outer ring is the largest bin's fraction (rounded up to 1%).
  const double outer = std::max(0.01, std::ceil(nmax * 100.0) / 100.0);
  for (int i = 0; i < Fabric::kBins; ++i) {
    frac[i] /= outer;
    force[i] = fmax > 0 ? force[i] / fmax : 0.0;
  }
  const std::string ring = "outer ring " + fixed_digits(100 * outer, 0) + "% of contacts";
  const std::string left = "a = " + fixed_digits(f.orientation.a, 3) + ", major direction " +
                           fixed_digits(f.orientation.direction_deg, 1) + " deg; " + std::to_string(f.contacts) +
                           " grain-grain contacts";
  const std::string right =
      "a_f = " + fixed_digits(f.force.a, 3) + ", major direction " + fixed_digits(f.force.direction_deg, 1) + " deg";
  img.draw_in_bands([&](Image& band) {
    rose(band, 300, 360, radius, frac, {0.20, 0.40, 0.70}, "contact normal orientation", ring);
    rose(band, 900, 360, radius, force, {0.75, 0.30, 0.15}, "mean normal force / max", "outer ring 1");
    band.text(40, 20, caption, 2.0, {0, 0, 0});
    band.text(60, 640, left, 1.6, {0.1, 0.1, 0.1});
    band.text(660, 640, right, 1.6, {0.1, 0.1, 0.1});
  });
  return img;
}

}  // namespace porebox
