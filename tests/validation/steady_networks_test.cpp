// Validation: every network of the layout table (tests/validation/network_layouts.hpp)
// reaches its steady state from the default settings (docs/model.md 5.1). Anchored spans in
// still water against the independent elastic catenary (reference/catenary.hpp) at second
// order in the segment length; every layout by the force balance of each of its bodies and
// junctions, written here from the cable tensions, and of each vehicle by its own steady
// force rows, and by the closure of every cable on the node at its far end.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "elements/point_body/point_body.hpp"
#include "elements/vehicle6dof/vehicle6dof.hpp"
#include "solver/jacobian_check.hpp"
#include "solver/steady_start.hpp"
#include "tests/validation/network_layouts.hpp"
#include "tests/validation/reference/catenary.hpp"

namespace {

using cablenet::CableEnd;
using cablenet::testing::Run;
using cablenet::testing::layouts::Layout;

/// Force balance of a vehicle: its steady force rows (model.md M24 with d/dt = 0: the tow
/// points' pulls, weight, buoyancy and hydrodynamic forces at the steady state, in body
/// axes), evaluated by the element itself at the solved state, relative to the largest force
/// acting on it.
double vehicle_imbalance(Run& run, const cablenet::Vehicle6Dof& vehicle) {
  const cablenet::Model& model = *run.topology.model;
  cablenet::DenseEvaluator ev(model.blocks, {&vehicle});
  const Eigen::VectorXd x = run.sim->state();
  const cablenet::TimeLevels steady{cablenet::Mode::kSteady, 0.0, 0.0, 0.0, 1.0, 0.0};
  const Eigen::VectorXd r = ev.residual(steady, model.env, x, x);
  const Eigen::Vector3d force = r.segment<3>(ev.dofs().equation_offsets()[vehicle.dynamics_block().id]);
  double scale = 1000.0;
  for (const auto& port : vehicle.ports())
    scale =
        std::max(scale, cablenet::to_eigen(cablenet::port_pull(port, run.sim->view().cur(port.node))).norm());
  return force.norm() / scale;
}

/// Force balance of every point body (junction, depressor, float, clump) from the tensions
/// and angles at its cable ends: sum of T t pulls + W k - drag = 0, relative to the largest
/// force acting on it; and of every vehicle, by its own steady rows.
double worst_imbalance(Run& run, int& vehicles) {
  double worst = 0.0;
  for (const auto& n : run.topology.model->nodes) {
    if (const auto* vehicle = dynamic_cast<const cablenet::Vehicle6Dof*>(n.get())) {
      worst = std::max(worst, vehicle_imbalance(run, *vehicle));
      ++vehicles;
    }
    const auto* body = dynamic_cast<const cablenet::PointBody*>(n.get());
    if (!body) continue;
    const auto& ports = body->ports();
    const double* y0 = run.sim->view().cur(ports[0].node);
    const auto v = cablenet::port_velocity(ports[0], y0);
    auto f = body->body_force(v);
    double scale = std::max(1000.0, std::abs(body->params().weight_in_water));
    for (const auto& port : ports) {
      const auto pull = cablenet::port_pull(port, run.sim->view().cur(port.node));
      f = f + pull;
      scale = std::max(scale, cablenet::to_eigen(pull).norm());
    }
    worst = std::max(worst, cablenet::to_eigen(f).norm() / scale);
  }
  return worst;
}

/// Largest relative error of the tension at the span's two anchors against the elastic
/// catenary of its whole length (massless junctions do not change the curve).
double catenary_end_error(const Layout& l, Run& run) {
  const double w = l.line.weight();
  // A buoyant line hangs upwards: the catenary of |w| through the vertically mirrored chord.
  const Eigen::Vector3d d = l.b - l.a;
  const ref::CatenaryResult c =
      ref::solve_catenary(l.length, std::abs(w), l.line.ea, {d.x(), d.y(), w > 0.0 ? d.z() : -d.z()});
  const double ta = run.tension(l.chain.front(), CableEnd::kStart);
  const double tb = run.tension(l.chain.back(), CableEnd::kEnd);
  return std::max(std::abs(ta / c.tension(0.0) - 1.0), std::abs(tb / c.tension(l.length) - 1.0));
}

}  // namespace

