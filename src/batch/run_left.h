#pragma once
// What a run directory holds of a given scene, the one test a batch's --resume and a
// study's variant make before they run it again: a run is trusted for agreeing with the
// scene asked for (its scene.json hashes the same), never for being there.
#include <string>

#include "scene/scene.h"

namespace porebox {

struct RunLeft {
  bool of_scene = false;    // a run of this scene is there (else nothing below holds)
  std::string status;       // its summary's status ("" without a readable summary)
  bool checkpoint = false;  // it left a checkpoint to resume from
};

RunLeft run_left(const std::string& dir, const Scene& scene);

}  // namespace porebox
