// summary.json's typed record: written and read back through its one field list.
#include <doctest/doctest.h>

#include <cmath>
#include <set>
#include <string>

#include "observe/record_json.h"
#include "observe/summary.h"

using namespace porebox;

namespace {

// A record's fields each set to a value of its own (numbers count up from `next`).
struct FillRecord {
  double& next;
  void operator()(const char*, double& v) { v = next++ + 0.5; }
  void operator()(const char*, int& v) { v = int(next++); }
  void operator()(const char*, bool& v) { v = true; }
  void operator()(const char* key, std::string& v) { v = std::string("text ") + key; }
  void operator()(const char*, std::optional<double>& v) { v = next++ + 0.75; }
};

// Every field set to a value of its own: numbers count up, so no two fields share one.
struct Fill {
  double next = 1;
  std::set<std::string> keys;
  void operator()(const char* key, std::optional<double>& v, const char*, const char*) { v = next++ + 0.25; keys.insert(key); }
  void operator()(const char* key, std::optional<std::int64_t>& v, const char*, const char*) { v = std::int64_t(next++); keys.insert(key); }
  void operator()(const char* key, std::optional<bool>& v, const char*, const char*) { v = true; keys.insert(key); }
  void operator()(const char* key, std::optional<std::string>& v, const char*, const char*) { v = std::string("text ") + key; keys.insert(key); }
  void operator()(const char* key, std::optional<std::vector<std::string>>& v, const char*, const char*) {
    v = std::vector<std::string>{std::string("file ") + key};
    keys.insert(key);
  }
  void operator()(const char* key, std::optional<std::vector<double>>& v, const char*, const char*) {
    v = std::vector<double>{next++ + 0.125, next++ + 0.125};
    keys.insert(key);
  }
  template <class R>
  void operator()(const char* key, std::optional<R>& v, const char*, const char*) {
    R r{};
    FillRecord f{next};
    r.fields(f);
    v = r;
    keys.insert(key);
  }
  template <class R>
  void operator()(const char* key, std::optional<std::vector<R>>& v, const char*, const char*) {
    R r{};
    FillRecord f{next};
    r.fields(f);
    v = std::vector<R>{r, r};
    keys.insert(key);
  }
};

}  // namespace

TEST_CASE("summary: every field has its own key and reads back to the same JSON") {
  Summary s;
  Fill fill;
  Summary::fields(s, fill);
  const json j = summary_json(s);
  CHECK(j.size() == fill.keys.size());  // no key named twice
  CHECK(summary_json(read_summary(j)) == j);
  CHECK(read_summary(j).deviator_peak_Pa == s.deviator_peak_Pa);
  CHECK(read_summary(j).steps == s.steps);
  REQUIRE(read_summary(j).fabric.has_value());
  CHECK(record_json((*read_summary(j).fabric)[1]) == record_json((*s.fabric)[1]));
  CHECK(read_summary(j).state_at_liquefaction_ru->reached);
  CHECK(read_summary(j).per_cycle->size() == 2);
}

TEST_CASE("summary: unset fields are not written, NaN is written as null and read back as NaN") {
  Summary s;
  s.status = "completed";
  s.sin_phi_at_10pct = NAN;  // a test that stopped short of 10%
  const json j = json::parse(summary_json(s).dump());
  CHECK(j.size() == 2);
  CHECK(j["sin_phi_at_10pct"].is_null());
  const Summary back = read_summary(j);
  REQUIRE(back.sin_phi_at_10pct.has_value());
  CHECK(std::isnan(*back.sin_phi_at_10pct));
  CHECK(!back.sin_phi_peak.has_value());
  CHECK(std::isnan(value_or_nan(back.sin_phi_peak)));
}

TEST_CASE("summary: a value of the wrong type leaves its field unset, unknown keys are left aside") {
  const Summary s = read_summary(json{{"steps", "many"}, {"status", 3}, {"no_such_key", 1}, {"dt_s", 2e-6}});
  CHECK(!s.steps.has_value());
  CHECK(!s.status.has_value());
  CHECK(s.dt_s == 2e-6);
}
