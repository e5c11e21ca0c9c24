// Validation of the shipped moorings (topologies/moored_buoy.json,
// topologies/buoy_mooring_three_leg.json): in still water each line is the elastic catenary
// (reference/catenary.hpp, independent of the framework) between its anchor and where the
// steady start put the float, and the catenaries' pulls hold the float against its buoyancy.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "elements/point_body/point_body.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/validation/reference/catenary.hpp"

namespace {

using cablenet::CableEnd;
using cablenet::testing::Run;

struct LineCheck {
  double tension_error = 0.0;  ///< max relative error of T at the two ends
  Eigen::Vector3d pull_on_float = Eigen::Vector3d::Zero();  ///< the catenary's pull on the float [N]
};

/// The catenary of one line between the anchor at its start and the float at its other end,
/// against the line's end tensions in the run.
LineCheck check_line(Run& run, const cablenet::CableLink& link, const cablenet::NodeElement& buoy) {
  const bool buoy_at_end = link.end == &buoy;
  // Every line of a shipped mooring is of one cable type.
  const cablenet::Json& type = run.topology.source["cable_types"][run.topology.source["cables"][0]["cable_type"].get<std::string>()];
  const double rho = 1025.0, g = 9.81, d = type["diameter"];
  const double w = (type["mass_per_length"].get<double>() - rho * M_PI * d * d / 4.0) * g;
  // s = 0 at the start of the cable, whichever node is there.
  const Eigen::Vector3d a = link.start->port_position(link.start_port), b = link.end->port_position(link.end_port);
  const Eigen::Vector3d ab = b - a;
  const ref::CatenaryResult c = ref::solve_catenary(link.cable->length(), w, type["axial_stiffness"], {ab.x(), ab.y(), ab.z()});
  LineCheck out;
  const double L = link.cable->length();
  out.tension_error = std::max(std::abs(run.tension(link.cable->id(), CableEnd::kStart) / c.tension(0.0) - 1.0),
                               std::abs(run.tension(link.cable->id(), CableEnd::kEnd) / c.tension(L) - 1.0));
  // The cable pulls on what is at its start with +T t, at its end with -T t (model.md M20).
  const auto tv = c.tension_vector(buoy_at_end ? L : 0.0);
  out.pull_on_float = (buoy_at_end ? -1.0 : 1.0) * Eigen::Vector3d(tv[0], tv[1], tv[2]);
  return out;
}

/// Runs a shipped mooring and checks every line and the float's balance.
Eigen::Vector3d check_mooring(const std::string& file, const std::string& buoy_id) {
  Run run(cablenet::testing::read_json_file(file), file);
  const auto& buoy = dynamic_cast<const cablenet::PointBody&>(run.node(buoy_id));
  // At the files' 3-6 m segments the box scheme's O(dS^2) error in T is below 1e-4
  // (tests/validation/steady_networks_test.cpp measures the order on the same lines); 1e-3
  // is the bound the steady-networks issue sets.
  constexpr double kTensionTolerance = 1e-3;
  Eigen::Vector3d sum = Eigen::Vector3d(0.0, 0.0, buoy.params().weight_in_water);
  for (const auto& link : run.topology.model->links) {
    INFO(file << " line " << link.cable->id());
    const LineCheck l = check_line(run, link, buoy);
    CHECK(l.tension_error < kTensionTolerance);
    sum += l.pull_on_float;
  }
  // The independent catenaries hold the float where the run put it: the imbalance is the
  // catenaries' own tension error times the float's load.
  CHECK(sum.norm() < kTensionTolerance * std::abs(buoy.params().weight_in_water));
  return buoy.position();
}

}  // namespace

TEST_CASE("moored buoy: two catenaries hold the float", "[validation]") {
  const Eigen::Vector3d p = check_mooring("topologies/moored_buoy.json", "float");
  // Symmetric about the mid-plane x = 100 m, and subsurface.
  CHECK(std::abs(p.x() - 100.0) < 1e-6);
  CHECK(std::abs(p.y()) < 1e-9);
  CHECK(p.z() > 0.0);
}

TEST_CASE("three-leg buoy mooring: three catenaries hold the buoy on its axis", "[validation]") {
  const Eigen::Vector3d p = check_mooring("topologies/buoy_mooring_three_leg.json", "buoy");
  CHECK(std::hypot(p.x(), p.y()) < 1e-6);
  CHECK(p.z() > 0.0);
}
