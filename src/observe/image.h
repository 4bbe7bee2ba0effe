#pragma once
// A small RGB canvas for headless pictures: filled disks, thick lines, polygons,
// translucent rectangles, text (stb_easy_font's bitmap strokes) and PNG output
// (stb_image_write). Coordinates are pixels, y down; shapes are antialiased by
// 4x4 supersampling of their coverage at the edge pixels.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace porebox {

struct Rgb {
  double r = 0, g = 0, b = 0;  // each in [0, 1]
};

// Colour maps over t in [0, 1].
Rgb viridis(double t);
Rgb diverging(double t);  // blue - white - red, white at 0.5

class Image {
 public:
  Image(int width, int height, Rgb background = {1, 1, 1});
  int width() const { return w_; }
  int height() const { return h_; }

  void disk(double cx, double cy, double r, Rgb c, double alpha = 1.0);
  void ring(double cx, double cy, double r, double thickness, Rgb c, double alpha = 1.0);
  // A segment with round caps of full width `width`.
  void line(double x0, double y0, double x1, double y1, double width, Rgb c, double alpha = 1.0);
  void arrow(double x0, double y0, double x1, double y1, double width, Rgb c);
  void rect(double x0, double y0, double x1, double y1, Rgb c, double alpha = 1.0);
  // Filled simple polygon (even-odd), vertices in pixels.
  void polygon(const std::vector<double>& xy, Rgb c, double alpha = 1.0);
  // Text with its top-left corner at (x, y); `scale` multiplies stb_easy_font's ~7 px glyphs.
  void text(double x, double y, const std::string& s, double scale, Rgb c);
  static double text_width(const std::string& s, double scale);

  // draw(*this) once per band of rows, the bands side by side on porebox's threads, each
  // call writing only its band's rows: the pixels of one call (a pixel depends only on
  // the shapes over it, in their order), in less time for a picture of many shapes.
  // `draw` must only draw (what it computes besides, it computes once per band).
  void draw_in_bands(const std::function<void(Image&)>& draw);

  Rgb pixel(int x, int y) const;
  // Writes a PNG; throws std::runtime_error naming the path when it cannot.
  void save_png(const std::string& path) const;

 private:
  void blend(int x, int y, Rgb c, double a);
  // Covers pixels of the box with `inside(x, y)` coverage (supersampled on edges).
  // `near_edge(x, y)`, false only where the shape's edge surely misses the pixel at
  // (x, y), lets a pixel with all four corners out skip its samples (they would all be
  // out).
  template <class F, class E>
  void fill(double x0, double y0, double x1, double y1, Rgb c, double alpha, F inside, E near_edge);
  template <class F>
  void fill(double x0, double y0, double x1, double y1, Rgb c, double alpha, F inside) {
    fill(x0, y0, x1, y1, c, alpha, inside, [](int, int) { return true; });
  }

  int w_, h_;
  std::vector<double> px_;  // linear rgb, row-major
};

}  // namespace porebox
