// Validation of the water's wave motion (docs/model.md M44, M45): a tow at constant speed in a
// regular head sea, where the waves move the water and nothing moves the ship, converges at
// second order in dt with the water read at the positions predicted for each step (M36).
#include <catch2/catch.hpp>
#include <cmath>
#include <utility>

#include "elements/vehicle6dof/vehicle6dof.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/time_order.hpp"

namespace {

using cablenet::Json;
using cablenet::testing::Run;

/// A ship at 3 m/s (towards -x) towing 300 m of steel cable to a 2 t ball depressor, in a
/// regular 2 m, 8 s sea travelling towards +x (a head sea; k = 0.063 1/m, so the cable's
/// upper half moves with the water), ramped in over one period.
Json tow_in_waves(double dt, double amplitude = 2.0) {
  Json j = cablenet::testing::steel_ball_tow(30);
  j["environment"] = {{"waves",
                       {{"components", {{{"amplitude", amplitude}, {"period", 8.0}, {"direction", 0.0}}}},
                        {"ramp_time", 8.0}}}};
  j["simulation"] = {{"duration", 30.0},
                     {"dt", dt},
                     {"alpha", 0.5},
                     {"newton", {{"tolerance", 1e-12}, {"jacobian", "exact"}}}};
  return j;
}

/// The ball's and the cable's middle mesh node's positions at t = 30 s.
std::pair<Eigen::Vector3d, Eigen::Vector3d> positions_at_30s(double dt, double amplitude = 2.0) {
  Run run(tow_in_waves(dt, amplitude), "tow in waves");
  const int n = static_cast<int>(std::lround(30.0 / dt));
  for (int k = 0; k < n; ++k) run.sim->step(dt);
  return {run.node("ball").position(), run.shape("tow")[15]};
}

}  // namespace

TEST_CASE("waves: a tow in a regular head sea is second order in dt (model.md M44)", "[validation]") {
  // Position errors against dt = 0.025 s (measured: ball 2.9e-5 m at dt 0.2 s, 6.7e-6 m at 0.1 s;
  // orders 2.10 and 2.10, mid-cable 2.06 and 1.97).
  const cablenet::testing::TimeOrder order =
      cablenet::testing::check_second_order_in_dt([](double dt) { return positions_at_30s(dt); });
  const auto& ref = order.reference;
  const double prev_ball = order.error_ball, prev_mid = order.error_mid;
  // The errors are of the motion the waves cause: at t = 30 s they have moved the ball by
  // 0.059 m and the middle of the cable by 0.090 m from where the same tow is in calm water
  // (measured), 8000 times the dt 0.1 s error; not an order measured on a tow that does not move.
  const auto calm = positions_at_30s(0.1, 0.0);
  INFO("the waves move the ball by " << (ref.first - calm.first).norm() << " m, mid-cable by "
                                     << (ref.second - calm.second).norm() << " m");
  CHECK((ref.first - calm.first).norm() > 1000.0 * prev_ball);
  CHECK((ref.second - calm.second).norm() > 1000.0 * prev_mid);
}

TEST_CASE("waves: the tow's response to a small sea is linear in its amplitude (M44, M45)", "[validation]") {
  // For a small sea the response of a tow whose cable meets the flow at an angle everywhere (a
  // mean cross-flow, about which the quadratic drag linearises) is linear in the amplitude a:
  // doubling a doubles the departure from the calm run, up to a deviation that is itself of
  // first order in a (the drag's curvature, the waves' second order), so it doubles with a too.
  // Measured: ratios 1.99476 (a 1.25 -> 2.5 mm) and 1.98950 (2.5 -> 5 mm), departures 1.8e-5 to
  // 7.3e-5 m at a Newton tolerance of 1e-12 (scaled); the deviation grows about 4 per metre of
  // amplitude (ratio 1.78 at 5 -> 10 cm). A tow with a horizontal neutrally
  // buoyant cable, like the paper's secondary, has no mean cross-flow: its drag v|v| is then
  // quadratic at every amplitude and this limit does not exist.
  const auto calm = positions_at_30s(0.1, 0.0);
  auto departure = [&](double a) {
    const auto p = positions_at_30s(0.1, a);
    Eigen::VectorXd d(6);
    d << p.first - calm.first, p.second - calm.second;
    return d;
  };
  const Eigen::VectorXd small = departure(0.00125), twice = departure(0.0025), four = departure(0.005);
  const double r1 = twice.norm() / small.norm(), r2 = four.norm() / twice.norm();
  INFO("departures " << small.norm() << ", " << twice.norm() << ", " << four.norm() << " m; ratios " << r1
                     << ", " << r2);
  CHECK(std::abs(r1 - 2.0) < 0.01);
  CHECK((2.0 - r2) / (2.0 - r1) > 1.8);
  CHECK((2.0 - r2) / (2.0 - r1) < 2.2);
  // The direction of the response is the same too (not only its size).
  CHECK((twice - 2.0 * small).norm() < 0.01 * twice.norm());
}
