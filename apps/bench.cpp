// cablenet bench: the measurements of docs/performance.md. Three parts:
//  - paper: the shipped two-part tow (and the same with more primary segments) run as a
//    user runs it, through command_run itself (the file's settings, outputs to a temp
//    folder), then an instrumented replica of its loop for the per-iteration split;
//  - single: the single tow at growing segment counts, time per step, peak memory, and the
//    fitted log-log slope of cost per step against unknowns;
//  - spread: the seismic spread (topologies/seismic_spread.json), as a user runs it and
//    instrumented like the paper case, with its steady start timed apart from the steps.
// Every case runs in its own forked child, so that its peak RSS (wait4 ru_maxrss) is its own.
// Only optimised (Release) builds give meaningful figures; the header says which build ran.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "apps/commands.hpp"
#include "apps/options.hpp"
#include "bench/measure.hpp"
#include "core/build_info.hpp"
#include "core/diagnostics.hpp"
#include "core/registry.hpp"
#include "io/results.hpp"
#include "run/run_driver.hpp"
#include "topologies/loader/duplicate_keys.hpp"
#include "topologies/loader/topology.hpp"

// Under valgrind --tool=callgrind --instr-atstart=no (scripts/callgrind_slope.sh) only the
// stepping loop is instrumented; elsewhere these client requests are a few no-op instructions.
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#endif

