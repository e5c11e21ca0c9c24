#pragma once
// The commands of the cablenet program as library functions (libcablenet_cli): a user's own
// main() calls them with a registry holding its own element types and keeps run, steady,
// --resume, checkpoints, validate and bench (docs/extending.md).
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace cablenet {

class ElementRegistry;

/// A command line the program cannot act on (exit code 1).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Polled before every step of a run: a nonzero value (a signal number) stops it cleanly
/// with a checkpoint, and the command returns 128 + that value.
using StopCheck = std::function<int()>;

/// `cablenet run ARGS` (`steady` with steady_only), `--resume` included: builds every element
/// through `registry`. An empty `stop` installs handlers for SIGINT, SIGTERM, SIGHUP and
/// SIGQUIT and stops on them; a given one is used instead (no handler is installed).
int command_run(const std::vector<std::string>& args, bool steady_only, const ElementRegistry& registry,
                StopCheck stop = {});
int command_validate(const std::vector<std::string>& args, const ElementRegistry& registry);
/// `cablenet schema`: the format's JSON Schema or key tables, plug-ins included (apps/schema_command.cpp).
int command_schema(const std::vector<std::string>& args, const ElementRegistry& registry);
/// `cablenet study STUDY.json` (docs/studies.md).
int command_study(const std::vector<std::string>& args, const ElementRegistry& registry);
int command_bench(const std::vector<std::string>& args, const ElementRegistry& registry);
/// `cablenet modes FILE`: the growing modes about the steady state and what the file's time
/// scheme does to them (apps/modes_command.cpp, docs/model.md section 8).
int command_modes(const std::vector<std::string>& args, const ElementRegistry& registry);
/// `cablenet plot RESULTS_DIR`: figures of a results folder (docs/outputs.md, "Figures").
int command_plot(const std::vector<std::string>& args);
/// `cablenet conformance FILE --type TYPE`: the conformance kit's checks of an element type
/// (apps/conformance_command.cpp); 0 all passed, 5 one failed.
int command_conformance(const std::vector<std::string>& args, const ElementRegistry& registry);

}  // namespace cablenet
