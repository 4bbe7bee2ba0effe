#include "base/number_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace porebox {

namespace {

// The fewest significant digits that read back v: the digits of std::to_chars' shortest
// scientific form. printf's %.*g with fewer digits cannot read back v (it would be a
// shorter form), so the search below may start there.
int shortest_digits(double v) {
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  int digits = 0;
  for (const char* c = buf; c != r.ptr && *c != 'e'; ++c) digits += (*c >= '0' && *c <= '9');
  return digits;
}

}  // namespace

// The first precision from 6 at which %.*g reads back v; a series row has some fifty
// numbers, so the search starts at the shortest form's digits, not at 6.
std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  if (v == std::floor(v) && std::fabs(v) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  // std::to_chars with a precision writes what printf's %.*g writes, and from_chars reads
  // as strtod does (both correctly rounded), without the C library's locale and formatting.
  std::to_chars_result r{buf, std::errc()};
  for (int prec = std::max(6, shortest_digits(v)); prec <= 17; ++prec) {
    r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, prec);
    double back = 0;
    std::from_chars(buf, r.ptr, back);
    if (back == v) break;
  }
  return std::string(buf, r.ptr);
}

std::string fixed_digits(double v, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << std::fixed << v;
  return s.str();
}

}  // namespace porebox
