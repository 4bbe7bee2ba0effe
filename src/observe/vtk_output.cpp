#include "observe/vtk_output.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "base/output_files.h"
#include "observe/snapshots.h"
#include "observe/vtk_writer.h"

namespace porebox {

namespace {

using Section = VtkXml::Section;

std::string frame_file(const char* kind, int index, const char* ext) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%06d.%s", kind, index, ext);
  return name;
}

void add_time(VtkXml& x, double time, double strain, long long step) {
  x.add(Section::field, "TimeValue", std::vector<double>{time});
  x.add(Section::field, "axial_strain", std::vector<double>{strain});
  x.add(Section::field, "step", std::vector<double>{double(step)});
}

// Each body's contact force sum (vector, N) and the sum of the magnitudes, from this
// step's records in pair order (the same in a resumed run).
void contact_sums(const DemWorld& w, std::vector<double>& f, std::vector<double>& magnitude) {
  f.assign(3 * std::size_t(w.size()), 0.0);
  magnitude.assign(std::size_t(w.size()), 0.0);
  for (const ContactRecord& c : w.contacts_in_pair_order()) {
    const double fx = c.fn * c.nx - c.fs * c.ny, fy = c.fn * c.ny + c.fs * c.nx;  // on b (t = rot90 n)
    const double m = std::hypot(c.fn, c.fs);
    f[3 * std::size_t(c.b)] += fx;
    f[3 * std::size_t(c.b) + 1] += fy;
    f[3 * std::size_t(c.a)] -= fx;
    f[3 * std::size_t(c.a) + 1] -= fy;
    magnitude[std::size_t(c.b)] += m;
    magnitude[std::size_t(c.a)] += m;
  }
}

std::string bodies_file(const Assembly& a, const PoreFluid* fluid, const std::vector<BodyPose>& ref, double time,
                        double strain, long long step) {
  const DemWorld& w = *a.world;
  std::vector<int> ids;
  for (int id = 0; id < w.size(); ++id)
    if (w.alive(id) && w.kind(id) != Kind::wall) ids.push_back(id);
  const std::size_t n = ids.size();
  std::vector<double> f, fm;
  contact_sums(w, f, fm);
  const std::vector<double> gamma = local_shear_strain(w, ref);
  std::vector<double> points(3 * n), velocity(3 * n), displacement(3 * n), force(3 * n);
  std::vector<double> radius(n), spin(n), rotation(n), force_sum(n), shear_strain(n), u(n);
  std::vector<std::int32_t> kind(n), contacts(n);
  std::vector<std::int64_t> id64(n), connectivity(n), offsets(n);
  std::vector<std::uint8_t> types(n, 1);  // VTK_VERTEX
  for (std::size_t k = 0; k < n; ++k) {
    const int id = ids[k];
    const Vec2 p = w.position(id), v = w.velocity(id);
    points[3 * k] = p.x;
    points[3 * k + 1] = p.y;
    velocity[3 * k] = v.x;
    velocity[3 * k + 1] = v.y;
    const bool has_ref = std::size_t(id) < ref.size();
    displacement[3 * k] = has_ref ? p.x - ref[std::size_t(id)].x : 0.0;
    displacement[3 * k + 1] = has_ref ? p.y - ref[std::size_t(id)].y : 0.0;
    rotation[k] = has_ref ? w.angle(id) - ref[std::size_t(id)].angle : 0.0;
    force[3 * k] = f[3 * std::size_t(id)];
    force[3 * k + 1] = f[3 * std::size_t(id) + 1];
    force_sum[k] = fm[std::size_t(id)];
    radius[k] = w.radius(id);
    spin[k] = w.spin(id);
    shear_strain[k] = std::size_t(id) < gamma.size() ? gamma[std::size_t(id)] : NAN;
    if (fluid) u[k] = fluid->pressure_at(p.x, p.y);
    kind[k] = std::int32_t(w.kind(id));
    contacts[k] = w.contact_count(id);
    id64[k] = id;
    connectivity[k] = std::int64_t(k);
    offsets[k] = std::int64_t(k + 1);
  }
  VtkXml x(VtkXml::Type::unstructured_grid, n, n);
  add_time(x, time, strain, step);
  x.add(Section::point, "id", id64);
  x.add(Section::point, "kind", kind);  // 0 grain, 1 bead
  x.add(Section::point, "radius", radius);
  x.add(Section::point, "velocity", velocity, 3);
  x.add(Section::point, "angular_velocity", spin);
  x.add(Section::point, "displacement", displacement, 3);
  x.add(Section::point, "rotation", rotation);
  x.add(Section::point, "contact_force", force, 3);
  x.add(Section::point, "contact_force_magnitude_sum", force_sum);
  x.add(Section::point, "contacts", contacts);
  x.add(Section::point, "local_shear_strain", shear_strain);
  if (fluid) x.add(Section::point, "pore_pressure", u);
  x.add(Section::points, "", points, 3);
  x.add(Section::cells, "connectivity", connectivity);
  x.add(Section::cells, "offsets", offsets);
  x.add(Section::cells, "types", types);
  return x.str();
}

// A .vtp of line cells: the points (x, y, z each) and the lines through them.
std::string with_lines(VtkXml& x, const std::vector<double>& points, const std::vector<std::int64_t>& connectivity,
                       const std::vector<std::int64_t>& offsets) {
  x.add(Section::points, "", points, 3);
  x.add(Section::lines, "connectivity", connectivity);
  x.add(Section::lines, "offsets", offsets);
  return x.str();
}

std::string contacts_file(const DemWorld& w, double time, double strain, long long step) {
  const std::vector<ContactRecord>& c = w.contacts_in_pair_order();
  const std::size_t n = c.size();
  std::vector<double> points(6 * n), fn(n), fs(n), overlap(n), normal(3 * n);
  std::vector<std::uint8_t> sliding(n);
  std::vector<std::int64_t> connectivity(2 * n), offsets(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 pa = w.kind(c[k].a) == Kind::wall ? Vec2(c[k].cx, c[k].cy) : w.position(c[k].a);
    const Vec2 pb = w.position(c[k].b);
    points[6 * k] = pa.x;
    points[6 * k + 1] = pa.y;
    points[6 * k + 3] = pb.x;
    points[6 * k + 4] = pb.y;
    fn[k] = c[k].fn;
    fs[k] = c[k].fs;
    overlap[k] = c[k].overlap;
    normal[3 * k] = c[k].nx;
    normal[3 * k + 1] = c[k].ny;
    sliding[k] = c[k].sliding;
    connectivity[2 * k] = std::int64_t(2 * k);
    connectivity[2 * k + 1] = std::int64_t(2 * k + 1);
    offsets[k] = std::int64_t(2 * k + 2);
  }
  VtkXml x(VtkXml::Type::poly_data, 2 * n, n);
  add_time(x, time, strain, step);
  x.add(Section::cell, "normal_force", fn);
  x.add(Section::cell, "tangential_force", fs);
  x.add(Section::cell, "sliding", sliding);
  x.add(Section::cell, "overlap", overlap);
  x.add(Section::cell, "normal", normal, 3);
  return with_lines(x, points, connectivity, offsets);
}

std::string pore_grid_file(const PoreFluid& fluid, double sigma3, double time, double strain, long long step) {
  const PoreGrid& g = fluid.grid();
  std::vector<double> xs(std::size_t(g.nx()) + 1), ys(std::size_t(g.ny()) + 1), zs{0.0};
  for (int i = 0; i <= g.nx(); ++i) xs[std::size_t(i)] = g.x0() + i * g.dx();
  for (int j = 0; j <= g.ny(); ++j) ys[std::size_t(j)] = g.y0() + j * g.dy();
  std::vector<double> ratio = fluid.pressure();
  for (double& r : ratio) r /= sigma3;  // excess pore pressure over the consolidation stress
  VtkXml x(VtkXml::Type::rectilinear_grid, 0, 0);
  x.set_extent(g.nx(), g.ny());
  add_time(x, time, strain, step);
  x.add(Section::cell, "pore_pressure", fluid.pressure());
  x.add(Section::cell, "pore_pressure_ratio", ratio);
  x.add(Section::cell, "porosity", fluid.porosity());
  x.add(Section::cell, "permeability", fluid.permeability());
  x.add(Section::coordinates, "x", xs);
  x.add(Section::coordinates, "y", ys);
  x.add(Section::coordinates, "z", zs);
  return x.str();
}

std::string walls_file(const DemWorld& w, double time, double strain, long long step) {
  std::vector<double> points, force;
  std::vector<std::int64_t> connectivity, offsets, ids;
  for (int id = 0; id < w.size(); ++id) {
    if (!w.alive(id) || w.kind(id) != Kind::wall) continue;
    const Vec2 p = w.position(id), n = w.wall_normal(id);
    const double h = w.wall_half_length(id);
    const std::int64_t k = std::int64_t(ids.size());
    points.insert(points.end(), {p.x + h * n.y, p.y - h * n.x, 0.0, p.x - h * n.y, p.y + h * n.x, 0.0});
    force.insert(force.end(), {w.force_x(id), w.force_y(id), 0.0});
    connectivity.insert(connectivity.end(), {2 * k, 2 * k + 1});
    offsets.push_back(2 * k + 2);
    ids.push_back(id);
  }
  VtkXml x(VtkXml::Type::poly_data, 2 * ids.size(), ids.size());
  add_time(x, time, strain, step);
  x.add(Section::cell, "id", ids);
  x.add(Section::cell, "force", force, 3);
  return with_lines(x, points, connectivity, offsets);
}

}  // namespace

