#pragma once
namespace porebox {
constexpr const char* kVersion = "0.1.0";
}
