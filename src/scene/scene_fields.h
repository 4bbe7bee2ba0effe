#pragma once
// One list of fields per parameter struct, three uses of it.
//
// Every parameter struct names its fields once, in a member
//   template <class V> void fields(V& v) { v.number("kn", kn, "N/m", positive(), "..."); ... }
// and the visitors here walk that list to
//   - read a JSON object strictly (JsonReader: wrong type, out of range, unknown key
//     -> SceneError naming file, JSON path, what was expected and what was found),
//   - write the resolved scene back out (JsonWriter: every key, defaults included,
//     except a feature's keys that are zero or false while it is off: `number_if_used`,
//     `flag_if_used`, so a
//     scene that does not use the feature resolves to the same text as before it existed),
//   - document every key (DocWriter: `porebox keys`, docs/scene-keys.md).
// So the JSON maps onto the structs one to one and the three can never drift apart.
#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/number_text.h"

namespace porebox {

using json = nlohmann::ordered_json;

// A scene that cannot be used: where (file, JSON pointer) and why.
class SceneError : public std::runtime_error {
 public:
  SceneError(std::string file, std::string path, std::string expected, std::string found)
      : std::runtime_error(compose(file, path, expected, found)),
        file_(std::move(file)), path_(std::move(path)) {}
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

 private:
  static std::string compose(const std::string& file, const std::string& path,
                             const std::string& expected, const std::string& found) {
    std::string s = file + ": at " + (path.empty() ? "/" : path) + ": expected " + expected;
    if (!found.empty()) s += ", found " + found;
    return s;
  }
  std::string file_, path_;
};

// Closed or open interval a number must lie in.
struct Range {
  double lo = -INFINITY, hi = INFINITY;
  bool lo_open = false, hi_open = false;
  bool contains(double x) const {
    if (!std::isfinite(x)) return false;
    if (lo_open ? !(x > lo) : !(x >= lo)) return false;
    if (hi_open ? !(x < hi) : !(x <= hi)) return false;
    return true;
  }
  std::string text() const;  // "> 0", "in [0, 1]", ...
};
inline Range any_number() { return {}; }
inline Range positive() { return {0, INFINITY, true, false}; }
inline Range nonnegative() { return {0, INFINITY, false, false}; }
inline Range at_least(double a) { return {a, INFINITY, false, false}; }
inline Range between(double a, double b) { return {a, b, false, false}; }
inline Range above_up_to(double a, double b) { return {a, b, true, false}; }

std::string describe_json(const json& j);  // "-5", "string \"abc\"", ...

// A choice among the named values of an enum class: scenes and outputs say the
// names, the code compares the enum. The tables live beside the enums (scene.h).
template <class E>
struct Named {
  E value;
  const char* name;
};

template <class E, std::size_t N>
const char* enum_name(E value, const Named<E> (&names)[N]) {
  for (const Named<E>& n : names)
    if (n.value == value) return n.name;
  return "?";
}

// One field of a visitor (JsonReader, JsonWriter, DocWriter) whose value is an enum:
// the visitor sees the string choice, and the enum takes what it read.
template <class V, class E, std::size_t N>
void enum_choice(V& v, const char* key, E& value, const Named<E> (&names)[N], const char* help) {
  std::string text = enum_name(value, names);
  std::vector<std::string> options;
  for (const Named<E>& n : names) options.push_back(n.name);
  v.choice(key, text, options, help);
  for (const Named<E>& n : names)
    if (text == n.name) value = n.value;
}

class JsonReader {
 public:
  JsonReader(const json& object, std::string path, const std::string& file);

  void number(const char* key, double& value, const char* unit, Range range, const char* help);
  void number_if_used(const char* key, double& value, const char* unit, Range range, const char* help) {
    number(key, value, unit, range, help);
  }
  void integer(const char* key, std::int64_t& value, Range range, const char* help);
  void integer(const char* key, int& value, Range range, const char* help);
  void flag(const char* key, bool& value, const char* help);
  void flag_if_used(const char* key, bool& value, const char* help) { flag(key, value, help); }
  void text(const char* key, std::string& value, const char* help);
  void choice(const char* key, std::string& value, std::vector<std::string> options, const char* help);
  void numbers(const char* key, std::vector<double>& value, const char* unit, Range each,
               std::size_t min_count, std::size_t max_count, const char* help);

