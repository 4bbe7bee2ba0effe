#include "observe/image.h"

#include "base/output_files.h"
#include "base/parallel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>
#include <stb_easy_font.h>

namespace porebox {

namespace {

Rgb lerp(Rgb a, Rgb b, double t) { return {a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b)}; }

Rgb ramp(const Rgb* stops, int n, double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * (n - 1);
  const int i = std::min(n - 2, int(t));
  return lerp(stops[i], stops[i + 1], t - i);
}

double dist_to_segment(double px, double py, double x0, double y0, double x1, double y1) {
  const double dx = x1 - x0, dy = y1 - y0, l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((px - x0) * dx + (py - y0) * dy) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = px - (x0 + t * dx), ey = py - (y0 + t * dy);
  return std::sqrt(ex * ex + ey * ey);
}

// The rows [band_begin, band_end) this thread draws: all of them, or one band of
// draw_in_bands.
thread_local int band_begin = 0;
thread_local int band_end = std::numeric_limits<int>::max();

}  // namespace

Rgb viridis(double t) {
  static const Rgb s[] = {{0.267, 0.005, 0.329}, {0.283, 0.141, 0.458}, {0.254, 0.265, 0.530},
                          {0.207, 0.372, 0.553}, {0.164, 0.471, 0.558}, {0.128, 0.567, 0.551},
                          {0.135, 0.659, 0.518}, {0.267, 0.749, 0.441}, {0.478, 0.821, 0.318},
                          {0.741, 0.873, 0.150}, {0.993, 0.906, 0.144}};
  return ramp(s, 11, t);
}

Rgb diverging(double t) {
  static const Rgb s[] = {{0.230, 0.299, 0.754}, {0.552, 0.690, 0.996}, {0.865, 0.865, 0.865},
                          {0.958, 0.604, 0.482}, {0.706, 0.016, 0.150}};
  return ramp(s, 5, t);
}

Image::Image(int width, int height, Rgb bg) : w_(width), h_(height), px_(std::size_t(width) * height * 3) {
  for (std::size_t i = 0; i < px_.size(); i += 3) {
    px_[i] = bg.r;
    px_[i + 1] = bg.g;
    px_[i + 2] = bg.b;
  }
}

void Image::blend(int x, int y, Rgb c, double a) {
  if (x < 0 || y < 0 || x >= w_ || y >= h_ || a <= 0) return;
  double* p = &px_[(std::size_t(y) * w_ + x) * 3];
  p[0] += a * (c.r - p[0]);
  p[1] += a * (c.g - p[1]);
  p[2] += a * (c.b - p[2]);
}

Rgb Image::pixel(int x, int y) const {
  const double* p = &px_[(std::size_t(y) * w_ + x) * 3];
  return {p[0], p[1], p[2]};
}

