// `cablenet plot RESULTS_DIR`: a thin launcher. The figures are drawn by
// scripts/plot_results.py under Debian's python3 (matplotlib); this command only checks that
// the folder holds results, finds the interpreter and the script, and reports the outcome.
#include <cstdio>
#include <filesystem>
#include <string>

#include "apps/commands.hpp"
#include "apps/python_script.hpp"
#include "core/diagnostics.hpp"

namespace cablenet {

namespace {

const char* kPlotHelp =
    "usage: cablenet plot RESULTS_DIR\n"
    "\n"
    "Draws the figures of a results folder (of any topology) into RESULTS_DIR/figures/:\n"
    "shapes.png (steady and snapshot shapes of every cable, side and plan view), plan.png (the whole\n"
    "network in plan view at every snapshot, coloured by time), bodies.png (depth\n"
    "and heave of every computed node), tensions.png (tension at both ends of every cable) and\n"
    "newton.png (Newton iterations per step), each with a JSON sidecar of the data drawn; a\n"
    "steady-only folder gets shapes.png and plan.png alone (docs/outputs.md, \"Figures\"). Needs python3 "
    "with\n"
    "matplotlib (scripts/install-deps.sh); the script is $CABLENET_PLOT_SCRIPT when set, else the\n"
    "installed PREFIX/share/cablenet/scripts/plot_results.py, else the source tree's.\n"
    "\n"
    "Exit codes: 0 drawn, 1 usage, 2 not a results folder, 4 the figures could not be drawn.\n";

}  // namespace

int command_plot(const std::vector<std::string>& args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::fputs(kPlotHelp, stdout);
    return 0;
  }
  if (args.size() != 1) throw UsageError("expects one RESULTS_DIR");
  namespace fs = std::filesystem;
  const std::string dir = args[0];
  for (const char* needed : {"summary.json", "shapes.csv", "solver.csv"})
    if (!fs::is_regular_file(fs::path(dir) / needed))
      throw InputError(dir + ": not a cablenet results folder (no " + needed +
                       "; 'cablenet run' or 'cablenet steady' writes one)");
  const std::string python = find_python();
  if (python.empty())
    throw UsageError("no python3 found (/usr/bin/python3 or on PATH); run scripts/install-deps.sh");
  const std::string script = script_path("CABLENET_PLOT_SCRIPT", "plot_results.py");
  if (!fs::is_regular_file(script))
    throw UsageError("the plot script " + script +
                     " is missing; set CABLENET_PLOT_SCRIPT to scripts/plot_results.py");
  const int code = run_script(python, script, dir);
  if (code == 0) return 0;
  if (code == 2) return 2;  // the script found the folder unreadable, and said why
  std::fprintf(stderr, "cablenet plot: %s %s failed (%s); figures in %s/figures may be incomplete\n",
               python.c_str(), script.c_str(),
               code < 0 ? "could not run or was killed" : ("exit code " + std::to_string(code)).c_str(),
               dir.c_str());
  return 4;
}

}  // namespace cablenet
