#pragma once
// ParaView output of a shear (the scene's `vtk`): at each of its triggers, under DIR/vtk/,
//   bodies_NNNNNN.vtu      grains and beads as points: kind, radius, velocity, angular
//                          velocity, displacement and rotation since shear began, the
//                          contact force sum, contacts, local shear strain, the pore
//                          pressure of the body's cell
//   contacts_NNNNNN.vtp    the touching pairs as lines: normal and tangential force,
//                          sliding, overlap, normal
//   pore_grid_NNNNNN.vtr   the pore grid's cells (with a fluid): u, u / sigma3',
//                          porosity, permeability
//   walls_NNNNNN.vtp       the platens as lines, with the force they carry
// and one collection per kind (bodies.pvd, ...) that ties the frames to their time;
// each file's field data holds TimeValue, axial_strain and step. Every file is written
// whole (temp file, rename) before the collections list it, so a run that stops (a
// full disk included) leaves collections of complete files only.
#include <cstdint>
#include <string>
#include <vector>

#include "fluid/pore_fluid.h"
#include "observe/local_strain.h"
#include "scene/scene.h"
#include "specimen/assembly.h"

namespace porebox {

// What a checkpoint keeps: the targets left and the frames written.
struct VtkState {
  struct Frame {
    double time = 0, strain = 0;  // s, -
    std::int64_t step = 0;
    template <class V>
    void fields(V& v) {
      v("time", time);
      v("strain", strain);
      v("step", step);
    }
  };
  std::vector<double> targets;  // -, sorted, still to take: axial strains, or a cyclic test's cycles
  std::vector<Frame> frames;
  template <class V>
  void fields(V& v) {
    v("targets", targets);
    v("frames", frames);
  }
};

class VtkOutput {
 public:
  VtkOutput(const Scene& scene, std::string dir);
  VtkState state() const { return s_; }
  void restore(const VtkState& saved) { s_ = saved; }  // a resumed run's
  // Whether take() at this step would write (it reads the contact records). `at`: the
  // axial strain, or a cyclic test's cycles.
  bool due(double at, long long step, bool last) const;
  // At this step's positions and forces, when due.
  void take(const Assembly& a, const PoreFluid* fluid, const std::vector<BodyPose>& reference, double at,
            double strain, double sigma3, bool last);
  // A frame now, due or not (a cyclic test's moments of liquefaction).
  void take_now(const Assembly& a, const PoreFluid* fluid, const std::vector<BodyPose>& reference, double strain,
                double sigma3);
  int frames() const { return int(s_.frames.size()); }

 private:
  bool target_due(double at, bool last) const;
  double axis_end() const;  // the end of the test on its axis
  void write_collections() const;

  const Scene& scene_;
  const Vtk& params_;
  std::string dir_;
  VtkState s_;
};

}  // namespace porebox
