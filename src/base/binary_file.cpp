#include "base/binary_file.h"

#include <fstream>
#include <sstream>

namespace porebox {

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string wrap_state(const char (&magic)[9], std::uint32_t version, const std::string& payload) {
  BinaryWriter file;
  file.bytes().append(magic, 8);
  file.put<std::uint32_t>(version);
  file.put<std::uint64_t>(payload.size());
  file.bytes() += payload;
  file.put<std::uint64_t>(fnv1a(payload));
  return file.bytes();
}

std::pair<std::size_t, std::size_t> unwrap_state(const std::string& bytes, const char (&magic)[9],
                                                 std::uint32_t version, const std::string& name,
                                                 const std::string& kind, const std::string& redo) {
  const std::size_t header = 8 + 4 + 8;
  if (bytes.size() < header || std::memcmp(bytes.data(), magic, 8) != 0)
    throw StateFileError(name + ": not a porebox " + kind + " (no " + std::string(magic, 8) + " header)");
  std::uint32_t v;
  std::memcpy(&v, bytes.data() + 8, 4);
  if (v != version)
    throw StateFileError(name + ": " + kind + " format version " + std::to_string(v) + "; this porebox reads version " +
                         std::to_string(version) + " (" + redo + ")");
  std::uint64_t payload;
  std::memcpy(&payload, bytes.data() + 12, 8);
  if (bytes.size() < header + 8 || payload > bytes.size() - header - 8)
    throw StateFileError(name + ": truncated " + kind + " (" + std::to_string(bytes.size()) + " bytes; the header promises " +
                         std::to_string(payload + header + 8) + ")");
  if (bytes.size() != header + payload + 8)
    throw StateFileError(name + ": " + kind + " has " + std::to_string(bytes.size() - header - payload - 8) +
                         " bytes after its end");
  std::uint64_t sum;
  std::memcpy(&sum, bytes.data() + header + payload, 8);
  if (sum != fnv1a(bytes.substr(header, payload)))
    throw StateFileError(name + ": corrupted " + kind + " (checksum mismatch)");
  return {header, header + std::size_t(payload)};
}

std::string read_whole_file(const std::string& path, const std::string& kind) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw StateFileError(path + ": cannot open the " + kind);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace porebox
