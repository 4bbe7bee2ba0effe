#include "sim/biaxial_test.h"

#include <algorithm>
#include <memory>

#include "observe/local_strain.h"
#include "observe/shear_band.h"
#include "sim/axial_strain_end.h"
#include "sim/checkpointer.h"
#include "sim/constant_volume_servo.h"
#include "sim/cyclic_loading.h"
#include "sim/fluid_coupling.h"
#include "sim/lateral_wall_drive.h"
#include "sim/membrane_load.h"
#include "sim/series_recorder.h"
#include "sim/shear_progress.h"
#include "sim/snapshot_part.h"
#include "sim/step.h"
#include "sim/vtk_part.h"
#include "specimen/measure.h"
#include "specimen/servo.h"

namespace porebox {

namespace {

// The parts of a shear, in the order the step runs them: the lateral walls (when there
// are) or the cell pressure set (constant volume) before the membrane carries it, the end caps after it; the cyclic criteria,
// the end condition and the onlooker (which can end the test too) before the
// recorders, which write the last step; progress before the checkpoint. Monotonic or cyclic, drained, constant volume or coupled is
// which parts are here.
struct ShearParts {
  std::unique_ptr<LateralWallDrive> lateral;
  std::unique_ptr<ConstantVolumeServo> servo;
  MembraneLoad membrane;
  std::unique_ptr<SnapshotPart> snapshots;
  std::unique_ptr<CyclicLoading> cyclic;
  std::unique_ptr<AxialStrainEnd> end;
  std::unique_ptr<WatchPart> watch;
  std::unique_ptr<VtkPart> vtk;
  std::unique_ptr<SeriesRecorder> series;
  std::unique_ptr<ShearProgress> progress;
  std::unique_ptr<Checkpointer> checkpoints;
  std::vector<Part*> list;

