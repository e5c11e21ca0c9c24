// Where the steady solver fails (docs/reliability.md), its message names the equation's element
// by id and JSON pointer, says what was tried and what the user can change. The failure is
// forced by a budget of two pseudo-time steps (simulation.steady.max_pseudo_steps), which no
// layout of the table meets (each takes 3-12, docs/performance.md).
#include <algorithm>
#include <catch2/catch.hpp>
#include <fstream>
#include <regex>
#include <string>

#include "solver/steady_start.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"
#include "tests/validation/network_layouts.hpp"

namespace {

using cablenet::Json;

/// What every message of a pseudo-transient failure must say with a budget of 2 steps.
void check_advice(const std::string& m) {
  CHECK_THAT(m, Catch::Contains("steady state (pseudo-transient continuation) did not converge after 2 "
                                "pseudo-time steps"));
  CHECK_THAT(m, Catch::Contains("Tried: pseudo-time steps from"));
  CHECK_THAT(m, Catch::Contains("You can: check that each cable can reach between the points it joins"));
  CHECK_THAT(m, Catch::Contains("give the cables more segments"));
  CHECK_THAT(m, Catch::Contains("raise simulation.steady.max_pseudo_steps (now 2)"));
}

/// The element the message names for its largest residual, "<type> '<id>' ... (/<kind>/<n>)",
/// is the topology's <kind>[n] with that id.
void check_named_element(const std::string& m, const Json& topology) {
  const std::regex named(R"(largest in (\w+) '([^']+)' [^(]*\(/(cables|nodes)/(\d+)\))");
  std::smatch hit;
  REQUIRE(std::regex_search(m, hit, named));
  const Json& list = topology[hit[3].str()];
  const std::size_t index = std::stoul(hit[4].str());
  REQUIRE(index < list.size());
  CHECK(list[index]["id"].get<std::string>() == hit[2].str());
}

}  // namespace

TEST_CASE("a steady start out of pseudo-time steps names the element, what was tried and what to change",
          "[reliability]") {
  const auto table = cablenet::testing::layouts::table();
  const auto layout =
      std::find_if(table.begin(), table.end(), [](const auto& l) { return l.name == "towed_loop_uneven"; });
  REQUIRE(layout != table.end());
  Json j = layout->topology;
  j["simulation"]["steady"] = {{"max_pseudo_steps", 2}};
  cablenet::Topology topology = cablenet::testing::build(j, "towed_loop_uneven.json");
  cablenet::Simulation sim(*topology.model, topology.settings.solver);
  try {
    sim.solve_steady();
    FAIL("the steady start converged in 2 pseudo-time steps");
  } catch (const cablenet::SolverError& e) {
    const std::string m = e.what();
    INFO(m);
    check_advice(m);
    check_named_element(m, j);
    // The loop's two junctions were placed by the first guess (docs/model.md 5.1).
    CHECK_THAT(m, Catch::Contains("The first guess placed 2 nodes between 3 spans in force balance"));
  }
}

TEST_CASE("cablenet steady with too few pseudo-time steps exits 3 with the same advice", "[reliability]") {
  // The shipped two-part tow with the budget added (--set changes only keys the file has).
  Json j = cablenet::testing::read_json_file("topologies/two_part_tow.json");
  j["simulation"]["steady"] = {{"max_pseudo_steps", 2}};
  cablenet::testing::TempDir dir;
  const std::string file = (dir.path / "two_part_tow.json").string();
  std::ofstream(file) << j.dump(2);
  const auto r = cablenet::testing::run_cablenet("steady " + file);
  INFO(r.output);
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.output, Catch::StartsWith("cablenet: solver failure: " + file + ": steady state"));
  check_advice(r.output);
  check_named_element(r.output, j);
}