namespace cablenet {

namespace {

const char* kBenchHelp =
    "usage: cablenet bench [--only paper|single|spread] [--json FILE] [options]\n"
    "\n"
    "paper part: the two-part tow as a user runs it, once per primary segment count: first\n"
    "'cablenet run FILE --out TMP --quiet' itself (the file's settings, outputs on): wall and CPU\n"
    "time, steps, Newton iterations, factorisations, peak memory; then an instrumented replica of\n"
    "its loop: CPU time in the steps and in the output, and time per Newton iteration split into\n"
    "assembly (residual + Jacobian), KLU factorisation and solve.\n"
    "single part: the single tow at each segment count for a few steps after the steady start:\n"
    "time per step, peak memory (each size in its own process), and the fitted log-log slope of\n"
    "cost per step against unknowns over the sizes with at least --fit-from segments.\n"
    "spread part: the seismic spread (12 streamers, paravanes, birds; 1 h straight, then a 180 deg\n"
    "line change) as a user runs it: wall and CPU time, simulated/wall ratio, peak memory, steps,\n"
    "iterations and factorisations per step; then the instrumented replica: the steady start's time,\n"
    "time per step and per Newton iteration split into assembly, factorisation and solve.\n"
    "With --only spread it runs the file's whole 7920 s (about 20 s wall per run, two runs); in the\n"
    "default bench (all parts) only the first 600 s, unless --spread-duration says otherwise.\n"
    "\n"
    "  --only PART            paper, single or spread (default: all three)\n"
    "  --json FILE            also write every figure to FILE (machine-readable)\n"
    "  --paper-file FILE      default topologies/two_part_tow.json of the source tree\n"
    "  --paper-segments LIST  primary segment counts (default 30,300,3000)\n"
    "  --duration S           paper simulated time [s] (default: the file's, 600)\n"
    "  --file FILE            single tow file (default examples/single_tow.json)\n"
    "  --segments LIST        single tow segment counts (default 30,300,3000,30000)\n"
    "  --steps N              single tow steps per size, the same for all sizes, so that each\n"
    "                         sees the same stretch of the motion (default 100)\n"
    "  --paper-outputs on|off  write the paper case's results (default on, as a user runs it;\n"
    "                         off: only the instrumented replica, without the results writer)\n"
    "  --paper-split on|off    also run the instrumented replica for the split (default on)\n"
    "  --single-outputs on|off write results for the single tow too (default off)\n"
    "  --fit-from N           smallest segment count in the slope fit (default 300)\n"
    "  --dt S                 time step [s] for every part (default: each file's, 0.3)\n"
    "  --jacobian reuse|exact override the files' simulation.newton.jacobian\n"
    "  --spread-file FILE     default topologies/seismic_spread.json of the source tree (other\n"
    "                         sizes: scripts/make_seismic_spread.py --streamers N)\n"
    "  --spread-duration S    spread simulated time [s] (default: the file's with --only spread,\n"
    "                         else 600)\n"
    "  --spread-as-run on|off  also run the spread through 'cablenet run' (default on; off: only the\n"
    "                         instrumented replica, as scripts/callgrind_slope.sh --spread does)\n"
    "  --repeat N             run each case N times, keep the fastest (noisy machines; default 1)\n"
    "  --no-fork              run the cases in this process (for valgrind; peak memory is then\n"
    "                         the process's high-water mark so far)\n";

using namespace cablenet::bench;

struct BenchOptions {
  bool paper = true, single = true, spread = true, fork = true;
  std::string json_file;
  std::string paper_file = std::string(CABLENET_SOURCE_DIR) + "/topologies/two_part_tow.json";
  std::vector<long> paper_segments{30, 300, 3000};
  double duration = -1;  ///< [s]; < 0: the file's
  std::string single_file = std::string(CABLENET_SOURCE_DIR) + "/examples/single_tow.json";
  std::vector<long> single_segments{30, 300, 3000, 30000};
  long steps = 100;
  long repeat = 1;
  bool paper_outputs = true, single_outputs = false;
  bool paper_split = true;  ///< also the instrumented replica of the paper case
  long fit_from = 300;
  std::string spread_file = std::string(CABLENET_SOURCE_DIR) + "/topologies/seismic_spread.json";
  double spread_duration = -1;  ///< [s]; < 0: the file's with --only spread, else kShortSpread
  bool spread_as_run = true;
  double dt = -1;        ///< [s]; < 0: the file's
  std::string jacobian;  ///< "", "reuse" or "exact"
};

/// One measured run: which file, how it was changed, how long.
struct CaseSpec {
  std::string part;  ///< "paper", "single" or "spread"
  std::string file;
  long segments = 0;     ///< of the first cable ("primary"); 0: as in the file
  double duration = -1;  ///< [s]; < 0: the file's
  long steps = -1;       ///< > 0: run this many steps instead of the duration
  double dt = -1;        ///< [s]; < 0: the file's
  bool outputs = true;
  std::string jacobian;
};

std::vector<long> parse_list(const std::string& opt, const std::string& s) {
  std::vector<long> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) out.push_back(parse_count(opt, item));
  if (out.empty()) throw UsageError(opt + " expects a comma-separated list of counts");
  return out;
}

bool parse_on_off(const std::string& opt, const std::string& v) {
  if (v == "on") return true;
  if (v == "off") return false;
  throw UsageError(opt + " expects on or off, got '" + v + "'");
}

BenchOptions parse_options(const std::vector<std::string>& args, bool* help) {
  BenchOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&] { return option_value(args, i); };
    auto positive = [&] {
      const double d = parse_number(a, value());
      if (!(d > 0)) throw UsageError(a + " must be > 0");
      return d;
    };
    if (a == "--help" || a == "-h") {
      *help = true;
      return o;
    } else if (a == "--only") {
      const std::string v = value();
      if (v != "paper" && v != "single" && v != "spread")
        throw UsageError("--only expects paper, single or spread, got '" + v + "'");
      o.paper = v == "paper";
      o.single = v == "single";
      o.spread = v == "spread";
    } else if (a == "--json") {
      o.json_file = value();
    } else if (a == "--paper-file") {
      o.paper_file = value();
    } else if (a == "--paper-segments") {
      o.paper_segments = parse_list(a, value());
    } else if (a == "--duration") {
      o.duration = positive();
    } else if (a == "--file") {
      o.single_file = value();
    } else if (a == "--segments") {
      o.single_segments = parse_list(a, value());
    } else if (a == "--steps") {
      o.steps = parse_count(a, value());
    } else if (a == "--paper-outputs") {
      o.paper_outputs = parse_on_off(a, value());
    } else if (a == "--paper-split") {
      o.paper_split = parse_on_off(a, value());
    } else if (a == "--single-outputs") {
      o.single_outputs = parse_on_off(a, value());
    } else if (a == "--fit-from") {
      o.fit_from = parse_count(a, value());
    } else if (a == "--spread-file") {
      o.spread_file = value();
    } else if (a == "--spread-duration") {
      o.spread_duration = positive();
    } else if (a == "--spread-as-run") {
      o.spread_as_run = parse_on_off(a, value());
    } else if (a == "--dt") {
      o.dt = positive();
    } else if (a == "--jacobian") {
      o.jacobian = value();
      if (o.jacobian != "reuse" && o.jacobian != "exact")
        throw UsageError("--jacobian expects reuse or exact, got '" + o.jacobian + "'");
    } else if (a == "--repeat") {
      o.repeat = parse_count(a, value());
    } else if (a == "--no-fork") {
      o.fork = false;
    } else {
      throw UsageError("unknown option " + a);
    }
  }
  return o;
}

