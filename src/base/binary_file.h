#pragma once
// The binary container of porebox's state files (specimens, checkpoints):
//   magic (8 bytes) | u32 format version | u64 payload bytes | payload | u64 FNV-1a of payload
// Every double is stored as its 8 bytes (exact). Reading checks the magic, the
// version, the length and the checksum, and bounds every count by the bytes left,
// so a truncated, foreign or corrupted file is a clear error, never a crash.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace porebox {

class StateFileError : public std::runtime_error {
 public:
  explicit StateFileError(const std::string& what) : std::runtime_error(what) {}
};

class BinaryWriter {
 public:
  template <class T>
  void put(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out_.append(b, sizeof(T));
  }
  void str(const std::string& s) {
    put<std::uint64_t>(s.size());
    out_ += s;
  }
  void doubles(const std::vector<double>& v) {
    put<std::uint64_t>(v.size());
    for (double x : v) put<double>(x);
  }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class BinaryReader {
 public:
  // Reads bytes[begin, end); messages say "<name>: corrupted <kind> (...)".
  BinaryReader(const std::string& bytes, std::size_t begin, std::size_t end, const std::string& name,
               const std::string& kind)
      : b_(bytes), pos_(begin), end_(end), what_(name + ": corrupted " + kind) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  // A count of records of `record_bytes` each: never more than the bytes left.
  std::size_t count(std::size_t record_bytes) {
    const std::uint64_t n = get<std::uint64_t>();
    if (record_bytes > 0 && n > (end_ - pos_) / record_bytes) fail("a count larger than the file");
    if (record_bytes == 0 && n > end_ - pos_) fail("a count larger than the file");
    return std::size_t(n);
  }
  std::string str() {
    const std::size_t n = count(1);
    std::string s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  std::vector<double> doubles() {
    std::vector<double> v(count(8));
    for (double& x : v) x = get<double>();
    return v;
  }
  int index(std::size_t limit) {
    const std::int32_t i = get<std::int32_t>();
    if (i < -1 || (i >= 0 && std::size_t(i) >= limit)) fail("a body index out of range");
    return i;
  }
  bool at_end() const { return pos_ == end_; }
  std::size_t position() const { return pos_; }
  [[noreturn]] void fail(const std::string& why) const {
    throw StateFileError(what_ + " (" + why + " at byte " + std::to_string(pos_) + ")");
  }

 private:
  void need(std::size_t n) const {
    if (end_ - pos_ < n) fail("data ends early");
  }
  const std::string& b_;
  std::size_t pos_, end_;
  std::string what_;
};

std::uint64_t fnv1a(const std::string& s);
// The container around `payload`.
std::string wrap_state(const char (&magic)[9], std::uint32_t version, const std::string& payload);
// Checks the container and returns [begin, end) of its payload in `bytes`. Messages
// name the file and its kind ("specimen file"); `redo` says what to do about another
// version ("prepare the specimen again").
std::pair<std::size_t, std::size_t> unwrap_state(const std::string& bytes, const char (&magic)[9],
                                                 std::uint32_t version, const std::string& name,
                                                 const std::string& kind, const std::string& redo);
std::string read_whole_file(const std::string& path, const std::string& kind);  // throws StateFileError

}  // namespace porebox
