// Validation of the seismic spread (topologies/seismic_spread.json, docs/seismic-spread.md): 12
// streamers of 6 km on lead-ins, separation ropes, two paravanes, 252 birds, tail buoys. Its steady
// start from the default settings, and the physics of the steady tow:
//  - without current the spread is mirror-symmetric about the tow line, and the vessel's tow
//    force is the sum of every external force on the network (drag, lift, weight);
//  - the birds hold every streamer at their commanded depth;
//  - in the cross-current every streamer's rear half trails along the flow through the water,
//    at atan(Vc/V) from the tow direction (feathering).
//  - through the line change no cable goes slack; the spread's width is reported.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <map>
#include <regex>
#include <string>

#include "core/frames.hpp"
#include "elements/cable/cable.hpp"
#include "tests/support/fixtures.hpp"

namespace {

using cablenet::Json;
using cablenet::testing::Run;

constexpr int kStreamers = 12;
constexpr double kCommandedDepth = 8.0;  // [m], the birds' depth_control.commanded_depth
constexpr double kTowSpeed = 2.5;        // [m/s], the vessel's
constexpr double kCrossCurrent = 0.5;    // [m/s], environment.current

Json spread(bool current) {
  Json j = cablenet::testing::read_json_file("topologies/seismic_spread.json");
  REQUIRE(j["environment"]["current"]["velocity"][1].get<double>() == kCrossCurrent);
  if (!current) j["environment"].erase("current");
  return j;
}

/// The id of the element mirrored about the tow line: streamer i <-> 11 - i, port <-> starboard.
std::string mirrored(const std::string& id) {
  static const std::regex indexed(R"(^([a-z_]+?)_(\d+)(_\d+)?$)");
  static const std::regex separation(R"(^separation_(\d+)_(\d+)$)");
  std::smatch m;
  if (std::regex_match(id, m, separation))
    return "separation_" + std::to_string(kStreamers - 1 - std::stoi(m[2])) + "_" +
           std::to_string(kStreamers - 1 - std::stoi(m[1]));
  for (const auto& [a, b] : {std::pair{"port", "starboard"}, std::pair{"starboard", "port"}}) {
    const std::size_t at = id.rfind(a);
    if (at != std::string::npos && at + std::string(a).size() == id.size()) return id.substr(0, at) + b;
  }
  if (std::regex_match(id, m, indexed))
    return m[1].str() + "_" + std::to_string(kStreamers - 1 - std::stoi(m[2])) + m[3].str();
  return id;  // the vessel
}

Eigen::Vector3d mirror(const Eigen::Vector3d& p) { return {p.x(), -p.y(), p.z()}; }

/// The external load on a cable, weight and drag (model.md M3) of its state integrated along it
/// by the trapezoidal rule, written here from the model's formulas [N, inertial].
Eigen::Vector3d cable_load(const cablenet::Cable& cable, const cablenet::StateView& state, double rho) {
  const cablenet::CableProperties& p = cable.properties();
  const double e = 1.0 / p.axial_stiffness;
  const Eigen::Matrix3d C = cable.angle_frame();
  const auto& blocks = cable.node_blocks();
  std::vector<Eigen::Vector3d> q;
  for (const auto& b : blocks) {
    const double* y = state.cur(b);
    const auto f = cablenet::cable_frame(y[cablenet::kTheta], y[cablenet::kPhi]);
    const double stretch = std::sqrt(1.0 + e * y[cablenet::kTension]);
    const double vt = y[cablenet::kVt], vn = y[cablenet::kVn], vb = y[cablenet::kVb];
    const double ft = 0.5 * rho * M_PI * p.diameter * p.tangential_drag * vt * std::abs(vt) * stretch;
    const double cross = 0.5 * rho * p.diameter * p.normal_drag * std::hypot(vn, vb) * stretch;
    const Eigen::Vector3d drag = -(ft * cablenet::to_eigen(f.t) + cross * vn * cablenet::to_eigen(f.n) +
                                   cross * vb * cablenet::to_eigen(f.b));
    q.push_back(C * drag + cable.submerged_weight() * Eigen::Vector3d::UnitZ());
  }
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (std::size_t j = 0; j + 1 < q.size(); ++j)
    total += 0.5 * cable.segment_lengths()[j] * (q[j] + q[j + 1]);
  return total;
}

/// |tow force - sum of external forces| / |tow force| of the steady network (see the test).
double network_imbalance(Run& run) {
  const cablenet::Model& model = *run.topology.model;
  const cablenet::NodeElement& vessel = run.node("vessel");
  Eigen::Vector3d pull = Eigen::Vector3d::Zero();
  for (const cablenet::CablePort& p : vessel.ports())
    pull += cablenet::to_eigen(cablenet::port_pull(p, run.sim->view().cur(p.node)));
  Eigen::Vector3d loads = Eigen::Vector3d::Zero();
  const Eigen::Vector3d U = vessel.steady_velocity();
  for (const auto& n : model.nodes)
    if (!n->prescribed()) loads += n->steady_external_force(U);
  for (const auto& link : model.links)
    loads += cable_load(dynamic_cast<const cablenet::Cable&>(*link.cable), run.sim->view(),
                        model.env.water_density);
  return (pull - loads).norm() / pull.norm();
}

/// The spread with twice the segments on every cable but the streamers' (straight, where the
/// trapezoidal sum is exact).
Json refined(Json j) {
  for (Json& c : j["cables"]) {
    const std::string id = c["id"].get<std::string>();
    if (id.rfind("streamer_", 0) != 0 && id.rfind("stretch_", 0) != 0)
      c["segments"] = 2 * c["segments"].get<int>();
  }
  return j;
}

/// Depth error of every streamer point from its first bird to its tail buoy (mesh nodes of the
/// sections between them), and of every bird: the largest |z - commanded| [m].
double worst_depth_error(Run& run, std::string& where) {
  double worst = 0.0;
  for (const auto& link : run.topology.model->links) {
    const std::string id = link.cable->id();
    if (id.rfind("streamer_", 0) != 0) continue;
    const std::vector<Eigen::Vector3d> p = run.shape(id);
    for (const Eigen::Vector3d& r : p)
      if (std::abs(r.z() - kCommandedDepth) > worst) {
        worst = std::abs(r.z() - kCommandedDepth);
        where = id;
      }
  }
  return worst;
}

}  // namespace