// ---- what ran where -------------------------------------------------------------------

std::string build_type() {
#ifdef CABLENET_BUILD_TYPE
  std::string s = CABLENET_BUILD_TYPE;
#else
  std::string s;
#endif
#if defined(__OPTIMIZE__) && defined(NDEBUG)
  s += s.empty() ? "optimised, NDEBUG (Release)" : " (optimised, NDEBUG)";
#elif defined(__OPTIMIZE__)
  s += " (optimised, assertions ON: not a Release build)";
#else
  s += " (NOT optimised: figures are meaningless, use a Release build)";
#endif
#ifdef CABLENET_ARCH
  s += std::string(", instruction set ") + CABLENET_ARCH;
#endif
  return s;
}

Json machine_info() {
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) < 0) load[0] = load[1] = load[2] = -1;
  char host[256] = "";
  gethostname(host, sizeof host - 1);
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return Json{{"cpu", cpu_model()},
              {"cores", std::thread::hardware_concurrency()},
              {"load_average", {load[0], load[1], load[2]}},
              {"host", host},
              {"date", date},
              {"build", build_type()},
              {"compiler", __VERSION__},
              {"cablenet", std::string(cablenet::build_version()) + " (" + cablenet::build_commit() + ")"}};
}

/// The settings a case ran with, read back from what the solver was given.
Json settings_json(const RunSettings& rs, const CaseSpec& spec) {
  const SolverSettings& s = rs.solver;
  const bool reuse = s.newton.reuse_jacobian;
  return Json{
      {"newton_tolerance", s.newton.tolerance},
      {"newton_max_iterations", s.newton.max_iterations},
      {"solver", reuse ? "modified Newton (reuse the factorised Jacobian while the residual contracts)"
                       : "exact Newton (fresh Jacobian every iteration)"},
      {"jacobian", reuse ? "reuse" : "exact"},
      {"reuse_contraction", s.newton.reuse_contraction},
      {"predictor", s.extrapolate ? "linear extrapolation" : "previous level"},
      {"alpha", s.alpha},
      {"dt", rs.dt},
      {"duration", rs.duration},
      {"steady_method", s.steady.method},
      {"outputs", spec.outputs}};
}

// ---- one case -----------------------------------------------------------------------

/// The bench's options over the file's settings.
void apply_overrides(RunSettings& rs, const CaseSpec& spec) {
  if (spec.dt > 0) rs.dt = spec.dt;
  if (spec.duration > 0) rs.duration = spec.duration;
  if (spec.steps > 0) rs.duration = spec.steps * rs.dt;
  if (!spec.jacobian.empty()) rs.solver.newton.reuse_jacobian = spec.jacobian == "reuse";
}

/// The case's file with its first cable's segment count set to spec.segments; null when
/// the file already has that count, when spec.segments is 0 (as in the file), or when it is
/// not a topology (the loader reports why).
Json edited_topology(const CaseSpec& spec) {
  if (spec.segments <= 0) return Json();
  std::ifstream in(spec.file);
  if (!in) throw UsageError("cannot open " + spec.file);
  std::stringstream buf;
  buf << in.rdbuf();
  Json j = Json::parse(buf.str(), nullptr, false);
  // A file with a repeated key goes to the loader as it is, which refuses it (dumping the
  // parsed object would silently keep only the last of the two).
  if (j.is_discarded() || !duplicate_keys(buf.str()).empty() || !j.contains("cables") ||
      !j["cables"].is_array() || j["cables"].empty() || !j["cables"][0].is_object() ||
      j["cables"][0].value("segments", Json()) == Json(spec.segments))
    return Json();
  Json& cable = j["cables"][0];
  cable["segments"] = spec.segments;
  cable.erase("segment_lengths");
  return j;
}

/// The case's file, loaded as `cablenet run` loads it, with the segment count edited in memory.
Topology load_case(const CaseSpec& spec, const ElementRegistry& registry) {
  const Json j = edited_topology(spec);
  if (j.is_null()) return load_topology(spec.file, registry);
  const std::string base = std::filesystem::path(spec.file).parent_path().string();
  return load_topology_text(j.dump(), spec.file, base.empty() ? "." : base, registry);
}

