#include "specimen/specimen_file.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "base/binary_file.h"
#include "base/state_fields.h"
#include "base/output_files.h"

namespace porebox {

namespace {

constexpr char kMagic[9] = "PBOXSPEC";

}  // namespace

std::string encode_specimen_payload(const SpecimenState& s) { return encode_fields(s); }

std::string encode_specimen(const SpecimenState& s) {
  return wrap_state(kMagic, kSpecimenFormatVersion, encode_specimen_payload(s));
}

SpecimenState decode_specimen(const std::string& bytes, const std::string& name) {
  const auto range = unwrap_state(bytes, kMagic, kSpecimenFormatVersion, name, "specimen file", "prepare the specimen again");
  BinaryReader r(bytes, range.first, range.second, name, "specimen file");
  SpecimenState s = decode_specimen_payload(r);
  if (!r.at_end()) r.fail("data after the last field");
  return s;
}

SpecimenState decode_specimen_payload(BinaryReader& r) {
  SpecimenState s;
  StateReader v(r);
  s.fields(v);
  for (const BodyState& b : s.bodies) {
    for (double v : {b.radius, b.density, b.mass, b.inertia, b.x, b.y, b.angle, b.vx, b.vy, b.w, b.nx, b.ny,
                     b.half_length})
      if (!std::isfinite(v)) r.fail("a non-finite number");
    if (b.kind > Kind::wall) r.fail("an unknown body kind");
    if (b.kind != Kind::wall && !(b.radius > 0 && b.mass > 0 && b.inertia > 0)) r.fail("a disk without size or mass");
    if (b.kind == Kind::wall && !(std::fabs(std::hypot(b.nx, b.ny) - 1.0) < 1e-9 && b.half_length > 0))
      r.fail("a wall without a unit normal");
  }
  const std::size_t n = s.bodies.size();
  auto index = [&](int i) {
    if (i < -1 || (i >= 0 && std::size_t(i) >= n)) r.fail("a body index out of range");
  };
  for (const std::vector<int>* list : {&s.grains, &s.beads})
    for (int i : *list) index(i);
  index(s.bottom);
  index(s.top);
  for (const ContactHistory& h : s.history) {
    if (h.a < 0 || h.b < 0 || std::size_t(h.a) >= n || std::size_t(h.b) >= n) r.fail("a contact's body index out of range");
    if (!std::isfinite(h.shear) || !std::isfinite(h.rolling)) r.fail("a non-finite contact force or moment");
  }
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
  return decode_specimen(read_whole_file(path, "specimen file"), path);
}

}  // namespace porebox
