#pragma once
// Specimen preparation (the paper's procedure, steps 1-3):
//   generate    radii / shrink at random non-overlapping places in a loose box,
//               grow to full size, close the box walls (servo) to generation.pressure
//               with the generation friction until settled;
//   enclose     the side walls give way to the membrane ring, top and bottom walls
//               move onto the ring's beads;
//   consolidate membrane pressure and wall servo at sigma3 (drained) until
//               equilibrium: |sigma1 - sigma3| / sigma3 < stress_tolerance and mean
//               unbalanced / mean contact force < consolidation.unbalanced.
// With generation.target_void_ratio the generation friction is tuned toward the void
// ratio after consolidation (sim/friction_search.h).
#include <iosfwd>
#include <string>

#include "specimen/assembly.h"
#include "base/output_files.h"
#include "sim/watch.h"

namespace porebox {

struct StageIO {
  SeriesWriter* preparation_csv = nullptr;  // a row every few hundred steps
  std::ostream* progress = nullptr;         // terminal progress, nullptr = quiet
  Watch* watch = nullptr;                   // an onlooker of the stages (sim/watch.h), nullptr = none
};

std::vector<std::string> preparation_columns();

// One preparation at a given generation friction, all of it at dt.
SpecimenState prepare_specimen(const Scene& scene, double dt, double generation_friction, const StageIO& io);
// The preparation the scene asks for (tuned when it has a target void ratio).
// `tuning` receives one line per trial.
SpecimenState prepare(const Scene& scene, double dt, const StageIO& io, std::string* tuning);

// The resolved settings a prepared specimen depends on (not the test's friction or
// the shear settings): specimens with equal keys are interchangeable.
std::string preparation_key(const Scene& scene);

}  // namespace porebox
