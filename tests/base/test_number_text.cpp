// Numbers as text: format_number's text is the first precision from 6 at which printf's
// %g reads back the double, checked against that search made in full here, on random
// doubles over many decades and on the awkward ones (powers of two, subnormals, the
// largest double).
#include <doctest/doctest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "base/number_text.h"

using namespace porebox;

namespace {

// The search from precision 6, one precision after another: the definition.
std::string first_precision_reading_back(double v) {
  char buf[64];
  for (int prec = 6; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

}  // namespace

TEST_CASE("format_number: the first precision from 6 that reads back, on 200000 random doubles and edge cases") {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> mantissa(1.0, 10.0);
  std::uniform_int_distribution<int> decade(-300, 300);
  int checked = 0, mismatches = 0;
  auto check = [&](double v) {
    if (!std::isfinite(v) || (v == std::floor(v) && std::fabs(v) < 1e15)) return;  // the integer form: another branch
    ++checked;
    const std::string got = format_number(v), want = first_precision_reading_back(v);
    if (got != want && ++mismatches <= 5) FAIL_CHECK(got << " against " << want);
    CHECK(std::strtod(got.c_str(), nullptr) == v);
  };
  for (int k = 0; k < 100000; ++k) {
    const double v = mantissa(rng) * std::pow(10.0, decade(rng));
    check(rng() % 2 ? v : -v);
  }
  for (int k = 0; k < 100000; ++k) {  // any bit pattern: every digit count from 1 to 17
    const std::uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    check(v);
  }
  for (int e = -1074; e <= 1023; ++e) {  // powers of two: the uneven gaps on either side
    check(std::ldexp(1.0, e));
    check(std::nextafter(std::ldexp(1.0, e), 0.0));
  }
  for (double v : {DBL_MAX, DBL_MIN, DBL_TRUE_MIN, 0.1, 0.3, 1.0 / 3.0, 2e-6, 1.7082984259451347e-06, 123456.5})
    check(v);
  CHECK(mismatches == 0);
  CHECK(checked > 200000);
  CHECK(format_number(2.0) == "2");
  CHECK(format_number(-0.5) == "-0.5");
  CHECK(format_number(std::nan("")) == "nan");
  CHECK(format_number(-std::numeric_limits<double>::infinity()) == "-inf");
}
