// Validation: the steady state of a cable between two anchors in still water is the
// elastic catenary (model.md section 5, "drag-free cable"; geometric closure between fixed points),
// compared with the independent closed form of tests/validation/reference/catenary.hpp.
// The anchors are at different depths and out of each other's vertical x-z plane, so the
// azimuth theta is nonzero and the closure works in 3-D. The box scheme and the
// trapezoidal shape (model.md M5, M2) are second order in dS: the error must fall by ~4
// per halving of the segments.
#include "tests/validation/reference/catenary.hpp"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "tests/support/fixtures.hpp"

namespace {

using cablenet::CableEnd;
using cablenet::Json;
using cablenet::testing::Run;

constexpr double kRho = 1025.0, kG = 9.81;
constexpr double kMass = 2.7, kDiameter = 0.02, kEA = 2.0e7, kLength = 300.0;
const std::array<double, 3> kA{0.0, 0.0, 20.0};
const std::array<double, 3> kB{240.0, 60.0, 60.0};

void note(const std::string& line) {
  if (std::getenv("CABLENET_VALIDATION_VERBOSE")) std::printf("%s\n", line.c_str());
}

Json catenary_json(int segments) {
  return Json{{"name", "validation_catenary"},
              {"environment", {{"water_density", kRho}, {"gravity", kG}}},
              {"cable_types",
               {{"steel",
                 {{"mass_per_length", kMass},
                  {"diameter", kDiameter},
                  {"tangential_drag", 0.02},
                  {"normal_drag", 2.0},
                  {"axial_stiffness", kEA}}}}},
              {"nodes", Json::array({{{"id", "a"}, {"type", "anchor"}, {"position", kA}},
                                     {{"id", "b"}, {"type", "anchor"}, {"position", kB}}})},
              {"cables", Json::array({{{"id", "line"},
                                       {"cable_type", "steel"},
                                       {"from", "a"},
                                       {"to", "b"},
                                       {"length", kLength},
                                       {"segments", segments}}})},
              {"simulation", {{"duration", 10.0}, {"dt", 1.0}}}};
}

struct CatenaryErrors {
  double position;     ///< max |R_j - R_ref(s_j)| over the mesh nodes [m]
  double tension;      ///< max relative error of T at the two ends
  double tension_all;  ///< max relative error of T over all nodes
  double angle;        ///< max error of phi and theta over all nodes [rad]
};

CatenaryErrors solve_and_compare(int segments, const ref::CatenaryResult& c) {
  Run run(catenary_json(segments));
  const std::vector<Eigen::Vector3d> shape = run.shape("line");
  const auto& blocks = run.cable("line").node_blocks();
  REQUIRE(shape.size() == static_cast<std::size_t>(segments + 1));
  REQUIRE(blocks.size() == shape.size());
  const double theta_ref = std::atan2(c.e_h[1], c.e_h[0]);
  CatenaryErrors e{0, 0, 0, 0};
  for (int j = 0; j <= segments; ++j) {
    const double s = kLength * j / segments;
    const auto p = c.position(s);
    const Eigen::Vector3d ref_pos(kA[0] + p[0], kA[1] + p[1], kA[2] + p[2]);
    e.position = std::max(e.position, (shape[j] - ref_pos).norm());
    const double* y = run.sim->view().cur(blocks[j]);
    e.tension_all = std::max(e.tension_all, std::fabs(y[cablenet::kTension] / c.tension(s) - 1.0));
    e.angle = std::max(e.angle, std::fabs(y[cablenet::kPhi] - c.inclination(s)));
    e.angle = std::max(e.angle, std::fabs(std::remainder(y[cablenet::kTheta] - theta_ref, 2 * M_PI)));
  }
  e.tension = std::max(std::fabs(run.tension("line", CableEnd::kStart) / c.tension(0.0) - 1.0),
                       std::fabs(run.tension("line", CableEnd::kEnd) / c.tension(kLength) - 1.0));
  // The last mesh node must close on anchor B (the steady geometric closure).
  CHECK((shape.back() - Eigen::Vector3d(kB[0], kB[1], kB[2])).norm() < 1e-7);
  CHECK((shape.front() - Eigen::Vector3d(kA[0], kA[1], kA[2])).norm() < 1e-12);
  return e;
}

}  // namespace

TEST_CASE("steady elastic catenary between two anchors matches the closed form at second order",
          "[validation]") {
  // The brief's bounds on the observed order for max position error and end tension.
  constexpr double kMinOrder = 1.8, kMaxOrder = 2.2;
  // Absolute accuracy at 40 segments (7.5 m): the O(dS^2) error is a few cm and ~1e-4 in T;
  // these bounds catch a wrong weight (rho A g), stretch or closure long before the order does.
  constexpr double kPositionTolerance40 = 0.1;  // [m]
  // The documented figure (docs/validation.md): the position error at 40 segments, 0.050 m,
  // to half a unit of its last digit. It is the scheme's own O(dS^2) error, fixed for a fixed
  // mesh and reference; the order rows bound how it falls.
  constexpr double kDocumentedPositionError40 = 0.050, kDocumentedDigit = 5e-4;  // [m]
  constexpr double kTensionTolerance40 = 1e-3;  // relative
  constexpr double kAngleTolerance40 = 1e-3;    // [rad]

  const double w = (kMass - kRho * M_PI * kDiameter * kDiameter / 4.0) * kG;
  const ref::CatenaryResult c =
      ref::solve_catenary(kLength, w, kEA, {kB[0] - kA[0], kB[1] - kA[1], kB[2] - kA[2]});
  note("catenary reference: H " + std::to_string(c.H) + " N, VA " + std::to_string(c.VA) + " N, TA " +
       std::to_string(c.tension(0.0)) + " N, TB " + std::to_string(c.tension(kLength)) + " N");

  std::vector<CatenaryErrors> errors;
  const std::vector<int> meshes{10, 20, 40, 80};
  for (int n : meshes) {
    const CatenaryErrors e = solve_and_compare(n, c);
    char line[200];
    std::snprintf(
        line, sizeof line,
        "  N = %2d: max position error %.4e m, end tension %.4e, all-node tension %.4e, angle %.4e rad", n,
        e.position, e.tension, e.tension_all, e.angle);
    note(line);
    INFO(line);
    if (n == 40) {
      CHECK(e.position < kPositionTolerance40);
      CHECK(std::abs(e.position - kDocumentedPositionError40) <= kDocumentedDigit);
      CHECK(e.tension < kTensionTolerance40);
      CHECK(e.tension_all < kTensionTolerance40);
      CHECK(e.angle < kAngleTolerance40);
    }
    errors.push_back(e);
  }
  for (std::size_t k = 0; k + 1 < errors.size(); ++k) {
    const double p_pos = std::log2(errors[k].position / errors[k + 1].position);
    const double p_ten = std::log2(errors[k].tension / errors[k + 1].tension);
    char line[160];
    std::snprintf(line, sizeof line, "  order %d->%d: position %.3f, end tension %.3f", meshes[k],
                  meshes[k + 1], p_pos, p_ten);
    note(line);
    INFO(line);
    CHECK(p_pos > kMinOrder);
    CHECK(p_pos < kMaxOrder);
    CHECK(p_ten > kMinOrder);
    CHECK(p_ten < kMaxOrder);
  }
}
