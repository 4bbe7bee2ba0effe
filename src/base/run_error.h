#pragma once
// A run, study or reproduce refused before it starts: options that do not go together,
// an output directory in use, a variant or a scene directory that is not there. The
// command line prints its message and exits 2 (base/exit_code.h); Python raises
// porebox.RunError. A refused scene or study file is a SceneError (scene/scene_fields.h).
#include <stdexcept>
#include <string>

namespace porebox {

class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace porebox
