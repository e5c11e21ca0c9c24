// The time steps factorise on pivots chosen for a time step's Jacobian, not the steady start's
// (solver/newton.cpp): the steady Jacobian has no mass terms, and its pivots filled the seismic
// spread's factors to 2.8 nnz(A) against 1.19 for fresh ones (docs/performance.md, "Seismic
// spread"), a cost the pivot growth check cannot see.
#include <catch2/catch.hpp>

#include "tests/support/fixtures.hpp"

namespace cablenet::testing {
namespace {

TEST_CASE("The first time step pivots afresh: its factors are KLU's own for its Jacobian", "[unit]") {
  Run run(read_json_file("topologies/two_part_tow.json"));
  const int full_before = run.sim->klu_full_factorisations();
  REQUIRE(full_before >= 1);  // the steady start factorised: pivots exist to be kept or dropped
  run.sim->step(run.topology.settings.dt);
  CHECK(run.sim->klu_full_factorisations() == full_before + 1);

  // A solver that never saw the steady Jacobian, given the matrix the step pivoted on (the first
  // time step's Jacobian), chooses the same pivots, so the same fill.
  const KluSolver::Memory memory = run.sim->klu().memory();
  REQUIRE(memory.pivot_values);
  const SparsityPattern& p = run.sim->assembler().pattern();
  KluSolver fresh;
  fresh.analyze(p.size(), p.column_pointers().data(), p.row_indices().data());
  REQUIRE(fresh.factor(memory.pivot_values->data()));
  CHECK(run.sim->klu().factors().factor_nonzeros() == fresh.factors().factor_nonzeros());

  // Later steps keep these pivots: one full factorisation per change of mode, not per step.
  for (int i = 0; i < 5; ++i) run.sim->step(run.topology.settings.dt);
  CHECK(run.sim->klu_full_factorisations() == full_before + 1);
}

}  // namespace
}  // namespace cablenet::testing
