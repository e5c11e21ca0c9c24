#pragma once
// What a run is asked to do: how long, in which steps, with which solver settings, and what
// it writes. The loader reads them from the topology file's "simulation" and "output"
// sections (docs/topology-format.md); the run driver (run/run_driver.hpp), the results
// writer and the checkpoints use them.
#include <cmath>
#include <string>
#include <vector>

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

}  // namespace cablenet
