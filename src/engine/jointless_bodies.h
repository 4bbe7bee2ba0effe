#pragma once
// Who integrates the bodies without joints (the grains, the walls): porebox itself, in the
// pass that damps them (engine/box2d_external_bodies.h), or Box2D's island as it integrates the
// membrane's jointed beads. A setting of the process, as the body order is: the outputs
// are the same bits either way, only the cost differs, so tests compare the two and runs
// take the faster.
namespace porebox {

enum class JointlessBodies { island, engine };

void set_jointless_bodies(JointlessBodies who);  // engine unless set
JointlessBodies jointless_bodies();

}  // namespace porebox
