#pragma once
// The report of `porebox reproduce`: one row per test of Table 6 from its
// summary.json and series.csv, and the paper's qualitative observations (spec, last
// section), each decided by a stated numeric criterion computed from the runs.
#include <map>
#include <string>
#include <vector>

#include "scene/scene_fields.h"

namespace porebox {

// A test's series.csv as columns by name.
struct Series {
  std::map<std::string, std::vector<double>> col;
  bool empty() const { return col.empty() || col.begin()->second.empty(); }
  const std::vector<double>& operator[](const std::string& name) const;
};
Series read_series(const std::string& csv_path);  // empty when missing or unreadable

struct TestResult {
  int number = 0;        // 1..9 (Table 6)
  std::string name;      // scene name, also its directory under the report
  std::string status;    // completed / failed / unstable / interrupted / missing
  json summary;          // its summary.json (null when missing)
  Series series;
};

// Rows and observations as JSON (report.json) and the same as Markdown (report.md).
json report_json(const std::vector<TestResult>& tests, double wall_time_s, bool quick);
std::string report_markdown(const json& report);
// Each observation's verdicts over several realisations (the same nine tests with other
// seeds): {"count", "observations": [{observation, verdicts, reproduced_in,
// evaluated_in}], "in_all", "in_majority", "in_none"}; report_markdown shows it.
json across_realisations(const std::vector<json>& reports);

}  // namespace porebox
