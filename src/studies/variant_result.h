#pragma once
// A study variant's result (its result.json, one entry of study.json's `variants`): which
// variant it is, how it ended and what it cost, typed and named once in the field list
// (VariantResult::fields); beside them the kind's own values by name (its measures,
// extras and what its checks read), written at the same level of the file.
#include <cstdint>
#include <optional>
#include <string>

#include "base/run_status.h"
#include "scene/scene_fields.h"

namespace porebox {

struct VariantResult {
  std::string id;                       // "c<curve>v<index>", with seeds "c<curve>v<index>s<seed>"
  int curve = 0;                        // -, the curve's index in the study file
  int index = 0;                        // -, the value's index along the curve
  std::string label;                    // the varied settings and their values
  std::int64_t seed = 0;                // -, the realisation (0: the scene's own; not written)
  json parameters;                      // the variant's parameters (null: not written, as a missing variant's)
  RunStatus status = RunStatus::completed;
  std::string message;                  // why it did not complete ("": not written)
  std::optional<double> wall_time_s;    // s, its run (a scene's: its shear's)
  std::optional<double> dt_s;           // s, its time step
  std::optional<bool> reference;        // whether it is its curve's reference (kinds with one)
  json values = json::object();         // the kind's values by name

  bool completed() const { return status == RunStatus::completed; }
  // The kind's value `key`: NaN when absent or not a number (null).
  double number(const std::string& key) const;
  json& operator[](const std::string& key) { return values[key]; }

  template <class Self, class V>
  static void fields(Self& r, V&& v) {
    v("id", r.id);
    v("curve", r.curve);
    v("index", r.index);
    v("label", r.label);
    v("seed", r.seed);
    v("parameters", r.parameters);
    v("status", r.status);
    v("message", r.message);
    v("wall_time_s", r.wall_time_s);
    v("dt_s", r.dt_s);
    v("reference", r.reference);
  }
};

// result.json's object: the fields in their list's order (seed 0, an empty message,
// unset values and null parameters left out), then the kind's values in the order it
// wrote them. Throws std::logic_error if a
// value is named as a field.
json result_json(const VariantResult& r);
// A result.json read back; throws std::runtime_error naming the field that is missing
// or of the wrong type (a file that is not a result).
VariantResult read_result(const json& j);

}  // namespace porebox
