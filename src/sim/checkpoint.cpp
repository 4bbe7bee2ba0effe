#include "sim/checkpoint.h"

#include "base/binary_file.h"
#include "base/output_files.h"
#include "base/state_fields.h"
#include "scene/scene_load.h"
#include "specimen/specimen_file.h"

namespace porebox {

namespace {
constexpr char kMagic[9] = "PBOXCKPT";
}

std::string scene_hash(const Scene& scene) {
  Scene s = scene;
  s.porebox.reset();
  return std::to_string(fnv1a(resolved_json(s).dump()));
}

const std::string& Checkpoint::part(const std::string& name, const std::string& file) const {
  for (const PartState& p : parts)
    if (p.name == name) return p.bytes;
  throw StateFileError(file + ": the checkpoint keeps no state of the part '" + name +
                       "' (written for another stage): run the scene again");
}

std::string encode_checkpoint(const Checkpoint& c) {
  BinaryWriter w;
  w.str(encode_specimen_payload(c.bodies));
  StateWriter v(w);
  const_cast<Checkpoint&>(c).fields(v);  // the writer only reads the fields
  return wrap_state(kMagic, kCheckpointFormatVersion, w.bytes());
}

Checkpoint decode_checkpoint(const std::string& bytes, const std::string& name) {
  const auto range = unwrap_state(bytes, kMagic, kCheckpointFormatVersion, name, "checkpoint",
                                  "run the scene again");
  BinaryReader r(bytes, range.first, range.second, name, "checkpoint");
  Checkpoint c;
  const std::string specimen = r.str();
  {
    BinaryReader s(specimen, 0, specimen.size(), name, "checkpoint (its bodies)");
    c.bodies = decode_specimen_payload(s);
    if (!s.at_end()) s.fail("data after the bodies");
  }
  StateReader v(r);
  c.fields(v);
  if (!r.at_end()) r.fail("data after the last field");
  if (c.solver.link_impulses.size() != 3 * c.bodies.beads.size()) r.fail("link impulses for another ring");
  if (!(c.dt > 0)) r.fail("a time step that is not positive");
  if (c.series_bytes < 0) r.fail("a negative series length");
  return c;
}

void save_checkpoint(const std::string& path, const Checkpoint& c) { write_file_atomic(path, encode_checkpoint(c)); }

Checkpoint load_checkpoint(const std::string& path) {
  return decode_checkpoint(read_whole_file(path, "checkpoint"), path);
}

}  // namespace porebox
