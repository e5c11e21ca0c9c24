// The example's towfish (examples/custom_body: the paper's vehicle plus a depth-keeping fin, a
// body component) loaded as the plug-in an installed user builds from the same source: the depth
// its fin reads, its steady start, its JSON errors, the conformance kit, and its claim on the
// head-sea wave case.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "conformance/element_conformance.hpp"
#include "core/diagnostics.hpp"
#include "core/plugins.hpp"
#include "elements/vehicle6dof/vehicle6dof.hpp"
#include "run/run_driver.hpp"
#include "solver/simulation.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"
#include "topologies/loader/topology.hpp"

namespace {

using cablenet::Json;

const cablenet::ElementRegistry& towfish_registry() {
  static const cablenet::ElementRegistry registry = [] {
    cablenet::ElementRegistry r = cablenet::builtin_registry();
    cablenet::load_plugin(std::string(CABLENET_TEST_PLUGIN_DIR) + "/towfish.so", r, "towfish_test");
    return r;
  }();
  return registry;
}

/// examples/custom_body/towfish_tow.json without its "plugins" key (it names the example's own
/// build folder; this suite's build of the same source is loaded above).
Json towfish_tow() {
  Json j = cablenet::testing::read_json_file("examples/custom_body/towfish_tow.json");
  j.erase("plugins");
  return j;
}

Json& node(Json& topology, const std::string& id) {
  for (Json& n : topology["nodes"])
    if (n["id"] == id) return n;
  throw std::logic_error("no node " + id);
}

cablenet::Topology build(const Json& j) {
  return cablenet::load_topology_text(j.dump(), "towfish_tow.json",
                                      cablenet::testing::source_path("examples/custom_body"),
                                      towfish_registry());
}

/// Records the depth its body's components see at the new level (a component that adds nothing).
struct DepthProbe {
  std::shared_ptr<double> seen;
  bool reads_depth() const { return false; }
  template <class S>
  void operator()(const cablenet::BodyLevel<S>& body, S*) const {
    if (body.new_level) *seen = cablenet::value_of(body.depth);
  }
};

/// The first problem of a topology the loader refuses ("" when it loads).
std::string load_error(const Json& j) {
  try {
    build(j);
  } catch (const cablenet::InputError& e) {
    return e.what();
  }
  return "";
}

/// RMS of z about `centre` over [t0, t1]; with `about_mean`, about the mean over that window.
double rms_depth(const std::vector<double>& t, const std::vector<double>& z, double t0, double t1,
                 double centre, bool about_mean) {
  double n = 0, sum = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0 && t[i] <= t1) {
      n += 1;
      sum += z[i];
    }
  const double c = about_mean ? sum / n : centre;
  double ss = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0 && t[i] <= t1) ss += (z[i] - c) * (z[i] - c);
  return std::sqrt(ss / n);
}

struct DepthHistory {
  std::vector<double> t, z;
};

DepthHistory run_depths(cablenet::Topology& topo, const std::string& body, double duration) {
  cablenet::Simulation sim(*topo.model, topo.settings.solver);
  sim.solve_steady();
  const cablenet::NodeElement& n = *topo.model->find_node(body);
  DepthHistory h;
  h.t.push_back(sim.time());
  h.z.push_back(n.position().z());
  topo.settings.duration = duration;
  cablenet::RunHooks hooks;
  hooks.after_step = [&](double t) {
    h.t.push_back(t);
    h.z.push_back(n.position().z());
  };
  cablenet::RunDriver driver(topo, sim, nullptr, cablenet::RunOptions{"towfish_test", false, false}, hooks);
  REQUIRE(driver.run(0, sim.time()).completed);
  return h;
}

/// A bang-bang depth keeper: +f0 (down) above `depth`, -f0 (up) below it. Its steady loop has no
/// root -- the depth it is placed at jumps across the one it assumes -- so the steady solve must
/// stop with a SolverError that says so.
struct BangBang {
  double depth, f0;
  bool reads_depth() const { return true; }
  template <class S>
  void operator()(const cablenet::BodyLevel<S>& body, S* f) const {
    f[2] += cablenet::value_of(body.depth) < depth ? f0 : -f0;
  }
};

}  // namespace

