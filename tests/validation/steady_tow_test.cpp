// Validation of the discrete steady tow (model.md section 5) against the independent references of
// tests/validation/reference/ (they share no code with the framework):
//  1. the paper's primary cable with the ball depressor vs an RK4 integration of the steady
//     ODEs (ref::single_tow), and the error's second-order fall under mesh refinement
//     (the box scheme is second order in dS, model.md M2);
//  2. a long cable without tangential drag: far from the body it lies at the critical angle
//     (model.md M18), and its tension follows the closed-form tension ratio (Ct = 0, e ~ 0).
// The framework runs through tests/support/fixtures.hpp, i.e. the JSON loader and the
// default steady solver (pseudo-transient continuation). Frame: z down, ship towards -x.
#include "tests/validation/reference/steady_tow.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "tests/support/fixtures.hpp"
#include "tests/validation/reference/critical_angle.hpp"

namespace {

using cablenet::CableEnd;
using cablenet::Json;
using cablenet::testing::Run;

constexpr double kRho = 1025.0, kG = 9.81, kV0 = 6.28;
constexpr double kDiameter = 0.02, kCt = 0.02, kCn = 2.0, kMass = 2.7, kEA = 2.0e7;
constexpr double kBallDiameter = 0.85, kBallWeight = 19620.0, kBallCd = 0.5;

/// Prints a line when CABLENET_VALIDATION_VERBOSE is set (the numbers of the report).
void note(const std::string& line) {
  if (std::getenv("CABLENET_VALIDATION_VERBOSE")) std::printf("%s\n", line.c_str());
}

/// Ship (constant velocity -V0 i, at the origin) -> cable -> ball depressor, inline JSON.
Json single_tow_json(double length, int segments, double ct, double ea) {
  return Json{
      {"name", "validation_single_tow"},
      {"environment", {{"water_density", kRho}, {"gravity", kG}}},
      {"cable_types",
       {{"wire",
         {{"mass_per_length", kMass},
          {"diameter", kDiameter},
          {"tangential_drag", ct},
          {"normal_drag", kCn},
          {"axial_stiffness", ea}}}}},
      {"nodes", Json::array({{{"id", "ship"},
                              {"type", "ship"},
                              {"position", {0.0, 0.0, 0.0}},
                              {"motion", {{"type", "constant_velocity"}, {"velocity", {-kV0, 0.0, 0.0}}}}},
                             {{"id", "depressor"},
                              {"type", "ball_depressor"},
                              {"diameter", kBallDiameter},
                              {"weight_in_water", kBallWeight},
                              {"drag_coefficient", kBallCd}}})},
      {"cables", Json::array({{{"id", "primary"},
                               {"cable_type", "wire"},
                               {"from", "ship"},
                               {"to", "depressor"},
                               {"length", length},
                               {"segments", segments}}})},
      {"simulation", {{"duration", 10.0}, {"dt", 1.0}}}};
}

/// Observed order of convergence from errors at h and h/2.
double order(double e_coarse, double e_fine) { return std::log2(e_coarse / e_fine); }

struct TowErrors {
  double depth, layback, tension;  // relative errors (signed)
};

}  // namespace

