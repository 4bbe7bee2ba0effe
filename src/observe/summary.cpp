#include "observe/summary.h"

#include <cmath>

namespace porebox {

namespace {

struct Writer {
  json& out;
  template <class T>
  void operator()(const char* key, const std::optional<T>& v) {
    if (v) out[key] = *v;  // nlohmann writes a NaN as null
  }
};

struct Reader {
  const json& in;
  void operator()(const char* key, std::optional<double>& v) {
    if (!in.contains(key)) return;
    const json& x = in[key];
    if (x.is_number()) v = x.get<double>();
    else if (x.is_null()) v = NAN;
  }
  void operator()(const char* key, std::optional<std::int64_t>& v) {
    if (in.contains(key) && in[key].is_number()) v = in[key].get<std::int64_t>();
  }
  void operator()(const char* key, std::optional<bool>& v) {
    if (in.contains(key) && in[key].is_boolean()) v = in[key].get<bool>();
  }
  void operator()(const char* key, std::optional<std::string>& v) {
    if (in.contains(key) && in[key].is_string()) v = in[key].get<std::string>();
  }
  void operator()(const char* key, std::optional<json>& v) {
    if (in.contains(key)) v = in[key];
  }
};

}  // namespace

json summary_json(const Summary& s) {
  json out = json::object();
  Writer w{out};
  Summary::fields(s, w);
  return out;
}

Summary read_summary(const json& j) {
  Summary s;
  if (!j.is_object()) return s;
  Reader r{j};
  Summary::fields(s, r);
  return s;
}

}  // namespace porebox
