#include "paper/realisations.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "base/number_text.h"
#include "base/output_files.h"
#include "observe/series_row.h"

namespace porebox {

namespace {

// The series' axis: the axial strain's column.
const std::string& strain_column() {
  static const std::string c = series_column(&SeriesRow::axial_strain);
  return c;
}

// y of (x, y) at each of `at` (rising), by linear interpolation in one merge pass.
std::vector<double> resample(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& at) {
  std::vector<double> out(at.size());
  std::size_t i = 1;
  for (std::size_t k = 0; k < at.size(); ++k) {
    const double s = at[k];
    if (s <= x.front()) {
      out[k] = y.front();
      continue;
    }
    while (i < x.size() && x[i] < s) ++i;
    out[k] = i >= x.size() ? y.back() : y[i - 1] + (s - x[i - 1]) / (x[i] - x[i - 1]) * (y[i] - y[i - 1]);
  }
  return out;
}

// The strain grid of the mean: the first run's rows up to the shortest run's end.
std::vector<double> common_strains(const std::vector<const TestResult*>& runs) {
  double end = INFINITY;
  for (const TestResult* r : runs) {
    const auto& x = r->series[strain_column()];
    end = std::min(end, x.empty() ? -INFINITY : x.back());
  }
  std::vector<double> grid;
  for (double s : runs.front()->series[strain_column()])
    if (s <= end) grid.push_back(s);
  return grid;
}

// Each column resampled on `grid` for every run that has it.
template <class F>
void for_each_column(const std::vector<const TestResult*>& runs, const std::vector<double>& grid, F f) {
  for (const auto& [name, first] : runs.front()->series.col) {
    if (name == strain_column()) continue;
    std::vector<std::vector<double>> columns;
    for (const TestResult* r : runs) {
      const auto& x = r->series[strain_column()];
      const auto& y = r->series[name];
      if (y.size() == x.size() && x.size() >= 2) columns.push_back(resample(x, y, grid));
    }
    if (columns.size() == runs.size()) f(name, columns);
  }
}

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / double(v.size());
}
double sd_of(const std::vector<double>& v) {
  if (v.size() < 2) return NAN;
  const double m = mean_of(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / double(v.size() - 1));
}

template <class F>
json combine(const std::vector<json>& values, F reduce) {
  const json& first = values.front();
  if (first.is_number()) {
    std::vector<double> v;
    for (const json& x : values) {
      if (!x.is_number()) return nullptr;
      v.push_back(x.get<double>());
      if (!std::isfinite(v.back())) return nullptr;
    }
    const double r = reduce(v);
    return std::isfinite(r) ? json(r) : json(nullptr);
  }
  if (first.is_object()) {
    json out = json::object();
    for (auto it = first.begin(); it != first.end(); ++it) {
      std::vector<json> parts;
      for (const json& x : values) parts.push_back(x.is_object() && x.contains(it.key()) ? x[it.key()] : json(nullptr));
      out[it.key()] = combine(parts, reduce);
    }
    return out;
  }
  if (first.is_array()) {
    json out = json::array();
    for (std::size_t i = 0; i < first.size(); ++i) {
      std::vector<json> parts;
      for (const json& x : values) parts.push_back(x.is_array() && i < x.size() ? x[i] : json(nullptr));
      out.push_back(combine(parts, reduce));
    }
    return out;
  }
  return first;
}

}  // namespace

json mean_json(const std::vector<json>& values) {
  return values.empty() ? json(nullptr) : combine(values, mean_of);
}
json sd_json(const std::vector<json>& values) {
  return values.empty() ? json(nullptr) : combine(values, sd_of);
}

TestResult mean_result(const std::vector<const TestResult*>& runs) {
  TestResult m;
  m.number = runs.front()->number;
  m.name = runs.front()->name;
  m.status = runs.front()->status;
  std::vector<json> summaries;
  for (const TestResult* r : runs) summaries.push_back(r->summary);
  m.set_summary(mean_json(summaries));
  if (runs.front()->series.empty()) return m;
  const std::vector<double> grid = common_strains(runs);
  if (grid.size() < 2) return m;
  m.series.col[strain_column()] = grid;
  for_each_column(runs, grid, [&](const std::string& name, const std::vector<std::vector<double>>& columns) {
    std::vector<double> mean(grid.size(), 0.0);
    for (const auto& c : columns)
      for (std::size_t k = 0; k < grid.size(); ++k) mean[k] += c[k] / double(columns.size());
    m.series.col[name] = std::move(mean);
  });
  return m;
}

Series mean_series_with_sd(const std::vector<const TestResult*>& runs) {
  Series s = mean_result(runs).series;
  if (s.empty()) return s;
  const std::vector<double> grid = s[strain_column()];
  for_each_column(runs, grid, [&](const std::string& name, const std::vector<std::vector<double>>& columns) {
    std::vector<double> sd(grid.size(), 0.0), v(columns.size());
    for (std::size_t k = 0; k < grid.size(); ++k) {
      for (std::size_t i = 0; i < columns.size(); ++i) v[i] = columns[i][k];
      sd[k] = columns.size() > 1 ? sd_of(v) : 0.0;
    }
    s.col[name + "_sd"] = std::move(sd);
  });
  return s;
}

void write_series_csv(const std::string& path, const Series& s) {
  std::vector<std::string> names = {strain_column()};
  for (const auto& [name, v] : s.col)
    if (name != strain_column()) names.push_back(name);
  std::ostringstream out;
  for (std::size_t i = 0; i < names.size(); ++i) out << (i ? "," : "") << names[i];
  out << "\n";
  const std::size_t rows = s[strain_column()].size();
  for (std::size_t k = 0; k < rows; ++k) {
    for (std::size_t i = 0; i < names.size(); ++i) out << (i ? "," : "") << format_number(s[names[i]][k]);
    out << "\n";
  }
  write_file_atomic(path, out.str());
}

}  // namespace porebox
