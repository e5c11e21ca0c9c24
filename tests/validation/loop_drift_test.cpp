// Validation of the loop-closure drift correction (docs/model.md M37): towed networks with
// loops, driven by a ship in waves, keep every cable's far end (rebuilt from its start node
// along the cable, M5) on the node it is attached to (placed by the node's own integrated
// motion, M19), through a run. Without M37 the error of the two discretisations accumulates.
#include <catch2/catch.hpp>
#include <string>

#include "tests/validation/network_layouts.hpp"

TEST_CASE("towed loops stay closed through a run in waves", "[validation]") {
  for (const auto& layout : cablenet::testing::layouts::table()) {
    const bool towed_loop = layout.name.rfind("towed_loop", 0) == 0 || layout.name == "two_ships_100_tail";
    if (!towed_loop) continue;
    DYNAMIC_SECTION(layout.name) {
      cablenet::Json j = layout.topology;
      for (cablenet::Json& node : j["nodes"])
        if (node["type"] == "ship") {
          const double speed = -node["motion"]["velocity"][0].get<double>();
          node["motion"] = {{"type", "wave_path"}, {"speed", speed},     {"wave_amplitude", 1.0},
                            {"wave_period", 6.0},  {"sea", "head"},      {"sway_amplitude", 4.0},
                            {"sway_period", 60.0}, {"surge_ratio", 0.1}, {"heave_ratio", 0.9}};
        }
      j["simulation"] = {{"duration", 300.0}, {"dt", 0.5}, {"alpha", 0.51}};
      cablenet::testing::Run run(j, layout.name + ".json");
      double worst = run.largest_end_gap();
      for (long k = 0; k < run.topology.settings.steps(); ++k) {
        run.sim->step(run.topology.settings.dt);
        worst = std::max(worst, run.largest_end_gap());
      }
      // Measured: 4.2e-9 m (towed_loop), 8.7e-10 m (towed_loop_uneven), 2.0e-9 m
      // (two_ships_100_tail): the Newton tolerance, scaled by dt, not the drift. Without the
      // tail weight, two ships 100 m apart slackened a cable at t = 4 s in the sanitizer build
      // (-O1) though not in Release: near slack in these waves, that layout is left out.
      INFO("largest gap between a cable's far end and its node: " << worst << " m");
      CHECK(worst < 1e-6);
    }
  }
}
