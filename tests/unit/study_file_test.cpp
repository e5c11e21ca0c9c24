// A study file (study/study_file.hpp, docs/studies.md): its cases in the documented order, range
// ends exact, and every mistake reported with its pointer.
#include "study/study_file.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "tests/support/fixtures.hpp"

using cablenet::Json;
using cablenet::Study;

namespace {

Study study(const Json& j) {
  return cablenet::load_study_text(j.dump(), "s.json", cablenet::testing::source_path("examples"));
}

Json minimal() {
  return Json::parse(R"({
    "base": "single_tow.json",
    "parameters": [{"path": "/nodes/ship/motion/speed", "values": [3, 4]},
                   {"path": "/cables/primary/length", "range": {"from": 250, "to": 350, "count": 3}}],
    "quantities": [{"name": "depth", "pointer": "/nodes/depressor/depth [m]/mean"},
                   {"name": "heave", "pointer": "/nodes/depressor/heave_amplitude [m]"},
                   {"name": "per_metre", "ratio": ["heave", "depth"]}]
  })");
}

}  // namespace

TEST_CASE("a grid's cases vary the last parameter fastest; zipped ones go together", "[unit]") {
  const Study grid = study(minimal());
  CHECK(grid.name == "s");
  CHECK(grid.directory == "results/s");
  const auto cases = cablenet::study_cases(grid);
  REQUIRE(cases.size() == 6);
  CHECK(cases[1].values == std::vector<Json>{Json(3), Json(300.0)});
  CHECK(cases[3].values == std::vector<Json>{Json(4), Json(250.0)});
  CHECK(cases[5].overrides.back().path == "/cables/primary/length");
  CHECK(cases[5].overrides.back().value == Json(350.0));

  Json z = minimal();
  z["combine"] = "zip";
  z["parameters"][1]["range"]["count"] = 2;
  z["run"] = {{"mode", "steady"}, {"duration", 30}, {"scheme", "sdirk3"}};
  const Study zipped = study(z);
  const auto pairs = cablenet::study_cases(zipped);
  REQUIRE(pairs.size() == 2);
  CHECK(pairs[1].values == std::vector<Json>{Json(4), Json(350.0)});
  CHECK(zipped.steady_only);
  // The run settings come first, so a parameter may still change them.
  CHECK(pairs[0].overrides.front().path == "/simulation/duration");
  CHECK(pairs[0].overrides[1].path == "/simulation/scheme");
  CHECK(pairs[0].overrides[1].value == Json("sdirk3"));
}

TEST_CASE("a log-range is geometric and ends exactly where it says", "[unit]") {
  Json j = minimal();
  j["parameters"][1] = {{"path", "/cables/primary/length"},
                        {"log_range", {{"from", 10}, {"to", 1000}, {"count", 3}}}};
  const auto cases = cablenet::study_cases(study(j));
  REQUIRE(cases.size() == 6);
  CHECK(cases[0].values[1].get<double>() == 10.0);
  CHECK(cases[1].values[1].get<double>() == Approx(100.0).epsilon(1e-14));
  CHECK(cases[2].values[1].get<double>() == 1000.0);
}

TEST_CASE("every mistake in a study file is reported with its pointer", "[unit]") {
  Json j = minimal();
  j["base"] = "no_such.json";
  j["parameters"][0]["vaules"] = j["parameters"][0]["values"];
  j["parameters"][0].erase("values");
  j["parameters"][1]["range"]["count"] = 0;
  j["combine"] = "zipp";
  j["quantities"][2]["ratio"] = {"heave", "dept"};
  j["quantities"][1]["name"] = "depth";
  j["run"]["durration"] = 3;
  j["run"]["scheme"] = "rk4";
  try {
    study(j);
    FAIL("accepted");
  } catch (const cablenet::InputError& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK(m.find("s.json: /base: no topology file") != std::string::npos);
    CHECK(m.find("s.json: /parameters/0: expected exactly one of \"values\"") != std::string::npos);
    CHECK(m.find("s.json: /parameters/1/range/count: ") != std::string::npos);
    CHECK(m.find("s.json: /combine: ") != std::string::npos);
    CHECK(
        m.find("/quantities/2/ratio/1: expected the name of a quantity listed before this one, got \"dept\" "
               "(did you mean \"depth\"?)") != std::string::npos);
    CHECK(m.find("/quantities/1/name: a second quantity named \"depth\"") != std::string::npos);
    CHECK(m.find("/run/durration: unknown key \"durration\" (did you mean \"duration\"?)") !=
          std::string::npos);
    CHECK(m.find("/run/scheme: ") != std::string::npos);
  }
  Json huge = minimal();
  huge["parameters"][1]["range"]["count"] = 100000;
  huge["parameters"].push_back(
      {{"path", "/nodes/depressor/diameter"}, {"range", {{"from", 0.5}, {"to", 1}, {"count", 100}}}});
  CHECK_THROWS_WITH(
      study(huge),
      Catch::Contains("s.json: /parameters: the grid has 20000000 cases, more than the 1000000"));
  Json uneven = minimal();
  uneven["combine"] = "zip";
  CHECK_THROWS_WITH(study(uneven),
                    Catch::Contains("/parameters/1: zipped parameters need as many values as the first (2)"));
}
