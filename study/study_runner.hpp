#pragma once
// Running a study (docs/studies.md): every case on a pool of threads, each into its own results
// folder DIR/cases/<key>, results.csv rewritten atomically after every case (a crash leaves the
// previous whole file), failed cases recorded and the study going on, and cases whose key
// already has a completed folder taken from it instead of run again. Prints nothing: progress
// goes to a callback (apps/ prints it).
#include <functional>
#include <string>

#include "core/registry.hpp"
#include "study/study_file.hpp"

namespace cablenet {

class CaseDistributor;

struct StudyProgress {
  std::size_t done = 0, total = 0, failed = 0, cached = 0;
  double wall = 0.0;  ///< [s] since the study started
};

struct StudyOptions {
  std::string directory;                              ///< the study's folder (results.csv, cases/)
  unsigned jobs = 1;                                  ///< threads
  std::string command;                                ///< recorded in every case's summary.json
  std::function<void(const StudyProgress&)> on_case;  ///< after every case, on one thread at a time
  /// Several processes sharing the study (study/case_distributor.hpp); null: this one runs
  /// every case. Only its leader writes results.csv and calls on_case (for every process's cases).
  CaseDistributor* distributor = nullptr;
};

struct StudyReport {
  std::size_t cases = 0, failed = 0, cached = 0;
  double wall = 0.0;  ///< [s]
};

/// Runs the study. Under a distributor, the report of a process other than the leader counts
/// only its own cases. InputError (before any case runs) when a parameter's path does not resolve
/// in the base topology; OutputError when results.csv cannot be written.
StudyReport run_study(const Study& study, const ElementRegistry& registry, const StudyOptions& options);

/// results.csv's name in the study's folder.
inline constexpr const char* kStudyResultsFile = "results.csv";

}  // namespace cablenet