TEST_CASE("steady single tow matches the RK4 reference and converges at second order", "[validation]") {
  // Within 0.5% at the paper's 30 segments (brief). The discretisation error there is
  // 1.8e-3 in depth, 7e-4 in layback, 1.3e-4 in T0; a 2% change of Cn already breaks it.
  constexpr double kPaperTolerance = 5e-3;
  // The documented errors at 30 segments (docs/validation.md: -0.18% / -0.07% / -0.013%), each
  // to half a unit of its last digit: the scheme's own O(dS^2) error at a fixed mesh, which
  // changes only if the scheme, the shipped coefficients or the reference do.
  constexpr double kDocumentedDepth = -1.8e-3, kDocumentedLayback = -7e-4, kDocumentedTension = -1.3e-4;
  constexpr double kDocumentedDigit = 5e-5, kDocumentedTensionDigit = 5e-6;
  // Second-order box scheme (model.md M2): each halving of dS divides the error by ~4.
  // Bounds leave room for the pre-asymptotic 15-segment mesh.
  constexpr double kMinOrder = 1.7, kMaxOrder = 2.3;
  // The 120-segment solution must be far closer than the tolerance (errors ~1.1e-4 in
  // depth, ~5e-5 in layback, ~8e-6 in T0: the 30-segment error / 16).
  constexpr double kFineTolerance = 2e-4;
  // The end tension is the ball's steady force (model.md M17), mesh independent: equal to the
  // reference up to the solver tolerance (scaled residual 1e-8 on a 19620 N force scale).
  constexpr double kSolverLevel = 1e-7;

  const ref::RefCable cable{300.0, kMass, kDiameter, kCt, kCn, kEA};
  const ref::RefEnv env{kRho, kG};
  const auto ball = ref::sphere_ball(kBallDiameter, kBallWeight, kBallCd);
  const ref::RefSingleTow r = ref::single_tow(cable, env, kV0, ball, 20000);
  note("single tow reference: depth " + std::to_string(r.depth) + " m, layback " + std::to_string(r.layback) +
       " m, T0 " + std::to_string(r.T0) + " N");

  std::vector<TowErrors> errors;
  for (int segments : {15, 30, 60, 120}) {
    Run run(single_tow_json(300.0, segments, kCt, kEA));
    const Eigen::Vector3d ship = run.node("ship").position();
    const Eigen::Vector3d ball_pos = run.node("depressor").position();
    const TowErrors e{(ball_pos.z() - ship.z()) / r.depth - 1.0, (ball_pos.x() - ship.x()) / r.layback - 1.0,
                      run.tension("primary", CableEnd::kStart) / r.T0 - 1.0};
    // The end tension is the ball's steady force exactly (model.md M17): mesh independent.
    const double TN = run.tension("primary", CableEnd::kEnd);
    CHECK(std::fabs(TN / r.TN - 1.0) < kSolverLevel);
    // In-line tow: nothing leaves the x-z plane.
    CHECK(std::fabs(ball_pos.y() - ship.y()) < 1e-8);
    char line[200];
    std::snprintf(line, sizeof line, "  N = %3d: depth %.6e, layback %.6e, T0 %.6e (relative errors)",
                  segments, e.depth, e.layback, e.tension);
    note(line);
    INFO(line);
    if (segments == 30) {
      CHECK(std::fabs(e.depth) < kPaperTolerance);
      CHECK(std::fabs(e.layback) < kPaperTolerance);
      CHECK(std::fabs(e.tension) < kPaperTolerance);
      CHECK(std::fabs(e.depth - kDocumentedDepth) <= kDocumentedDigit);
      CHECK(std::fabs(e.layback - kDocumentedLayback) <= kDocumentedDigit);
      CHECK(std::fabs(e.tension - kDocumentedTension) <= kDocumentedTensionDigit);
    }
    errors.push_back(e);
  }
  const TowErrors& fine = errors.back();
  CHECK(std::fabs(fine.depth) < kFineTolerance);
  CHECK(std::fabs(fine.layback) < kFineTolerance);
  CHECK(std::fabs(fine.tension) < kFineTolerance);
  for (std::size_t k = 0; k + 1 < errors.size(); ++k) {
    const double p_depth = order(std::fabs(errors[k].depth), std::fabs(errors[k + 1].depth));
    const double p_layback = order(std::fabs(errors[k].layback), std::fabs(errors[k + 1].layback));
    const double p_tension = order(std::fabs(errors[k].tension), std::fabs(errors[k + 1].tension));
    char line[200];
    std::snprintf(line, sizeof line, "  order %d->%d: depth %.3f, layback %.3f, T0 %.3f", 15 << k,
                  15 << (k + 1), p_depth, p_layback, p_tension);
    note(line);
    INFO(line);
    CHECK(p_depth > kMinOrder);
    CHECK(p_depth < kMaxOrder);
    CHECK(p_layback > kMinOrder);
    CHECK(p_layback < kMaxOrder);
    CHECK(p_tension > kMinOrder);
    CHECK(p_tension < kMaxOrder);
  }
}

