#pragma once
// The time step: each room's bound on the explicit step, combined here. The contact
// springs' is the engine's critical step (engine/dem_world.h: critical_time_step) on
// the lightest disk and the stiffest spring; the pore fluid's are the overlay's own
// (fluid/fluid_time_steps.h), on the specimen the scene's grains could make.
#include <string>

#include "scene/scene.h"

namespace porebox {

// The stable time step of each mechanism the scene has, s, and the smallest. The
// contact springs' is the critical step itself (the scene's safety factor applies to
// it); the others already carry their own factors.
struct StableTimeSteps {
  double contact = 0;              // 2 sqrt(m_min / kn_max), 2 sqrt(m_min / (3 ks_max))
  double rolling = INFINITY;       // the rolling spring with the tangential one (engine: rolling_time_step)
  double fluid = INFINITY;         // a membrane bead on the pore fluid of its cell
  double grains_fluid = INFINITY;  // a grain on the pressure increment of the cells it straddles
  double fixed_point = INFINITY;   // the paper's fixed-point iteration converging (bound < 1)
  double fluid_limit() const { return std::min({fluid, grains_fluid, fixed_point}); }
  double springs() const { return std::min(contact, rolling); }  // the contact springs' bound, s
  double limit() const { return std::min(springs(), fluid_limit()); }
  const char* limited_by(double safety = 1.0) const;
  // Each bound in words: "contact springs on the lightest disk 1.7e-06 s, ...".
  std::string each() const;
};
StableTimeSteps stable_time_steps(const Scene& scene);

// The time step: scene.time.dt, or safety x the critical step of the lightest disk
// on the stiffest spring, within the fluid's bounds. Throws SceneError (naming `file`)
// if a given dt exceeds the stable one.
double choose_time_step(const Scene& scene, const std::string& file);

// The generation's step (grains and the box's walls only, before the membrane): at a
// fixed scene dt that one, else time.safety x the grains' own critical step, never
// below dt (2.2x the step with the membrane's beads at the paper's sizes).
double generation_time_step(const Scene& scene, double dt);

}  // namespace porebox