/// The case exactly as a user runs it: `cablenet run FILE --out DIR --quiet` through
/// command_run itself (apps/commands.cpp: checkpoints, progress, results and all). An edited
/// segment count or --jacobian goes into a copy of the file in a temporary folder (so a
/// topology that names other files relative to its own folder can only run as shipped).
/// Steps, iterations and factorisations are read back from the run's summary.json.
Json run_as_user(const CaseSpec& spec, const ElementRegistry& registry) {
  const TempFolder folder;
  std::string file = spec.file;
  Json edited = edited_topology(spec);
  if (!spec.jacobian.empty()) {
    if (edited.is_null()) edited = Json::parse(std::ifstream(spec.file));
    edited["simulation"]["newton"]["jacobian"] = spec.jacobian;
  }
  if (!edited.is_null()) {
    file = (folder.path / std::filesystem::path(spec.file).filename()).string();
    std::ofstream(file) << edited.dump(2);
  }
  const std::string out = (folder.path / "results").string();
  std::vector<std::string> args{file, "--out", out, "--quiet"};
  auto exact = [](double v) {  // the shortest of %.15g / %.17g that reads back as v
    char num[32];
    std::snprintf(num, sizeof num, "%.15g", v);
    if (std::strtod(num, nullptr) != v) std::snprintf(num, sizeof num, "%.17g", v);
    return std::string(num);
  };
  if (spec.dt > 0) args.insert(args.end(), {"--dt", exact(spec.dt)});
  if (spec.duration > 0) args.insert(args.end(), {"--duration", exact(spec.duration)});
  Stopwatch sw;
  int code = 0;
  sw.time([&] { code = command_run(args, false, registry); });
  if (code != 0) throw std::runtime_error("cablenet run exited with code " + std::to_string(code));
  const Json summary = Json::parse(std::ifstream(out + "/summary.json"), nullptr, false);
  const Json solver = summary.is_object() ? summary.value("solver", Json::object()) : Json::object();
  const double steps = solver.value("steps", 0.0);
  const double jacobians =
      solver.value("klu_full_factorisations", 0.0) + solver.value("klu_refactorisations", 0.0);
  std::uintmax_t bytes = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(out))
    if (e.is_regular_file()) bytes += e.file_size();
  const Json model = summary.is_object() ? summary.value("model", Json::object()) : Json::object();
  std::string command = "cablenet run " + spec.file;
  if (!edited.is_null()) command += " (a copy with the bench's edits)";
  for (std::size_t k = 1; k < args.size(); ++k) command += " " + args[k];
  return Json{{"command", command},
              {"unknowns", model.value("unknowns", -1)},
              {"wall_seconds", sw.wall},
              {"cpu_seconds", sw.cpu},
              {"steps", steps},
              {"iterations_per_step", solver.value("newton_iterations_mean", 0.0)},
              {"jacobians_per_step", steps > 0 ? jacobians / steps : 0.0},  // steady start included
              {"results_bytes", bytes},
              {"vm_hwm_kb", vm_hwm_kb()}};
}

/// Counters of the simulation at one moment, to difference the stepping phase.
struct Snapshot {
  NewtonTimers timers;
  long iterations = 0;
  int jacobians = 0;
  explicit Snapshot(const Simulation& sim)
      : timers(sim.newton_timers()),
        iterations(sim.stats().newton_iterations),
        jacobians(sim.klu_full_factorisations() + sim.klu_refactorisations()) {}
};

/// The figures of a finished case; `before` was taken after the steady start.
Json case_json(const CaseSpec& spec, const Topology& topo, const Simulation& sim, const Snapshot& before,
               const Stopwatch& steps_sw, const Stopwatch& loop_sw) {
  const Snapshot after(sim);
  const double iters = static_cast<double>(after.iterations - before.iterations);
  const double steps = static_cast<double>(sim.stats().steps);
  const int jacobians = after.jacobians - before.jacobians;
  auto per_iter_us = [&](double s) { return iters > 0 ? 1e6 * s / iters : 0.0; };
  auto per_step = [&](double v) { return steps > 0 ? v / steps : 0.0; };
  return Json{{"part", spec.part},
              {"file", topo.file},
              {"segments", spec.segments},
              {"unknowns", sim.assembler().dofs().unknowns()},
              {"nonzeros", sim.assembler().pattern().nonzeros()},
              // nnz(L + U): the off-diagonal factor entries and the off-diagonal blocks of the
              // block triangular form, plus U's diagonal.
              {"factor_nonzeros", sim.klu().factors().factor_nonzeros() + sim.assembler().dofs().unknowns()},
              {"btf_blocks", sim.klu().factors().blocks()},
              {"settings", settings_json(topo.settings, spec)},
              {"steps", sim.stats().steps},
              {"retries", sim.stats().retries},
              {"newton_iterations", iters},
              {"iterations_per_step", per_step(iters)},
              {"max_iterations", sim.stats().max_iterations},
              {"jacobians", jacobians},
              {"jacobians_per_step", per_step(jacobians)},
              {"stepping_seconds", steps_sw.wall},
              {"stepping_cpu_seconds", steps_sw.cpu},
              {"us_per_step", per_step(1e6 * steps_sw.wall)},
              {"cpu_us_per_step", per_step(1e6 * steps_sw.cpu)},
              // Steps and their outputs, not the summary at the end: what callgrind counts.
              {"loop_us_per_step", per_step(1e6 * loop_sw.wall)},
              {"us_per_iteration", per_iter_us(steps_sw.wall)},
              {"assembly_us_per_iteration", per_iter_us(after.timers.assemble - before.timers.assemble)},
              {"factor_us_per_iteration", per_iter_us(after.timers.factor - before.timers.factor)},
              {"solve_us_per_iteration", per_iter_us(after.timers.solve - before.timers.solve)},
              {"vm_hwm_kb", vm_hwm_kb()}};
}