// Each row's corners are tested once and shared by the pixels on either side of them
// (the same points: x + 1.0 of one pixel is (x + 1) + 0.0 of the next). A pixel's result
// depends only on its own corners, samples and earlier value, so a large box is split
// into bands of rows over the threads (the same pixels for any split).
template <class F, class E>
void Image::fill(double x0, double y0, double x1, double y1, Rgb c, double alpha, F inside, E near_edge) {
  const int ix0 = std::max(0, int(std::floor(x0))), ix1 = std::min(w_ - 1, int(std::ceil(x1)));
  int iy0 = std::max(0, int(std::floor(y0))), iy1 = std::min(h_ - 1, int(std::ceil(y1)));
  if (ix1 < ix0 || iy1 < iy0) return;
  iy0 = std::max(iy0, band_begin);
  iy1 = std::min(iy1, band_end - 1);
  if (iy1 < iy0) return;
  const std::size_t columns = std::size_t(ix1 - ix0 + 1);
  auto rows = [&](std::size_t begin, std::size_t end) {
    std::vector<char> top(columns + 1), bottom(columns + 1);
    auto corners = [&](std::vector<char>& row, int y) {
      for (std::size_t k = 0; k <= columns; ++k) row[k] = inside(double(ix0 + int(k)), y + 0.0);
    };
    corners(top, iy0 + int(begin));
    for (int y = iy0 + int(begin), y_end = iy0 + int(end); y < y_end; ++y) {
      corners(bottom, y + 1);
      for (std::size_t k = 0; k < columns; ++k) {
        const int x = ix0 + int(k);
        // Corners decide: all in or all out -> no sampling.
        const bool a = top[k], b = top[k + 1], d = bottom[k], e = bottom[k + 1];
        double cover;
        if (a && b && d && e) {
          cover = 1.0;
        } else if (!(a || b || d || e) && !near_edge(x, y)) {
          continue;  // wholly outside: blending 0 would leave the pixel as it is
        } else {
          int n = 0;
          for (int sy = 0; sy < 4; ++sy)
            for (int sx = 0; sx < 4; ++sx) n += inside(x + (sx + 0.5) / 4.0, y + (sy + 0.5) / 4.0);
          cover = n / 16.0;
        }
        blend(x, y, c, alpha * cover);
      }
      std::swap(top, bottom);
    }
  };
  const std::size_t height = std::size_t(iy1 - iy0 + 1);
  constexpr std::size_t kPixelsPerBand = 4096;  // below this a pass costs more than it shares
  if (height * columns < 2 * kPixelsPerBand) {
    rows(0, height);
    return;
  }
  parallel_chunks(height, std::max<std::size_t>(1, kPixelsPerBand / columns),
                  [&](int, std::size_t begin, std::size_t end) { rows(begin, end); });
}

void Image::disk(double cx, double cy, double r, Rgb c, double alpha) {
  const double r2 = r * r;
  fill(cx - r, cy - r, cx + r, cy + r, c, alpha,
       [&](double x, double y) { return (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r2; });
}

void Image::ring(double cx, double cy, double r, double t, Rgb c, double alpha) {
  const double ro = r, ri = std::max(0.0, r - t);
  fill(cx - r, cy - r, cx + r, cy + r, c, alpha, [&](double x, double y) {
    const double d2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
    return d2 <= ro * ro && d2 >= ri * ri;
  });
}

void Image::line(double x0, double y0, double x1, double y1, double width, Rgb c, double alpha) {
  const double h = 0.5 * width;
  fill(std::min(x0, x1) - h, std::min(y0, y1) - h, std::max(x0, x1) + h, std::max(y0, y1) + h, c, alpha,
       [&](double x, double y) { return dist_to_segment(x, y, x0, y0, x1, y1) <= h; });
}

void Image::arrow(double x0, double y0, double x1, double y1, double width, Rgb c) {
  const double dx = x1 - x0, dy = y1 - y0, l = std::sqrt(dx * dx + dy * dy);
  if (l < 1e-9) return;
  const double head = std::min(0.4 * l, 4.0 * width + 2.0);
  const double ux = dx / l, uy = dy / l;
  line(x0, y0, x1 - ux * head * 0.5, y1 - uy * head * 0.5, width, c);
  polygon({x1, y1, x1 - ux * head - uy * head * 0.5, y1 - uy * head + ux * head * 0.5, x1 - ux * head + uy * head * 0.5,
           y1 - uy * head - ux * head * 0.5},
          c);
}

void Image::rect(double x0, double y0, double x1, double y1, Rgb c, double alpha) {
  fill(x0, y0, x1, y1, c, alpha, [&](double x, double y) { return x >= x0 && x <= x1 && y >= y0 && y <= y1; });
}

void Image::polygon(const std::vector<double>& xy, Rgb c, double alpha) {
  const std::size_t n = xy.size() / 2;
  if (n < 3) return;
  double x0 = xy[0], x1 = xy[0], y0 = xy[1], y1 = xy[1];
  for (std::size_t i = 0; i < n; ++i) {
    x0 = std::min(x0, xy[2 * i]);
    x1 = std::max(x1, xy[2 * i]);
    y0 = std::min(y0, xy[2 * i + 1]);
    y1 = std::max(y1, xy[2 * i + 1]);
  }
  auto inside = [&](double x, double y) {
    bool in = false;
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const double xi = xy[2 * i], yi = xy[2 * i + 1], xj = xy[2 * j], yj = xy[2 * j + 1];
      if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = !in;
    }
    return in;
  };
  // An edge near the pixel (x, y): the segment meets the pixel's square grown by a
  // hundredth of a pixel (their boxes overlap, and the square's corners are not all on
  // one side of its line). With no edge near and the corners out, the pixel is wholly
  // outside, further from every edge than the rounding of `inside`.
  auto near_edge = [&](int px, int py) {
    const double m = 0.01, bx0 = px - m, bx1 = px + 1 + m, by0 = py - m, by1 = py + 1 + m;
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const double xi = xy[2 * i], yi = xy[2 * i + 1], xj = xy[2 * j], yj = xy[2 * j + 1];
      if (std::max(xi, xj) < bx0 || std::min(xi, xj) > bx1 || std::max(yi, yj) < by0 || std::min(yi, yj) > by1)
        continue;
      auto side = [&](double cx, double cy) { return (xj - xi) * (cy - yi) - (yj - yi) * (cx - xi); };
      const double s0 = side(bx0, by0), s1 = side(bx1, by0), s2 = side(bx0, by1), s3 = side(bx1, by1);
      if ((s0 > 0 && s1 > 0 && s2 > 0 && s3 > 0) || (s0 < 0 && s1 < 0 && s2 < 0 && s3 < 0)) continue;
      return true;
    }
    return false;
  };
  fill(x0, y0, x1, y1, c, alpha, inside, near_edge);
}

