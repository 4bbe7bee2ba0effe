#pragma once
// The biaxial shear stage (spec, Procedure 4): the top wall moves down at
// strain_rate x H0, the bottom wall stays, the membrane holds the cell (total
// lateral) stress at sigma3; stops at axial_strain_end. Writes series.csv rows and fills the
// test's results into the summary.
#include <iosfwd>

#include "assembly.h"
#include "output_files.h"

namespace porebox {

std::vector<std::string> series_columns(const Scene& scene);

// Runs the shear of `specimen` and writes into `summary` (a JSON object); fabric
// roses and frames go under `dir` (snapshots.h).
void run_biaxial_test(const Scene& scene, const SpecimenState& specimen, double dt, const std::string& dir,
                      SeriesWriter& series, std::ostream* progress, json& summary);

}  // namespace porebox
