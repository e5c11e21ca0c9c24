// cablenet bench: cost per Newton iteration and per time step of the single tow as
// its segment count grows (Release builds only give meaningful figures).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "apps/commands.hpp"
#include "apps/options.hpp"
#include "core/registry.hpp"
#include "topologies/loader/topology.hpp"

namespace cablenet {

namespace {

const char* kBenchHelp =
    "usage: cablenet bench [--file FILE.json] [--segments 30,300,3000] [--steps N] [--dt S]\n"
    "\n"
    "Runs the single tow (default examples/single_tow.json of the source tree) with each segment\n"
    "count of its first cable for N steps (default 200) after the steady start, and prints time per\n"
    "Newton iteration and per step, split into assembly (residual + Jacobian) and KLU\n"
    "factorisation and solve, with the fitted log-log slope of cost per step against unknowns.\n";

std::vector<long> parse_list(const std::string& s) {
  std::vector<long> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) {
    out.push_back(parse_count("--segments", item));
  }
  return out;
}

}  // namespace

int command_bench(const std::vector<std::string>& args) {
  std::string file = std::string(CABLENET_SOURCE_DIR) + "/examples/single_tow.json";
  std::vector<long> segments{30, 300, 3000};
  long steps = 200;
  double dt = 0.3;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&] { return option_value(args, i); };
    if (a == "--help" || a == "-h") {
      std::fputs(kBenchHelp, stdout);
      return 0;
    } else if (a == "--file") {
      file = value();
    } else if (a == "--segments") {
      segments = parse_list(value());
    } else if (a == "--steps") {
      steps = parse_count(a, value());
    } else if (a == "--dt") {
      dt = parse_number(a, value());
      if (!(dt > 0)) throw UsageError("--dt must be > 0");
    } else {
      throw UsageError("unknown option " + a);
    }
  }
  std::ifstream in(file);
  if (!in) throw UsageError("cannot open " + file);
  std::stringstream buf;
  buf << in.rdbuf();
  Json base = Json::parse(buf.str());
  ElementRegistry registry;
  register_builtin_elements(registry);

  std::printf("# cablenet bench: %s, %ld steps at dt = %g s after the steady start\n", file.c_str(), steps,
              dt);
  std::printf("# Newton tolerance and solver: the file's defaults (exact Newton, KLU refactor)\n");
  std::printf("%9s %9s %10s %8s %12s %12s %12s %12s %12s\n", "segments", "unknowns", "nonzeros", "it/step",
              "us/iter", "us/step", "asm us/it", "fact us/it", "solve us/it");
  std::vector<double> log_n, log_cost;
  for (long n : segments) {
    Json j = base;
    j["cables"][0]["segments"] = n;
    j["cables"][0].erase("segment_lengths");
    j["output"] = Json::object();
    Topology topo =
        load_topology_text(j.dump(), file, std::string(CABLENET_SOURCE_DIR) + "/examples", registry);
    Simulation sim(*topo.model, topo.settings.solver);
    sim.solve_steady();
    const NewtonTimers before = sim.newton_timers();
    const long it0 = sim.stats().newton_iterations;
    const auto t0 = std::chrono::steady_clock::now();
    for (long k = 0; k < steps; ++k) sim.step(dt);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double iters = static_cast<double>(sim.stats().newton_iterations - it0);
    const NewtonTimers& t = sim.newton_timers();
    const double us = 1e6;
    std::printf("%9ld %9d %10d %8.2f %12.1f %12.1f %12.1f %12.1f %12.1f\n", n,
                sim.assembler().dofs().unknowns(), sim.assembler().pattern().nonzeros(), iters / steps,
                us * wall / iters, us * wall / steps, us * (t.assemble - before.assemble) / iters,
                us * (t.factor - before.factor) / iters, us * (t.solve - before.solve) / iters);
    log_n.push_back(std::log(sim.assembler().dofs().unknowns()));
    log_cost.push_back(std::log(wall / steps));
  }
  if (log_n.size() >= 2) {
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < log_n.size(); ++i) {
      mx += log_n[i];
      my += log_cost[i];
    }
    mx /= log_n.size();
    my /= log_n.size();
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < log_n.size(); ++i) {
      sxy += (log_n[i] - mx) * (log_cost[i] - my);
      sxx += (log_n[i] - mx) * (log_n[i] - mx);
    }
    std::printf("# fitted slope of log(cost per step) against log(unknowns): %.3f (1 = linear)\n", sxy / sxx);
  }
  return 0;
}

}  // namespace cablenet
