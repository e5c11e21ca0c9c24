// `cablenet modes` (apps/modes_command.cpp, docs/model.md section 8): the shipped two-part
// tow's growing modes of the discrete equations, damped at its own dt and alpha and let grow
// by shorter steps; a network too large for the dense analysis is refused in words.
#include <catch2/catch.hpp>
#include <string>

#include "tests/support/process.hpp"

using cablenet::testing::run_cablenet;

TEST_CASE("modes: the shipped two-part tow's growing modes are damped at its dt, not at dt/32", "[cli]") {
  const auto m = run_cablenet("modes " + std::string(CABLENET_SOURCE_DIR) + "/topologies/two_part_tow.json");
  INFO(m.output);
  REQUIRE(m.exit_code == 0);
  CHECK(m.output.find("255 unknowns") != std::string::npos);
  // The junction's real mode (docs/model.md section 8: 4574 1/s at the steady state).
  CHECK(m.output.find("cable 'primary' node 30, T [N]") != std::string::npos);
  CHECK(m.output.find("dt 0.3        ") != std::string::npos);
  CHECK(m.output.find("every growing mode damped; the file's dt") != std::string::npos);
  CHECK(m.output.find("dt 0.009375   1.05") != std::string::npos);
}

TEST_CASE("modes: a network beyond the dense analysis is refused, naming the limit", "[cli]") {
  const auto r =
      run_cablenet("modes " + std::string(CABLENET_SOURCE_DIR) + "/topologies/seismic_spread.json");
  INFO(r.output);
  CHECK(r.exit_code == 3);
  CHECK(r.output.find("for at most 1000 unknowns; this network has") != std::string::npos);
}
