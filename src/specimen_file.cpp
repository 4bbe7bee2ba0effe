#include "specimen_file.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "output_files.h"

namespace porebox {

namespace {

constexpr char kMagic[8] = {'P', 'B', 'O', 'X', 'S', 'P', 'E', 'C'};

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

class Writer {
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
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(const std::string& bytes, std::size_t begin, std::size_t end, const std::string& name)
      : b_(bytes), pos_(begin), end_(end), name_(name) {}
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
    return std::size_t(n);
  }
  std::string str() {
    const std::size_t n = count(1);
    std::string s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  int index(std::size_t limit) {
    const std::int32_t i = get<std::int32_t>();
    if (i < -1 || (i >= 0 && std::size_t(i) >= limit)) fail("a body index out of range");
    return i;
  }
  bool at_end() const { return pos_ == end_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw SpecimenFileError(name_ + ": corrupted specimen file (" + what + " at byte " + std::to_string(pos_) + ")");
  }

 private:
  void need(std::size_t n) const {
    if (end_ - pos_ < n) fail("data ends early");
  }
  const std::string& b_;
  std::size_t pos_, end_;
  const std::string& name_;
};

constexpr std::size_t kBodyBytes = 1 + 13 * 8;

}  // namespace

std::string encode_specimen(const SpecimenState& s) {
  Writer w;
  w.put<std::uint64_t>(s.bodies.size());
  for (const BodyState& b : s.bodies) {
    w.put<std::uint8_t>(std::uint8_t(b.kind));
    for (double v : {b.radius, b.density, b.mass, b.inertia, b.x, b.y, b.angle, b.vx, b.vy, b.w, b.nx, b.ny,
                     b.half_length})
      w.put<double>(v);
  }
  auto ints = [&](const std::vector<int>& v) {
    w.put<std::uint64_t>(v.size());
    for (int i : v) w.put<std::int32_t>(i);
  };
  ints(s.grains);
  ints(s.beads);
  w.put<double>(s.bead_radius);
  w.put<double>(s.spacing);
  w.put<double>(s.link_length);
  w.put<std::int32_t>(s.bottom);
  w.put<std::int32_t>(s.top);
  w.put<std::uint64_t>(s.history.size());
  for (const auto& h : s.history) {
    w.put<std::int32_t>(h.a);
    w.put<std::int32_t>(h.b);
    w.put<double>(h.shear);
  }
  for (double v : {s.void_ratio, s.sigma3, s.generation_friction, s.generation_void_ratio}) w.put<double>(v);
  w.str(s.preparation_key);
  const std::string payload = w.bytes();
  Writer file;
  file.bytes().append(kMagic, sizeof kMagic);
  file.put<std::uint32_t>(kSpecimenFormatVersion);
  file.put<std::uint64_t>(payload.size());
  file.bytes() += payload;
  file.put<std::uint64_t>(fnv1a(payload));
  return file.bytes();
}

SpecimenState decode_specimen(const std::string& bytes, const std::string& name) {
  const std::size_t header = sizeof kMagic + 4 + 8;
  if (bytes.size() < header || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw SpecimenFileError(name + ": not a porebox specimen file (no PBOXSPEC header)");
  std::uint32_t version;
  std::memcpy(&version, bytes.data() + 8, 4);
  if (version != kSpecimenFormatVersion)
    throw SpecimenFileError(name + ": specimen file format version " + std::to_string(version) +
                            "; this porebox reads version " + std::to_string(kSpecimenFormatVersion) +
                            " (prepare the specimen again)");
  std::uint64_t payload;
  std::memcpy(&payload, bytes.data() + 12, 8);
  if (payload > bytes.size() || bytes.size() - header - 8 < payload || bytes.size() < header + 8)
    throw SpecimenFileError(name + ": truncated specimen file (" + std::to_string(bytes.size()) +
                            " bytes; the header promises " + std::to_string(payload + header + 8) + ")");
  if (bytes.size() != header + payload + 8)
    throw SpecimenFileError(name + ": specimen file has " + std::to_string(bytes.size() - header - payload - 8) +
                            " bytes after its end");
  std::uint64_t sum;
  std::memcpy(&sum, bytes.data() + header + payload, 8);
  if (sum != fnv1a(bytes.substr(header, payload)))
    throw SpecimenFileError(name + ": corrupted specimen file (checksum mismatch)");
  Reader r(bytes, header, header + payload, name);
  SpecimenState s;
  s.bodies.resize(r.count(kBodyBytes));
  for (BodyState& b : s.bodies) {
    const std::uint8_t k = r.get<std::uint8_t>();
    if (k > std::uint8_t(Kind::wall)) r.fail("an unknown body kind");
    b.kind = Kind(k);
    for (double* v : {&b.radius, &b.density, &b.mass, &b.inertia, &b.x, &b.y, &b.angle, &b.vx, &b.vy, &b.w, &b.nx,
                      &b.ny, &b.half_length})
      *v = r.get<double>();
  }
  for (const BodyState& b : s.bodies) {
    for (double v : {b.radius, b.density, b.mass, b.inertia, b.x, b.y, b.angle, b.vx, b.vy, b.w, b.nx, b.ny,
                     b.half_length})
      if (!std::isfinite(v)) r.fail("a non-finite number");
    if (b.kind != Kind::wall && !(b.radius > 0 && b.mass > 0 && b.inertia > 0)) r.fail("a disk without size or mass");
    if (b.kind == Kind::wall && !(std::fabs(std::hypot(b.nx, b.ny) - 1.0) < 1e-9 && b.half_length > 0))
      r.fail("a wall without a unit normal");
  }
  const std::size_t n = s.bodies.size();
  auto ints = [&](std::vector<int>& v) {
    v.resize(r.count(4));
    for (int& i : v) i = r.index(n);
  };
  ints(s.grains);
  ints(s.beads);
  s.bead_radius = r.get<double>();
  s.spacing = r.get<double>();
  s.link_length = r.get<double>();
  s.bottom = r.index(n);
  s.top = r.index(n);
  s.history.resize(r.count(16));
  for (auto& h : s.history) {
    h.a = r.index(n);
    h.b = r.index(n);
    h.shear = r.get<double>();
  }
  for (double* v : {&s.void_ratio, &s.sigma3, &s.generation_friction, &s.generation_void_ratio}) *v = r.get<double>();
  s.preparation_key = r.str();
  if (!r.at_end()) r.fail("data after the last field");
  for (int i : s.grains)
    if (i < 0 || s.bodies[i].kind != Kind::grain) r.fail("a grain index that is not a grain");
  for (int i : s.beads)
    if (i < 0 || s.bodies[i].kind != Kind::bead) r.fail("a bead index that is not a bead");
  for (int i : {s.bottom, s.top})
    if (i >= 0 && s.bodies[i].kind != Kind::wall) r.fail("a wall index that is not a wall");
  return s;
}

void save_specimen(const std::string& path, const SpecimenState& s) { write_file_atomic(path, encode_specimen(s)); }

SpecimenState load_specimen(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SpecimenFileError(path + ": cannot open the specimen file");
  std::stringstream ss;
  ss << in.rdbuf();
  return decode_specimen(ss.str(), path);
}

}  // namespace porebox
