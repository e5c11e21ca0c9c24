#include "run/run_driver.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/build_info.hpp"
#include "core/diagnostics.hpp"
#include "core/out_of_memory.hpp"
#include "io/checkpoint.hpp"
#include "io/output_error.hpp"
#include "io/run_metadata.hpp"

namespace cablenet {

void check_resume_point(const RunSettings& rs, double time, long outer_step, double next_checkpoint) {
  const long n_steps = rs.steps();
  const double expected = std::min(static_cast<double>(outer_step) * rs.dt, rs.duration);
  // Accumulated rounding of outer_step additions of dt: far below 1e-9 of the duration.
  const double allowance = 1e-9 * std::max(1.0, rs.duration);
  const bool on_the_grid = std::isfinite(time) && outer_step >= 0 && outer_step <= n_steps &&
                           std::abs(time - expected) <= allowance;
  if (!on_the_grid)
    throw InputError("the checkpoint's time t = " + std::to_string(time) + " s after step " +
                     std::to_string(outer_step) + " is not one of this run's step times (dt " +
                     std::to_string(rs.dt) + " s, duration " + std::to_string(rs.duration) + " s)");
  const double interval = rs.output.checkpoint_interval;
  const double eps = 1e-9 * std::max(1.0, std::abs(time));
  if (interval > 0.0 && !(next_checkpoint > time - eps && next_checkpoint <= time + interval + eps))
    throw InputError("the checkpoint's next checkpoint time " + std::to_string(next_checkpoint) +
                     " s does not follow its time t = " + std::to_string(time) +
                     " s within output.checkpoint_interval");
}

RunDriver::RunDriver(const Topology& topo, Simulation& sim, ResultsWriter* writer, RunOptions options,
                     RunHooks hooks)
    : topo_(topo), sim_(sim), writer_(writer), options_(std::move(options)), hooks_(std::move(hooks)) {}

RunOutcome RunDriver::run(long first_step, double next_checkpoint, double on_disk) {
  begin(first_step, next_checkpoint, on_disk);
  return run_until(total_steps());
}

void RunDriver::begin(long first_step, double next_checkpoint, double on_disk) {
  next_step_ = first_step;
  next_checkpoint_ = next_checkpoint;
  checkpoint_time_ = on_disk;
  begun_ = false;
}

RunOutcome RunDriver::run_until(long last_step) {
  try {
    return run_steps(std::min(last_step, total_steps()));
  } catch (const OutputError& e) {
    // The first failed write stops the run: the folder is cut back to the checkpoint on
    // disk (resumable) or marked incomplete, and the run ends with exit 4.
    if (!writer_) throw;
    throw OutputError(e.what() + std::string(".") + abandon("output failed: " + std::string(e.what())));
  } catch (const std::bad_alloc& e) {
    // The same for an allocation that failed mid-run, which ends with exit 3 (apps/main.cpp).
    if (!writer_) throw;
    throw OutOfMemory::with_aftermath(e, abandon(OutOfMemory::text(e)));
  }
}

std::string RunDriver::abandon(const std::string& stop_reason) {
  const bool resumable = checkpoint_time_ >= 0.0 && !on_disk_files_.empty();
  return writer_->abandon(stop_reason, resumable ? &on_disk_files_ : nullptr, checkpoint_time_,
                          options_.command);
}

RunOutcome RunDriver::run_steps(long last_step) {
  const RunSettings& rs = topo_.settings;
  if (!begun_) {
    begun_ = true;
    checkpoint_if_due(next_step_);
  }
  for (; next_step_ < last_step; ++next_step_) {
    const long k = next_step_;
    if (const int sig = hooks_.stop_signal ? hooks_.stop_signal() : 0) {
      if (checkpoints_on()) checkpoint_now(k);
      if (writer_)
        writer_->finish(false, "interrupted by signal " + std::to_string(sig), wall(), options_.command);
      return RunOutcome{false, sig, checkpoint_time_};
    }
    const double step = rs.step_at(sim_.time());
    try {
      phase(RunPhase::kSolve, [&] { sim_.step(step); });
      // inside: a refused (non-finite) step still gets its summary
      if (writer_) phase(RunPhase::kRecord, [&] { writer_->record_step(step); });
    } catch (const SolverError& e) {
      if (!writer_) throw;
      writer_->finish(false, e.what(), wall(), options_.command);
      throw SolverError(std::string(e.what()) + " Results up to t = " + std::to_string(sim_.time()) +
                        " s are in " + writer_->directory());
    }
    checkpoint_if_due(k + 1);
    if (hooks_.after_step) hooks_.after_step(sim_.time());
  }
  if (next_step_ < total_steps()) return RunOutcome{false, 0, checkpoint_time_};  // paused
  if (writer_) phase(RunPhase::kFinish, [&] { writer_->finish(true, "", wall(), options_.command); });
  return RunOutcome{true, 0, checkpoint_time_};
}

void RunDriver::checkpoint_if_due(long outer_step) {
  const double interval = topo_.settings.output.checkpoint_interval;
  const double t = sim_.time();
  const double eps = 1e-9 * std::max(1.0, std::abs(t));
  if (!checkpoints_on() || t < next_checkpoint_ - eps) return;
  while (next_checkpoint_ <= t + eps) next_checkpoint_ += interval;
  // Scheduled checkpoints closer in wall time than checkpoint_wall_interval are skipped:
  // they would protect almost no computing time. Any checkpoint resumes exactly, so which
  // ones are written changes no result.
  const double since = std::chrono::duration<double>(Clock::now() - last_checkpoint_wall_).count();
  if (checkpoint_time_ >= 0.0 && since < topo_.settings.output.checkpoint_wall_interval) return;
  checkpoint_now(outer_step);
}

void RunDriver::checkpoint_now(long outer_step) {
  const double t = sim_.time();
  RunCheckpoint c;
  c.version = cablenet::build_version();
  c.commit = cablenet::build_commit();
  c.topology_file = std::filesystem::absolute(topo_.file).string();
  c.topology_label = topo_.file;
  c.topology_hash = fnv1a64_hex(topo_.source_text);
  c.overrides = overrides_json(topo_.overrides).dump();
  c.settings = checkpoint_settings(topo_.settings);
  c.command = options_.command;
  c.duration = topo_.settings.duration;
  c.dt = topo_.settings.dt;
  c.alpha = topo_.settings.solver.alpha;
  c.vtk = topo_.settings.output.vtk;
  c.outer_step = outer_step;
  c.next_checkpoint = next_checkpoint_;
  c.wall_seconds = options_.earlier_wall + wall();
  // The state vectors are copied; the factorisation's matrices are shared with the solver, and
  // the encoding is streamed into the file (docs/performance.md, "Memory at 30 000 segments").
  c.sim = building("a checkpoint (a copy of the solver state)", [&] { return sim_.save_checkpoint(); });
  c.results = writer_->checkpoint();
  write_checkpoint(std::filesystem::path(writer_->directory()) / kCheckpointFile, c);
  on_disk_files_ = std::move(c.results.files);
  checkpoint_time_ = t;
  last_checkpoint_wall_ = Clock::now();
}

}  // namespace cablenet
