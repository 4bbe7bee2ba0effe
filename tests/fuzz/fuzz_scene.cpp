// libFuzzer target: the scene loader (tests/fuzz/run).
#include <cstddef>
#include <cstdint>

#include "fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  porebox::fuzz::scene(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
