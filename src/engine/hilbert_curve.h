#pragma once
// The position of a cell along the Hilbert curve that fills a 2^bits x 2^bits grid.
// Cells next to each other along the curve are neighbours in the plane, and a run of
// the curve covers a compact patch, so bodies numbered in curve order that touch in
// space lie near each other in memory.
#include <cstdint>
#include <utility>

namespace porebox {

// Index of cell (x, y), 0 <= x, y < 2^bits (bits <= 31), from 0 to 4^bits - 1: at each
// scale from the coarsest, the quadrant's place in the curve's U, then the cell's
// coordinates turned into that quadrant's frame.
inline std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y, int bits) {
  std::uint64_t d = 0;
  for (std::uint32_t s = std::uint32_t(1) << (bits - 1); s > 0; s >>= 1) {
    const std::uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += std::uint64_t(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {  // the lower quadrants are turned so the curve enters and leaves them at its ends
      if (rx == 1) {
        x = s - 1 - (x & (s - 1));
        y = s - 1 - (y & (s - 1));
      }
      std::swap(x, y);
    }
    x &= s - 1;
    y &= s - 1;
  }
  return d;
}

}  // namespace porebox
