#include "apps/commands.hpp"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "apps/inputs_outside_results.hpp"
#include "apps/options.hpp"
#include "apps/progress.hpp"
#include "core/build_info.hpp"
#include "core/diagnostics.hpp"
#include "core/out_of_memory.hpp"
#include "core/plugins.hpp"
#include "core/registry.hpp"
#include "io/checkpoint.hpp"
#include "io/folder_lock.hpp"
#include "io/output_error.hpp"
#include "io/results.hpp"
#include "io/run_metadata.hpp"
#include "run/run_driver.hpp"
#include "topologies/loader/topology.hpp"

namespace cablenet {

namespace {

volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int sig) { g_signal = sig; }

/// SIGINT, SIGTERM, SIGHUP (the terminal closed) and SIGQUIT all stop a run after its current
/// step with a checkpoint and a summary (exit 128 + N), instead of killing it mid-row.
void handle_stop_signals() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) std::signal(sig, on_signal);
}

const char* kRunHelp =
    "usage: cablenet run FILE.json [--set PATH=VALUE ...] [--plugin LIB.so ...] [--out DIR] [--duration S]\n"
    "                              [--dt S] [--alpha A] [--vtk] [--quiet]\n"
    "       cablenet run --resume DIR [--quiet]\n"
    "\n"
    "Loads the topology, solves its steady state (pseudo-transient continuation by default),\n"
    "steps it in time with the box scheme and writes the results folder (docs/outputs.md):\n"
    "summary.json, nodes/<id>.csv, cables/<id>.csv, shapes.csv, solver.csv.\n"
    "\n"
    "  --set PATH=VALUE  change one value of the file before it is checked (repeatable): PATH is a\n"
    "                  JSON pointer in which a node or cable may be named by its id\n"
    "                  (/nodes/ship/motion/speed=5, /cables/primary/length=320), VALUE is JSON (a bare\n"
    "                  word is a string); recorded in summary.json and the checkpoint\n"
    "  --plugin LIB.so load element types from a plug-in library (repeatable; docs/extending.md): code\n"
    "                  that runs with your rights, so load only what you trust; recorded with its hash\n"
    "                  in summary.json and the checkpoint, and reloaded by --resume\n"
    "  --out DIR       results folder (default: the file's output.directory, or results/<name>)\n"
    "  --duration S    simulated time [s] (default: simulation.duration)\n"
    "  --dt S          time step [s] (default: simulation.dt)\n"
    "  --alpha A       off-centring weight of the new time level, 0.5..1 (default 0.5)\n"
    "  --vtk           also write the snapshots for ParaView (output.vtk): DIR/run.pvd and DIR/vtk/\n"
    "  --quiet         no progress and no report on the terminal\n"
    "  --resume DIR    continue the interrupted run whose results are in DIR from its last\n"
    "                  checkpoint (DIR/checkpoint.bin, written at t = 0, on a signal and every\n"
    "                  output.checkpoint_interval seconds of simulated time, 60 by default, once\n"
    "                  output.checkpoint_wall_interval s of wall time passed, 10 by default): same\n"
    "                  topology file (refused if it changed), --set overrides and settings; the\n"
    "                  files are cut back to the checkpoint and continued, giving the histories\n"
    "                  of an uninterrupted run\n"
    "\n"
    "Exit codes: 0 done, 1 usage, 2 bad input (also: a missing, damaged or mismatched checkpoint),\n"
    "3 solver failure, 4 output failed (a results file could not be written: the folder is cut back\n"
    "to its last checkpoint for --resume, or marked incomplete), 128+N interrupted by signal N (the\n"
    "results up to the last step are kept, and summary.json says \"completed\": false).\n";

const char* kSteadyHelp =
    "usage: cablenet steady FILE.json [--set PATH=VALUE ...] [--plugin LIB.so ...] [--out DIR] [--vtk] "
    "[--quiet]\n"
    "\n"
    "Solves only the steady state and writes it (summary.json, nodes/, cables/, shapes.csv).\n"
    "--set, --plugin and --vtk as for 'cablenet run'.\n";

