#pragma once
// Numbers as text in every file porebox writes.
#include <string>

namespace porebox {

std::string format_number(double v);  // shortest text that reads back the same double
std::string fixed_digits(double v, int digits);  // `digits` after the point, as std::fixed prints it

}  // namespace porebox
