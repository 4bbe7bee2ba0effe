#pragma once
// A typed record (a struct with a fields() list, base/state_fields.h) as a JSON object,
// its keys in the list's order and each value of its own type.
#include "scene/scene_fields.h"

namespace porebox {

struct RecordJsonWriter {
  json& out;
  template <class T>
  void operator()(const char* key, T& v) {
    out[key] = v;
  }
};

template <class R>
json record_json(const R& record) {
  json out = json::object();
  RecordJsonWriter w{out};
  const_cast<R&>(record).fields(w);  // the writer only reads the fields
  return out;
}

template <class R>
json records_json(const std::vector<R>& records) {
  json out = json::array();
  for (const R& r : records) out.push_back(record_json(r));
  return out;
}

}  // namespace porebox
