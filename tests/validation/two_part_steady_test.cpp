// Validation: the steady state of the paper's two-part tow (model.md sections 5, 11)
// at 6.28 m/s against the independent RK4 reference ref::two_part_tow: depressor ball on a
// 6 m cable, neutrally buoyant 20 m secondary to the vehicle's tow point, massless junction
// (model.md M7), all hung on the 300 m primary. The topology is that of
// topologies/two_part_tow.json with a constant-velocity ship, built inline.
// Checks: the pseudo-transient steady solve (model.md section 5) reaches the solver tolerance; the
// vehicle and depressor depths and laybacks and the tensions at P0, DN and SN are within
// 0.2% at the paper's 30/3/5 segments and within 0.1% (in fact 0.0125%) at 120/12/20; the
// errors fall at second order on x2 and x4 meshes; and the reference's own figures (documented
// in docs/validation.md) are asserted at the digits printed there.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "tests/support/fixtures.hpp"
#include "tests/validation/reference/steady_tow.hpp"

namespace {

using cablenet::CableEnd;
using cablenet::Json;

constexpr double kRho = 1025.0, kG = 9.81, kV0 = 6.28;
constexpr double kD = 0.02, kCt = 0.02, kCn = 2.0, kEA = 2.0e7;
constexpr double kVehicleDiameter = 0.3, kVehicleCdx = 0.85;

void note(const std::string& line) {
  if (std::getenv("CABLENET_VALIDATION_VERBOSE")) std::printf("%s\n", line.c_str());
}

/// The shipped topology file itself (its steady state is that of the ship's tow velocity at
/// t = 0, -V0 i), every cable's segment count times `refine`. The reference below is written
/// from the paper's values, so a change of any coefficient or dimension in the shipped file
/// that moves a steady figure by more than its tolerance fails here.
Json two_part_json(int refine) {
  Json j = cablenet::testing::read_json_file("topologies/two_part_tow.json");
  for (auto& c : j["cables"]) c["segments"] = c["segments"].get<int>() * refine;
  return j;
}

/// The seven compared quantities, in the order of kNames.
constexpr int kQuantities = 7;
const char* const kNames[kQuantities] = {
    "vehicle depth", "vehicle layback", "ball depth", "ball layback", "T_P0", "T_DN", "T_SN"};

/// The paper's two-part tow as the independent reference takes it (the shipped file's
/// coefficients).
struct PaperCase {
  ref::RefEnv env{kRho, kG};
  ref::RefCable primary{300.0, 2.7, kD, kCt, kCn, kEA};
  ref::RefCable depressor_cable{6.0, 2.7, kD, kCt, kCn, kEA};
  ref::RefCable secondary{20.0, kRho* M_PI* kD* kD / 4.0, kD, kCt, kCn, kEA};
  ref::RefBall ball = ref::sphere_ball(0.85, 19620.0, 0.5);
  double x_uu = 0.5 * kRho * kVehicleCdx * M_PI * kVehicleDiameter * kVehicleDiameter / 4.0;
  /// The RK4 reference with `steps` steps per cable.
  ref::RefTwoPartTow reference(int steps = 20000) const {
    return ref::two_part_tow(primary, depressor_cable, secondary, env, kV0, ball, x_uu, steps);
  }
};

/// The steady state of a two-part tow topology: the seven quantities of kNames (depths and
/// laybacks below and behind the ship's tow point at t = 0, tensions [N]), the sideways
/// offsets of the vehicle's tow point and of the ball from the ship [m], and the solver's report.
struct SteadyFigures {
  std::array<double, kQuantities> q;
  double vehicle_y, ball_y;
  cablenet::SteadyReport report;
};

SteadyFigures steady_figures(const Json& topology) {
  cablenet::Topology topo = cablenet::testing::build(topology);
  cablenet::Simulation sim(*topo.model, topo.settings.solver);
  const cablenet::SteadyReport report = sim.solve_steady();
  auto tension = [&](const char* cable, CableEnd end) {
    return sim.view().cur(topo.model->find_cable(cable)->port(end).node)[cablenet::kTension];
  };
  // The ship's tow point at t = 0 (the wave path's offset r(0) = (0.1, 8, 0.9) m).
  const Eigen::Vector3d ship = topo.model->find_node("ship")->position();
  const Eigen::Vector3d tow_point = topo.model->find_node("vehicle")->port_position(0);
  const Eigen::Vector3d ball = topo.model->find_node("depressor")->position();
  return {{tow_point.z() - ship.z(), tow_point.x() - ship.x(), ball.z() - ship.z(), ball.x() - ship.x(),
           tension("primary", CableEnd::kStart), tension("depressor_cable", CableEnd::kEnd),
           tension("secondary", CableEnd::kEnd)},
          tow_point.y() - ship.y(),
          ball.y() - ship.y(),
          report};
}

}  // namespace

