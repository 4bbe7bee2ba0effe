#include "observe/summary.h"

#include <cmath>
#include <vector>

#include "observe/record_json.h"

namespace porebox {

namespace {

struct Writer {
  json& out;
  template <class T>
  void operator()(const char* key, const std::optional<T>& v, const char*, const char*) {
    if (v) out[key] = value_json(*v);  // nlohmann writes a NaN as null
  }
};

struct Reader {
  const json& in;
  void operator()(const char* key, std::optional<double>& v, const char*, const char*) {
    if (!in.contains(key)) return;
    const json& x = in[key];
    if (x.is_number()) v = x.get<double>();
    else if (x.is_null()) v = NAN;
  }
  void operator()(const char* key, std::optional<std::int64_t>& v, const char*, const char*) {
    if (in.contains(key) && in[key].is_number()) v = in[key].get<std::int64_t>();
  }
  void operator()(const char* key, std::optional<bool>& v, const char*, const char*) {
    if (in.contains(key) && in[key].is_boolean()) v = in[key].get<bool>();
  }
  void operator()(const char* key, std::optional<std::string>& v, const char*, const char*) {
    if (in.contains(key) && in[key].is_string()) v = in[key].get<std::string>();
  }
  // Records and lists of them: what of them fits (observe/record_json.h).
  template <class T>
  void operator()(const char* key, std::optional<T>& v, const char*, const char*) {
    if (!in.contains(key)) return;
    T x{};
    read_value(in[key], x);
    v = x;
  }
};

struct Doc {
  std::vector<OutputKey>& out;
  static const char* type(const std::optional<double>*) { return "number"; }
  static const char* type(const std::optional<std::int64_t>*) { return "integer"; }
  static const char* type(const std::optional<bool>*) { return "boolean"; }
  static const char* type(const std::optional<std::string>*) { return "text"; }
  static const char* type(const std::optional<std::vector<std::string>>*) { return "list of text"; }
  static const char* type(const std::optional<std::vector<double>>*) { return "list of numbers"; }
  static const char* type(const std::optional<MomentRecord>*) { return "object or null"; }
  template <class R>
  static const char* type(const std::optional<std::vector<R>>*) { return "list of objects"; }
  template <class T>
  void operator()(const char* key, const std::optional<T>& v, const char* unit, const char* meaning) {
    out.push_back({key, type(&v), unit, meaning});
  }
};

}  // namespace

std::vector<OutputKey> summary_keys() {
  std::vector<OutputKey> keys;
  Doc d{keys};
  const Summary s;
  Summary::fields(s, d);
  return keys;
}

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