TEST_CASE("towfish: the depth its fin reads is the depth it is placed at, steady and in every step",
          "[validation]") {
  const cablenet::Topology topo = build(towfish_tow());
  auto& fish = dynamic_cast<cablenet::Vehicle6Dof&>(*topo.model->find_node("towfish"));
  REQUIRE(fish.type() == "towfish");
  REQUIRE(fish.reads_depth());
  auto seen = std::make_shared<double>(NAN);
  fish.add_component(cablenet::make_body_component(DepthProbe{seen}));
  cablenet::Simulation sim(*topo.model, topo.settings.solver);
  const cablenet::SteadyReport report = sim.solve_steady();
  // Steady: the Newton steps on the assumed depth end within kAssumedDepthTolerance = 1e-8 m
  // of the placed depth (solver/simulation.cpp).
  CHECK(std::abs(*seen - fish.position().z()) < 1e-8);
  std::printf("towfish steady: depth %.6f m (commanded %.3f m), %d depth passes, %d Newton iterations\n",
              fish.position().z(), towfish_tow()["nodes"][3]["commanded_depth"].get<double>(),
              report.depth_passes, report.newton_iterations);
  // Transient: the new level's depth (level_depth, from the body's own unknowns) against where
  // accept() then places the body, over 40 steps (12 s) of the wave case. They differ by what
  // the last Newton update and the coupling residual leave, measured at most 1.6e-10 m; bound 1e-8 m.
  double worst = 0.0;
  for (int k = 0; k < 40; ++k) {
    sim.step(topo.settings.dt);
    worst = std::max(worst, std::abs(*seen - fish.position().z()));
  }
  std::printf("towfish transient: largest |depth seen - depth placed| %.3g m over 40 steps\n", worst);
  CHECK(worst < 1e-8);
}

TEST_CASE("towfish: its keys are checked with JSON pointers and a did-you-mean", "[validation]") {
  Json j = towfish_tow();
  node(j, "towfish").erase("commanded_depth");
  const std::string missing = load_error(j);
  CHECK(missing.find("/nodes/3/commanded_depth") != std::string::npos);

  j = towfish_tow();
  node(j, "towfish")["depth_gian"] = 0.1;
  const std::string misspelt = load_error(j);
  CHECK(misspelt.find("/nodes/3/depth_gian") != std::string::npos);
  CHECK(misspelt.find("depth_gain") != std::string::npos);

  j = towfish_tow();
  node(j, "towfish")["max_deflection"] = 60.0;
  CHECK(load_error(j).find("/nodes/3/max_deflection") != std::string::npos);
  // The vehicle's own keys stay checked in the towfish.
  j = towfish_tow();
  node(j, "towfish")["diameter"] = -1.0;
  CHECK(load_error(j).find("/nodes/3/diameter") != std::string::npos);
}

TEST_CASE("towfish: the conformance kit passes on the example's plug-in", "[conformance]") {
  cablenet::testing::TempDir dir;
  const std::string file = (dir.path / "towfish_tow.json").string();
  std::ofstream(file) << towfish_tow().dump();
  const cablenet::ConformanceReport report = cablenet::check_node_type(towfish_registry(), file, "towfish");
  INFO(report.text());
  CHECK(report.ok());
}

TEST_CASE("towfish: over 300-600 s of the head-sea wave case its depth error is well below the vehicle's",
          "[validation]") {
  // The claim of examples/custom_body/README.md: the towfish's RMS depth error about its
  // commanded depth against the finless vehicle's RMS about its own mean depth, 300-600 s.
  const Json fish_json = towfish_tow();
  cablenet::Topology fish_topo = build(fish_json);
  cablenet::Topology bare_topo =
      cablenet::testing::build(cablenet::testing::read_json_file("topologies/two_part_tow.json"));
  const DepthHistory fish = run_depths(fish_topo, "towfish", 600.0);
  const DepthHistory bare = run_depths(bare_topo, "vehicle", 600.0);
  const double commanded = fish_json["nodes"][3]["commanded_depth"].get<double>();
  const double fish_rms = rms_depth(fish.t, fish.z, 300.0, 600.0, commanded, false);
  const double bare_rms = rms_depth(bare.t, bare.z, 300.0, 600.0, 0.0, true);
  std::printf("towfish RMS depth error %.4f m, vehicle RMS about its mean %.4f m, ratio %.3f\n", fish_rms,
              bare_rms, fish_rms / bare_rms);
  // The claim is at least 30% smaller (ratio <= 0.7); measured 0.481 (0.0178 m against 0.0369 m).
  // Both runs are deterministic to the solver's tolerance (depths to ~1e-9 m), so the bound sits
  // at 0.55, between the measurement and the claim, where a change that costs the fin a seventh
  // of its effect fails.
  CHECK(fish_rms <= 0.55 * bare_rms);
}

TEST_CASE("steady depth: a loop without a root stops with a SolverError naming the body and what was tried",
          "[validation]") {
  const cablenet::Topology topo =
      cablenet::testing::build(cablenet::testing::read_json_file("topologies/two_part_tow.json"));
  auto& vehicle = dynamic_cast<cablenet::Vehicle6Dof&>(*topo.model->find_node("vehicle"));
  // 500 N moves the vehicle behind its 20 m secondary by metres (tension 1.2 kN), around the
  // finless steady depth 87.39 m.
  vehicle.add_component(cablenet::make_body_component(BangBang{87.39, 500.0}));
  cablenet::Simulation sim(*topo.model, topo.settings.solver);
  CHECK_THROWS_AS(sim.solve_steady(), cablenet::SolverError);
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(sim.solve_steady(),
                    Contains("did not reach the depth the cables place it at after 50 solves") &&
                        Contains("body 'vehicle' (/nodes/3): assumed") &&
                        Contains("Tried: Newton steps on the assumed depths"));
}