/// Runs one case the way command_run does (apps/commands.cpp): load, steady start,
/// results writer, the run driver's steps each recorded, finish. Returns its figures.
Json run_case(const CaseSpec& spec, const ElementRegistry& registry) {
  Stopwatch total, load_sw, steady_sw, output_sw, steps_sw, loop_sw;
  const TempFolder folder;  // made and removed outside the timed run
  const auto start = Clock::now();
  Json out;
  total.time([&] {
    Topology topo;
    load_sw.time([&] { topo = load_case(spec, registry); });
    RunSettings& rs = topo.settings;
    apply_overrides(rs, spec);
    rs.output.directory = (folder.path / "results").string();

    Simulation sim(*topo.model, rs.solver);
    sim.time_newton_phases(true);
    SteadyReport steady;
    steady_sw.time([&] { steady = sim.solve_steady(); });
    std::unique_ptr<ResultsWriter> writer;
    if (spec.outputs)
      output_sw.time([&] {
        writer = std::make_unique<ResultsWriter>(topo, sim, rs.output.directory);
        writer->begin(steady);
      });
    const Snapshot before(sim);
    // The driver's loop without checkpoints (a user run's few checkpoints are in the
    // as-run figures); callgrind counts the steps only, not the summary at the end.
    RunHooks hooks;
    hooks.around = [&](RunPhase phase, const std::function<void()>& f) {
      if (phase == RunPhase::kFinish) {
        CALLGRIND_STOP_INSTRUMENTATION;
        output_sw.time(f);
        return;
      }
      loop_sw.time([&] { (phase == RunPhase::kSolve ? steps_sw : output_sw).time(f); });
    };
    RunDriver driver(topo, sim, writer.get(), RunOptions{"cablenet bench", false, false, 0.0, start}, hooks);
    CALLGRIND_START_INSTRUMENTATION;
    driver.run(0, sim.time());
    CALLGRIND_STOP_INSTRUMENTATION;
    out = case_json(spec, topo, sim, before, steps_sw, loop_sw);
    out["steady"] = Json{{"wall_seconds", steady_sw.wall}, {"cpu_seconds", steady_sw.cpu}};
    out["steady"]["pseudo_steps"] = steady.pseudo_steps;
    out["steady"]["newton_iterations"] = steady.newton_iterations;
  });
  out["load"] = Json{{"wall_seconds", load_sw.wall}, {"cpu_seconds", load_sw.cpu}};
  out["output"] = Json{{"wall_seconds", output_sw.wall}, {"cpu_seconds", output_sw.cpu}};
  out["wall_seconds"] = total.wall;
  out["cpu_seconds"] = total.cpu;
  return out;
}

using CaseWork = Json (*)(const CaseSpec&, const ElementRegistry&);

/// work(spec) in a forked child, so that the child's peak RSS is the case's own.
Json run_forked(const CaseSpec& spec, const ElementRegistry& registry, CaseWork work) {
  const ChildResult child = run_in_child([&](int* code) {
    Json r;
    try {
      r = work(spec, registry);
    } catch (const InputError& e) {
      r = Json{{"error", e.what()}, {"exit_code", *code = 2}};
    } catch (const SolverError& e) {
      r = Json{{"error", e.what()}, {"exit_code", *code = 3}};
    } catch (const std::exception& e) {
      r = Json{{"error", e.what()}, {"exit_code", *code = 1}};
    }
    return r.dump();
  });
  if (!child.abnormal.empty())
    return Json{{"error", "the benchmark child " + child.abnormal}, {"exit_code", 1}};
  Json r = Json::parse(child.text);
  r["peak_rss_kb"] = child.peak_rss_kb;
  return r;
}

