#include "study/study_runner.hpp"

#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "io/folder_lock.hpp"
#include "io/run_metadata.hpp"
#include "study/case_distributor.hpp"
#include "study/case_run.hpp"
#include "study/results_table.hpp"
#include "study/target_solve.hpp"
#include "topologies/loader/topology.hpp"

namespace cablenet {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

/// A JSON file's content; null when it is missing or not JSON.
Json read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return nullptr;
  std::stringstream text;
  text << in.rdbuf();
  Json j = Json::parse(text.str(), nullptr, false);
  return j.is_discarded() ? Json(nullptr) : j;
}

/// The summary of a completed run in `dir`, or null (no folder, an interrupted or failed run).
Json completed_summary(const fs::path& dir) {
  Json s = read_json(dir / "summary.json");
  return s.is_object() && s.value("completed", false) ? s : Json(nullptr);
}

/// The base topology's JSON; the loader's message (line, column) when it is not JSON.
Json read_base(const Study& study, const ElementRegistry& registry) {
  std::ifstream in(study.base, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  Json base = Json::parse(text.str(), nullptr, false);
  if (base.is_discarded()) load_topology(study.base, registry);  // throws
  return base;
}

/// g of the derived parameters' expressions: the base's gravity with the run settings applied,
/// else the loader's default (topologies/loader/builder.cpp). A bad value is the loader's to report.
double base_gravity(Json base, const Study& study) {
  apply_overrides(base, study.settings, study.base);
  const Json* g = base.contains("environment") && base["environment"].is_object() &&
                          base["environment"].contains("gravity")
                      ? &base["environment"]["gravity"]
                      : nullptr;
  return g && g->is_number() ? g->get<double>() : 9.81;
}

/// Every parameter's path resolves in the base topology (with the first case's other overrides):
/// a misspelt path is the study file's mistake, reported once before anything runs.
void check_paths(const Study& study, Json base, const std::vector<StudyCase>& cases) {
  if (cases.empty()) return;
  apply_overrides(base, cases[0].overrides, study.base + " (the base of " + study.file + ")");
}

/// One invocation of a study: its rows, which are done, and the pool that fills them.
class StudyRun {
 public:
  StudyRun(const Study& study, const ElementRegistry& registry, const StudyOptions& options)
      : study_(study),
        registry_(registry),
        options_(options),
        base_(read_base(study, registry)),
        cases_(study_cases(study, base_gravity(base_, study))) {}

  StudyReport run() {
    check_paths(study_, base_, cases_);
    std::optional<FolderLock> lock;
    // The leader's setup; another process runs nothing until begin() says it succeeded.
    std::exception_ptr setup_failure;
    try {
      if (leader()) {
        lock.emplace(options_.directory);  // one study per folder at a time (its other processes share it)
        fs::create_directories(case_root());
        write_file_atomically(fs::path(options_.directory) / kStudyPlanFile,
                              study_plan(study_).dump(2) + "\n");
      }
    } catch (...) {
      setup_failure = std::current_exception();
    }
    plan();
    if (options_.distributor)
      options_.distributor->begin(!setup_failure, to_run_.size(), [this](CaseRow row) {
        const std::size_t i = row.index;
        finished(i, std::move(row));
      });
    if (setup_failure) std::rethrow_exception(setup_failure);
    const unsigned jobs =
        std::max(1u, std::min<unsigned>(options_.jobs, static_cast<unsigned>(to_run_.size())));
    std::vector<std::thread> threads;
    for (unsigned w = 1; w < jobs; ++w) threads.emplace_back([this, w] { work(w); });
    work(0);
    for (std::thread& t : threads) t.join();
    if (options_.distributor) options_.distributor->end();
    if (output_failure_) std::rethrow_exception(output_failure_);
    if (!leader()) return StudyReport{ran_here_, progress_.failed, progress_.cached, seconds_since(start_)};
    // A case with the topology of an earlier one has its results.
    for (std::size_t i = 0; i < cases_.size(); ++i) {
      if (same_as_[i] == cases_.size()) continue;
      CaseRow row = rows_[same_as_[i]];
      row.index = i;
      row.values = cases_[i].values;
      row.worker = "same as case " + std::to_string(same_as_[i]);
      row.wall = 0.0;
      finished(i, std::move(row));
      if (output_failure_) std::rethrow_exception(output_failure_);
    }
    // Also when no case ran (every one failed to load, or the study is empty).
    write_results();
    return StudyReport{cases_.size(), progress_.failed, progress_.cached, seconds_since(start_)};
  }

 private:
  bool leader() const { return !options_.distributor || options_.distributor->leader(); }
  fs::path case_root() const { return fs::path(options_.directory) / "cases"; }
  static double seconds_since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  }
  void write_results() const {
    write_file_atomically(fs::path(options_.directory) / kStudyResultsFile,
                          results_csv(study_, rows_, done_));
  }

  /// Each case's key first: a case whose topology is refused is done (failed), and two cases
  /// with one topology share one folder and one run.
  void plan() {
    const std::size_t n = cases_.size();
    rows_.resize(n);
    done_.assign(n, false);
    same_as_.assign(n, n);
    std::map<std::string, std::size_t> first_with_key;
    for (std::size_t i = 0; i < n; ++i) {
      CaseRow& r = rows_[i];
      r.index = i;
      r.values = cases_[i].values;
      try {
        if (!cases_[i].error.empty()) throw InputError(cases_[i].error);
        r.key = case_key(load_topology(study_.base, registry_, Json::object(), cases_[i].overrides),
                         study_.steady_only, study_.target ? study_.target->spec : Json());
      } catch (const std::exception& e) {
        r.status = "failed";
        r.error = e.what();
        done_[i] = true;
        ++progress_.failed;
        continue;
      }
      const auto [it, fresh] = first_with_key.emplace(r.key, i);
      if (fresh)
        to_run_.push_back(i);
      else
        same_as_[i] = it->second;
    }
    progress_.total = n;
    progress_.done = progress_.failed;
  }

  /// Takes cases off the list until none is left.
  void work(unsigned worker) {
    for (std::size_t k; (k = take()) < to_run_.size();) {
      const std::size_t i = to_run_[k];
      CaseRow row = rows_[i];
      row.worker = options_.distributor ? options_.distributor->worker(worker) : std::to_string(worker);
      const Clock::time_point t0 = Clock::now();
      try {
        const fs::path dir = case_root() / row.key;
        Json summary = completed_summary(dir);
        const Json found = study_.target ? read_json(dir / kTargetFile) : Json();
        if (summary.is_null() || (study_.target && !found.is_object())) {
          std::vector<Override> overrides = cases_[i].overrides;
          if (study_.target) overrides.push_back({study_.target->path, solve(row, i)});
          // Built again here rather than kept from plan(): a study may hold a million cases.
          Topology t = load_topology(study_.base, registry_, Json::object(), overrides);
          summary = run_case(t, study_.steady_only, dir.string(),
                             options_.command + " (case " + std::to_string(i) + ")");
          if (study_.target)
            write_file_atomically(dir / kTargetFile, Json{{"path", study_.target->path},
                                                          {"value", row.target_value},
                                                          {"steady_solves", row.target_solves}}
                                                             .dump(2) +
                                                         "\n");
        } else {
          row.worker = "cached";  // done before: its folder's summary is read, nothing is built
          if (study_.target) {
            row.target_value = found.value("value", Json());
            row.target_solves = found.value("steady_solves", Json());
          }
        }
        row.quantities = case_quantities(study_, summary);
        row.status = "ok";
      } catch (const std::exception& e) {
        row.status = "failed";
        row.error = e.what();
      }
      row.wall = seconds_since(t0);
      finished(i, std::move(row));
    }
  }

  /// The next entry of to_run_: this process's own count, or the distributor's for all of them.
  std::size_t take() {
    if (next_ >= to_run_.size()) return to_run_.size();  // after a failed write
    return options_.distributor ? options_.distributor->next() : next_++;
  }

  /// The target's value for case i (its steady solves counted in the row); std::runtime_error
  /// with the root finder's reason when it found none.
  double solve(CaseRow& row, std::size_t i) {
    int solves = 0;
    const fs::path scratch = case_root() / (row.key + ".target");
    try {
      const RootResult r = solve_target(study_, registry_, cases_[i].overrides, scratch.string(), solves);
      row.target_solves = solves;
      if (!r.converged) throw std::runtime_error(r.reason);
      row.target_value = r.x;
      return r.x;
    } catch (...) {
      row.target_solves = solves;
      throw;
    }
  }

  /// Records a case's row and rewrites results.csv; after a failed write no case starts. Under
  /// a distributor, a process other than the leader sends the row to it instead.
  void finished(std::size_t i, CaseRow row) {
    if (!leader()) {
      options_.distributor->finished(row);
      const std::lock_guard<std::mutex> guard(mutex_);
      ++ran_here_;
      progress_.failed += row.status != "ok";
      progress_.cached += row.worker == "cached";
      return;
    }
    const std::lock_guard<std::mutex> guard(mutex_);
    rows_[i] = std::move(row);
    done_[i] = true;
    ++progress_.done;
    progress_.failed += rows_[i].status != "ok";
    progress_.cached += rows_[i].worker == "cached";
    progress_.wall = seconds_since(start_);
    try {
      write_results();
    } catch (...) {
      if (!output_failure_) output_failure_ = std::current_exception();
      next_ = to_run_.size();
    }
    if (options_.on_case) options_.on_case(progress_);
  }

  const Study& study_;
  const ElementRegistry& registry_;
  const StudyOptions& options_;
  const Json base_;  ///< the base topology's JSON
  const std::vector<StudyCase> cases_;
  const Clock::time_point start_ = Clock::now();
  std::vector<CaseRow> rows_;
  std::vector<bool> done_;
  std::vector<std::size_t> to_run_;   ///< the cases to run, the first of each key
  std::vector<std::size_t> same_as_;  ///< the earlier case of the same key; cases_.size(): none
  std::atomic<std::size_t> next_{0};  ///< the next entry of to_run_ to take
  std::mutex mutex_;                  ///< guards rows_, done_, progress_ and results.csv
  StudyProgress progress_;
  std::size_t ran_here_ = 0;  ///< the cases a process other than the leader ran
  std::exception_ptr output_failure_;
};

}  // namespace

StudyReport run_study(const Study& study, const ElementRegistry& registry, const StudyOptions& options) {
  return StudyRun(study, registry, options).run();
}

}  // namespace cablenet