const char* kValidateHelp =
    "usage: cablenet validate FILE.json [FILE.json ...] [--set PATH=VALUE ...] [--plugin LIB.so ...]\n"
    "\n"
    "Checks each file completely (types, units, references, ports, counts of equations and\n"
    "unknowns) and reports every problem with the file, the JSON pointer and what was expected.\n"
    "--set (as for 'cablenet run') changes each file before it is checked; --plugin loads element\n"
    "types from a plug-in library first.\n"
    "Exit code 0 when all files are valid, 2 otherwise.\n";

/// The command line as a user would retype it.
std::string join(const char* subcommand, const std::vector<std::string>& args) {
  std::string s = std::string("cablenet ") + subcommand;
  for (const auto& a : args) s += " " + a;
  return s;
}

using Clock = std::chrono::steady_clock;

/// The driver's loop (run/run_driver.hpp) with the command line's hooks: the stop signals,
/// the progress bar and the report at the end. Returns the exit code.
int drive(const Topology& topo, Simulation& sim, ResultsWriter& writer, RunOptions options, bool quiet,
          const StopCheck& stop, long first_step, double next_checkpoint, double on_disk = -1.0,
          std::vector<ResultsCheckpoint::File> files_on_disk = {}) {
  Progress progress(quiet, isatty(STDERR_FILENO) != 0, sim.time(), topo.settings.duration);
  RunHooks hooks;
  hooks.stop_signal = stop;
  hooks.after_step = [&](double t) { progress.update(t); };
  RunDriver driver(topo, sim, &writer, std::move(options), std::move(hooks));
  driver.set_checkpoint_on_disk(std::move(files_on_disk));
  RunOutcome outcome;
  try {
    outcome = driver.run(first_step, next_checkpoint, on_disk);
  } catch (...) {
    progress.done();
    throw;
  }
  progress.done();
  if (!outcome.completed) {
    std::fprintf(stderr, "cablenet: interrupted at t = %.3f s; results so far are in %s\n", sim.time(),
                 writer.directory().c_str());
    if (outcome.checkpoint_time >= 0.0)
      std::fprintf(stderr,
                   "cablenet: 'cablenet run --resume %s' continues from the checkpoint at t = %.3f s\n",
                   writer.directory().c_str(), outcome.checkpoint_time);
    return 128 + outcome.stop_signal;
  }
  if (!quiet) {
    const SolverStats& st = sim.stats();
    std::fprintf(stderr, "%s: %ld steps to t = %.1f s in %.2f s wall; Newton iterations mean %.2f, max %d",
                 topo.name.c_str(), st.steps, sim.time(), driver.wall(),
                 st.steps ? double(st.newton_iterations) / st.steps : 0.0, st.max_iterations);
    if (st.retries) std::fprintf(stderr, "; %ld step retries", st.retries);
    std::fprintf(stderr, "\nresults: %s\n", writer.directory().c_str());
  }
  return 0;
}

/// The caller's stop check, or handlers for the stop signals and a check of their flag.
StopCheck stop_check(StopCheck stop) {
  if (stop) return stop;
  handle_stop_signals();
  return [] { return static_cast<int>(g_signal); };
}