TEST_CASE("steady states of the network table from the default settings", "[validation]") {
  // Closure to the steady closure rows' resolution (tolerance 1e-8 on metres, M9); force
  // balance to the Newton tolerance on force rows scaled by at least 1000 N (docs/model.md 7).
  constexpr double kClosureTolerance = 1e-6;   // [m]
  constexpr double kBalanceTolerance = 1e-7;   // relative to the largest force on the body
  constexpr double kCatenaryTolerance = 1e-3;  // the bound at the table's meshes
  // Second order in dS (box scheme, trapezoidal shape): error ratio 4 per halving of dS.
  constexpr double kMinOrder = 1.8, kMaxOrder = 2.2;
  const auto table = cablenet::testing::layouts::table();
  REQUIRE(table.size() >= 25);
  int vehicles = 0;
  for (const Layout& l : table) {
    INFO("layout " << l.name);
    std::unique_ptr<Run> run;
    REQUIRE_NOTHROW(run = std::make_unique<Run>(l.topology, l.name + ".json"));
    CHECK(run->largest_end_gap() < kClosureTolerance);
    CHECK(worst_imbalance(*run, vehicles) < kBalanceTolerance);
    if (!l.catenary) continue;
    const double coarse = catenary_end_error(l, *run);
    CHECK(coarse < kCatenaryTolerance);
    Run fine(cablenet::testing::layouts::refined(l, 2).topology, l.name + "_fine.json");
    const double order = std::log2(coarse / catenary_end_error(l, fine));
    INFO("end tension error " << coarse << ", observed order " << order);
    CHECK(order > kMinOrder);
    CHECK(order < kMaxOrder);
  }
  CHECK(vehicles >= 1);  // the two-part tow's vehicle was balanced too
}

TEST_CASE("steady start of every layout: wall time (benchmark)", "[.bench]") {
  for (const Layout& l : cablenet::testing::layouts::table()) {
    cablenet::Topology topology = cablenet::testing::build(l.topology, l.name + ".json");
    const auto start = std::chrono::steady_clock::now();
    cablenet::Simulation sim(*topology.model, topology.settings.solver);
    const cablenet::SteadyReport r = sim.solve_steady();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf(
        "%-26s %8.4f s  core nodes %2d, spans %2d, statics iterations %3d, pseudo steps %3d, Newton %3d\n",
        l.name.c_str(), s, r.statics.core_nodes, r.statics.core_cables, r.statics.iterations, r.pseudo_steps,
        r.newton_iterations);
  }
}

TEST_CASE("a float whose lines are too long to hold it under is refused before any Newton iteration",
          "[validation]") {
  // 20 kN of buoyancy on two 150 m lines to anchors 100 m apart at 80 m depth: the lines would
  // let it rise 60 m above the anchors' depth, i.e. out of the water (docs/model.md 5.1).
  cablenet::Json j = cablenet::testing::layouts::base("float_too_high");
  using cablenet::testing::layouts::anchor;
  using cablenet::testing::layouts::cable;
  j["nodes"] = {anchor("west", Eigen::Vector3d(0, 0, 80)), anchor("east", Eigen::Vector3d(100, 0, 80)),
                cablenet::testing::layouts::junction("float", -20000.0)};
  j["cables"] = {cable("west_line", "west", "float", 150.0, 30),
                 cable("east_line", "float", "east", 150.0, 30)};
  auto topology = cablenet::testing::build(j, "float_too_high.json");
  cablenet::Simulation sim(*topology.model, topology.settings.solver);
  try {
    sim.solve_steady();
    FAIL("a steady state above the surface was accepted");
  } catch (const cablenet::SolverError& e) {
    const std::string m = e.what();
    CHECK_THAT(m, Catch::Contains("junction 'float' (/nodes/2) would float"));
    CHECK_THAT(m, Catch::Contains("above the surface"));
  }
}
