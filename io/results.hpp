#pragma once
// The results folder of a run (docs/outputs.md): CSV histories flushed as the run goes
// (buffered in memory and written every half second of wall time or 64 KB, 4 KB per file
// when there are more than 16 files, at the first step, at checkpoints and at the end), cable shapes at
// chosen times, solver statistics, and summary.json written to a temporary file and renamed, so a reader
// never sees a half-written file.
#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/network.hpp"
#include "io/output_file.hpp"
#include "io/run_metadata.hpp"
#include "io/strain_watch.hpp"
#include "io/vtk_series.hpp"
#include "solver/simulation.hpp"
#include "topologies/loader/topology.hpp"

namespace cablenet {

/// What a ResultsWriter has accumulated up to a checkpoint (io/results_resume.cpp): the
/// summary's inputs and the length of every file it appends to.
struct ResultsCheckpoint {
  struct File {
    std::string path;         ///< relative to the results folder
    std::uint64_t bytes = 0;  ///< its length at the checkpoint
    std::uint64_t hash = 0;   ///< FNV-1a 64 of those bytes (--resume refuses a file changed in place)
  };
  RunIdentity run;  ///< the run the folder's files belong to
  SteadyReport steady;
  Eigen::VectorXd steady_state;
  std::vector<Eigen::Vector3d> steady_positions;
  long steps = 0;
  double next_shape = 0.0;
  std::uint64_t next_shape_time = 0;
  int shapes_written = 0;
  std::vector<double> resumed_at;                       ///< [s] checkpoint times earlier resumes started from
  std::vector<double> max_gaps;                         ///< [m] per node, the largest position gap so far
  std::vector<double> max_strains, strain_exceeded_at;  ///< per cable (io/strain_watch.hpp)
  /// The per-step samples the summary statistics are computed from are not in the checkpoint
  /// (they would make each checkpoint as long as the run so far) but appended, at each
  /// checkpoint, to the results folder's checkpoint-tracks.bin: this many samples, whose
  /// bytes hash (FNV-1a 64) to tracks_hash.
  std::uint64_t track_samples = 0;
  std::uint64_t tracks_hash = 0;
  std::vector<File> files;
  /// [s] of every VTK snapshot written (output.vtk; empty without): io/vtk_series.hpp.
  std::vector<double> vtk_times;
};

/// An id made safe as a file name (nodes/<id>.csv, cables/<id>.csv).
std::string safe_file_name(const std::string& id);

/// Half the peak-to-peak of a signal after removing its least-squares linear trend.
double detrended_half_range(const std::vector<double>& t, const std::vector<double>& v);

class ResultsWriter {
 public:
  ResultsWriter(const Topology& topology, Simulation& sim, std::string directory);
  ~ResultsWriter();
  /// Creates the folder and the CSV headers; records the steady state as t = t0. Starts a new
  /// run: a new run id, the hashes of the data files the topology read.
  void begin(const SteadyReport& steady);
  /// Records the state after an accepted step.
  void record_step(double dt);
  /// Writes summary.json (atomically). `completed` false for an interrupted run.
  void finish(bool completed, const std::string& stop_reason, double wall_seconds,
              const std::string& command_line);
  const std::string& directory() const { return dir_; }
  /// Where the run's warnings go (an implausible strain, io/strain_watch.hpp): stderr by
  /// default; empty for nowhere (summary.json lists them either way). A study's cases run on
  /// threads beside each other and keep them to their own summaries.
  void on_warning(std::function<void(const std::string&)> sink) { strain_.warn = std::move(sink); }
  const RunIdentity& run() const { return run_; }

  /// Flushes every file and returns what a resumed run needs (io/results_resume.cpp); the
  /// summary then names the checkpoint's time.
  ResultsCheckpoint checkpoint();
  /// Instead of begin(): cuts every file back to its length at the checkpoint, reopens it
  /// for appending and restores the accumulators. InputError, before any file is touched,
  /// when the folder's summary.json names another run, a data file changed since the run
  /// started, or a file is missing, shorter than it was, or its bytes up to the checkpoint's
  /// length are not those the checkpoint recorded.
  void resume(const ResultsCheckpoint& c);
  /// Wall time of the processes before a resume [s], added to the summary's.
  void set_earlier_wall_time(double seconds) { earlier_wall_ = seconds; }

