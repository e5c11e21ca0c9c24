// The towfish as a plug-in against the same body built into the program (docs/performance.md,
// "Plug-in bodies"): examples/custom_body/towfish.cpp is compiled into this program and also
// loaded as the test plug-in built from the same source; both run the example's two-part tow
// (towfish_tow.json, head-sea wave case), alternating, and the medians of the stepping CPU and
// wall time per step are printed (and, for scale, one run of the finless vehicle's tow). A
// benchmark, not a test: it prints figures and asserts nothing.
//   build/bench/cablenet_towfish_bench [--repeat N] [--steps N] [--only built_in|plug-in]
// --only runs that variant once, for instruction counts of the stepping alone:
//   valgrind --tool=callgrind --collect-atstart=no --toggle-collect='*step_loop*'
//            build/bench/cablenet_towfish_bench --only plug-in --steps 200
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bench/measure.hpp"
#include "core/plugins.hpp"
#include "solver/simulation.hpp"
#include "topologies/loader/topology.hpp"
#include "towfish.hpp"

namespace {

struct Timing {
  std::vector<double> cpu, wall;  ///< per step [s], one entry per repeat
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

std::string read_file(const char* path) {
  std::ifstream in(path);
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

/// The measured part, a function of its own so callgrind can count it alone.
__attribute__((noinline)) void step_loop(cablenet::Simulation& sim, double dt, int steps) {
  for (int k = 0; k < steps; ++k) sim.step(dt);
}

void run_once(const cablenet::ElementRegistry& registry, const std::string& text, int steps, Timing& out) {
  cablenet::Topology topo = cablenet::load_topology_text(
      text, "towfish_tow.json", CABLENET_SOURCE_DIR "/examples/custom_body", registry);
  cablenet::Simulation sim(*topo.model, topo.settings.solver);
  sim.solve_steady();
  cablenet::bench::Stopwatch watch;
  watch.time([&] { step_loop(sim, topo.settings.dt, steps); });
  out.cpu.push_back(watch.cpu / steps);
  out.wall.push_back(watch.wall / steps);
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 15, steps = 2000;  // 2000 steps: the 600 s of the wave case at dt = 0.3 s
  std::string only;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--repeat")) repeat = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--steps")) steps = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--only")) only = argv[i + 1];
  }
  std::ifstream in(CABLENET_SOURCE_DIR "/examples/custom_body/towfish_tow.json");
  cablenet::Json j = cablenet::Json::parse(in);
  j.erase("plugins");
  const std::string text = j.dump();

  cablenet::ElementRegistry built_in = cablenet::builtin_registry();
  towfish::register_towfish(built_in);
  cablenet::ElementRegistry plugin = cablenet::builtin_registry();
  cablenet::load_plugin(CABLENET_TOWFISH_PLUGIN, plugin, "towfish_bench");

  if (!only.empty()) {
    Timing t;
    run_once(only == "plug-in" ? plugin : built_in, text, steps, t);
    std::printf("%s: %.2f us CPU per step\n", only == "plug-in" ? "plug-in" : "built in", 1e6 * t.cpu[0]);
    return 0;
  }
  // For scale: the finless vehicle in the same tow (topologies/two_part_tow.json), built in.
  const std::string finless = read_file(CABLENET_SOURCE_DIR "/topologies/two_part_tow.json");
  const cablenet::ElementRegistry& builtin = cablenet::builtin_registry();

  Timing a, b, c;
  run_once(built_in, text, std::min(steps, 100), a);  // warm-up of both, not counted
  run_once(plugin, text, std::min(steps, 100), b);
  a = b = Timing{};
  run_once(builtin, finless, steps, c);
  for (int r = 0; r < repeat; ++r) {
    // Alternating order, so a slow phase of the shared machine falls on both.
    if (r % 2 == 0) {
      run_once(built_in, text, steps, a);
      run_once(plugin, text, steps, b);
    } else {
      run_once(plugin, text, steps, b);
      run_once(built_in, text, steps, a);
    }
  }
  const double ca = median(a.cpu), cb = median(b.cpu), wa = median(a.wall), wb = median(b.wall);
  double load[3] = {-1, -1, -1};
  getloadavg(load, 3);
  std::printf("towfish bench: %d steps of the wave case, %d repeats, %s, load %.2f\n", steps, repeat,
              cablenet::bench::cpu_model().c_str(), load[0]);
  std::printf("  built in : median %.2f us CPU, %.2f us wall per step\n", 1e6 * ca, 1e6 * wa);
  std::printf("  plug-in  : median %.2f us CPU, %.2f us wall per step\n", 1e6 * cb, 1e6 * wb);
  std::printf("  finless vehicle (two_part_tow.json, built in, one run): %.2f us CPU per step\n",
              1e6 * c.cpu[0]);
  std::printf("  plug-in / built in: CPU %+.2f%%, wall %+.2f%%\n", 100.0 * (cb / ca - 1.0),
              100.0 * (wb / wa - 1.0));
  return 0;
}
