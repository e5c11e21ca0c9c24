// Validation: a straight streamer in line with the flow (the seismic spread's streamer cable type,
// topologies/seismic_spread.json) carries its tail buoy's drag plus its own tangential drag. Towed
// level at 8 m, neutrally buoyant, it has no cross-flow, and the tangential drag of model.md M3 per
// unstretched metre, q sqrt(1 + e T) with q = 1/2 rho pi d Ct V^2, integrates exactly:
//     sqrt(1 + e T(s)) = sqrt(1 + e T_tail) + (e q / 2) (L - s),
// which tends to the line T = T_tail + q (L - s) as e = 1/EA -> 0.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "tests/support/fixtures.hpp"

namespace {

using cablenet::Json;
using cablenet::testing::Run;

constexpr double kRho = 1025.0, kSpeed = 2.5, kLength = 6000.0;
constexpr double kTailDrag =
    0.5 * kRho * 1.0 * 0.5 * kSpeed * kSpeed;  // the tail buoy's Cd A = 1.0 x 0.5 m^2

/// The spread's streamer cable type, read once.
const Json& streamer_type() {
  static const Json type =
      cablenet::testing::read_json_file("topologies/seismic_spread.json")["cable_types"]["streamer"];
  return type;
}

/// q = 1/2 rho pi d Ct V^2 [N/m], the tangential drag per metre of model.md M3 without stretch.
double tangential_drag_per_metre() {
  return 0.5 * kRho * M_PI * streamer_type()["diameter"].get<double>() *
         streamer_type()["tangential_drag"].get<double>() * kSpeed * kSpeed;
}

Json streamer_tow(double axial_stiffness) {
  Json streamer = streamer_type();
  streamer["axial_stiffness"] = axial_stiffness;
  return Json{{"name", "streamer_tension"},
              {"environment", {{"water_density", kRho}, {"gravity", 9.81}}},
              {"cable_types", {{"streamer", streamer}}},
              {"nodes",
               {{{"id", "ship"},
                 {"type", "ship"},
                 {"position", {0.0, 0.0, 8.0}},
                 {"motion", {{"type", "constant_velocity"}, {"velocity", {kSpeed, 0.0, 0.0}}}}},
                {{"id", "tail_buoy"}, {"type", "drogue"}, {"drag_coefficient", 1.0}, {"area", 0.5}}}},
              {"cables",
               {{{"id", "streamer"},
                 {"cable_type", "streamer"},
                 {"from", "ship"},
                 {"to", "tail_buoy"},
                 {"length", kLength},
                 {"segments", 240}}}},
              {"simulation", {{"duration", 1.0}, {"dt", 1.0}}}};
}

/// Largest |T_j - T(s_j)| / T(s_j) over the mesh nodes, against the exact line of M3 (stretched)
/// or the inextensible one.
double worst_error(Run& run, double ea, bool stretched) {
  const double q = tangential_drag_per_metre();
  const double e = 1.0 / ea;
  const cablenet::CableBase& cable = run.cable("streamer");
  double s = 0.0, worst = 0.0;
  for (std::size_t j = 0; j < cable.node_blocks().size(); ++j) {
    const double T = run.sim->view().cur(cable.node_blocks()[j])[cablenet::kTension];
    const double root = std::sqrt(1.0 + e * kTailDrag) + 0.5 * e * q * (kLength - s);
    const double expected = stretched ? (root * root - 1.0) / e : kTailDrag + q * (kLength - s);
    worst = std::max(worst, std::abs(T - expected) / expected);
    if (j < cable.segment_lengths().size()) s += cable.segment_lengths()[j];
  }
  return worst;
}

}  // namespace

TEST_CASE(
    "streamer tension: a straight streamer in line with the flow carries its tail buoy's drag plus "
    "1/2 rho pi d Ct V^2 per metre",
    "[validation]") {
  const double shipped_ea = streamer_type()["axial_stiffness"].get<double>();
  // The shipped streamer against the exact line of M3: measured 1e-12 (the box scheme averages the
  // drag over each segment, exact for this all but linear load); the bound is 0.1%.
  Run shipped(streamer_tow(shipped_ea));
  const double exact = worst_error(shipped, shipped_ea, true);
  // Against the inextensible line it is off by e T / 2: 0.2% at the head's 20 kN for EA = 5e6 N;
  // 100 times stiffer, by 1e-5 (measured).
  const double stiff_ea = 100.0 * shipped_ea;
  Run stiff(streamer_tow(stiff_ea));
  const double line = worst_error(stiff, stiff_ea, false);
  std::printf(
      "streamer tension: %.3g from the exact line of M3 (EA %.3g N), %.3g from T_tail + q (L - s) (EA %.3g "
      "N)\n",
      exact, shipped_ea, line, stiff_ea);
  CHECK(exact < 1e-3);
  CHECK(line < 1e-3);
  // The head tension itself: the tail buoy's drag plus 6 km of tangential drag (18.1 kN).
  CHECK(stiff.tension("streamer", cablenet::CableEnd::kStart) ==
        Approx(kTailDrag + tangential_drag_per_metre() * kLength).epsilon(1e-3));
}
