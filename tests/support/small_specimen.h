#pragma once
// A small prepared specimen (150 grains, 80 beads, 100 kPa) shared by the tests
// that need a real packing; prepared once per test run (about a second).
#include "sim/time_step.h"
#include "sim/preparation.h"
#include "scene/scene_load.h"

namespace porebox::testing {

inline const Scene& small_scene() {
  static const Scene s = load_scene_text(R"({
      "grains": {"count": 150},
      "membrane": {"beads": 80},
      "walls": {},
      "consolidation": {"sigma3": 100e3},
      "generation": {"friction": 0.1}
    })", "small.json").scene;
  return s;
}

inline double small_dt() { return choose_time_step(small_scene(), "small.json"); }

inline const SpecimenState& small_specimen() {
  static const SpecimenState s = prepare_specimen(small_scene(), small_dt(), 0.1, StageIO{});
  return s;
}

}  // namespace porebox::testing