void Image::draw_in_bands(const std::function<void(Image&)>& draw) {
  // Bands of at least 32 rows, four a thread (shapes crowd some bands more than others);
  // on one thread, one call.
  constexpr int kRowsPerBand = 32;
  const int bands = threads() > 1 ? std::max(1, std::min(4 * threads(), h_ / kRowsPerBand)) : 1;
  if (bands == 1) {
    draw(*this);
    return;
  }
  // The thread's band, set for one call and back to every row after it (also when it throws).
  struct Band {
    Band(int begin, int end) { band_begin = begin, band_end = end; }
    ~Band() { band_begin = 0, band_end = std::numeric_limits<int>::max(); }
  };
  parallel_jobs(bands, [&](int k, std::size_t, std::size_t) {
    const Band band(int(std::int64_t(h_) * k / bands), int(std::int64_t(h_) * (k + 1) / bands));
    draw(*this);
  });
}

double Image::text_width(const std::string& s, double scale) {
  return scale * stb_easy_font_width(const_cast<char*>(s.c_str()));
}

void Image::text(double x, double y, const std::string& s, double scale, Rgb c) {
  // stb_easy_font emits quads (4 vertices of 16 bytes: x, y, z floats and a colour).
  std::vector<char> buffer(s.size() * 300 + 64);
  const int quads = stb_easy_font_print(0, 0, const_cast<char*>(s.c_str()), nullptr, buffer.data(), int(buffer.size()));
  for (int q = 0; q < quads; ++q) {
    const float* v = reinterpret_cast<const float*>(buffer.data() + q * 64);
    const double qx0 = x + scale * v[0], qy0 = y + scale * v[1];
    const double qx1 = x + scale * v[8], qy1 = y + scale * v[9];
    rect(qx0, qy0, qx1, qy1, c);
  }
}

void Image::save_png(const std::string& path) const {
  std::vector<unsigned char> bytes(px_.size());
  parallel_chunks(px_.size(), std::size_t(1) << 18, [&](int, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      bytes[i] = static_cast<unsigned char>(std::lround(255.0 * std::clamp(px_[i], 0.0, 1.0)));
  });
  std::string png;
  auto sink = [](void* ctx, void* data, int size) {
    static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), std::size_t(size));
  };
  if (!stbi_write_png_to_func(sink, &png, w_, h_, 3, bytes.data(), w_ * 3))
    throw std::runtime_error("cannot encode the image " + path);
  write_file_atomic(path, png);
}

}  // namespace porebox
