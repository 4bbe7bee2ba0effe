#include "sim/checkpoint.h"

#include "base/binary_file.h"
#include "base/output_files.h"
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

std::string encode_checkpoint(const Checkpoint& c) {
  BinaryWriter w;
  w.str(c.scene_hash);
  w.str(c.written_by);
  w.put<double>(c.dt);
  w.str(encode_specimen_payload(c.bodies));
  w.put<double>(c.solver.inv_dt0);
  w.doubles(c.solver.link_impulses);
  w.doubles(c.solver.link_forces);
  const ShearLoopState& l = c.loop;
  for (double v : {l.H0, l.A0, l.e0, l.v, l.cell_pressure, l.area_error_max, l.u_max, l.u_min, l.strain_zero_u, l.u_prev,
                   l.next_row, l.drift_max, l.area_strain_prev, l.time, l.shear_wall_time, l.e_interior0})
    w.put<double>(v);
  w.put<std::int64_t>(l.last_row_step);
  w.put<std::int64_t>(l.steps);
  for (const auto* v : {&l.strain, &l.sin_phi, &l.deviator, &l.e, &l.sin_phi_contacts}) w.doubles(*v);
  w.put<std::uint64_t>(c.snapshots.reference.size());
  for (const BodyPose& p : c.snapshots.reference) {
    w.put<double>(p.x);
    w.put<double>(p.y);
    w.put<double>(p.angle);
  }
  w.doubles(c.snapshots.fabric_left);
  w.doubles(c.snapshots.frames_left);
  w.str(c.snapshots.record);
  w.str(c.vtk);
  w.str(c.cyclic);
  w.put<std::uint8_t>(c.fluid.present);
  if (c.fluid.present) {
    for (const auto* v : {&c.fluid.u, &c.fluid.u_star, &c.fluid.n1, &c.fluid.pore1, &c.fluid.factored}) w.doubles(*v);
    w.put<std::uint8_t>(c.fluid.first);
    w.put<double>(c.fluid.max_balance);
  }
  w.str(c.summary);
  w.put<std::uint64_t>(c.series_bytes);
  w.put<double>(c.wall_time);
  return wrap_state(kMagic, kCheckpointFormatVersion, w.bytes());
}

Checkpoint decode_checkpoint(const std::string& bytes, const std::string& name) {
  const auto range = unwrap_state(bytes, kMagic, kCheckpointFormatVersion, name, "checkpoint",
                                  "run the scene again");
  BinaryReader r(bytes, range.first, range.second, name, "checkpoint");
  Checkpoint c;
  c.scene_hash = r.str();
  c.written_by = r.str();
  c.dt = r.get<double>();
  const std::string specimen = r.str();
  {
    BinaryReader s(specimen, 0, specimen.size(), name, "checkpoint (its bodies)");
    c.bodies = decode_specimen_payload(s);
    if (!s.at_end()) s.fail("data after the bodies");
  }
  c.solver.inv_dt0 = r.get<double>();
  c.solver.link_impulses = r.doubles();
  c.solver.link_forces = r.doubles();
  ShearLoopState& l = c.loop;
  for (double* v : {&l.H0, &l.A0, &l.e0, &l.v, &l.cell_pressure, &l.area_error_max, &l.u_max, &l.u_min,
                    &l.strain_zero_u, &l.u_prev, &l.next_row, &l.drift_max, &l.area_strain_prev, &l.time, &l.shear_wall_time, &l.e_interior0})
    *v = r.get<double>();
  l.last_row_step = r.get<std::int64_t>();
  l.steps = r.get<std::int64_t>();
  for (auto* v : {&l.strain, &l.sin_phi, &l.deviator, &l.e, &l.sin_phi_contacts}) *v = r.doubles();
  if (l.sin_phi.size() != l.strain.size() || l.sin_phi_contacts.size() != l.strain.size() || l.deviator.size() != l.strain.size() || l.e.size() != l.strain.size())
    r.fail("curve columns of different lengths");
  c.snapshots.reference.resize(r.count(24));
  for (BodyPose& p : c.snapshots.reference) {
    p.x = r.get<double>();
    p.y = r.get<double>();
    p.angle = r.get<double>();
  }
  c.snapshots.fabric_left = r.doubles();
  c.snapshots.frames_left = r.doubles();
  c.snapshots.record = r.str();
  c.vtk = r.str();
  c.cyclic = r.str();
  c.fluid.present = r.get<std::uint8_t>() != 0;
  if (c.fluid.present) {
    for (auto* v : {&c.fluid.u, &c.fluid.u_star, &c.fluid.n1, &c.fluid.pore1, &c.fluid.factored}) *v = r.doubles();
    c.fluid.first = r.get<std::uint8_t>() != 0;
    c.fluid.max_balance = r.get<double>();
  }
  c.summary = r.str();
  c.series_bytes = r.get<std::uint64_t>();
  c.wall_time = r.get<double>();
  if (!r.at_end()) r.fail("data after the last field");
  if (c.solver.link_impulses.size() != 3 * c.bodies.beads.size()) r.fail("link impulses for another ring");
  if (!(c.dt > 0)) r.fail("a time step that is not positive");
  return c;
}

void save_checkpoint(const std::string& path, const Checkpoint& c) { write_file_atomic(path, encode_checkpoint(c)); }

Checkpoint load_checkpoint(const std::string& path) {
  return decode_checkpoint(read_whole_file(path, "checkpoint"), path);
}

}  // namespace porebox
