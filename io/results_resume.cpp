// ResultsWriter::checkpoint / resume: the results folder's share of a checkpoint
// (docs/outputs.md, "Checkpoints and --resume"). A resumed run cuts every file it appends
// to back to its length at the checkpoint and restores the accumulators the summary is
// computed from, so its files and summary are those of the uninterrupted run.
#include <filesystem>
#include <iomanip>

#include "core/diagnostics.hpp"
#include "io/results.hpp"

namespace cablenet {

namespace fs = std::filesystem;

namespace {

/// The files a writer appends to, relative to its folder, in a fixed order.
std::vector<std::string> appended_files(const Model& m) {
  std::vector<std::string> out;
  for (const auto& n : m.nodes) out.push_back("nodes/" + safe_file_name(n->id()) + ".csv");
  for (const auto& c : m.cables) out.push_back("cables/" + safe_file_name(c->id()) + ".csv");
  out.push_back("shapes.csv");
  out.push_back("solver.csv");
  return out;
}

std::ofstream open_append(const fs::path& p) {
  std::ofstream f(p, std::ios::app);
  if (!f) throw std::runtime_error("cannot append to " + p.string());
  f << std::setprecision(10);  // as ResultsWriter::begin() writes them
  return f;
}

}  // namespace

ResultsCheckpoint ResultsWriter::checkpoint() {
  flush_files();  // the file sizes below must include every recorded row
  ResultsCheckpoint c;
  c.steady = steady_;
  c.steady_state = steady_state_;
  c.steady_positions = steady_positions_;
  c.steps = steps_;
  c.next_shape = next_shape_;
  c.next_shape_time = next_shape_time_;
  c.shapes_written = shapes_written_;
  c.resumed_at = resumed_at_;
  for (const NodeTrack& n : nodes_) c.nodes.push_back({n.t, n.z, n.x, n.y, n.max_gap});
  for (const CableTrack& t : cables_) c.cables.push_back({t.t, t.t_start, t.t_end});
  for (const std::string& f : appended_files(*topology_->model))
    c.files.push_back({f, static_cast<std::uint64_t>(fs::file_size(fs::path(dir_) / f))});
  checkpoint_time_ = sim_->time();
  return c;
}

void ResultsWriter::resume(const ResultsCheckpoint& c) {
  const Model& m = *topology_->model;
  const std::vector<std::string> files = appended_files(m);
  if (c.nodes.size() != m.nodes.size() || c.cables.size() != m.cables.size() ||
      c.files.size() != files.size())
    throw InputError("the checkpoint records " + std::to_string(c.nodes.size()) + " nodes and " +
                     std::to_string(c.cables.size()) + " cables, the topology has " +
                     std::to_string(m.nodes.size()) + " and " + std::to_string(m.cables.size()));
  bool consistent = c.steady_state.size() == sim_->assembler().dofs().unknowns() &&
                    c.steady_positions.size() == m.nodes.size();
  for (const auto& n : c.nodes)
    consistent =
        consistent && n.z.size() == n.t.size() && n.x.size() == n.t.size() && n.y.size() == n.t.size();
  for (const auto& t : c.cables)
    consistent = consistent && t.t_start.size() == t.t.size() && t.t_end.size() == t.t.size();
  if (!consistent) throw InputError("the checkpoint's histories do not fit the topology");
  // Check every file before cutting any, so a refused resume changes nothing.
  for (std::size_t i = 0; i < files.size(); ++i) {
    const fs::path p = fs::path(dir_) / files[i];
    if (c.files[i].path != files[i])
      throw InputError("the checkpoint's file " + c.files[i].path + " should be " + files[i]);
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(p, ec);
    if (ec)
      throw InputError(p.string() + ": missing; a resumed run appends to the files of the interrupted one");
    if (size < c.files[i].bytes)
      throw InputError(p.string() + ": " + std::to_string(size) + " bytes, shorter than the " +
                       std::to_string(c.files[i].bytes) + " it had at the checkpoint");
  }
  for (std::size_t i = 0; i < files.size(); ++i) fs::resize_file(fs::path(dir_) / files[i], c.files[i].bytes);

  nodes_.clear();
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    NodeTrack tr;
    tr.csv = std::make_unique<std::ofstream>(open_append(fs::path(dir_) / files[i]));
    tr.t = c.nodes[i].t;
    tr.z = c.nodes[i].z;
    tr.x = c.nodes[i].x;
    tr.y = c.nodes[i].y;
    tr.max_gap = c.nodes[i].max_gap;
    nodes_.push_back(std::move(tr));
  }
  cables_.clear();
  for (std::size_t i = 0; i < m.cables.size(); ++i) {
    CableTrack tr;
    tr.csv = std::make_unique<std::ofstream>(open_append(fs::path(dir_) / files[m.nodes.size() + i]));
    tr.t = c.cables[i].t;
    tr.t_start = c.cables[i].t_start;
    tr.t_end = c.cables[i].t_end;
    cables_.push_back(std::move(tr));
  }
  shapes_ = open_append(fs::path(dir_) / "shapes.csv");
  solver_ = open_append(fs::path(dir_) / "solver.csv");

  steady_ = c.steady;
  steady_state_ = c.steady_state;
  steady_positions_ = c.steady_positions;
  steps_ = c.steps;
  next_shape_ = c.next_shape;
  next_shape_time_ = static_cast<std::size_t>(c.next_shape_time);
  shapes_written_ = c.shapes_written;
  resumed_at_ = c.resumed_at;
  resumed_at_.push_back(sim_->time());
  checkpoint_time_ = sim_->time();
}

}  // namespace cablenet