TEST_CASE("steady two-part tow matches the RK4 reference and converges at second order", "[validation]") {
  constexpr double kResidualTolerance =
      1e-8;  // the steady solve's scaled residual (brief, model.md section 7)
  // Largest error at 30/3/5 segments 0.19% (the vehicle depth); second order makes it 1/16 of
  // that at 120/12/20. The bounds: 0.2% and 0.0125%, the latter inside the 0.1%.
  constexpr double kPaperTolerance = 2e-3;
  constexpr double kFineTolerance = 1.25e-4;
  // Second order in dS (model.md M2): each error must fall by 2^1.7 to 2^2.3 per halving.
  constexpr double kMinOrder = 1.7, kMaxOrder = 2.3;
  // T_DN (the ball's steady force) and T_SN (the vehicle's axial drag X_uu V0^2) are mesh
  // independent (model.md section 5): equal to the reference up to the solver tolerance (scaled
  // residual 1e-8 on force scales of 1e3-2e4 N, i.e. ~1e-8 relative), and left out of the
  // order check.
  constexpr double kMeshIndependent = 1e-7;

  const ref::RefTwoPartTow r = PaperCase().reference();
  const double expected[kQuantities] = {
      r.vehicle_depth, r.vehicle_layback, r.ball_depth, r.ball_layback, r.T_P0, r.T_DN, r.T_SN};
  {
    char line[240];
    std::snprintf(line, sizeof line,
                  "two-part reference: vehicle tow point depth %.4f m layback %.4f m, ball depth %.4f m "
                  "layback %.4f m, T_P0 %.2f N, T_DN %.2f N, T_SN %.2f N",
                  expected[0], expected[1], expected[2], expected[3], expected[4], expected[5], expected[6]);
    note(line);
  }

  std::vector<std::array<double, kQuantities>> errors;
  for (int refine : {1, 2, 4}) {
    const SteadyFigures f = steady_figures(two_part_json(refine));
    const cablenet::SteadyReport& report = f.report;
    const auto& got = f.q;
    std::array<double, kQuantities> e{};
    char head[120];
    std::snprintf(head, sizeof head, "  segments x%d: residual %.3e (%d pseudo steps, %d Newton iterations)",
                  refine, report.residual, report.pseudo_steps, report.newton_iterations);
    std::string line = head;
    for (int q = 0; q < kQuantities; ++q) {
      e[q] = got[q] / expected[q] - 1.0;
      char buf[80];
      std::snprintf(buf, sizeof buf, "; %s %.4e", kNames[q], e[q]);
      line += buf;
    }
    note(line);
    INFO(line);
    CHECK(report.residual < kResidualTolerance);
    // In-line tow: the vehicle tows straight and level, nothing leaves the x-z plane.
    CHECK(std::fabs(f.vehicle_y) < 1e-6);
    CHECK(std::fabs(f.ball_y) < 1e-6);
    CHECK(std::fabs(e[5]) < kMeshIndependent);
    CHECK(std::fabs(e[6]) < kMeshIndependent);
    for (int q = 0; q < kQuantities && refine != 2; ++q) {
      INFO(kNames[q]);
      CHECK(std::fabs(e[q]) < (refine == 1 ? kPaperTolerance : kFineTolerance));
    }
    errors.push_back(e);
  }
  for (std::size_t k = 0; k + 1 < errors.size(); ++k) {
    for (int q = 0; q < kQuantities; ++q) {
      if (q == 5 || q == 6) continue;  // T_DN, T_SN: mesh independent
      const double p = std::log2(std::fabs(errors[k][q]) / std::fabs(errors[k + 1][q]));
      char line[120];
      std::snprintf(line, sizeof line, "  order x%d->x%d %s: %.3f", 1 << k, 2 << k, kNames[q], p);
      note(line);
      INFO(line);
      CHECK(p > kMinOrder);
      CHECK(p < kMaxOrder);
    }
  }
}

