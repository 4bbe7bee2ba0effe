#pragma once
// Settings of the process that change what a world's step costs, never its outputs (the
// same bits either way), as the thread count does: tests and benchmarks compare both
// sides, runs take the faster.
namespace porebox {

// How a world lays its grains out in memory: as they were added, or along a
// space-filling curve (DemWorld::renumber_along_curve).
enum class BodyOrder { as_built, along_curve };
void set_body_order(BodyOrder order);  // along_curve unless set
BodyOrder body_order();

// Who integrates the bodies without joints (the grains, the walls): porebox itself, in
// the pass that damps them (engine/box2d_external_bodies.h), or Box2D's island as it
// integrates the membrane's jointed beads.
enum class JointlessBodies { island, engine };
void set_jointless_bodies(JointlessBodies who);  // engine unless set
JointlessBodies jointless_bodies();

}  // namespace porebox