TEST_CASE("seismic spread: without current the steady spread is symmetric, balanced and held at depth",
          "[validation][slow]") {
  Run run(spread(false));
  const cablenet::Model& model = *run.topology.model;

  // Mirror symmetry: every node and every cable's mesh point against its mirror image. Measured
  // 5e-12 m over the 7 km spread: the solve ends one Newton iteration past its tolerance, so
  // both halves are exact to round-off (1e-9 m is the issue's bound).
  double worst = 0.0;
  int pairs = 0;
  for (const auto& n : model.nodes) {
    const cablenet::NodeElement* other = model.find_node(mirrored(n->id()));
    REQUIRE(other);
    worst = std::max(worst, (n->position() - mirror(other->position())).cwiseAbs().maxCoeff());
    ++pairs;
  }
  for (const auto& link : model.links) {
    const std::string id = link.cable->id();
    const std::vector<Eigen::Vector3d> a = run.shape(id), b = run.shape(mirrored(id));
    REQUIRE(a.size() == b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      // A separation rope runs from the port head to the starboard one: its mirror runs backwards.
      const Eigen::Vector3d& m = id.rfind("separation_", 0) == 0 ? b[b.size() - 1 - k] : b[k];
      worst = std::max(worst, (a[k] - mirror(m)).cwiseAbs().maxCoeff());
    }
    ++pairs;
  }
  std::printf("seismic spread: mirror asymmetry %.3g m over %d nodes and cables\n", worst, pairs);
  CHECK(pairs == static_cast<int>(model.nodes.size() + model.links.size()));
  CHECK(worst < 1e-9);

  // Force balance of the whole network: the cables' pull on the vessel against the sum of every
  // external force on the network, the bodies' (drag, lift, weight at the tow velocity) and the
  // cables' own, integrated along each cable by the trapezoidal rule from the formulas of M3.
  // The box scheme balances each segment in its own frame (M2), so the sum is exact on the
  // straight streamers and second order in dS on the curved lead-ins and ropes: measured 1.0e-4
  // of the 708 kN tow force, and 4.0 times less with those cables' segments doubled.
  const double imbalance = network_imbalance(run);
  Run finer(refined(spread(false)));
  const double finer_imbalance = network_imbalance(finer);
  std::printf("seismic spread: relative imbalance of the whole network %.3g, %.3g with twice the segments\n",
              imbalance, finer_imbalance);
  CHECK(imbalance < 1.5e-4);
  CHECK(imbalance / finer_imbalance > 3.5);  // second order: 4
  CHECK(imbalance / finer_imbalance < 4.5);

  // The birds hold every streamer at their depth: every mesh point from the first bird (25 m
  // behind the head) to the tail buoy.
  std::string where;
  const double depth_error = worst_depth_error(run, where);
  std::printf("seismic spread: largest streamer depth error %.3g m (%s)\n", depth_error, where.c_str());
  CHECK(depth_error < 0.5);
}

