// cablenet command line: run, steady, validate, schema, study, plot, modes, bench, conformance. Errors are
// caught here once and printed as one clear message; exit codes: 0 ok, 1 usage, 2 bad input, 3 solver
// failure, 4 output failed (a results file could not be written), 128+signal when interrupted.
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "core/build_info.hpp"
#include "core/diagnostics.hpp"
#include "core/out_of_memory.hpp"
#include "core/registry.hpp"
#include "io/folder_lock.hpp"
#include "io/output_error.hpp"

namespace {

const char* kUsage =
    "cablenet — simulation of underwater towed cable networks\n"
    "\n"
    "usage: cablenet <command> [options]\n"
    "\n"
    "commands:\n"
    "  run FILE.json       solve the steady state, step it in time, write results\n"
    "  steady FILE.json    solve only the steady state and write it\n"
    "  validate FILE.json  check a topology file and report every problem in it\n"
    "  schema              print the topology format's JSON Schema (or --markdown key tables), plug-ins "
    "included\n"
    "  study STUDY.json    run the cases of a parameter study on every core, into one results.csv\n"
    "  plot RESULTS_DIR    draw a results folder's shapes, bodies, tensions and Newton iterations\n"
    "  modes FILE.json     the growing modes about the steady state, and the dt that lets them grow\n"
    "  bench               time Newton iterations and steps of the single tow (Release build)\n"
    "  conformance FILE.json --type TYPE   check an element type (a plug-in's) as the built-ins are\n"
    "\n"
    "Run 'cablenet <command> --help' for a command's options. Topology format:\n"
    "docs/topology-format.md. Results: docs/outputs.md.\n";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 1 : 0;
  }
  if (args[0] == "--version") {
    std::printf("cablenet %s (%s)\n", cablenet::build_version(), cablenet::build_commit());
    return 0;
  }
  // Past a file-size limit (ulimit -f) write() then fails with EFBIG, which names the file
  // and stops the run cleanly (exit 4), instead of the signal killing the process mid-row.
  std::signal(SIGXFSZ, SIG_IGN);
  const std::string command = args[0];
  args.erase(args.begin());
  // The program knows the shipped element types; a main() of one's own may add more.
  const cablenet::ElementRegistry& registry = cablenet::builtin_registry();
  try {
    if (command == "run") return cablenet::command_run(args, false, registry);
    if (command == "steady") return cablenet::command_run(args, true, registry);
    if (command == "validate") return cablenet::command_validate(args, registry);
    if (command == "schema") return cablenet::command_schema(args, registry);
    if (command == "study") return cablenet::command_study(args, registry);
    if (command == "plot") return cablenet::command_plot(args);
    if (command == "modes") return cablenet::command_modes(args, registry);
    if (command == "bench") return cablenet::command_bench(args, registry);
    if (command == "conformance") return cablenet::command_conformance(args, registry);
    std::fprintf(stderr, "cablenet: unknown command '%s'\n\n%s", command.c_str(), kUsage);
    return 1;
  } catch (const cablenet::UsageError& e) {
    std::fprintf(stderr, "cablenet %s: %s\n(see 'cablenet %s --help')\n", command.c_str(), e.what(),
                 command.c_str());
    return 1;
  } catch (const cablenet::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const cablenet::SolverError& e) {
    std::fprintf(stderr, "cablenet: solver failure: %s\n", e.what());
    return 3;
  } catch (const cablenet::FolderBusy& e) {
    std::fprintf(stderr, "cablenet: results folder busy: %s\n", e.what());
    return 4;
  } catch (const cablenet::OutputError& e) {
    std::fprintf(stderr, "cablenet: output failed: %s\n", e.what());
    return 4;
  } catch (const std::filesystem::filesystem_error& e) {
    // A file-system call outside the results writer's checked ones: still an output failure,
    // in words, not the library's raw "filesystem error:" text.
    std::fprintf(stderr, "cablenet: output failed: %s\n",
                 cablenet::output_failure("use", e.path1().string(), e.code().value()).what());
    return 4;
  } catch (const std::bad_alloc& e) {
    // OutOfMemory names the step ("out of memory while building the Jacobian pattern ...") and,
    // in a run, what it left in the results folder.
    const auto* named = dynamic_cast<const cablenet::OutOfMemory*>(&e);
    std::fprintf(stderr,
                 "cablenet: %s (a memory or address-space limit, or a model too large for this machine); "
                 "see docs/reliability.md, \"Memory\"\n",
                 cablenet::OutOfMemory::text(e).c_str());
    if (named && !named->aftermath().empty())
      std::fprintf(stderr, "cablenet:%s\n", named->aftermath().c_str());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cablenet: error: %s\n", e.what());
    return 1;
  }
}
