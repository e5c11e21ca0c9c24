#pragma once
// The results folder of a run (docs/outputs.md): CSV histories flushed as the run goes,
// cable shapes at chosen times, solver statistics, and summary.json written to a
// temporary file and renamed, so a reader never sees a half-written file.
#include <Eigen/Core>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "core/network.hpp"
#include "solver/simulation.hpp"
#include "topologies/loader/topology.hpp"

namespace cablenet {

/// Half the peak-to-peak of a signal after removing its least-squares linear trend.
double detrended_half_range(const std::vector<double>& t, const std::vector<double>& v);

class ResultsWriter {
 public:
  ResultsWriter(const Topology& topology, Simulation& sim, std::string directory);
  ~ResultsWriter();
  /// Creates the folder and the CSV headers; records the steady state as t = t0.
  void begin(const SteadyReport& steady);
  /// Records the state after an accepted step.
  void record_step(double dt);
  /// Writes summary.json (atomically). `completed` false for an interrupted run.
  void finish(bool completed, const std::string& stop_reason, double wall_seconds,
              const std::string& command_line);
  const std::string& directory() const { return dir_; }

 private:
  struct NodeTrack {
    std::unique_ptr<std::ofstream> csv;
    std::vector<double> t, z, x, y;
    double max_gap = 0.0;
  };
  struct CableTrack {
    std::unique_ptr<std::ofstream> csv;
    std::vector<double> t, t_start, t_end;
  };
  void write_histories(bool force);
  void write_shapes(double t);
  std::vector<Eigen::Vector3d> reconstructed_positions() const;
  bool shape_due(double t) const;

  const Topology* topology_;
  Simulation* sim_;
  std::string dir_;
  SpanningForest forest_;
  std::vector<NodeTrack> nodes_;
  std::vector<CableTrack> cables_;
  std::ofstream shapes_, solver_;
  SteadyReport steady_;
  Eigen::VectorXd steady_state_;
  std::vector<Eigen::Vector3d> steady_positions_;
  long steps_ = 0;
  double next_shape_ = 0.0;
  std::vector<double> shape_times_;
  std::size_t next_shape_time_ = 0;
  int shapes_written_ = 0;
};

}  // namespace cablenet
