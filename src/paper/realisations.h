#pragma once
// Several realisations of one test (the same scene with other seeds) taken together:
// the mean of every series column on a common strain grid, with its standard
// deviation, and the mean and standard deviation of every number of the summary.
#include <vector>

#include "paper/report.h"

namespace porebox {

// The mean test of `runs` (realisations of one test, at least one): each series column
// averaged at the first run's axial strains up to the shortest run's end (a column
// missing from a run is left out), and its summary as mean_json of theirs. Number, name
// and status are the first run's.
TestResult mean_result(const std::vector<const TestResult*>& runs);

// The standard deviation (n - 1 in the denominator) of each column of the mean, named
// "<column>_sd", beside the mean's own columns: what a plot with a band reads.
Series mean_series_with_sd(const std::vector<const TestResult*>& runs);

// Element by element over values of one shape: numbers averaged (null if any is not
// finite or missing), objects by key and arrays by index (the first value's keys and
// length), anything else the first value's.
json mean_json(const std::vector<json>& values);
// The same shape with each number's sample standard deviation (null below 2 values).
json sd_json(const std::vector<json>& values);

// Writes a Series as CSV, columns in name order with axial_strain first.
void write_series_csv(const std::string& path, const Series& s);

}  // namespace porebox
