#pragma once
// Loading a topology file: parse, validate everything (collecting every problem),
// build the elements through the registry, wire ports, set up steady closures, and
// check that equations and unknowns balance. Format: docs/topology-format.md.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "core/params.hpp"
#include "core/registry.hpp"
#include "solver/simulation.hpp"

namespace cablenet {

struct OutputSettings {
  std::string directory;            ///< results folder
  double shape_interval = 10.0;     ///< [s] between cable-shape snapshots (0: start and end only)
  std::vector<double> shape_times;  ///< extra snapshot times [s]
  int history_every = 1;            ///< write every n-th step to the CSV histories
  /// [s] of simulated time between checkpoints (DIR/checkpoint.bin, `run --resume`); 0: none
  double checkpoint_interval = 60.0;
  /// [s] of wall time that must pass after a checkpoint before the next scheduled one is
  /// written (checkpoints guard against losing computing time; a fast run needs few); 0: all
  double checkpoint_wall_interval = 10.0;
};

struct RunSettings {
  double duration = 600.0;  ///< [s]
  double dt = 0.3;          ///< [s]
  SolverSettings solver;
  OutputSettings output;
  /// Steps of the run: the last one is shortened to end at `duration` (a duration within
  /// rounding of a whole number of steps takes that number).
  long steps() const { return static_cast<long>(std::ceil(duration / dt - 1e-9)); }
};

struct Topology {
  std::string file;  ///< path as given
  std::string name;
  Json source;              ///< the parsed file
  std::string source_text;  ///< its bytes (for the input hash)
  std::unique_ptr<Model> model;
  RunSettings settings;
};

/// The largest topology file read [bytes]: the shipped ones are about 2 kB.
inline constexpr std::uintmax_t kMaxTopologyBytes = 64ull << 20;

/// Loads and builds; throws InputError listing every problem (file, JSON pointer, expectation).
/// Only a regular file of at most kMaxTopologyBytes is read (a device, FIFO or folder is
/// refused before it is opened). `simulation_overrides` (the command line's --duration, --dt,
/// --alpha as {"duration": ..., ...}) replace the file's values before they are checked, so
/// they meet the file's rules (dt <= duration, the memory estimate).
Topology load_topology(const std::string& path, const ElementRegistry& registry,
                       const Json& simulation_overrides = Json::object());
/// Same, from text already in memory (`label` names it in messages).
Topology load_topology_text(const std::string& text, const std::string& label, const std::string& base_dir,
                            const ElementRegistry& registry,
                            const Json& simulation_overrides = Json::object());

/// "line L, column C" of a byte offset in text.
std::string line_and_column(const std::string& text, std::size_t byte);

}  // namespace cablenet
