#pragma once
// Prepared specimens on disk: the state-file container (binary_file.h) with magic
// "PBOXSPEC" around the SpecimenState, written and read by its field list
// (base/state_fields.h: bodies and contact histories as tables whose columns are named
// once). Written atomically (temp file, fsync, rename). Checkpoints (checkpoint.h) hold
// a SpecimenState in the same encoding. Another format version is refused.
#include <stdexcept>
#include <string>

#include "specimen/assembly.h"
#include "base/binary_file.h"

namespace porebox {

constexpr unsigned kSpecimenFormatVersion = 2;  // 2: by the field list

using SpecimenFileError = StateFileError;

std::string encode_specimen(const SpecimenState& s);
// The SpecimenState alone, as it sits inside a state file.
std::string encode_specimen_payload(const SpecimenState& s);
SpecimenState decode_specimen_payload(BinaryReader& r);
SpecimenState decode_specimen(const std::string& bytes, const std::string& name);
void save_specimen(const std::string& path, const SpecimenState& s);
SpecimenState load_specimen(const std::string& path);

}  // namespace porebox