TEST_CASE(
    "seismic spread: in a cross-current the streamers feather at atan(Vc/V) and none goes slack in "
    "the line change",
    "[validation][slow]") {
  // The shipped run less 3540 s of its hour straight, which repeats the steady tow: 60 s, the
  // 180 deg turn on 3 km (3770 s), 300 s straight after it, at the shipped dt.
  Json j = spread(true);
  Json& legs = j["nodes"][0]["motion"]["legs"];
  REQUIRE(legs[1]["type"] == "turn");
  legs[0]["duration"] = 60.0;
  const double dt = j["simulation"]["dt"].get<double>();
  const double turn_ends = 60.0 + M_PI * legs[1]["radius"].get<double>() / kTowSpeed;
  Run run(j);

  // Through the water the vessel moves at (V, -Vc): a streamer's rear half, far from the heads'
  // constraints, lies along that flow, at atan(Vc/V) = 11.31 deg from the tow direction.
  // Measured: 2e-14 deg (the straight rear sections are exactly along the flow).
  const double expected = std::atan(kCrossCurrent / kTowSpeed);
  double worst = 0.0;
  for (int i = 0; i < kStreamers; ++i) {
    const std::string s = std::to_string(i);
    const Eigen::Vector3d mid = run.node("bird_" + s + "_10").position();  // 3 km behind the head
    const Eigen::Vector3d tail = run.node("tail_buoy_" + s).position();
    const double feather = std::atan2(tail.y() - mid.y(), -(tail.x() - mid.x()));
    worst = std::max(worst, std::abs(feather - expected));
  }
  std::printf("seismic spread: feathering within %.3g deg of atan(Vc/V) = %.4g deg\n", worst * 180.0 / M_PI,
              expected * 180.0 / M_PI);
  CHECK(worst * 180.0 / M_PI < 0.3);

  // The line change: every cable stays taut (a slack one would stop the run with a SolverError),
  // and the spread's width (outer heads, outer tail buoys) and the tension margin are reported.
  const cablenet::Model& model = *run.topology.model;
  const auto width = [&](const char* a, const char* b) {
    return (run.node(a).position() - run.node(b).position()).head<2>().norm();
  };
  double least = INFINITY;
  std::string least_at;
  double head_min = INFINITY, head_max = 0.0, tail_min = INFINITY, tail_max = 0.0;
  std::printf("seismic spread line change:   t [s]  head width [m]  tail width [m]  least tension [N]\n");
  for (int k = 1; k * dt <= turn_ends + 300.0 + 1e-9; ++k) {
    REQUIRE_NOTHROW(run.sim->step(dt));
    double step_least = INFINITY;
    for (const auto& link : model.links)
      for (const auto& b : link.cable->node_blocks()) {
        const double T = run.sim->view().cur(b)[cablenet::kTension];
        if (T < step_least) step_least = T;
        if (T < least) {
          least = T;
          least_at = link.cable->id();
        }
      }
    const double heads = width("head_0", "head_11"), tails = width("tail_buoy_0", "tail_buoy_11");
    head_min = std::min(head_min, heads);
    head_max = std::max(head_max, heads);
    tail_min = std::min(tail_min, tails);
    tail_max = std::max(tail_max, tails);
    if (k % 400 == 0)
      std::printf("seismic spread line change: %7.0f  %14.1f  %14.1f  %17.1f\n", run.sim->time(), heads,
                  tails, step_least);
  }
  std::printf(
      "seismic spread line change: head width %.1f-%.1f m, tail width %.1f-%.1f m, least tension %.1f N "
      "(%s)\n",
      head_min, head_max, tail_min, tail_max, least, least_at.c_str());
  CHECK(least > cablenet::kSlackTension);
  // The turn happened: the vessel heads back along -x, 6 km across from where it started.
  const Eigen::Vector3d vessel = run.node("vessel").position();
  CHECK(vessel.y() == Approx(2.0 * legs[1]["radius"].get<double>()).margin(1.0));
}