TEST_CASE("steady tow without tangential drag: critical angle and closed-form tension ratio",
          "[validation]") {
  // A 2000 m cable, Ct = 0, nearly inextensible (e T ~ 3e-8), with the ball depressor on its
  // end (73.7 deg there). Upward from the body the angle relaxes to the critical angle over
  // ~90 m (the linearised phi equation of model.md M18), so the upper part is at phi_c.
  constexpr double kLength = 2000.0;
  constexpr int kSegments = 200;  // 10 m segments: the relaxation length is resolved
  constexpr double kStiff = 1e12;
  // Constant phi = phi_c satisfies the box rows exactly (Q is constant along the segment),
  // so the discrete cable tends to phi_c itself. The departure decays by ~3 per 100 m
  // upwards (observed), so on the far part (s <= 0.3 L, >= 1400 m from the body) it is
  // <= ~4e-8 rad, then round-off (~1e-9) near the ship.
  constexpr double kAngleTolerance = 1e-7;
  constexpr double kFarFraction = 0.3;
  // On the critical part T' = -w sin(phi_c) exactly (constant integrand, model.md M18);
  // the relative error there follows the angle's (~2e-7 at s = 0.3 L).
  constexpr double kGradientTolerance = 1e-6;
  // Closed-form ln(T/T_N) evaluated at the framework's own phi_j: the box scheme's O(dS^2)
  // consistency error over the transition (~1e-4 at 10 m); kept off the critical part, where
  // ln|c - c1| makes the closed form ill-conditioned (d lnT/dphi ~ 0.014/(phi - phi_c)).
  constexpr double kRatioTolerance = 1e-3;
  constexpr double kMinDistanceFromCritical = 1e-3;  // [rad]

  Run run(single_tow_json(kLength, kSegments, 0.0, kStiff));
  const auto& blocks = run.cable("primary").node_blocks();
  REQUIRE(blocks.size() == static_cast<std::size_t>(kSegments + 1));
  const double w = (kMass - kRho * M_PI * kDiameter * kDiameter / 4.0) * kG;
  const double phi_c = ref::critical_angle(w, kRho, kDiameter, kCn, kV0);
  const double dT_c = ref::critical_tension_gradient(w, kRho, kDiameter, 0.0, kCn, kV0);
  const double ds = kLength / kSegments;

  std::vector<double> T(blocks.size()), phi(blocks.size());
  for (std::size_t j = 0; j < blocks.size(); ++j) {
    const double* y = run.sim->view().cur(blocks[j]);
    T[j] = y[cablenet::kTension];
    phi[j] = y[cablenet::kPhi];
    CHECK(std::fabs(y[cablenet::kTheta]) < 1e-9);  // in-line tow
  }
  // Far part (s <= 0.3 L): at the critical angle, with the closed-form T'.
  double worst_angle = 0.0, worst_gradient = 0.0;
  const std::size_t far_nodes = static_cast<std::size_t>(kFarFraction * kSegments);
  for (std::size_t j = 0; j <= far_nodes; ++j) {
    worst_angle = std::max(worst_angle, std::fabs(phi[j] - phi_c));
    if (j > 0) worst_gradient = std::max(worst_gradient, std::fabs((T[j] - T[j - 1]) / ds / dT_c - 1.0));
  }
  // Transition: ln(T_j / T_N) vs the closed form between phi_N and phi_j.
  const std::size_t last = blocks.size() - 1;
  double worst_ratio = 0.0;
  int compared = 0;
  for (std::size_t j = 0; j < last; ++j) {
    if (std::fabs(phi[j] - phi_c) < kMinDistanceFromCritical) continue;
    const double closed =
        ref::log_tension_ratio_no_tangential_drag(w, kRho, kDiameter, kCn, kV0, phi[last], phi[j]);
    worst_ratio = std::max(worst_ratio, std::fabs(std::log(T[j] / T[last]) - closed));
    ++compared;
  }
  char line[240];
  std::snprintf(line, sizeof line,
                "no tangential drag: phi_c %.6f deg, top phi %.6f deg, worst |phi - phi_c| %.3e rad, "
                "worst T' error %.3e, worst ln T ratio error %.3e over %d nodes",
                phi_c * 180 / M_PI, phi[0] * 180 / M_PI, worst_angle, worst_gradient, worst_ratio, compared);
  note(line);
  INFO(line);
  CHECK(worst_angle < kAngleTolerance);
  CHECK(worst_gradient < kGradientTolerance);
  CHECK(compared >= 5);  // the transition is resolved by several nodes
  CHECK(worst_ratio < kRatioTolerance);
  // The body end keeps the ball's own angle, far from phi_c: the test spans a real transition.
  CHECK(phi[last] > 1.2);
}