/// The fastest (by `key`, a wall time) of `repeat` runs of work(spec); a failure ends the series.
Json run_one(const CaseSpec& spec, const BenchOptions& o, const ElementRegistry& registry, CaseWork work,
             const char* key) {
  Json best;
  for (long k = 0; k < o.repeat; ++k) {
    Json r = o.fork ? run_forked(spec, registry, work) : work(spec, registry);
    if (!o.fork) r["peak_rss_kb"] = r["vm_hwm_kb"];
    if (r.contains("error")) return r;
    if (best.is_null() || r[key].get<double>() < best[key].get<double>()) best = std::move(r);
  }
  best["repeats"] = o.repeat;
  best["peak_rss_mb"] = best["peak_rss_kb"].get<double>() / 1024.0;
  return best;
}

// ---- reports ------------------------------------------------------------------------

void print_settings(const Json& s) {
  std::printf(
      "# settings: Newton tolerance %g, %s, alpha %g, dt %g s, %g s simulated, predictor %s, outputs %s\n",
      s["newton_tolerance"].get<double>(), s["solver"].get<std::string>().c_str(), s["alpha"].get<double>(),
      s["dt"].get<double>(), s["duration"].get<double>(), s["predictor"].get<std::string>().c_str(),
      s["outputs"].get<bool>() ? "on (temp dir)" : "off");
}

/// A table column: header, printf format of the value, JSON pointer into a case.
struct Column {
  const char* header;
  const char* format;
  const char* pointer;
};

// Paper: the first columns are `cablenet run` itself (/as_run), the rest the instrumented
// replica of its loop (per-iteration split, output time).
const std::vector<Column> kPaperColumns{{"primary", "%7.0f", "/segments"},
                                        {"unknowns", "%8.0f", "/unknowns"},
                                        {"steps", "%6.0f", "/as_run/steps"},
                                        {"it/step", "%7.2f", "/as_run/iterations_per_step"},
                                        {"jac/st", "%6.3f", "/as_run/jacobians_per_step"},
                                        {"wall s", "%8.3f", "/as_run/wall_seconds"},
                                        {"cpu s", "%8.3f", "/as_run/cpu_seconds"},
                                        {"peak MB", "%7.1f", "/as_run/peak_rss_mb"},
                                        {"| step cpu", "%10.3f", "/stepping_cpu_seconds"},
                                        {"out cpu", "%8.3f", "/output/cpu_seconds"},
                                        {"us/iter", "%8.1f", "/us_per_iteration"},
                                        {"asm us/it", "%9.1f", "/assembly_us_per_iteration"},
                                        {"fact us/it", "%10.1f", "/factor_us_per_iteration"},
                                        {"solv us/it", "%10.1f", "/solve_us_per_iteration"}};

const std::vector<Column> kSingleColumns{{"segments", "%8.0f", "/segments"},
                                         {"unknowns", "%8.0f", "/unknowns"},
                                         {"nonzeros", "%9.0f", "/nonzeros"},
                                         {"steps", "%6.0f", "/steps"},
                                         {"it/step", "%7.2f", "/iterations_per_step"},
                                         {"jac/st", "%6.3f", "/jacobians_per_step"},
                                         {"us/step", "%10.1f", "/us_per_step"},
                                         {"cpu us/st", "%10.1f", "/cpu_us_per_step"},
                                         {"asm us/it", "%9.1f", "/assembly_us_per_iteration"},
                                         {"fact us/it", "%10.1f", "/factor_us_per_iteration"},
                                         {"solv us/it", "%10.1f", "/solve_us_per_iteration"},
                                         {"steady s", "%8.3f", "/steady/wall_seconds"},
                                         {"peak MB", "%8.1f", "/peak_rss_mb"}};