  // Any JSON value, checked by its reader (a study's curves, a kind's free parameters).
  void raw(const char* key, json& value, const char* help) {
    (void)help;
    if (const json* j = find(key)) value = *j;
  }
  template <class S>
  void object(const char* key, S& sub, const char* help) {
    (void)help;
    seen_.push_back(key);
    if (!object_.contains(key)) return;
    const json& j = object_.at(key);
    if (!j.is_object()) fail(key, "an object", describe_json(j));
    JsonReader r(j, child(key), file_);
    sub.fields(r);
    r.finish();
  }
  // An optional component: absent -> not built; present (even {}) -> built with defaults.
  template <class S>
  void component(const char* key, std::optional<S>& sub, const char* help) {
    (void)help;
    seen_.push_back(key);
    if (!object_.contains(key) || object_.at(key).is_null()) {
      sub.reset();
      return;
    }
    const json& j = object_.at(key);
    if (!j.is_object()) fail(key, "an object (the component's settings; {} for defaults) or null", describe_json(j));
    sub.emplace();
    JsonReader r(j, child(key), file_);
    sub->fields(r);
    r.finish();
  }
  // Unknown keys are errors; call after the last field.
  void finish() const;

 private:
  const json* find(const char* key);
  std::string child(const char* key) const { return path_ + "/" + key; }
  [[noreturn]] void fail(const char* key, const std::string& expected, const std::string& found) const;

  const json& object_;
  std::string path_;
  const std::string& file_;
  std::vector<std::string> seen_;
};

class JsonWriter {
 public:
  explicit JsonWriter(json& out) : out_(out) {}
  void number(const char* key, double& v, const char*, Range, const char*) { out_[key] = v; }
  void number_if_used(const char* key, double& v, const char*, Range, const char*) {
    if (v != 0.0) out_[key] = v;
  }
  template <class I>
  void integer(const char* key, I& v, Range, const char*) { out_[key] = v; }
  void flag(const char* key, bool& v, const char*) { out_[key] = v; }
  void flag_if_used(const char* key, bool& v, const char*) {
    if (v) out_[key] = v;
  }
  void text(const char* key, std::string& v, const char*) { out_[key] = v; }
  void choice(const char* key, std::string& v, std::vector<std::string>, const char*) { out_[key] = v; }
  void numbers(const char* key, std::vector<double>& v, const char*, Range, std::size_t, std::size_t,
               const char*) { out_[key] = v; }
  template <class S>
  void object(const char* key, S& sub, const char*) {
    json j = json::object();
    JsonWriter w(j);
    sub.fields(w);
    out_[key] = j;
  }
  template <class S>
  void component(const char* key, std::optional<S>& sub, const char*) {
    if (!sub) return;  // not declared: not written, so the resolved scene reads back the same
    object(key, *sub, "");
  }

 private:
  json& out_;
};

// One row per key: path, type, default, unit, allowed values, meaning.
struct KeyDoc {
  std::string path, type, default_value, unit, allowed, help;
};

class DocWriter {
 public:
  DocWriter(std::vector<KeyDoc>& rows, std::string prefix) : rows_(rows), prefix_(std::move(prefix)) {}
  void number(const char* key, double& v, const char* unit, Range r, const char* help);
  void number_if_used(const char* key, double& v, const char* unit, Range r, const char* help) {
    number(key, v, unit, r, help);
  }
  template <class I>
  void integer(const char* key, I& v, Range r, const char* help) {
    add(key, "integer", std::to_string(v), "", r.text(), help);
  }
  void flag(const char* key, bool& v, const char* help) { add(key, "bool", v ? "true" : "false", "", "", help); }
  void flag_if_used(const char* key, bool& v, const char* help) { flag(key, v, help); }
  void text(const char* key, std::string& v, const char* help) { add(key, "string", "\"" + v + "\"", "", "", help); }
  void choice(const char* key, std::string& v, std::vector<std::string> options, const char* help);
  void numbers(const char* key, std::vector<double>& v, const char* unit, Range each, std::size_t, std::size_t,
               const char* help);
  template <class S>
  void object(const char* key, S& sub, const char* help) {
    add(key, "object", "", "", "", help);
    DocWriter d(rows_, prefix_ + key + ".");
    sub.fields(d);
  }
  template <class S>
  void component(const char* key, std::optional<S>&, const char* help) {
    add(key, "component", "absent", "", "absent = not built", help);
    S defaults;
    DocWriter d(rows_, prefix_ + key + ".");
    defaults.fields(d);
  }

 private:
  void add(const char* key, std::string type, std::string def, std::string unit, std::string allowed,
           const char* help) {
    rows_.push_back({prefix_ + key, std::move(type), std::move(def), std::move(unit), std::move(allowed), help});
  }
  std::vector<KeyDoc>& rows_;
  std::string prefix_;
};


}  // namespace porebox