/// `cablenet run --resume DIR`: everything is checked before any file is touched.
int resume_run(const std::string& dir, bool quiet, const ElementRegistry& registry, StopCheck stop) {
  const std::filesystem::path file = std::filesystem::path(dir) / kCheckpointFile;
  if (!std::filesystem::is_directory(dir)) throw InputError(dir + ": no such results folder to resume");
  const FolderLock lock(dir);  // before anything is read: another process may be writing it
  const RunCheckpoint cp = read_checkpoint(file);
  if (!std::filesystem::exists(cp.topology_file))
    throw InputError(file.string() + ": the run's topology file " + cp.topology_file + " is missing");
  // The same plug-ins, each only if it is the very library the run started with: a rebuilt
  // one would join two different models (and is not run at all).
  ElementRegistry types = registry;
  for (const HashedFile& p : cp.results.run.plugins) load_plugin(p.path, types, file.string(), p.hash);
  // The run's --set overrides come from the checkpoint: a resume continues that model.
  const Json recorded = Json::parse(cp.overrides, nullptr, false);  // discarded (damaged): refused below
  Topology topo =
      load_topology(cp.topology_file, types, Json::object(), overrides_from_json(recorded, file.string()));
  const std::string hash = fnv1a64_hex(topo.source_text);
  if (hash != cp.topology_hash)
    throw InputError(cp.topology_file + ": changed since the run in " + dir + " started (FNV-1a 64 " + hash +
                     ", the checkpoint recorded " + cp.topology_hash +
                     "); resuming would join two different models. Start a new run instead.");
  topo.file = cp.topology_label;
  RunSettings& rs = topo.settings;
  rs.duration = cp.duration;
  rs.dt = cp.dt;
  rs.solver.alpha = cp.alpha;
  rs.output.vtk = cp.vtk;
  rs.output.directory = dir;
  if (checkpoint_settings(rs) != cp.settings)
    throw InputError(file.string() +
                     ": this cablenet reads the topology's settings differently from the one " +
                     "that wrote the checkpoint (" + cp.version + ", " + cp.commit + "); start a new run");
  if (!quiet && cp.commit != cablenet::build_commit())
    std::fprintf(stderr,
                 "cablenet: warning: the checkpoint was written by cablenet %s (%s), this is %s (%s)\n",
                 cp.version.c_str(), cp.commit.c_str(), cablenet::build_version(), cablenet::build_commit());

  stop = stop_check(std::move(stop));
  const Clock::time_point wall0 = Clock::now();
  Simulation sim(*topo.model, rs.solver);
  ResultsWriter writer(topo, sim, dir);
  try {
    sim.restore_checkpoint(cp.sim);
    check_resume_point(rs, sim.time(), cp.outer_step, cp.next_checkpoint);
    writer.resume(cp.results);
  } catch (const InputError& e) {
    throw InputError(file.string() + ": " + e.what() + "; cannot resume from it");
  }
  writer.set_earlier_wall_time(cp.wall_seconds);
  if (!quiet)
    std::fprintf(stderr, "%s: resuming from the checkpoint at t = %.3f s in %s\n", topo.name.c_str(),
                 sim.time(), dir.c_str());
  return drive(topo, sim, writer, RunOptions{cp.command, false, true, cp.wall_seconds, wall0}, quiet, stop,
               cp.outer_step, cp.next_checkpoint, sim.time(), cp.results.files);
}

}  // namespace

