// `cablenet modes FILE.json`: the modes of a network's equations linearised about its steady
// state, the growing ones listed, and what the file's time scheme does to them at its dt and
// at shorter ones (docs/model.md section 8, "The modes, isolated"). A growing mode of the
// discrete equations that a shorter step resolves is why refining dt can make a run fail.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "apps/options.hpp"
#include "core/plugins.hpp"
#include "solver/linear_modes.hpp"
#include "topologies/loader/topology.hpp"

namespace cablenet {

namespace {

const char* kModesHelp =
    "usage: cablenet modes FILE.json [--plugin LIB.so ...]\n"
    "\n"
    "Solves the steady state, linearises the network's equations about it and prints the modes\n"
    "that grow (rate > 0), fastest first, with the unknown each is largest in; then, for the\n"
    "file's time scheme and alpha, the largest factor a step multiplies a growing mode by at the\n"
    "file's dt and at dt/2 ... dt/32. A factor above 1 at a dt means a run at that dt lets the mode\n"
    "grow (docs/model.md section 8). Dense (QZ): for networks of at most 1000 unknowns (the 255 of\n"
    "the two-part tow take 0.1 s; 1815 took 4 min).\n"
    "\n"
    "  --plugin LIB.so   add a plug-in's element types (repeatable)\n";

constexpr int kListed = 40;   // growing modes printed
constexpr int kHalvings = 5;  // dt, dt/2, ..., dt/32

/// One number printed by `format` (a single %g conversion and its unit).
std::string formatted(const char* format, double v) {
  char b[48];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

/// The growing mode a step of dt multiplies most, and by how much (|factor|); -1 if none.
std::pair<int, double> most_amplified(const LinearModes& modes, double dt, const SolverSettings& s) {
  std::pair<int, double> worst{-1, 0.0};
  for (std::size_t k = 0; k < modes.growing.size(); ++k) {
    const double f = std::abs(step_factor(modes.growing[k].rate * dt, s.scheme, s.alpha));
    if (f > worst.second) worst = {static_cast<int>(k), f};
  }
  return worst;
}

}  // namespace

int command_modes(const std::vector<std::string>& args, const ElementRegistry& registry) {
  std::string file;
  std::vector<std::string> plugins;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kModesHelp, stdout);
      return 0;
    }
    if (a == "--plugin") {
      plugins.push_back(option_value(args, i));
      continue;
    }
    if (!a.empty() && a[0] == '-') throw UsageError("unknown option " + a);
    if (!file.empty()) throw UsageError("takes one topology file (got " + file + " and " + a + ")");
    file = a;
  }
  if (file.empty()) throw UsageError("needs a topology file");
  const ElementRegistry types = with_plugins(registry, plugins, "--plugin");
  const Topology topo = load_topology(file, types);
  const SolverSettings& solver = topo.settings.solver;
  Simulation sim(*topo.model, solver);
  require_dense_modes(sim.assembler().pattern().size());
  sim.solve_steady();
  const LinearModes modes = linear_modes(*topo.model, sim.state(), sim.time());
  const auto name = [&](const LinearMode& m) {
    return sim.assembler().dofs().describe_unknown(topo.model->blocks, m.unknown);
  };

  std::printf("%s: %d unknowns, linearised about the steady state: %d modes below %.0e 1/s, %zu growing\n",
              file.c_str(), modes.unknowns, static_cast<int>(modes.resolved.size()), kFastestResolvedRate,
              modes.growing.size());
  if (!modes.growing.empty()) std::printf("  %14s %16s   largest in\n", "rate [1/s]", "frequency [rad/s]");
  int listed = 0;
  for (const LinearMode& m : modes.growing) {
    if (m.rate.imag() < 0.0) continue;  // its conjugate is listed
    if (++listed > kListed) break;
    std::printf("  %14.6g %16.6g   %s\n", m.rate.real(), m.rate.imag(), name(m).c_str());
  }
  std::printf("a step's largest factor on a growing mode (%s", scheme_name(solver.scheme));
  if (solver.scheme == TimeScheme::kBox) std::printf(", alpha %g", solver.alpha);
  std::printf("):\n");
  double dt = topo.settings.dt;
  for (int h = 0; h <= kHalvings; ++h, dt /= 2.0) {
    const auto [k, factor] = most_amplified(modes, dt, solver);
    if (k < 0) {
      std::printf("  dt %-10g none grows\n", dt);
      break;
    }
    // ln|factor| / dt: the rate the step grows the mode at, to set against the modes' own.
    const double growth = std::log(factor) / dt;
    std::printf("  dt %-10g %.6f a step: %s%s\n", dt, factor,
                growth > 0.0 ? ("grows e-fold in " + formatted("%.3g s", 1.0 / growth) + " (the mode of " +
                                formatted("%.6g 1/s", modes.growing[k].rate.real()) + ")")
                                   .c_str()
                             : "every growing mode damped",
                h == 0 ? "; the file's dt" : "");
  }
  return 0;
}

}  // namespace cablenet
