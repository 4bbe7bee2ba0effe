#pragma once
// Plots as gnuplot scripts written next to the CSV they read, so a user can restyle
// them and run `gnuplot plots.gp` again; porebox runs gnuplot when it is installed
// (Debian: gnuplot-nox) and says how to get the PNGs when it is not.
#include <string>
#include <vector>

namespace porebox {

// The per-test figure (curves.png): void ratio, deviator, pore pressure (mean and
// per cell), sin phi', contacts, fabric anisotropy against axial strain.
// `cells` = fluid cells (0 without fluid) for the per-cell pressure lines, which
// start at column `first_cell_column` (1-based) of series.csv.
std::string curves_script(const std::string& title, int first_cell_column, int cells);

// The per-test figure of a cyclic test (curves.png): the effective stress path p'-q,
// the q-strain loops, ru against cycles (mean and per cell, from column
// first_ru_column, 1-based), the axial strain and its double amplitude, q and its
// target, and the coordination number against cycles.
std::string cyclic_script(const std::string& title, int first_ru_column, int cells);

struct CompareSeries {
  std::string label;  // legend entry
  std::string csv;    // path of its series.csv, relative to the script's directory
  bool band = false;  // shade +- the "<column>_sd" columns (a mean over realisations)
};
// One figure (png) comparing several tests: void ratio, deviator, pore pressure, sin phi'.
std::string compare_script(const std::string& title, const std::string& png, const std::vector<CompareSeries>& s);

// Writes `script` to dir/name and runs gnuplot on it in dir. Returns a line for the
// user: what was made, or how to make it.
std::string write_and_plot(const std::string& dir, const std::string& name, const std::string& script);

}  // namespace porebox
