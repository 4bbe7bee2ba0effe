// A study variant's result record against the file it is written as: every field and
// value back as written, the fields first in their list's order, and the files that are
// not results refused naming what is wrong.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "studies/variant_result.h"

using namespace porebox;

TEST_SUITE("studies") {
  TEST_CASE("variant result: written and read back with every field and value the same") {
    VariantResult r;
    r.id = "c1v2s3";
    r.curve = 1;
    r.index = 2;
    r.seed = 3;
    r.label = "shear.cyclic.csr=0.2 seed=3";
    r.parameters = {{"shear.cyclic.csr", 0.2}};
    r.status = RunStatus::unstable;
    r.message = "overlap guard";
    r.wall_time_s = 12.5;
    r.dt_s = 1e-6;
    r.reference = false;
    r["cycles_to_liquefaction_ru"] = 4.5;
    r["method"] = "undrained_coupled";
    r["void_ratio_initial"] = NAN;  // written as null, read as NaN
    const json j = result_json(r);
    // The fields in the list's order, then the values in the order written.
    std::vector<std::string> keys;
    for (const auto& [k, v] : j.items()) keys.push_back(k);
    CHECK(keys == std::vector<std::string>{"id", "curve", "index", "label", "seed", "parameters", "status", "message",
                                           "wall_time_s", "dt_s", "reference", "cycles_to_liquefaction_ru", "method",
                                           "void_ratio_initial"});
    CHECK(j["status"] == "unstable");
    const VariantResult b = read_result(json::parse(j.dump()));
    CHECK(b.id == r.id);
    CHECK(b.curve == 1);
    CHECK(b.index == 2);
    CHECK(b.seed == 3);
    CHECK(b.label == r.label);
    CHECK(b.parameters == r.parameters);
    CHECK(b.status == RunStatus::unstable);
    CHECK(b.message == r.message);
    CHECK(b.wall_time_s == 12.5);
    CHECK(b.dt_s == 1e-6);
    CHECK(b.reference == false);
    CHECK(b.number("cycles_to_liquefaction_ru") == 4.5);
    CHECK(std::isnan(b.number("void_ratio_initial")));
    CHECK(std::isnan(b.number("method")));  // not a number
    CHECK(std::isnan(b.number("absent")));
    CHECK(b.values.value("method", "") == "undrained_coupled");
    CHECK(result_json(b).dump() == json::parse(j.dump()).dump());  // and written again, the same bytes
  }

  TEST_CASE("variant result: the defaults left out: seed 0 and no message or parameters or times") {
    VariantResult r;
    r.id = "c0v0";
    r.status = RunStatus::missing;
    const json j = result_json(r);
    CHECK(j == json{{"id", "c0v0"}, {"curve", 0}, {"index", 0}, {"label", ""}, {"status", "missing"}});
    // A time written as null (a run that measured none) stays null, not left out.
    const json unstable = {{"id", "c0v1"}, {"curve", 0}, {"index", 1}, {"status", "unstable"}, {"wall_time_s", nullptr}};
    CHECK(result_json(read_result(unstable)).contains("wall_time_s"));
    CHECK(result_json(read_result(unstable))["wall_time_s"].is_null());
  }

  TEST_CASE("variant result: refused when it is not one or a value is named as a field") {
    CHECK_THROWS_WITH_AS(read_result(json::array()), "a result is a JSON object", std::runtime_error);
    CHECK_THROWS_WITH_AS(read_result({{"curve", 0}, {"index", 0}, {"status", "completed"}}), "a result names its id",
                         std::runtime_error);
    CHECK_THROWS_WITH_AS(read_result({{"id", "c0v0"}, {"curve", 0}, {"index", 0}, {"status", "done"}}),
                         "status \"done\" is no run status", std::runtime_error);
    CHECK_THROWS_WITH_AS(read_result({{"id", "c0v0"}, {"curve", "0"}, {"index", 0}, {"status", "completed"}}),
                         "a result's curve of the wrong type", std::runtime_error);
    VariantResult r;
    r["status"] = "completed";
    CHECK_THROWS_AS(result_json(r), std::logic_error);
  }
}