// Spread: the first columns are `cablenet run` itself (/as_run), the rest the replica.
const std::vector<Column> kSpreadColumns{{"unknowns", "%8.0f", "/unknowns"},
                                         {"nonzeros", "%9.0f", "/nonzeros"},
                                         {"nnz(L+U)", "%9.0f", "/factor_nonzeros"},
                                         {"steps", "%6.0f", "/as_run/steps"},
                                         {"it/step", "%7.2f", "/as_run/iterations_per_step"},
                                         {"jac/st", "%6.3f", "/as_run/jacobians_per_step"},
                                         {"wall s", "%8.2f", "/as_run/wall_seconds"},
                                         {"cpu s", "%8.2f", "/as_run/cpu_seconds"},
                                         {"sim/wall", "%8.1f", "/as_run/simulated_per_wall"},
                                         {"peak MB", "%7.1f", "/as_run/peak_rss_mb"},
                                         {"| steady s", "%10.2f", "/steady/wall_seconds"},
                                         {"us/step", "%8.0f", "/us_per_step"},
                                         {"out cpu", "%8.2f", "/output/cpu_seconds"},
                                         {"asm us/it", "%9.0f", "/assembly_us_per_iteration"},
                                         {"fact us/it", "%10.0f", "/factor_us_per_iteration"},
                                         {"solv us/it", "%10.0f", "/solve_us_per_iteration"}};

/// The spread's simulated time in the default bench: enough for the steady start and the
/// first minutes of the straight run, about a fifth of the whole case's wall time (most of it
/// the steady start).
constexpr double kShortSpread = 600.0;  // [s]

void print_header(const std::vector<Column>& columns) {
  for (const Column& col : columns)
    std::printf(" %*s", std::atoi(col.format + 1), col.header);  // "%9.3f" -> 9
  std::printf("\n");
}

/// One row of the table; a failed case prints its message instead.
void print_row(const Json& c, const std::vector<Column>& columns) {
  if (c.contains("error")) {
    std::printf(" %8ld  FAILED: %s\n", c.value("segments", -1L), c["error"].get<std::string>().c_str());
  } else {
    for (const Column& col : columns) {
      const Json::json_pointer ptr(col.pointer);
      std::printf(" ");
      if (c.contains(ptr) && c[ptr].is_number())
        std::printf(col.format, c[ptr].get<double>());
      else
        std::printf("%*s", std::atoi(col.format + 1), "-");  // not measured (e.g. --paper-outputs off)
    }
    std::printf("\n");
  }
  std::fflush(stdout);
}

/// Slopes of wall and CPU time per step against unknowns over the sizes >= fit_from.
Json fit_slopes(const Json& cases, long fit_from) {
  std::vector<double> n, wall, cpu;
  long lo = 0, hi = 0;
  for (const Json& c : cases) {
    if (c.contains("error") || c["segments"].get<long>() < fit_from) continue;
    n.push_back(c["unknowns"].get<double>());
    wall.push_back(c["us_per_step"].get<double>());
    cpu.push_back(c["cpu_us_per_step"].get<double>());
    const long s = c["segments"].get<long>();
    lo = lo ? std::min(lo, s) : s;
    hi = std::max(hi, s);
  }
  if (n.size() < 2) return Json::object();
  return Json{{"wall", loglog_slope(n, wall)},
              {"cpu", loglog_slope(n, cpu)},
              {"segments_from", lo},
              {"segments_to", hi},
              {"points", n.size()}};
}

/// One paper case: `cablenet run` itself for the headline figures (skipped with outputs
/// off, which a user run cannot do) and the instrumented replica for the split (skipped with
/// --paper-split off).
Json run_paper_case(const CaseSpec& spec, const BenchOptions& o, const ElementRegistry& registry) {
  Json c = Json::object();
  if (o.paper_split || !spec.outputs) c = run_one(spec, o, registry, run_case, "stepping_seconds");
  if (c.contains("error") || !spec.outputs) return c;
  Json as_run = run_one(spec, o, registry, run_as_user, "wall_seconds");
  if (as_run.contains("error")) return as_run;
  if (!c.contains("unknowns")) c["unknowns"] = as_run["unknowns"];
  c["as_run"] = std::move(as_run);
  return c;
}

/// The spread: the instrumented replica (steady start, split), then `cablenet run` itself for
/// the headline figures unless --spread-as-run off (under callgrind, where only the
/// replica's steps are counted); the replica's own figures are in the JSON either way.
Json run_spread_case(const CaseSpec& spec, const BenchOptions& o, const ElementRegistry& registry) {
  Json c = run_one(spec, o, registry, run_case, "stepping_seconds");
  if (c.contains("error") || !o.spread_as_run) return c;
  Json as_run = run_one(spec, o, registry, run_as_user, "wall_seconds");
  if (as_run.contains("error")) return as_run;
  const double simulated = c["settings"]["duration"].get<double>();
  as_run["simulated_per_wall"] = simulated / as_run["wall_seconds"].get<double>();
  c["as_run"] = std::move(as_run);
  return c;
}

