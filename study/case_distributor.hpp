#pragma once
// Which cases of a study this process runs, when several processes share one study (docs/studies.md,
// "Across machines"). study_runner knows only this interface, so it and libcablenet stay free of
// MPI; the MPI implementation is its own library (study/mpi/), loaded by load_case_distributor()
// only when the program was started by mpirun with more than one rank.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "study/results_table.hpp"

namespace cablenet {

class CaseDistributor {
 public:
  virtual ~CaseDistributor() = default;
  /// The process that takes the folder's lock, writes results.csv and study.json, prints progress
  /// and draws the figures (rank 0).
  virtual bool leader() const = 0;
  /// results.csv's worker column for thread `thread` of this process ("RANK:THREAD").
  virtual std::string worker(unsigned thread) const = 0;
  /// Collective, once every process planned the same `count` cases to run: `ready` is whether
  /// this one could start (the leader: its lock). When one could not, none runs any: each that
  /// could throws std::runtime_error naming the first that could not, the others return to throw
  /// their own error. On the leader, `arrived` then receives every other process's finished rows
  /// (on a thread of the distributor's, one row at a time).
  virtual void begin(bool ready, std::size_t count, std::function<void(CaseRow)> arrived) = 0;
  /// The next entry of the list of cases to run, `count` when none is left; any thread.
  virtual std::size_t next() = 0;
  /// A row this process finished: sent to the leader (the leader keeps its own); any thread.
  virtual void finished(const CaseRow& row) = 0;
  /// After this process's threads are done; on the leader it returns once every row arrived.
  virtual void end() = 0;
  /// An error after begin(): prints `message` once and ends every process (they would otherwise
  /// wait for this one). Returns without doing anything before begin() or after end().
  virtual void abort_if_running(const std::string& message) = 0;
};

/// The MPI distributor when this process was started by mpirun (OpenMPI's OMPI_COMM_WORLD_SIZE)
/// with more than one rank; null otherwise. std::runtime_error naming what is missing when it is
/// such a launch but libcablenet_study_mpi cannot be loaded (a build without MPI): running the
/// whole study K times into one folder is never what was meant.
std::unique_ptr<CaseDistributor> load_case_distributor();

/// Points this process's stderr at /dev/null: a rank other than 0 prints nothing, since every
/// rank meets the same mistakes of a study file.
void silence_stderr();

/// The library's file name and its factory's symbol (study/mpi/mpi_case_distributor.cpp).
inline constexpr const char* kMpiDistributorLibrary = "libcablenet_study_mpi.so";
inline constexpr const char* kMpiDistributorFactory = "cablenet_study_mpi_distributor";

/// A row as JSON and back (numbers exact), to send it between processes.
Json row_to_json(const CaseRow& row);
CaseRow row_from_json(const Json& j);

}  // namespace cablenet
