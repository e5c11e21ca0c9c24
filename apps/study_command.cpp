// `cablenet study STUDY.json [--plugin LIB.so ...] [--out DIR] [--jobs N] [--quiet]`: the options
// and the progress line; the study itself is library code (study/, docs/studies.md).
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "apps/commands.hpp"
#include "apps/options.hpp"
#include "apps/python_script.hpp"
#include "core/plugins.hpp"
#include "study/case_distributor.hpp"
#include "study/study_runner.hpp"

namespace cablenet {

namespace {

const char* kStudyHelp =
    "usage: cablenet study STUDY.json [--plugin LIB.so ...] [--out DIR] [--jobs N] [--duration S] [--dt S]\n"
    "                                 [--quiet] [--no-figures]\n"
    "\n"
    "Runs every case of a study (a base topology, parameters to vary, the quantities to read from\n"
    "each case's summary.json; docs/studies.md) and writes DIR/results.csv, one row per case, and\n"
    "each case's results folder DIR/cases/<key>. A case already done (same topology, same cablenet)\n"
    "is read from its folder instead of run again; a failed case is recorded and the study goes on.\n"
    "Then draws DIR/figures/: each quantity against each parameter, and the study's own figures\n"
    "(scripts/plot_study.py under python3 with matplotlib, or $CABLENET_STUDY_PLOT_SCRIPT).\n"
    "\n"
    "  --plugin LIB.so  load element types from a plug-in library before the study is read\n"
    "              (repeatable), as 'cablenet run --plugin' does (docs/extending.md): code that runs\n"
    "              with your rights; every case is built with them and records them in its summary.json\n"
    "  --out DIR   the study's folder (default: the study's output.directory, or results/<name>)\n"
    "  --jobs N    cases run at once, on threads (default: every core)\n"
    "  --duration S, --dt S  every case's, in place of the study's \"run\" (a parameter still wins)\n"
    "  --quiet     no progress\n"
    "  --no-figures  results.csv only\n"
    "\n"
    "Exit codes: 0 every case ran, 1 usage, 2 bad study file, 3 some cases failed (see results.csv),\n"
    "4 results.csv could not be written, or the figures could not be drawn.\n"
    "\n"
    "Under 'mpirun -n K' the cases are spread over the K ranks (each with --jobs threads), which\n"
    "share DIR; rank 0 writes results.csv, prints and draws (docs/studies.md, \"Across machines\").\n";

/// "study: 12/16 cases (1 failed, 3 done before), 0.80 cases/s, ETA 5 s": a redrawn bar on a
/// terminal, one line per case otherwise.
void print_progress(const StudyProgress& p, bool terminal) {
  const std::size_t ran = p.done - p.cached;
  const double rate = p.wall > 0 ? double(ran) / p.wall : 0.0;
  const double eta = rate > 0 ? double(p.total - p.done) / rate : 0.0;
  std::string bar;
  if (terminal) {
    const std::size_t width = 30, filled = p.total ? width * p.done / p.total : width;
    bar = "\r[" + std::string(filled, '#') + std::string(width - filled, '.') + "] ";
  }
  std::fprintf(stderr, "%sstudy: %zu/%zu cases (%zu failed, %zu done before), %.2f cases/s, ETA %.0f s%s",
               bar.c_str(), p.done, p.total, p.failed, p.cached, rate, eta,
               terminal && p.done < p.total ? "   " : "\n");
  std::fflush(stderr);
}

/// Runs scripts/plot_study.py on the study's folder; false (after saying why) when it failed.
bool draw_figures(const std::string& dir) {
  const std::string python = find_python();
  const std::string script = script_path("CABLENET_STUDY_PLOT_SCRIPT", "plot_study.py");
  const int code = python.empty() ? -1 : run_script(python, script, dir);
  if (code == 0) return true;
  std::fprintf(stderr, "cablenet study: the figures were not drawn (%s %s: %s); results.csv is complete\n",
               python.empty() ? "no python3" : python.c_str(), script.c_str(),
               code < 0 ? "could not run or was killed" : ("exit code " + std::to_string(code)).c_str());
  return false;
}

}  // namespace

int command_study(const std::vector<std::string>& args, const ElementRegistry& registry) {
  // First, so that under mpirun only rank 0 prints even a usage error (docs/studies.md, "Across machines").
  const std::unique_ptr<CaseDistributor> distributor = load_case_distributor();
  const bool leader = !distributor || distributor->leader();
  std::string file, out;
  std::vector<std::string> plugins;
  std::vector<Override> settings;  // --duration, --dt: checked by the loader like the file's
  bool quiet = false, figures = true;
  long jobs = static_cast<long>(std::max(1u, std::thread::hardware_concurrency()));
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kStudyHelp, stdout);
      return 0;
    } else if (a == "--out") {
      out = option_value(args, i);
      if (out.empty()) throw UsageError("--out expects a folder, got an empty string");
    } else if (a == "--plugin") {
      plugins.push_back(option_value(args, i));
    } else if (a == "--jobs") {
      jobs = parse_count(a, option_value(args, i));
    } else if (a == "--quiet" || a == "-q") {
      quiet = true;
    } else if (a == "--duration" || a == "--dt") {
      const std::string v = option_value(args, i);
      settings.push_back(parse_override("/simulation/" + a.substr(2) + "=" + v));
      if (!settings.back().value.is_number())
        throw UsageError(a + " expects a number of seconds, got '" + v + "'");
    } else if (a == "--no-figures") {
      figures = false;
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("unknown option " + a);
    } else if (file.empty()) {
      file = a;
    } else {
      throw UsageError("one study file at a time (got '" + file + "' and '" + a + "')");
    }
  }
  if (file.empty()) throw UsageError("missing the study file");
  const ElementRegistry types = with_plugins(registry, plugins, "--plugin");
  Study study = load_study(file);
  // After the study's own run settings, so they win; before the parameters, which still may.
  study.settings.insert(study.settings.end(), settings.begin(), settings.end());
  StudyOptions options;
  options.directory = out.empty() ? study.directory : out;
  options.jobs = static_cast<unsigned>(std::min(jobs, 4096L));
  options.command = "cablenet study " + file;
  for (const std::string& p : plugins) options.command += " --plugin " + p;
  options.distributor = distributor.get();
  const bool terminal = isatty(STDERR_FILENO) != 0;
  if (!quiet) options.on_case = [terminal](const StudyProgress& p) { print_progress(p, terminal); };
  StudyReport report;
  try {
    report = run_study(study, types, options);
  } catch (const std::exception& e) {
    if (distributor) distributor->abort_if_running(e.what());
    throw;
  }
  if (!leader) return 0;  // rank 0 reports, draws and gives the study's exit code
  if (!quiet)
    std::fprintf(stderr, "%s: %zu cases, %zu failed, %zu done before, in %.2f s wall\nresults: %s/%s\n",
                 study.name.c_str(), report.cases, report.failed, report.cached, report.wall,
                 options.directory.c_str(), kStudyResultsFile);
  if (figures && !draw_figures(options.directory)) return 4;
  return report.failed ? 3 : 0;
}

}  // namespace cablenet
