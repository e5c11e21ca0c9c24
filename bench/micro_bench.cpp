// Micro-benchmarks (Google Benchmark) of the three things a Newton iteration is made of
// (docs/performance.md, "What the time goes on"):
//  - one cable segment: the box-scheme residual rows with their exact autodiff Jacobian
//    (model.md M2, M4) scattered through the slot tables;
//  - a full assembly (residual + Jacobian) of the paper's two-part tow, and residual only;
//  - one KLU refactorisation + solve of the two-part tow's Jacobian, and the solve alone.
// All at the converged steady state of the shipped files, advanced one step, so the states
// are physical. Run: build/bench/cablenet_microbench [--benchmark_filter=REGEX]
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/registry.hpp"
#include "elements/cable/cable.hpp"
#include "solver/assembler.hpp"
#include "solver/klu_solver.hpp"
#include "solver/simulation.hpp"
#include "topologies/loader/topology.hpp"

namespace cablenet {
namespace {

/// The shipped two-part tow after its steady start and one time step.
struct PaperCase {
  ElementRegistry registry;
  Topology topo;
  std::unique_ptr<Simulation> sim;
  Eigen::VectorXd x, x_old;
  TimeLevels time;

  PaperCase() {
    register_builtin_elements(registry);
    topo = load_topology(std::string(CABLENET_SOURCE_DIR) + "/topologies/two_part_tow.json", registry);
    sim = std::make_unique<Simulation>(*topo.model, topo.settings.solver);
    sim->solve_steady();
    x_old = sim->state();
    sim->step(topo.settings.dt);
    x = sim->state();
    const double a = topo.settings.solver.alpha;
    time = TimeLevels{Mode::kTransient, sim->time() - topo.settings.dt, sim->time(), 1.0 / topo.settings.dt,
                      a, 1.0 - a};
  }
};

PaperCase& paper() {
  static PaperCase c;
  return c;
}

void BM_CableSegment(benchmark::State& state) {
  // A one-segment cable of the paper's steel (docs/model.md section 11), on its own slot tables.
  Environment env;
  BlockRegistry blocks;
  Cable cable("c", "/bench", CableProperties{2.7, 0.02, 0.02, 2.0, 2.0e7}, {10.0}, env);
  cable.declare(blocks);
  DofMap dofs(blocks);
  SparsityPattern pattern(blocks, dofs);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(dofs.unknowns()), residual(dofs.equations());
  cable.guess_between(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-9.0, 0.5, 4.0), x.data(),
                      dofs.unknown_offsets());
  Eigen::VectorXd x_old = x;
  x *= 1.001;  // a Newton iterate a little away from the old level
  std::vector<double> values(pattern.nonzeros());
  ResidualSink sink;
  sink.bind(residual.data(), dofs.equation_offsets(), values.data(), pattern.couplings());
  const TimeLevels time{Mode::kTransient, 0.0, 0.3, 1.0 / 0.3, 0.5, 0.5};
  const EvalContext ctx{time, &env, &blocks, StateView(dofs.unknown_offsets(), x.data(), x_old.data())};
  for (auto _ : state) {
    residual.setZero();
    cable.evaluate(ctx, sink);
    benchmark::DoNotOptimize(values.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CableSegment);

void BM_AssembleTwoPartTow(benchmark::State& state) {
  PaperCase& c = paper();
  Assembler assembler(*c.topo.model);
  const bool jacobian = state.range(0) != 0;
  for (auto _ : state) {
    assembler.assemble(c.time, c.x, c.x_old, jacobian);
    benchmark::DoNotOptimize(assembler.residual().data());
  }
  state.counters["unknowns"] = assembler.dofs().unknowns();
  state.SetLabel(jacobian ? "residual + Jacobian" : "residual only");
}
BENCHMARK(BM_AssembleTwoPartTow)->Arg(1)->Arg(0);

void BM_KluTwoPartTow(benchmark::State& state) {
  PaperCase& c = paper();
  Assembler assembler(*c.topo.model);
  assembler.assemble(c.time, c.x, c.x_old, true);
  const SparsityPattern& p = assembler.pattern();
  KluSolver klu;
  klu.analyze(p.size(), p.column_pointers().data(), p.row_indices().data());
  if (!klu.factor(assembler.values().data())) state.SkipWithError("singular Jacobian");
  const bool refactor = state.range(0) != 0;
  Eigen::VectorXd rhs(p.size());
  for (auto _ : state) {
    if (refactor) klu.factor(assembler.values().data());  // klu_refactor after the first
    rhs = -assembler.residual();
    klu.solve(rhs.data());
    benchmark::DoNotOptimize(rhs.data());
  }
  state.counters["unknowns"] = p.size();
  state.counters["nonzeros"] = p.nonzeros();
  state.SetLabel(refactor ? "refactor + solve" : "solve only");
}
BENCHMARK(BM_KluTwoPartTow)->Arg(1)->Arg(0);

}  // namespace
}  // namespace cablenet

BENCHMARK_MAIN();