int command_run(const std::vector<std::string>& args, bool steady_only, const ElementRegistry& registry,
                StopCheck stop) {
  std::string file, out, resume;
  std::vector<Override> overrides;
  std::vector<std::string> plugins;
  bool quiet = false, vtk = false;
  double duration = -1, dt = -1, alpha = -1;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&] { return option_value(args, i); };
    if (a == "--help" || a == "-h") {
      std::fputs(steady_only ? kSteadyHelp : kRunHelp, stdout);
      return 0;
    } else if (a == "--out") {
      out = value();
      if (out.empty()) throw UsageError("--out expects a folder, got an empty string");
    } else if (a == "--quiet" || a == "-q") {
      quiet = true;
    } else if (a == "--vtk") {
      vtk = true;
    } else if (a == "--set") {
      overrides.push_back(parse_override(value()));
    } else if (a == "--plugin") {
      plugins.push_back(value());
    } else if (!steady_only && a == "--duration") {
      duration = parse_number(a, value());
      if (!(duration > 0)) throw UsageError("--duration must be > 0");
    } else if (!steady_only && a == "--dt") {
      dt = parse_number(a, value());
      if (!(dt > 0)) throw UsageError("--dt must be > 0");
    } else if (!steady_only && a == "--alpha") {
      alpha = parse_number(a, value());
      if (alpha < 0.5 || alpha > 1.0) throw UsageError("--alpha must be from 0.5 to 1");
    } else if (!steady_only && a == "--resume") {
      resume = value();
    } else {
      take_file_argument(a, file, "topology");
    }
  }
  if (!resume.empty()) {
    if (!file.empty() || !out.empty() || duration > 0 || dt > 0 || alpha > 0 || vtk || !overrides.empty() ||
        !plugins.empty())
      throw UsageError(
          "--resume DIR continues a run with its own topology file, --set overrides, plug-ins and settings; "
          "only --quiet goes with it");
    return resume_run(resume, quiet, registry, std::move(stop));
  }
  if (file.empty()) throw UsageError("missing the topology file");

  // The command line's values go through the file's checks (dt <= duration, the memory
  // estimate, which counts the steps), as if the file held them.
  Json simulation = Json::object();
  if (duration > 0) simulation["duration"] = duration;
  if (dt > 0) simulation["dt"] = dt;
  if (alpha > 0) simulation["alpha"] = alpha;
  Topology topo = load_topology(file, with_plugins(registry, plugins, "--plugin"), simulation, overrides);
  RunSettings& rs = topo.settings;
  if (!out.empty()) rs.output.directory = out;
  if (vtk) rs.output.vtk = true;
  if (steady_only) rs.duration = 0.0;
  refuse_inputs_inside(topo, file, rs.output.directory);

  // The folder is locked for the whole run, before the steady solve: a second run into it is
  // refused at once (a folder this run creates is removed again if it stops before writing).
  const FolderLock lock(rs.output.directory);
  stop = stop_check(std::move(stop));
  const Clock::time_point wall0 = Clock::now();  // the wall time includes the steady solve
  Simulation sim(*topo.model, rs.solver);
  // A failure names the file it is of (a study or a script runs many).
  const SteadyReport steady = [&] {
    try {
      return sim.solve_steady();
    } catch (const SolverError& e) {
      throw SolverError(file + ": " + e.what());
    }
  }();
  ResultsWriter writer(topo, sim, rs.output.directory);
  const std::string command = join(steady_only ? "steady" : "run", args);
  try {
    writer.begin(steady);  // removes an earlier run's summary and checkpoint first
  } catch (const OutputError& e) {
    throw OutputError(e.what() + std::string(".") +
                      writer.abandon("output failed: " + std::string(e.what()), nullptr, -1.0, command));
  } catch (const std::bad_alloc& e) {
    // The folder is as it was (the histories' memory is taken first) or says why it is not.
    throw OutOfMemory::with_aftermath(e, writer.abandon(OutOfMemory::text(e), nullptr, -1.0, command));
  }
  if (!quiet)
    std::fprintf(stderr, "steady state: %d pseudo-time steps, %d Newton iterations, scaled residual %.2e\n",
                 steady.pseudo_steps, steady.newton_iterations, steady.residual);

  return drive(topo, sim, writer, RunOptions{command, steady_only, true, 0.0, wall0}, quiet, stop, 0,
               sim.time());
}

int command_validate(const std::vector<std::string>& args, const ElementRegistry& registry) {
  std::vector<std::string> files, plugins;
  std::vector<Override> overrides;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kValidateHelp, stdout);
      return 0;
    }
    if (a == "--set") {
      overrides.push_back(parse_override(option_value(args, i)));
      continue;
    }
    if (a == "--plugin") {
      plugins.push_back(option_value(args, i));
      continue;
    }
    if (!a.empty() && a[0] == '-') throw UsageError("unknown option " + a);
    files.push_back(a);
  }
  if (files.empty()) throw UsageError("missing the topology file");
  const ElementRegistry types = with_plugins(registry, plugins, "--plugin");
  int bad = 0;
  for (const auto& f : files) {
    try {
      Topology t = load_topology(f, types, Json::object(), overrides);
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
