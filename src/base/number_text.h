#pragma once
// Numbers as text in every file porebox writes.
#include <string>

namespace porebox {

std::string format_number(double v);  // shortest text that reads back the same double

}  // namespace porebox
