// Validation of topologies/dual_ship_tow.json: two ships 100 m apart, each on its own 200 m
// cable to one tow point of a vehicle's bridle, in the paper's waves. The steady start
// closes the loop ship - cable - bridle - cable - ship through the vehicle's attitude (M9,
// M33); in time the two cables, integrated from their ships, must keep meeting the vehicle at
// its two tow points, which the vehicle carries by its own motion (M8, M19, M37).
#include <catch2/catch.hpp>
#include <cmath>

#include "solver/steady_start.hpp"
#include "tests/support/fixtures.hpp"

TEST_CASE("dual-ship tow: both cables meet the vehicle's tow points over an hour in waves", "[validation][slow]") {
  cablenet::testing::Run run(cablenet::testing::read_json_file("topologies/dual_ship_tow.json"),
                             "dual_ship_tow.json");
  const auto& settings = run.topology.settings;
  REQUIRE(settings.duration == 3600.0);
  const cablenet::NodeElement& vehicle = run.node("vehicle");
  const double steady_gap = run.largest_end_gap();
  // The steady closure (M9 with the bridle's offset M33) meets the second tow point to its
  // rows' tolerance (1e-8 m scaled by 1 m).
  CHECK(steady_gap < 1e-7);
  // Both tow points are 0.3 m apart on the bridle and both cables stay taut.
  CHECK((vehicle.port_position(0) - vehicle.port_position(1)).norm() == Approx(0.3).epsilon(1e-9));
  double worst = steady_gap, lowest_tension = 1e300;
  for (long k = 0; k < settings.steps(); ++k) {
    run.sim->step(settings.dt);
    worst = std::max(worst, run.largest_end_gap());
    for (const auto& link : run.topology.model->links)
      lowest_tension = std::min(lowest_tension, run.tension(link.cable->id(), cablenet::CableEnd::kEnd));
  }
  INFO("largest tow-point gap " << worst << " m, lowest end tension " << lowest_tension << " N");
  CHECK(run.sim->time() == Approx(3600.0));
  // Measured over the hour: 1.6e-7 m. Without the closure's drift correction (M37) the second
  // tow point, carried rigidly by the integrated attitude (M28) while its cable end moves with
  // (u, v, w) + omega x r_T (M8), drifted 3.9e-5 m (the two integrate differently at O(dt^2)).
  CHECK(worst < 1e-6);
  CHECK(lowest_tension > 100.0);
}