  ShearParts(const Scene& scene, const ShearStart& start, double sigma3, const Assembly& a, const std::string& dir,
             SeriesWriter& writer, std::ostream* out, Watch* onlooker) {
    const Shear& shear = *scene.shear;
    const bool constant_volume = shear.method == ShearMethod::constant_volume;
    if (scene.lateral_walls)
      lateral = std::make_unique<LateralWallDrive>(constant_volume, sigma3, start.A0,
                                                   WallServo{0.5, scene.lateral_walls->contact.kn, 0.1});
    else if (constant_volume)
      servo = std::make_unique<ConstantVolumeServo>(AreaServo{shear.servo_stiffness, shear.servo_time}, start.A0, sigma3);
    snapshots = std::make_unique<SnapshotPart>(scene, dir, poses(*a.world));
    if (scene.vtk) vtk = std::make_unique<VtkPart>(scene, dir, *snapshots);
    if (shear.cyclic)
      cyclic = std::make_unique<CyclicLoading>(*shear.cyclic, sigma3, start.H0, scene.walls->contact.kn,
                                               scene.grains.median_diameter_by_mass(), scene.grains.density);
    else
      end = std::make_unique<AxialStrainEnd>(shear.axial_strain_end);
    series = std::make_unique<SeriesRecorder>(scene, writer, start.A0);
    progress = std::make_unique<ShearProgress>(out, name_of(shear.method), shear.cyclic ? shear.cyclic->cycles : shear.axial_strain_end);
    if (onlooker) watch = std::make_unique<WatchPart>(*onlooker, "shear", measures(scene));
    for (Part* p : std::initializer_list<Part*>{lateral.get(), servo.get(), &membrane, cyclic.get(), end.get(), watch.get(),
                                                snapshots.get(), vtk.get(), series.get(), progress.get()})
      if (p) list.push_back(p);
  }
  // What an onlooker is shown of a step: the row series.csv would have, with p'.
  WatchPart::MeasureFn measures(const Scene& scene) const {
    const SeriesRecorder* recorder = series.get();
    const std::vector<std::string> names = series_columns(scene);
    return [recorder, names](const StepContext& ctx) {
      const SeriesRow r = recorder->row(ctx);
      const std::vector<double> values = r.values();
      Measures m;
      for (std::size_t k = 0; k < names.size(); ++k) m.emplace_back(names[k], values[k]);
      const std::string p = series_column(&SeriesRow::mean_effective_stress);
      if (std::find(names.begin(), names.end(), p) == names.end())
        m.emplace_back(p, 0.5 * (r.sigma1_eff + r.sigma3_eff));
      return m;
    };
  }
  void add(std::unique_ptr<Checkpointer> c) {
    checkpoints = std::move(c);
    list.push_back(checkpoints.get());
  }
};

ShearStart shear_start(const Assembly& a, const Shear& shear) {
  ShearStart s;
  s.H0 = specimen_height(a);
  s.A0 = specimen_area(a);
  s.e0 = void_ratio(a);
  s.v = shear.cyclic ? 0.0 : shear.strain_rate * s.H0;  // cyclic: the loading drives the platen
  return s;
}

std::unique_ptr<PoreFluid> pore_fluid(const Scene& scene, const Assembly& a, double e0, const Checkpoint* resumed) {
  Fluid fluid = *scene.fluid;
  fluid.permeability = permeability_used(scene);
  auto f = std::make_unique<PoreFluid>(fluid, scene.grains.bulk_modulus, median_diameter(a), e0);
  if (resumed) f->set_state(resumed->fluid);
  return f;
}

// What the test reports besides its curves.
void summarise(const Scene& scene, const StepContext& ctx, const ShearStart& start, const ShearParts& parts,
               const FluidCoupling& coupling, Summary& summary) {
  const Assembly& a = ctx.a;
  const DemWorld& w = *a.world;
  summary.method = name_of(scene.shear->method);
  summary.void_ratio_initial = start.e0;
  summary.sigma3_Pa = ctx.sigma3;
  summary.friction = scene.grains.contact.friction;
  for (const Part* p : parts.list) p->summarise(ctx, summary);
  summary.axial_strain_final = ctx.strain;
  summary.loading_velocity_m_per_s = start.v;
  if (coupling.fluid) {
    summary.fluid_balance_max_rel_error = coupling.fluid->max_balance_error();
    summary.fluid_cells = scene.fluid->cells_x * scene.fluid->cells_y;
    summary.permeability_m_per_s = permeability_used(scene);
  }
  // How the specimen failed: a shear band concentrates the local shear strain, bulging
  // widens the middle.
  const Snapshots& snapshots = parts.snapshots->snapshots();
  const std::vector<double> gamma = local_shear_strain(w, snapshots.reference());
  summary.shear_localisation_index = localisation_index(gamma);
  if (!parts.cyclic) {
    SpecimenMeasures m;
    measure_specimen(a, m);
    const double d = 0.5 * (scene.grains.diameter_min + scene.grains.diameter_max);
    std::vector<Vec2> centres;
    for (int id = 0; id < w.size(); ++id) centres.push_back(w.position(id));
    const ShearBandVoidRatios band =
        shear_band_void_ratios(interior_region(a, m.boundary, d), grain_disks(a), centres, gamma, d);
    summary.void_ratio_band_final = band.band;
    summary.void_ratio_outside_band_final = band.outside;
    summary.band_area_fraction_final = band.band_area_fraction;
  }
  summary.bulge_ratio = bulge_ratio(a);
  summary.contacts_final = std::int64_t(w.contacts().size());
  const double shear_seconds = parts.checkpoints->shear_wall_time();
  int bodies = 0;
  for (int id = 0; id < w.size(); ++id) bodies += w.alive(id) && w.kind(id) != Kind::wall;
  summary.shear_wall_time_s = shear_seconds;
  summary.ns_per_particle_step = 1e9 * shear_seconds / (double(a.steps) * bodies);
  summary.steps = a.steps;
  summary.dt_s = a.dt;
}

}  // namespace

void run_biaxial_test(const Scene& scene, const SpecimenState& specimen, double dt, const std::string& dir,
                      SeriesWriter& series, std::ostream* progress, Summary& summary, const ShearOptions& opt) {
  const double sigma3 = specimen.sigma3;
  const Checkpoint* resumed = opt.resume;
  // A resumed run rebuilds the world from the checkpoint's bodies (same bodies, links
  // and order as the original) and puts back what Box2D carries between steps.
  Assembly a = build(resumed ? resumed->bodies : specimen, scene, shear_friction(scene), dt);
  DemWorld& w = *a.world;
  const ShearStart start = resumed ? resumed->start : shear_start(a, *scene.shear);
  if (resumed) {
    w.set_solver_state(resumed->solver);
    a.steps = resumed->steps;
    a.time = resumed->time;
  } else {
    w.set_wall_velocity(a.top, 0, -start.v);
    w.set_wall_velocity(a.bottom, 0, 0);
  }
  FluidCoupling coupling;
  if (scene.fluid) coupling.fluid = pore_fluid(scene, a, start.e0, resumed);
  ShearParts parts(scene, start, sigma3, a, dir, series, progress, opt.watch);
  const Checkpointer::Setup setup{opt.checkpoint_path, opt.checkpoint_every, scene_hash(scene), opt.written_by, dt,
                                  sigma3, start, resumed ? resumed->shear_wall_time : 0.0, opt.wall_time_before,
                                  opt.run_start, std::chrono::steady_clock::now()};
  parts.add(std::make_unique<Checkpointer>(setup, parts.list, coupling.fluid ? &coupling : nullptr, series,
                                           summary, summary));
  if (resumed)
    for (Part* p : parts.list)
      if (p->has_state()) p->restore(resumed->part(p->name(), opt.checkpoint_path), opt.checkpoint_path);
  const ShearClock clock{start.H0, scene.shear->cyclic ? scene.shear->cyclic->frequency : 0.0};
  EnergyGuard energy;
  Stage stage;
  stage.name = "shear";
  stage.parts = parts.list;
  stage.fluid = coupling.fluid ? &coupling : nullptr;
  stage.clock = &clock;
  stage.sigma3 = stage.cell_pressure = sigma3;
  stage.energy = &energy;
  StepContext ctx(a);
  w.set_damping_relative_to_neighbours(scene.damping.shear_frame == ShearFrame::neighbours);
  run_stage(stage, ctx);
  w.set_damping_relative_to_neighbours(false);
  w.set_recording(true);
  parts.progress->done(ctx);
  summarise(scene, ctx, start, parts, coupling, summary);
}

}  // namespace porebox
