#pragma once
// How a world lays its grains out in memory: as they were added, or along a
// space-filling curve (DemWorld::renumber_along_curve). A setting of the process, as
// the thread count is: the outputs are the same either way, only the cost differs, so
// tests and benchmarks compare the two and runs take the faster.
namespace porebox {

enum class BodyOrder { as_built, along_curve };

void set_body_order(BodyOrder order);  // along_curve unless set
BodyOrder body_order();

}  // namespace porebox
