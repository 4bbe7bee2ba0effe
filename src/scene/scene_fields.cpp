#include "scene/scene_fields.h"

#include <algorithm>
#include <cstdio>
#include <limits>

namespace porebox {

std::string Range::text() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (!has_lo && !has_hi) return "";
  if (has_lo && !has_hi) return std::string(lo_open ? "> " : ">= ") + format_number(lo);
  if (!has_lo && has_hi) return std::string(hi_open ? "< " : "<= ") + format_number(hi);
  return std::string("in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
         (hi_open ? ")" : "]");
}

std::string describe_json(const json& j) {
  std::string d = j.dump();
  if (d.size() > 60) d = d.substr(0, 57) + "...";
  switch (j.type()) {
    case json::value_t::string: return "string " + d;
    case json::value_t::object: return "object " + d;
    case json::value_t::array: return "array " + d;
    case json::value_t::boolean: return "boolean " + d;
    case json::value_t::null: return "null";
    default: return d;
  }
}

JsonReader::JsonReader(const json& object, std::string path, const std::string& file)
    : object_(object), path_(std::move(path)), file_(file) {
  if (!object_.is_object()) throw SceneError(file_, path_, "an object", describe_json(object_));
}

void JsonReader::fail(const char* key, const std::string& expected, const std::string& found) const {
  throw SceneError(file_, child(key), expected, found);
}

const json* JsonReader::find(const char* key) {
  seen_.push_back(key);
  auto it = object_.find(key);
  return it == object_.end() ? nullptr : &*it;
}

static std::string with_unit(std::string what, const char* unit) {
  if (unit && *unit) what += " (" + std::string(unit) + ")";
  return what;
}

void JsonReader::number(const char* key, double& value, const char* unit, Range range, const char*) {
  const json* j = find(key);
  if (!j) return;
  std::string expected = "a number";
  if (!range.text().empty()) expected += " " + range.text();
  expected = with_unit(expected, unit);
  if (!j->is_number()) fail(key, expected, describe_json(*j));
  const double v = j->get<double>();
  if (!range.contains(v)) fail(key, expected, format_number(v));
  value = v;
}

void JsonReader::integer(const char* key, std::int64_t& value, Range range, const char*) {
  const json* j = find(key);
  if (!j) return;
  std::string expected = "a whole number";
  if (!range.text().empty()) expected += " " + range.text();
  const bool whole = j->is_number_integer() ||
                     (j->is_number_float() && std::floor(j->get<double>()) == j->get<double>() &&
                      std::fabs(j->get<double>()) < 9.0e15);
  if (!whole) fail(key, expected, describe_json(*j));
  const double v = j->get<double>();
  if (!range.contains(v)) fail(key, expected, describe_json(*j));
  value = j->is_number_unsigned() ? static_cast<std::int64_t>(j->get<std::uint64_t>()) : j->get<std::int64_t>();
}

void JsonReader::integer(const char* key, int& value, Range range, const char* help) {
  Range r = range;
  r.lo = std::max(r.lo, double(std::numeric_limits<int>::min()));
  r.hi = std::min(r.hi, double(std::numeric_limits<int>::max()));
  std::int64_t v = value;
  integer(key, v, r, help);
  value = static_cast<int>(v);
}

void JsonReader::flag(const char* key, bool& value, const char*) {
  const json* j = find(key);
  if (!j) return;
  if (!j->is_boolean()) fail(key, "true or false", describe_json(*j));
  value = j->get<bool>();
}

void JsonReader::text(const char* key, std::string& value, const char*) {
  const json* j = find(key);
  if (!j) return;
  if (!j->is_string()) fail(key, "a string", describe_json(*j));
  value = j->get<std::string>();
}

static std::string one_of(const std::vector<std::string>& options) {
  std::string s = "one of ";
  for (std::size_t i = 0; i < options.size(); ++i) s += (i ? ", \"" : "\"") + options[i] + "\"";
  return s;
}

void JsonReader::choice(const char* key, std::string& value, std::vector<std::string> options, const char*) {
  const json* j = find(key);
  if (!j) return;
  if (!j->is_string()) fail(key, one_of(options), describe_json(*j));
  const auto v = j->get<std::string>();
  if (std::find(options.begin(), options.end(), v) == options.end()) fail(key, one_of(options), describe_json(*j));
  value = v;
}

void JsonReader::numbers(const char* key, std::vector<double>& value, const char* unit, Range each,
                         std::size_t min_count, std::size_t max_count, const char*) {
  const json* j = find(key);
  if (!j) return;
  std::string expected = "an array of " + std::to_string(min_count) +
                         (max_count == min_count ? "" : " to " + std::to_string(max_count)) + " numbers";
  if (!each.text().empty()) expected += " " + each.text();
  expected = with_unit(expected, unit);
  if (!j->is_array() || j->size() < min_count || j->size() > max_count) fail(key, expected, describe_json(*j));
  std::vector<double> out;
  for (std::size_t i = 0; i < j->size(); ++i) {
    const json& e = (*j)[i];
    if (!e.is_number() || !each.contains(e.get<double>()))
      throw SceneError(file_, child(key) + "/" + std::to_string(i), with_unit("a number " + each.text(), unit),
                       describe_json(e));
    out.push_back(e.get<double>());
  }
  value = out;
}

void JsonReader::finish() const {
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    if (std::find(seen_.begin(), seen_.end(), it.key()) != seen_.end()) continue;
    std::string known;
    for (std::size_t i = 0; i < seen_.size(); ++i) known += (i ? ", " : "") + seen_[i];
    throw SceneError(file_, child(it.key().c_str()), "a known key (one of: " + known + ")",
                     "unknown key \"" + it.key() + "\"");
  }
}

void DocWriter::number(const char* key, double& v, const char* unit, Range r, const char* help) {
  add(key, "number", format_number(v), unit ? unit : "", r.text(), help);
}

void DocWriter::choice(const char* key, std::string& v, std::vector<std::string> options, const char* help) {
  add(key, "string", "\"" + v + "\"", "", one_of(options), help);
}

void DocWriter::numbers(const char* key, std::vector<double>& v, const char* unit, Range each, std::size_t,
                        std::size_t, const char* help) {
  std::string def = "[";
  for (std::size_t i = 0; i < v.size(); ++i) def += (i ? ", " : "") + format_number(v[i]);
  def += "]";
  add(key, "numbers", def, unit ? unit : "", each.text().empty() ? "" : "each " + each.text(), help);
}

}  // namespace porebox
