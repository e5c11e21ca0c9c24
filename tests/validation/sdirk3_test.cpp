// The three-stage scheme (docs/model.md section 1.1, M47) against the box scheme on the same
// tow: third order in dt where the box scheme is second, and more accurate at every dt.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <utility>

#include "tests/support/fixtures.hpp"

namespace {

using cablenet::Json;
using cablenet::testing::Run;

/// The steel tow to a 2 t ball behind a ship heaving 0.9 m and surging on the wave path
/// (8 s waves at 3 m/s, ramped in over 8 s), or at constant speed in a 2 m, 8 s head sea.
Json tow(double dt, const std::string& scheme, bool sea) {
  Json j = cablenet::testing::steel_ball_tow(30);
  if (sea)
    j["environment"] = {
        {"waves",
         {{"components", {{{"amplitude", 2.0}, {"period", 8.0}, {"direction", 0.0}}}}, {"ramp_time", 8.0}}}};
  else
    j["nodes"][0]["motion"] = {{"type", "wave_path"},
                               {"speed", 3.0},
                               {"wave_amplitude", 1.0},
                               {"wave_period", 8.0},
                               {"ramp_time", 8.0}};
  j["simulation"] = {{"duration", 30.0},
                     {"dt", dt},
                     {"alpha", 0.5},
                     {"scheme", scheme},
                     {"newton", {{"tolerance", 1e-12}, {"jacobian", "exact"}}}};
  return j;
}

using Positions = std::pair<Eigen::Vector3d, Eigen::Vector3d>;

/// The ball's and the middle mesh node's positions at t = 30 s.
Positions at_30s(double dt, const std::string& scheme, bool sea) {
  Run run(tow(dt, scheme, sea), "tow");
  const int n = static_cast<int>(std::lround(30.0 / dt));
  for (int k = 0; k < n; ++k) run.sim->step(dt);
  return {run.node("ball").position(), run.shape("tow")[15]};
}

struct Errors {
  double ball[3], mid[3];  ///< at dt 0.4, 0.2, 0.1 s against dt 0.025 s [m]
  Positions reference;     ///< at dt 0.025 s
};

Errors errors(const std::string& scheme, bool sea) {
  const Positions ref = at_30s(0.025, scheme, sea);
  Errors e{};
  e.reference = ref;
  const double dts[3] = {0.4, 0.2, 0.1};
  for (int k = 0; k < 3; ++k) {
    const Positions p = at_30s(dts[k], scheme, sea);
    e.ball[k] = (p.first - ref.first).norm();
    e.mid[k] = (p.second - ref.second).norm();
  }
  return e;
}

/// Both schemes converge to the same motion: a stage whose time differences were not the
/// derivatives of the rows' functions (model.md M47) would integrate another equation, and its
/// own order would not show it. At dt 0.025 s the schemes differ by the box scheme's own error
/// there, e(0.1 s) / 15 for its second order (Richardson), sdirk3's being ~1/50 of it.
void check_same_limit(const Errors& s, const Errors& b) {
  const double ball = (s.reference.first - b.reference.first).norm() / (b.ball[2] / 15.0),
               mid = (s.reference.second - b.reference.second).norm() / (b.mid[2] / 15.0);
  INFO("sdirk3 - box at dt 0.025 s over the box scheme's own error there: ball " << ball << ", mid " << mid);
  // Measured 1.03, 0.91 behind the heaving ship, 0.82, 0.90 in the head sea (the box scheme's
  // orders are 2.05-2.11, not 2): a difference of more than 0.4 of the box scheme's error is not
  // its error.
  CHECK(ball > 0.6);
  CHECK(ball < 1.4);
  CHECK(mid > 0.6);
  CHECK(mid < 1.4);
}

/// The shipped two-part tow (junction, 2 t depressor, 6-DOF vehicle), its wave path ramped in
/// over 6 s, 20 s at dt under sdirk3, optionally in a uniform cross-current of (1, 0.5, 0) m/s:
/// the vehicle's position at t = 20 s.
Eigen::Vector3d vehicle_at_20s(double dt, bool current) {
  Json j = cablenet::testing::read_json_file("topologies/two_part_tow.json");
  j["nodes"][0]["motion"]["ramp_time"] = 6.0;
  if (current) j["environment"]["current"] = {{"velocity", {1.0, 0.5, 0.0}}};
  j["simulation"] = {{"duration", 20.0},
                     {"dt", dt},
                     {"scheme", "sdirk3"},
                     {"newton", {{"tolerance", 1e-12}, {"jacobian", "exact"}}}};
  Run run(j, "two-part tow");
  const int n = static_cast<int>(std::lround(20.0 / dt));
  for (int k = 0; k < n; ++k) run.sim->step(dt);
  return run.node("vehicle").position();
}

}  // namespace

