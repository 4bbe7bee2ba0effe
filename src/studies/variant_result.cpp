#include "studies/variant_result.h"

#include <cmath>
#include <stdexcept>
#include <type_traits>

namespace porebox {

namespace {

template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};

}  // namespace

double VariantResult::number(const std::string& key) const {
  const auto it = values.find(key);
  return it != values.end() && it->is_number() ? it->get<double>() : NAN;
}

json result_json(const VariantResult& r) {
  json j = json::object();
  VariantResult::fields(r, [&](const char* name, const auto& f) {
    using T = std::decay_t<decltype(f)>;
    if (r.values.contains(name))
      throw std::logic_error(std::string("a study kind's value is named as a result field: ") + name);
    if constexpr (std::is_same_v<T, RunStatus>) {
      j[name] = status_name(f);
    } else if constexpr (IsOptional<T>::value) {
      if (f) j[name] = std::isfinite(double(*f)) ? json(*f) : json(nullptr);
    } else if constexpr (std::is_same_v<T, json>) {
      if (!f.is_null()) j[name] = f;
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!f.empty() || std::string(name) != "message") j[name] = f;
    } else if constexpr (std::is_same_v<T, std::int64_t>) {
      if (f != 0) j[name] = f;
    } else {
      j[name] = f;
    }
  });
  for (const auto& [key, value] : r.values.items()) j[key] = value;
  return j;
}

VariantResult read_result(const json& j) {
  if (!j.is_object()) throw std::runtime_error("a result is a JSON object");
  VariantResult r;
  r.values = j;
  VariantResult::fields(r, [&](const char* name, auto& f) {
    using T = std::decay_t<decltype(f)>;
    const auto it = j.find(name);
    r.values.erase(name);
    const bool required = std::string(name) == "id" || std::string(name) == "curve" ||
                          std::string(name) == "index" || std::string(name) == "status";
    if (it == j.end() || it->is_null()) {
      if (required) throw std::runtime_error(std::string("a result names its ") + name);
      if constexpr (std::is_same_v<T, std::optional<double>>)
        if (it != j.end()) f = NAN;  // null: measured as not a number, written again as null
      return;
    }
    try {
      if constexpr (std::is_same_v<T, RunStatus>) {
        const std::string s = it->get<std::string>();
        bool known = false;
        for (const RunStatusName& n : kRunStatuses)
          if (s == n.name) f = n.status, known = true;
        if (!known) throw std::runtime_error("status \"" + s + "\" is no run status");
      } else if constexpr (IsOptional<T>::value) {
        f = it->get<typename T::value_type>();
      } else {
        f = it->get<T>();
      }
    } catch (const json::exception&) {
      throw std::runtime_error(std::string("a result's ") + name + " of the wrong type");
    }
  });
  return r;
}

}  // namespace porebox
