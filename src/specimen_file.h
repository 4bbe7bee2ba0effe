#pragma once
// Prepared specimens on disk. Binary, exact (every double as its 8 bytes):
//   "PBOXSPEC" | u32 format version | u64 payload bytes | payload | u64 FNV-1a of payload
// Written atomically (temp file, fsync, rename). Reading checks the magic, the
// version, the length and the checksum, and bounds every count by the bytes left,
// so a truncated, foreign or corrupted file is a clear error, never a crash.
#include <stdexcept>
#include <string>

#include "assembly.h"

namespace porebox {

constexpr unsigned kSpecimenFormatVersion = 1;

class SpecimenFileError : public std::runtime_error {
 public:
  explicit SpecimenFileError(const std::string& what) : std::runtime_error(what) {}
};

std::string encode_specimen(const SpecimenState& s);
SpecimenState decode_specimen(const std::string& bytes, const std::string& name);
void save_specimen(const std::string& path, const SpecimenState& s);
SpecimenState load_specimen(const std::string& path);

}  // namespace porebox