  /// After an OutputError or an allocation that failed: stops writing and leaves the folder in
  /// a state a user can act on (docs/reliability.md, "Output failures"). With `on_disk` (the
  /// file lengths of the checkpoint.bin in the folder, taken at `on_disk_time`) every file is cut
  /// back to them, so `--resume` continues from there; no .tmp file is left; summary.json, if it
  /// can be written, says "completed": false with `stop_reason` ("output failed: ...", "out of
  /// memory while building ..."). Before begin() touched the folder, nothing is done. Returns a
  /// sentence for the user on what was left. Never throws.
  std::string abandon(const std::string& stop_reason, const std::vector<ResultsCheckpoint::File>* on_disk,
                      double on_disk_time, const std::string& command_line) noexcept;

 private:
  struct NodeTrack {
    OutputFile csv;
    std::string pending;  ///< rows not yet handed to csv (flush_files)
    std::vector<double> t, z, x, y;
    double max_gap = 0.0;
  };
  struct CableTrack {
    OutputFile csv;
    std::string pending;
    std::vector<double> t, t_start, t_end;
  };
  /// Hands every buffered row to its file (to the operating system).
  void flush_files();
  /// Closes every file, each close checked.
  void close_files();
  /// Removes what an earlier run left that this one would not overwrite (summary.json,
  /// checkpoint.bin): OutputError when it cannot, before any file is written; sets touched_
  /// once it has removed something.
  void clear_earlier_run();
  /// The Json head every summary starts with: version, input, command.
  Json summary_head(const std::string& command_line) const;
  /// Opens checkpoint-tracks.bin, empty or for appending (io/results_resume.cpp).
  void open_tracks(bool append);
  /// Removes an earlier run's checkpoint-tracks.bin; the first checkpoint creates it afresh.
  void discard_tracks();
  /// Appends the samples recorded since the last call to checkpoint-tracks.bin.
  void save_tracks();
  /// InputError when the folder's summary.json names a run other than `c`'s.
  void check_same_run(const ResultsCheckpoint& c) const;
  /// InputError when a file's first c.files[i].bytes bytes do not hash to c.files[i].hash.
  void check_file_prefixes(const ResultsCheckpoint& c) const;
  /// The checkpoint's share of checkpoint-tracks.bin, verified; InputError when it does not match.
  std::string read_tracks(const ResultsCheckpoint& c) const;
  /// Puts those samples back into the tracks and reopens the file for appending.
  void load_tracks(const ResultsCheckpoint& c, const std::string& bytes);
  /// flush_files() when the buffers hold 64 KB (4 KB per file beyond 16 files) or half a second
  /// of wall time passed.
  void flush_if_due();
  void write_histories(bool force);
  void reserve_tracks();
  void write_shapes(double t);
  std::vector<Eigen::Vector3d> reconstructed_positions() const;
  bool shape_due(double t) const;

  const Topology* topology_;
  Simulation* sim_;
  std::string dir_;
  RunIdentity run_;
  std::vector<NodeTrack> nodes_;
  std::vector<CableTrack> cables_;
  OutputFile shapes_, solver_;
  OutputFile tracks_file_;         ///< checkpoint-tracks.bin (binary)
  std::size_t tracks_saved_ = 0;   ///< samples already in it
  std::uint64_t tracks_hash_ = 0;  ///< FNV-1a 64 of its bytes
  std::string shapes_pending_, solver_pending_, line_;
  std::size_t pending_bytes_ = 0;  ///< in all the buffers
  std::chrono::steady_clock::time_point last_flush_{};
  SteadyReport steady_;
  Eigen::VectorXd steady_state_;
  std::vector<Eigen::Vector3d> steady_positions_;
  long steps_ = 0;
  double next_shape_ = 0.0;
  std::vector<double> shape_times_;
  std::size_t next_shape_time_ = 0;
  int shapes_written_ = 0;
  bool touched_ = false;           ///< begin() or resume() started changing the folder
  double checkpoint_time_ = -1.0;  ///< [s] of the last checkpoint; < 0: none
  std::vector<double> resumed_at_;
  double earlier_wall_ = 0.0;
  StrainWatch strain_;
  VtkSeries vtk_;  ///< the VTK snapshots, written beside shapes.csv when output.vtk is on
};

}  // namespace cablenet
