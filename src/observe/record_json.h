#pragma once
// Typed records (a struct with a fields() list, base/state_fields.h) as JSON and back:
// keys in the list's order, each value of its own type; an unset optional field is not
// written. Reading is lenient, as summary.json's: a missing key or a value of the wrong
// type leaves the field as it was.
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "observe/shear_records.h"
#include "scene/scene_fields.h"

namespace porebox {

template <class R>
json record_json(const R& record);

// A value as JSON: numbers, flags and text as they are, vectors as arrays, records as
// objects; a moment not reached is null.
template <class T>
json value_json(const T& v) {
  if constexpr (std::is_class_v<T> && !std::is_same_v<T, std::string> && !std::is_same_v<T, json>)
    return record_json(v);
  else
    return json(v);
}
template <class T>
json value_json(const std::vector<T>& v) {
  json out = json::array();
  for (const T& x : v) out.push_back(value_json(x));
  return out;
}
inline json value_json(const MomentRecord& m);

struct RecordJsonWriter {
  json& out;
  template <class T>
  void operator()(const char* key, T& v) {
    out[key] = value_json(v);
  }
  template <class T>
  void operator()(const char* key, std::optional<T>& v) {
    if (v) out[key] = value_json(*v);
  }
};

template <class R>
json record_json(const R& record) {
  json out = json::object();
  RecordJsonWriter w{out};
  const_cast<R&>(record).fields(w);  // the writer only reads the fields
  return out;
}

inline json value_json(const MomentRecord& m) {
  if (!m.reached) return json(nullptr);
  json j = record_json(m);
  j.erase("reached");  // the record's own flag: null stands for not reached
  return j;
}

template <class R>
void read_record(const json& j, R& record);

// A value from JSON into v, left as it was where j does not fit.
inline void read_value(const json& j, double& v) {
  if (j.is_number()) v = j.get<double>();
  else if (j.is_null()) v = NAN;
}
inline void read_value(const json& j, int& v) {
  if (j.is_number()) v = int(j.get<double>());
}
inline void read_value(const json& j, std::int64_t& v) {
  if (j.is_number()) v = j.get<std::int64_t>();
}
inline void read_value(const json& j, bool& v) {
  if (j.is_boolean()) v = j.get<bool>();
}
inline void read_value(const json& j, std::string& v) {
  if (j.is_string()) v = j.get<std::string>();
}
inline void read_value(const json& j, json& v) { v = j; }
inline void read_value(const json& j, MomentRecord& m) {
  m = MomentRecord{};
  if (!j.is_object()) return;
  read_record(j, m);
  m.reached = true;
}
template <class T>
void read_value(const json& j, std::vector<T>& v) {
  if (!j.is_array()) return;
  v.assign(j.size(), T{});
  for (std::size_t i = 0; i < j.size(); ++i) read_value(j[i], v[i]);
}
template <class T, class = std::enable_if_t<std::is_class_v<T>>>
void read_value(const json& j, T& record) {
  if (j.is_object()) read_record(j, record);
}

struct RecordJsonReader {
  const json& in;
  template <class T>
  void operator()(const char* key, T& v) {
    if (in.contains(key)) read_value(in[key], v);
  }
  template <class T>
  void operator()(const char* key, std::optional<T>& v) {
    if (!in.contains(key)) return;
    T x{};
    read_value(in[key], x);
    v = x;
  }
};

template <class R>
void read_record(const json& j, R& record) {
  RecordJsonReader r{j};
  record.fields(r);
}

}  // namespace porebox
