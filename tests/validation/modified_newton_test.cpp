// Modified Newton (the default: the factorised Jacobian is reused while the residual
// contracts fast) must converge to the same tolerance as exact Newton and agree with it
// to 1e-6 relative on the histories (issue 4), with far fewer factorisations.
#include <catch2/catch.hpp>
#include <cmath>

#include "tests/support/fixtures.hpp"

namespace cablenet::testing {
namespace {

struct History {
  std::vector<double> values;  ///< per step: the unknowns of every cable end and every body position
  long factorisations = 0;
  double worst_residual = 0.0;
};

History run_wave_case(bool reuse_jacobian, double duration) {
  Json j = read_json_file("topologies/two_part_tow.json");
  j["simulation"]["newton"]["jacobian"] = reuse_jacobian ? "reuse" : "exact";
  Run run(j);
  History h;
  const double dt = run.topology.settings.dt;
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int i = 0; i < steps; ++i) {
    run.sim->step(dt);
    for (const std::string id : {"vehicle", "depressor"})
      for (int k = 0; k < 3; ++k) h.values.push_back(run.node(id).position()[k]);
    for (const std::string id : {"primary", "secondary", "depressor_cable"})
      for (CableEnd end : {CableEnd::kStart, CableEnd::kEnd}) h.values.push_back(run.tension(id, end));
  }
  h.factorisations = run.sim->klu_refactorisations() + run.sim->klu_full_factorisations();
  h.worst_residual = run.sim->stats().worst_residual;
  return h;
}

}  // namespace

TEST_CASE("Modified Newton agrees with exact Newton on the wave case to 1e-6", "[validation]") {
  const double duration = 60.0;
  const History exact = run_wave_case(false, duration);
  const History reuse = run_wave_case(true, duration);
  REQUIRE(exact.values.size() == reuse.values.size());
  const int per_step = 6 + 6;
  double worst = 0.0;
  for (int c = 0; c < per_step; ++c) {
    double scale = 0.0, diff = 0.0;
    for (std::size_t i = c; i < exact.values.size(); i += per_step) {
      scale = std::max(scale, std::abs(exact.values[i]));
      diff = std::max(diff, std::abs(exact.values[i] - reuse.values[i]));
    }
    worst = std::max(worst, diff / scale);
  }
  INFO("worst relative difference " << worst << "; factorisations exact " << exact.factorisations << ", reuse "
                                    << reuse.factorisations);
  CHECK(worst < 1e-6);
  CHECK(reuse.worst_residual < 1e-8);  // the same tolerance as exact Newton
  CHECK(reuse.factorisations < exact.factorisations / 2);
}

}  // namespace cablenet::testing
