#pragma once
// Mathematical constants, once.

namespace porebox {

constexpr double kPi = 3.14159265358979323846;

}  // namespace porebox