// A monotonic test's targets are axial strains, a cyclic test's cycles.
VtkOutput::VtkOutput(const Scene& scene, std::string dir)
    : scene_(scene), params_(*scene.vtk), dir_(std::move(dir) + "/vtk") {
  const double end = axis_end();
  const bool cyclic = bool(scene.shear->cyclic);
  std::vector<double> t = cyclic ? params_.at_cycles : params_.at_strains;
  const double every = cyclic ? params_.every_cycles : params_.interval_strain;
  if (every > 0)
    for (int k = 0; k * every <= end + 1e-12; ++k) t.push_back(k * every);
  s_.targets = strain_targets(t, end);
  std::filesystem::create_directories(dir_);
}

double VtkOutput::axis_end() const {
  return scene_.shear->cyclic ? scene_.shear->cyclic->cycles : scene_.shear->axial_strain_end;
}

bool VtkOutput::target_due(double at, bool last) const {
  return !s_.targets.empty() &&
         (at >= s_.targets.front() - 1e-12 || (last && s_.targets.front() >= axis_end() - 1e-9));
}

bool VtkOutput::due(double at, long long step, bool last) const {
  return target_due(at, last) || (params_.every_steps > 0 && step % params_.every_steps == 0);
}

void VtkOutput::take(const Assembly& a, const PoreFluid* fluid, const std::vector<BodyPose>& reference, double at,
                     double strain, double sigma3, bool last) {
  if (!due(at, a.steps, last)) return;
  while (target_due(at, last)) s_.targets.erase(s_.targets.begin());  // one frame for every target passed
  take_now(a, fluid, reference, strain, sigma3);
}