TEST_CASE("sdirk3: a tow behind a heaving ship is third order in dt (model.md M47)", "[validation]") {
  // Measured: ball 3.2e-4, 5.0e-5, 6.5e-6 m (orders 2.66, 2.95), mid-cable 2.7e-4, 4.3e-5,
  // 7.1e-6 m (2.63, 2.61); the box scheme at alpha 1/2: ball 1.9e-3, 4.6e-4, 1.1e-4 m (order
  // 2.05, 2.08). The ship's ramp is only C1 (M21), which costs the scheme a little of its
  // order at these dt; second order would give 2.
  const Errors s = errors("sdirk3", false), b = errors("box", false);
  for (int k = 1; k < 3; ++k) {
    const double order_ball = std::log2(s.ball[k - 1] / s.ball[k]),
                 order_mid = std::log2(s.mid[k - 1] / s.mid[k]);
    INFO("step " << k << ": ball " << s.ball[k] << " m (order " << order_ball << "), mid " << s.mid[k]
                 << " m (order " << order_mid << "); box: ball " << b.ball[k] << ", mid " << b.mid[k]);
    CHECK(order_ball > 2.5);
    CHECK(order_ball < 3.3);
    CHECK(order_mid > 2.4);
    CHECK(order_mid < 3.3);
    // At least 5 times more accurate than the box scheme at the same dt (measured 7.7-17).
    CHECK(s.ball[k] < b.ball[k] / 5.0);
    CHECK(s.mid[k] < b.mid[k] / 5.0);
  }
  check_same_limit(s, b);
}

TEST_CASE("sdirk3: in a head sea it is more accurate than the box scheme at every dt (model.md M47)",
          "[validation]") {
  // Measured: ball 4.5e-5, 7.0e-6, 1.9e-6 m, mid-cable 5.8e-5, 1.6e-5, 3.1e-6 m; the box scheme
  // 1.2e-4, 2.9e-5, 6.7e-6 m and 1.8e-4, 4.6e-5, 1.1e-5 m (2.7-4.1 times larger). Here the
  // order is 1.9-2.7: the water's velocity is read at positions predicted from the step's start
  // (M36), and the waves' ramp is C1.
  const Errors s = errors("sdirk3", true), b = errors("box", true);
  for (int k = 0; k < 3; ++k) {
    INFO("dt index " << k << ": ball " << s.ball[k] << " (box " << b.ball[k] << "), mid " << s.mid[k]
                     << " (box " << b.mid[k] << ")");
    CHECK(s.ball[k] < b.ball[k] / 2.5);
    CHECK(s.mid[k] < b.mid[k] / 2.5);
    if (k > 0) {
      CHECK(std::log2(s.ball[k - 1] / s.ball[k]) > 1.7);
      CHECK(std::log2(s.mid[k - 1] / s.mid[k]) > 1.7);
    }
  }
  check_same_limit(s, b);
}

TEST_CASE("sdirk3: the two-part tow with its vehicle is third order in dt (model.md M47)", "[validation]") {
  // The vehicle's position against dt = 0.0125 s, where even at alpha 0.51 the box scheme lets
  // the junction's growing mode of the discrete equations grow (docs/model.md section 8, "The
  // modes, isolated"); the stages step over it there, not at 0.00625 s in still water. Measured in
  // still water: 1.5e-3, 1.7e-4, 2.4e-5 m at dt 0.2, 0.1, 0.05 s (orders 3.1, 2.9). In the
  // cross-current the error is ten times smaller at dt 0.2 s (1.4e-4 m) and reaches its third
  // order only below dt 0.05 s: 3.6e-5, 6.3e-6, 7.4e-7 m at dt 0.1, 0.05, 0.025 s (orders 2.5,
  // 3.1; 2.0 from 0.2 to 0.1 s; the same against dt 0.00625 s). A second-order term would hold
  // the finest order near 2.
  for (const bool current : {false, true}) {
    const Eigen::Vector3d ref = vehicle_at_20s(0.0125, current);
    const double still_dts[3] = {0.2, 0.1, 0.05}, current_dts[3] = {0.1, 0.05, 0.025};
    const double* dts = current ? current_dts : still_dts;
    double e[3];
    for (int k = 0; k < 3; ++k) e[k] = (vehicle_at_20s(dts[k], current) - ref).norm();
    for (int k = 1; k < 3; ++k) {
      const double order = std::log2(e[k - 1] / e[k]);
      INFO("current " << current << ": error " << e[k] << " m at dt " << dts[k] << " s, order " << order);
      if (current && k == 1) {
        CHECK(order > 2.2);  // still on its way to third order (2.5)
      } else {
        CHECK(order > 2.6);
        CHECK(order < 3.4);
      }
    }
  }
}