/// Runs `base` once per segment count, printing each row as it finishes. The settings line
/// comes from loading the unmodified file here (which also reports bad input, exit 2, once
/// and before anything is timed).
Json run_part(const char* title, CaseSpec base, const std::vector<long>& sizes,
              const std::vector<Column>& columns, const BenchOptions& o, const ElementRegistry& registry,
              int& exit_code) {
  {
    Topology topo = load_topology(base.file, registry);
    apply_overrides(topo.settings, base);
    std::printf("\n## %s (%s)\n", title, base.file.c_str());
    print_settings(settings_json(topo.settings, base));
    print_header(columns);
  }
  Json cases = Json::array();
  for (long n : sizes) {
    base.segments = n;
    Json c = base.part == "paper"    ? run_paper_case(base, o, registry)
             : base.part == "spread" ? run_spread_case(base, o, registry)
                                     : run_one(base, o, registry, run_case, "stepping_seconds");
    c["segments"] = n;
    print_row(c, columns);
    if (c.contains("error")) {
      std::fprintf(stderr, "cablenet bench: %s\n", c["error"].get<std::string>().c_str());
      if (!exit_code) exit_code = c.value("exit_code", 1);
    }
    cases.push_back(c);
  }
  return Json{{"file", base.file}, {"cases", cases}};
}

}  // namespace

int command_bench(const std::vector<std::string>& args, const ElementRegistry& registry) {
  bool help = false;
  const BenchOptions o = parse_options(args, &help);
  if (help) {
    std::fputs(kBenchHelp, stdout);
    return 0;
  }
  Json report{{"machine", machine_info()}};
  Json& m = report["machine"];
  std::printf("# cablenet bench, %s\n# machine: %s, %d cores, load average %.2f; build: %s; %s\n",
              m["date"].get<std::string>().c_str(), m["cpu"].get<std::string>().c_str(),
              m["cores"].get<int>(), m["load_average"][0].get<double>(),
              m["build"].get<std::string>().c_str(), m["cablenet"].get<std::string>().c_str());
  if (o.fork) {
    m["fork_baseline_rss_kb"] = fork_baseline_kb();
    std::printf("# peak MB: each case's own process (a forked child starts from %.1f MB)\n",
                m["fork_baseline_rss_kb"].get<double>() / 1024.0);
  }
  int exit_code = 0;
  if (o.paper) {
    const CaseSpec base{"paper", o.paper_file, 0, o.duration, -1, o.dt, o.paper_outputs, o.jacobian};
    report["paper"] = run_part("paper wave case, as a user runs it", base, o.paper_segments, kPaperColumns, o,
                               registry, exit_code);
  }
  if (o.single) {
    const CaseSpec base{"single", o.single_file, 0, -1, o.steps, o.dt, o.single_outputs, o.jacobian};
    Json part = run_part("single tow, steps after the steady start", base, o.single_segments, kSingleColumns,
                         o, registry, exit_code);
    part["slope"] = fit_slopes(part["cases"], o.fit_from);
    const Json& slope = part["slope"];
    if (!slope.empty())
      std::printf(
          "# fitted slope of log(cost per step) against log(unknowns), %ld..%ld segments: "
          "%.3f (wall), %.3f (CPU); 1 = linear\n",
          slope["segments_from"].get<long>(), slope["segments_to"].get<long>(), slope["wall"].get<double>(),
          slope["cpu"].get<double>());
    report["single"] = std::move(part);
  }
  if (o.spread) {
    const bool only_spread = !o.paper && !o.single;
    const double duration = o.spread_duration > 0 ? o.spread_duration : only_spread ? -1 : kShortSpread;
    const CaseSpec base{"spread", o.spread_file, 0, duration, -1, o.dt, true, o.jacobian};
    // One size (the file's, segments 0); other sizes are other files (callgrind_slope.sh --spread).
    Json part =
        run_part("seismic spread, as a user runs it", base, {0}, kSpreadColumns, o, registry, exit_code);
    report["spread"] = std::move(part);
  }
  if (!o.json_file.empty()) {
    std::ofstream out(o.json_file);
    if (!out) throw UsageError("cannot write " + o.json_file);
    out << report.dump(2) << '\n';
    std::printf("# figures written to %s\n", o.json_file.c_str());
  }
  return exit_code;
}

}  // namespace cablenet