void VtkOutput::take_now(const Assembly& a, const PoreFluid* fluid, const std::vector<BodyPose>& reference,
                         double strain, double sigma3) {
  const int k = int(s_.frames.size());
  const DemWorld& w = *a.world;
  write_file_atomic(dir_ + "/" + frame_file("bodies", k, "vtu"), bodies_file(a, fluid, reference, a.time, strain, a.steps));
  if (params_.contacts) write_file_atomic(dir_ + "/" + frame_file("contacts", k, "vtp"), contacts_file(w, a.time, strain, a.steps));
  if (params_.pore_grid && fluid)
    write_file_atomic(dir_ + "/" + frame_file("pore_grid", k, "vtr"), pore_grid_file(*fluid, sigma3, a.time, strain, a.steps));
  if (params_.walls) write_file_atomic(dir_ + "/" + frame_file("walls", k, "vtp"), walls_file(w, a.time, strain, a.steps));
  s_.frames.push_back({a.time, strain, a.steps});
  write_collections();
}

void VtkOutput::write_collections() const {
  struct Kind {
    const char* name;
    const char* ext;
    bool on;
  };
  const bool grid = params_.pore_grid && scene_.fluid.has_value();
  for (const Kind& kind : {Kind{"bodies", "vtu", true}, Kind{"contacts", "vtp", params_.contacts},
                           Kind{"pore_grid", "vtr", grid}, Kind{"walls", "vtp", params_.walls}}) {
    if (!kind.on) continue;
    std::vector<PvdEntry> entries;
    for (std::size_t k = 0; k < s_.frames.size(); ++k) entries.push_back({s_.frames[k].time, frame_file(kind.name, int(k), kind.ext)});
    write_file_atomic(dir_ + "/" + kind.name + ".pvd", pvd_text(entries));
  }
}

}  // namespace porebox
