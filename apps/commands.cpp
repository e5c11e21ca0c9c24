#include "apps/commands.hpp"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "apps/options.hpp"
#include "apps/progress.hpp"
#include "core/diagnostics.hpp"
#include "core/registry.hpp"
#include "io/results.hpp"
#include "topologies/loader/topology.hpp"

namespace cablenet {

namespace {

volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int sig) { g_signal = sig; }

const char* kRunHelp =
    "usage: cablenet run FILE.json [--out DIR] [--duration S] [--dt S] [--alpha A] [--quiet]\n"
    "\n"
    "Loads the topology, solves its steady state (pseudo-transient continuation by default),\n"
    "steps it in time with the box scheme and writes the results folder (docs/outputs.md):\n"
    "summary.json, nodes/<id>.csv, cables/<id>.csv, shapes.csv, solver.csv.\n"
    "\n"
    "  --out DIR       results folder (default: the file's output.directory, or results/<name>)\n"
    "  --duration S    simulated time [s] (default: simulation.duration)\n"
    "  --dt S          time step [s] (default: simulation.dt)\n"
    "  --alpha A       off-centring weight of the new time level, 0.5..1 (default 0.5)\n"
    "  --quiet         no progress and no report on the terminal\n"
    "\n"
    "Exit codes: 0 done, 1 usage, 2 bad input, 3 solver failure, 128+N interrupted by signal N\n"
    "(the results up to the last step are kept, and summary.json says \"completed\": false).\n";

const char* kSteadyHelp =
    "usage: cablenet steady FILE.json [--out DIR] [--quiet]\n"
    "\n"
    "Solves only the steady state and writes it (summary.json, nodes/, cables/, shapes.csv).\n";

const char* kValidateHelp =
    "usage: cablenet validate FILE.json [FILE.json ...]\n"
    "\n"
    "Checks each file completely (types, units, references, ports, counts of equations and\n"
    "unknowns) and reports every problem with the file, the JSON pointer and what was expected.\n"
    "Exit code 0 when all files are valid, 2 otherwise.\n";

std::string join(const std::vector<std::string>& args) {
  std::string s = "cablenet";
  for (const auto& a : args) s += " " + a;
  return s;
}

}  // namespace

int command_run(const std::vector<std::string>& args, bool steady_only) {
  std::string file, out;
  bool quiet = false;
  double duration = -1, dt = -1, alpha = -1;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&] { return option_value(args, i); };
    if (a == "--help" || a == "-h") {
      std::fputs(steady_only ? kSteadyHelp : kRunHelp, stdout);
      return 0;
    } else if (a == "--out") {
      out = value();
    } else if (a == "--quiet" || a == "-q") {
      quiet = true;
    } else if (!steady_only && a == "--duration") {
      duration = parse_number(a, value());
      if (!(duration > 0)) throw UsageError("--duration must be > 0");
    } else if (!steady_only && a == "--dt") {
      dt = parse_number(a, value());
      if (!(dt > 0)) throw UsageError("--dt must be > 0");
    } else if (!steady_only && a == "--alpha") {
      alpha = parse_number(a, value());
      if (alpha < 0.5 || alpha > 1.0) throw UsageError("--alpha must be from 0.5 to 1");
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("unknown option " + a);
    } else if (file.empty()) {
      file = a;
    } else {
      throw UsageError("one topology file at a time (got '" + file + "' and '" + a + "')");
    }
  }
  if (file.empty()) throw UsageError("missing the topology file");

  ElementRegistry registry;
  register_builtin_elements(registry);
  Topology topo = load_topology(file, registry);
  RunSettings& rs = topo.settings;
  if (duration > 0) rs.duration = duration;
  if (dt > 0) rs.dt = dt;
  if (alpha > 0) rs.solver.alpha = alpha;
  if (!out.empty()) rs.output.directory = out;
  if (steady_only) rs.duration = 0.0;

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const auto wall0 = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); };

  Simulation sim(*topo.model, rs.solver);
  const SteadyReport steady = sim.solve_steady();
  ResultsWriter writer(topo, sim, rs.output.directory);
  writer.begin(steady);
  if (!quiet)
    std::fprintf(stderr, "steady state: %d pseudo-time steps, %d Newton iterations, scaled residual %.2e\n",
                 steady.pseudo_steps, steady.newton_iterations, steady.residual);

  Progress progress(quiet, isatty(STDERR_FILENO) != 0, sim.time(), rs.duration);
  const long n_steps = steady_only ? 0 : static_cast<long>(std::ceil(rs.duration / rs.dt - 1e-9));
  for (long k = 0; k < n_steps; ++k) {
    if (g_signal) {
      progress.done();
      const int sig = g_signal;
      writer.finish(false, "interrupted by signal " + std::to_string(sig), wall(), join(args));
      std::fprintf(stderr, "cablenet: interrupted at t = %.3f s; results so far are in %s\n", sim.time(),
                   writer.directory().c_str());
      return 128 + sig;
    }
    const double step = std::min(rs.dt, rs.duration - sim.time());
    try {
      sim.step(step);
    } catch (const SolverError& e) {
      progress.done();
      writer.finish(false, e.what(), wall(), join(args));
      throw SolverError(std::string(e.what()) + " Results up to t = " + std::to_string(sim.time()) +
                        " s are in " + writer.directory());
    }
    writer.record_step(step);
    progress.update(sim.time());
  }
  progress.done();
  writer.finish(true, "", wall(), join(args));
  if (!quiet) {
    const SolverStats& st = sim.stats();
    std::fprintf(stderr, "%s: %ld steps to t = %.1f s in %.2f s wall; Newton iterations mean %.2f, max %d",
                 topo.name.c_str(), st.steps, sim.time(), wall(),
                 st.steps ? double(st.newton_iterations) / st.steps : 0.0, st.max_iterations);
    if (st.retries) std::fprintf(stderr, "; %ld step retries", st.retries);
    std::fprintf(stderr, "\nresults: %s\n", writer.directory().c_str());
  }
  return 0;
}

int command_validate(const std::vector<std::string>& args) {
  std::vector<std::string> files;
  for (const auto& a : args) {
    if (a == "--help" || a == "-h") {
      std::fputs(kValidateHelp, stdout);
      return 0;
    }
    if (!a.empty() && a[0] == '-') throw UsageError("unknown option " + a);
    files.push_back(a);
  }
  if (files.empty()) throw UsageError("missing the topology file");
  ElementRegistry registry;
  register_builtin_elements(registry);
  int bad = 0;
  for (const auto& f : files) {
    try {
      Topology t = load_topology(f, registry);
      std::printf("%s: valid (%zu nodes, %zu cables, %d unknowns)\n", f.c_str(), t.model->nodes.size(),
                  t.model->cables.size(), static_cast<int>(DofMap(t.model->blocks).unknowns()));
    } catch (const InputError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      ++bad;
    }
  }
  return bad ? 2 : 0;
}

}  // namespace cablenet
