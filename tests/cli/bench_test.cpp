// `cablenet bench --only single --json`: the machine-readable figures a user plots and
// compares. Timings are not asserted (they belong to the benchmark, not to a test); what is
// asserted is that the counts beside them describe the problem that was really solved.
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"

using cablenet::testing::run_cablenet;
using cablenet::testing::TempDir;

TEST_CASE("bench --only single --json reports the sizes it solved and the settings it used", "[cli]") {
  TempDir dir;
  const std::string json = (dir.path / "bench.json").string();
  const auto r = run_cablenet("bench --only single --segments 30,300 --steps 4 --fit-from 30 --json " + json);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  CHECK_FALSE(j.contains("paper"));
  REQUIRE(j.contains("single"));
  const nlohmann::json& cases = j["single"]["cases"];
  REQUIRE(cases.size() == 2);
  for (const nlohmann::json& c : cases) {
    const long n = c["segments"].get<long>();
    CAPTURE(n);
    // A chain of N segments: 6 unknowns per cable node (T, vt, vn, vb, theta, phi), N + 1
    // nodes, and no unknowns of the ship or the depressor (they add end rows). Jacobian:
    // 6 rows x 12 columns per segment (cable.cpp declare()) plus the end rows' 36.
    CHECK(c["unknowns"].get<long>() == 6 * (n + 1));
    CHECK(c["nonzeros"].get<long>() == 72 * n + 36);
    CHECK(c["steps"].get<long>() == 4);
    CHECK(c["retries"].get<long>() == 0);
    // Every step converged within the iteration limit, with at least one iteration
    // (the predictor alone does not meet the 1e-8 tolerance in waves).
    CHECK(c["iterations_per_step"].get<double>() >= 1.0);
    CHECK(c["max_iterations"].get<int>() <= c["settings"]["newton_max_iterations"].get<int>());
    CHECK(c["newton_iterations"].get<double>() == Approx(4 * c["iterations_per_step"].get<double>()));
    CHECK(c["settings"]["newton_tolerance"].get<double>() == 1e-8);
    CHECK(c["settings"]["jacobian"] == "reuse");
    CHECK(c["peak_rss_kb"].get<double>() > 0.0);
  }
  // The bigger problem needs more memory: a peak measured per size, not the first one copied.
  CHECK(cases[1]["peak_rss_kb"].get<double>() > cases[0]["peak_rss_kb"].get<double>());
}

TEST_CASE("bench --only spread --json reports the spread it solved and its factorisation's fill", "[cli]") {
  TempDir dir;
  const std::string json = (dir.path / "bench.json").string();
  // Two steps of 1.5 s after the steady start, the replica only: the steady start is most of it.
  const auto r = run_cablenet("bench --only spread --spread-duration 3 --spread-as-run off --json " + json);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  CHECK_FALSE(j.contains("paper"));
  CHECK_FALSE(j.contains("single"));
  REQUIRE(j.contains("spread"));
  const nlohmann::json& cases = j["spread"]["cases"];
  REQUIRE(cases.size() == 1);
  const nlohmann::json& c = cases[0];
  CHECK_FALSE(c.contains("as_run"));
  CHECK(c["settings"]["duration"].get<double>() == 3.0);
  CHECK(c["settings"]["dt"].get<double>() == 1.5);  // the file's
  CHECK(c["steps"].get<long>() == 2);
  CHECK(c["retries"].get<long>() == 0);
  CHECK(c["iterations_per_step"].get<double>() >= 1.0);
  // Without cancellation the pattern of L + U holds every entry of P A Q, and U's diagonal
  // (counted once per unknown) is part of it: the fill cannot be below the matrix.
  CHECK(c["factor_nonzeros"].get<long>() >= c["nonzeros"].get<long>());
  CHECK(c["btf_blocks"].get<int>() >= 1);
  CHECK(c["btf_blocks"].get<int>() <= c["unknowns"].get<int>());
  CHECK(c["steady"]["wall_seconds"].get<double>() > 0.0);
}