TEST_CASE("steady two-part tow reference: the figures of docs/validation.md", "[validation]") {
  // The RK4 reference with 20000 steps per cable is converged far below the printed digits:
  // 5000 steps agree with it to 1e-9.
  const PaperCase p;
  const ref::RefTwoPartTow r = p.reference(), c = p.reference(5000);
  CHECK(std::fabs(c.vehicle_depth / r.vehicle_depth - 1.0) < 1e-9);
  CHECK(std::fabs(c.T_P0 / r.T_P0 - 1.0) < 1e-9);
  CHECK(r.T_P0 == Approx(30289.0).margin(0.5));
  CHECK(r.T_DN == Approx(20441.0).margin(0.5));
  CHECK(r.T_SN == Approx(1214.0).margin(0.5));
  CHECK(r.vehicle_depth == Approx(86.65).margin(0.005));
  CHECK(r.vehicle_layback == Approx(303.2).margin(0.05));
  // Paper Fig. 12: the primary length that puts the vehicle's tow point at 86.3 m (bisection
  // to 1e-10 on 4000 RK4 steps per cable, converged like the above).
  const double length = ref::primary_length_for_vehicle_depth(p.primary, p.depressor_cable, p.secondary,
                                                              p.env, kV0, p.ball, p.x_uu, 86.3, 200.0, 400.0);
  char line[120];
  std::snprintf(line, sizeof line, "primary length for a vehicle tow point at 86.3 m: %.4f m", length);
  note(line);
  CHECK(length == Approx(298.1).margin(0.05));
}

TEST_CASE("steady two-part tow: a primary normal drag of 3.0 instead of 2.0 fails the reference comparison",
          "[validation]") {
  // docs/validation.md: a change of a physical coefficient of the shipped file moves its
  // documented figures far beyond their tolerances. The vehicle's tow point rises from
  // 86.49 m to 68.61 m below the ship, each stated to the 0.2% discretisation error of the
  // shipped mesh (the tolerance of the comparison above: 0.17 m and 0.14 m).
  constexpr double kPaperTolerance = 2e-3;
  constexpr double kShippedDepth = 86.49, kRaisedDragDepth = 68.61;  // [m]
  const ref::RefTwoPartTow r = PaperCase().reference();
  const double shipped_depth = steady_figures(two_part_json(1)).q[0];
  Json j = two_part_json(1);
  // The primary alone: the depressor cable keeps its steel_20mm.
  j["cable_types"]["primary_cn3"] = j["cable_types"]["steel_20mm"];
  j["cable_types"]["primary_cn3"]["normal_drag"] = 3.0;
  for (auto& c : j["cables"])
    if (c["id"] == "primary") c["cable_type"] = "primary_cn3";
  const SteadyFigures f = steady_figures(j);
  INFO("vehicle tow point depth below the ship: shipped " << shipped_depth << " m, normal drag 3.0 " << f.q[0]
                                                          << " m, reference " << r.vehicle_depth << " m");
  CHECK(std::fabs(shipped_depth - kShippedDepth) <= kPaperTolerance * kShippedDepth);
  CHECK(std::fabs(f.q[0] - kRaisedDragDepth) <= kPaperTolerance * kRaisedDragDepth);
  // 21% off the reference: a hundred times the comparison's tolerance.
  CHECK(std::fabs(f.q[0] / r.vehicle_depth - 1.0) > 100 * kPaperTolerance);
}
