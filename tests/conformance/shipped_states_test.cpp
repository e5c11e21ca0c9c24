// Every element's Jacobian at the steady states of the shipped topologies, through the
// whole assembled model: the states the solver actually starts from, including the
// secondary cable's exactly zero cross-flow and the vehicle's zero rates.
#include <catch2/catch.hpp>

#include "solver/assembler.hpp"
#include "solver/jacobian_check.hpp"
#include "tests/support/fixtures.hpp"

namespace {

/// The dense check costs O(unknowns^2) memory and O(unknowns) whole-model evaluations: the
/// seismic spread (21 882 unknowns) would take minutes. Its elements' Jacobians are checked by
/// their conformance tests (the foil as a paravane and as a bird, the junction, the cable).
constexpr int kDenseCheckUnknowns = 5000;

void check_at_steady_state(const std::string& file) {
  const cablenet::Json j = cablenet::testing::read_json_file(file);
  {  // counted before the steady solve, which is all this check would spend on a large model
    const cablenet::Topology topology = cablenet::testing::build(j, file);
    if (cablenet::Assembler(*topology.model).dofs().unknowns() > kDenseCheckUnknowns) return;
  }
  cablenet::testing::Run run(j, file);
  const cablenet::Model& model = *run.topology.model;
  cablenet::DenseEvaluator ev(model.blocks, model.elements());
  const Eigen::VectorXd x = run.sim->state();
  // A transient step from the steady state (old level = new level) and the steady equations.
  const cablenet::TimeLevels step{cablenet::Mode::kTransient, 0.0, 0.3, 1.0 / 0.3, 0.5, 0.5};
  const cablenet::TimeLevels steady{cablenet::Mode::kSteady, 0.0, 0.0, 0.0, 1.0, 0.0};
  for (const auto& time : {step, steady}) {
    const cablenet::JacobianCheck check =
        cablenet::check_jacobian(ev, model.blocks, time, model.env, x, x, 1e-5);
    INFO(file << (time.steady() ? " steady" : " transient") << ": worst " << check.worst << " error "
              << check.max_error);
    CHECK(check.finite);
    // 1e-4: the checker's floor is 1e-6 of a row's natural size, and velocity rows of a
    // 6 m/s tow leave round-off of about 1e-5 of it in entries that are exactly zero.
    CHECK(check.max_error < 1e-4);
  }
}

}  // namespace

TEST_CASE("Jacobians at the shipped steady states match finite differences", "[conformance][slow]") {
  const std::vector<std::string> files = cablenet::testing::shipped_topology_files();
  CHECK(files.size() >= 4);  // two_part_tow, single_tow, catenary, paper/following_sea
  for (const std::string& f : files) check_at_steady_state(f);
}
