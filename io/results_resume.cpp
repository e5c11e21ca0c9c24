// ResultsWriter::checkpoint / resume: the results folder's share of a checkpoint
// (docs/outputs.md, "Checkpoints and --resume"). A resumed run cuts every file it appends
// to back to its length at the checkpoint and restores the accumulators the summary is
// computed from, so its files and summary are those of the uninterrupted run.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/diagnostics.hpp"
#include "io/binary_codec.hpp"
#include "io/output_error.hpp"
#include "io/results.hpp"
#include "io/run_metadata.hpp"

namespace cablenet {

namespace fs = std::filesystem;

namespace {

constexpr const char* kTracksFile = "checkpoint-tracks.bin";

/// The files a writer appends to, relative to its folder, in a fixed order.
std::vector<std::string> appended_files(const Model& m) {
  std::vector<std::string> out;
  for (const auto& n : m.nodes) out.push_back("nodes/" + safe_file_name(n->id()) + ".csv");
  for (const auto& c : m.cables) out.push_back("cables/" + safe_file_name(c->id()) + ".csv");
  out.push_back("shapes.csv");
  out.push_back("solver.csv");
  out.push_back(kTracksFile);
  return out;
}

/// Doubles per sample in checkpoint-tracks.bin: t, x, y, z per node, t, T_start, T_end per cable.
std::size_t sample_doubles(const Model& m) { return 4 * m.nodes.size() + 3 * m.cables.size(); }

/// InputError when a checkpoint's next shape times cannot follow its time t. After the shapes
/// of time t were written the next is due within one interval of t; a damaged value outside
/// that would make record_step's catch-up loop run for ever (a next shape time of -1e300 does
/// not move when 0.6 s is added to it: found by tests/fuzz/resume_fuzz.cpp).
void check_shape_schedule(const ResultsCheckpoint& c, double t, double interval, std::size_t shape_times) {
  const double eps = 1e-9 * std::max(1.0, std::abs(t));
  const bool interval_fits = interval <= 0.0 || (std::isfinite(c.next_shape) && c.next_shape > t - eps &&
                                                 c.next_shape <= t + interval + eps);
  if (!interval_fits || c.next_shape_time > shape_times || c.shapes_written < 0 || c.steps < 0)
    throw InputError("the checkpoint's shape schedule (next shapes at t = " + std::to_string(c.next_shape) +
                     " s) does not fit its time t = " + std::to_string(t) + " s and output.shape_interval");
}

}  // namespace

void ResultsWriter::open_tracks(bool append) {
  const fs::path p = fs::path(dir_) / kTracksFile;
  tracks_file_ = OutputFile(p.string(), append ? OutputFile::Mode::kAppend : OutputFile::Mode::kTruncate);
  if (!append) {
    tracks_saved_ = 0;
    tracks_hash_ = kFnv1a64Offset;
  }
}

void ResultsWriter::discard_tracks() {
  tracks_file_ = OutputFile();
  const fs::path p = fs::path(dir_) / kTracksFile;
  std::error_code ec;
  fs::remove(p, ec);
  if (ec) throw output_failure("remove the earlier run's", p.string(), ec.value());
  tracks_saved_ = 0;
  tracks_hash_ = kFnv1a64Offset;
}

void ResultsWriter::save_tracks() {
  if (!tracks_file_.is_open()) open_tracks(false);
  const std::size_t samples =
      nodes_.empty() ? (cables_.empty() ? 0 : cables_[0].t.size()) : nodes_[0].t.size();
  // Streamed in the encoder's blocks: collected whole, the samples since the last checkpoint
  // were a second copy of them in memory (56 MB at the seismic spread's checkpoint 10 s of wall
  // time after the start, its peak), and the faster the run, the more of them there are.
  std::uint64_t hash = tracks_hash_;
  binary::Encoder e([&](std::string_view block) {
    tracks_file_.write(block);
    hash = fnv1a64(block, hash);
  });
  for (std::size_t k = tracks_saved_; k < samples; ++k) {
    for (const NodeTrack& n : nodes_)
      for (double v : {n.t[k], n.x[k], n.y[k], n.z[k]}) e.put(v);
    for (const CableTrack& c : cables_)
      for (double v : {c.t[k], c.t_start[k], c.t_end[k]}) e.put(v);
  }
  e.flush();
  // Only once every block is written: a failed write leaves the record at the last checkpoint.
  tracks_hash_ = hash;
  tracks_saved_ = samples;
}

std::string ResultsWriter::read_tracks(const ResultsCheckpoint& c) const {
  const fs::path p = fs::path(dir_) / kTracksFile;
  const std::size_t length = c.track_samples * sample_doubles(*topology_->model) * sizeof(double);
  std::ifstream in(p, std::ios::binary);
  std::string bytes(length, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(length));
  if (!in || fnv1a64(bytes) != c.tracks_hash)
    throw InputError(p.string() + ": does not hold the " + std::to_string(c.track_samples) +
                     " samples the checkpoint recorded (damaged, or written by another run)");
  return bytes;
}

void ResultsWriter::load_tracks(const ResultsCheckpoint& c, const std::string& bytes) {
  binary::Decoder d(bytes, 0, bytes.size());  // read_tracks checked the length
  for (std::uint64_t k = 0; k < c.track_samples; ++k) {
    for (NodeTrack& n : nodes_)
      for (std::vector<double>* v : {&n.t, &n.x, &n.y, &n.z}) v->push_back(d.f64());
    for (CableTrack& t : cables_)
      for (std::vector<double>* v : {&t.t, &t.t_start, &t.t_end}) v->push_back(d.f64());
  }
  tracks_saved_ = c.track_samples;
  tracks_hash_ = c.tracks_hash;
  open_tracks(true);
  tracks_file_.continue_hash(c.tracks_hash);
}

ResultsCheckpoint ResultsWriter::checkpoint() {
  flush_files();  // the file sizes below must include every recorded row
  save_tracks();
  ResultsCheckpoint c;
  c.steady = steady_;
  c.steady_state = steady_state_;
  c.steady_positions = steady_positions_;
  c.steps = steps_;
  c.next_shape = next_shape_;
  c.next_shape_time = next_shape_time_;
  c.shapes_written = shapes_written_;
  c.resumed_at = resumed_at_;
  for (const NodeTrack& n : nodes_) c.max_gaps.push_back(n.max_gap);
  c.max_strains = strain_.max_strain;
  c.strain_exceeded_at = strain_.first_exceeded;
  c.track_samples = tracks_saved_;
  c.tracks_hash = tracks_hash_;
  c.vtk_times = vtk_.times();
  // The lengths the writer itself wrote (each write checked), not what the folder says.
  for (const NodeTrack& n : nodes_) c.files.push_back({"", n.csv.size(), n.csv.hash()});
  for (const CableTrack& t : cables_) c.files.push_back({"", t.csv.size(), t.csv.hash()});
  for (const OutputFile* f : {&shapes_, &solver_, &tracks_file_})
    c.files.push_back({"", f->size(), f->hash()});
  c.run = run_;
  const std::vector<std::string> names = appended_files(*topology_->model);
  for (std::size_t i = 0; i < names.size(); ++i) c.files[i].path = names[i];
  checkpoint_time_ = sim_->time();
  return c;
}

void ResultsWriter::check_same_run(const ResultsCheckpoint& c) const {
  // summary.json is written when a run stops (completed, interrupted or failed); a run killed
  // outright has none, and then the files' hashes below tell a foreign checkpoint.
  const fs::path summary = fs::path(dir_) / "summary.json";
  std::ifstream in(summary);
  if (!in) return;
  const Json s = Json::parse(in, nullptr, false);
  if (!s.is_object() || !s.contains("run_id") || !s["run_id"].is_string()) return;
  const std::string folder_run = s["run_id"].get<std::string>();
  if (folder_run != c.run.run_id)
    throw InputError("it belongs to run " + c.run.run_id + ", the results in " + dir_ + " to run " +
                     folder_run + " (" + summary.string() +
                     "): a checkpoint of another run (copied from another results folder?) would append "
                     "that run's rows to these files");
}

void ResultsWriter::check_file_prefixes(const ResultsCheckpoint& c) const {
  std::string buf(1 << 16, '\0');
  // The last file, checkpoint-tracks.bin, is verified as it is read (read_tracks).
  for (std::size_t i = 0; i + 1 < c.files.size(); ++i) {
    const ResultsCheckpoint::File& f = c.files[i];
    const fs::path p = fs::path(dir_) / f.path;
    std::ifstream in(p, std::ios::binary);
    std::uint64_t state = kFnv1a64Offset, left = f.bytes;
    while (in && left > 0) {
      const auto chunk = static_cast<std::streamsize>(std::min<std::uint64_t>(left, buf.size()));
      in.read(buf.data(), chunk);
      state = fnv1a64(std::string_view(buf.data(), static_cast<std::size_t>(in.gcount())), state);
      left -= static_cast<std::uint64_t>(in.gcount());
    }
    if (left == 0 && state == f.hash) continue;
    throw InputError(p.string() + ": its first " + std::to_string(f.bytes) +
                     " bytes are not those the checkpoint recorded (FNV-1a 64 " + hex64(state) +
                     ", recorded " + hex64(f.hash) +
                     "): the file was changed after the checkpoint, or the checkpoint belongs "
                     "to another run (run " +
                     c.run.run_id + ")");
  }
}

void ResultsWriter::resume(const ResultsCheckpoint& c) {
  const Model& m = *topology_->model;
  const std::vector<std::string> files = appended_files(m);
  if (c.max_gaps.size() != m.nodes.size() || c.files.size() != files.size() ||
      c.max_strains.size() != m.cables.size() || c.strain_exceeded_at.size() != m.cables.size())
    throw InputError("the checkpoint records " + std::to_string(c.max_gaps.size()) + " nodes and " +
                     std::to_string(c.files.size()) + " result files, the topology has " +
                     std::to_string(m.nodes.size()) + " and " + std::to_string(files.size()));
  const bool consistent =
      c.steady_state.size() == sim_->assembler().dofs().unknowns() &&
      c.steady_positions.size() == m.nodes.size() &&
      c.files.back().bytes == c.track_samples * sample_doubles(m) * sizeof(double) &&
      c.vtk_times.size() ==
          (topology_->settings.output.vtk ? static_cast<std::size_t>(c.shapes_written) : 0u);
  if (!consistent) throw InputError("the checkpoint's histories do not fit the topology");
  check_shape_schedule(c, sim_->time(), topology_->settings.output.shape_interval, shape_times_.size());
  check_same_run(c);
  check_data_files_unchanged(c.run, m.data_files, dir_);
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
  check_file_prefixes(c);
  vtk_.check_resumable(c.vtk_times);
  const std::string tracks = read_tracks(c);
  // The histories' memory first: a resume that cannot have it leaves the folder as it was.
  nodes_.clear();
  nodes_.resize(m.nodes.size());
  cables_.clear();
  cables_.resize(m.cables.size());
  reserve_tracks();
  touched_ = true;
  for (std::size_t i = 0; i < files.size(); ++i)
    resize_output((fs::path(dir_) / files[i]).string(), c.files[i].bytes);
  // The snapshots written after the checkpoint go, as the rows after it do.
  if (topology_->settings.output.vtk) vtk_.resume(c.vtk_times);

  auto open_append = [&](std::size_t i) {
    OutputFile f((fs::path(dir_) / files[i]).string(), OutputFile::Mode::kAppend);
    f.continue_hash(c.files[i].hash);  // check_file_prefixes verified it
    return f;
  };
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    nodes_[i].csv = open_append(i);
    nodes_[i].max_gap = c.max_gaps[i];
  }
  for (std::size_t i = 0; i < m.cables.size(); ++i) cables_[i].csv = open_append(m.nodes.size() + i);
  load_tracks(c, tracks);
  shapes_ = open_append(files.size() - 3);
  solver_ = open_append(files.size() - 2);
  run_ = c.run;

  steady_ = c.steady;
  steady_state_ = c.steady_state;
  steady_positions_ = c.steady_positions;
  steps_ = c.steps;
  next_shape_ = c.next_shape;
  next_shape_time_ = static_cast<std::size_t>(c.next_shape_time);
  shapes_written_ = c.shapes_written;
  resumed_at_ = c.resumed_at;
  resumed_at_.push_back(sim_->time());
  strain_.max_strain = c.max_strains;
  strain_.first_exceeded = c.strain_exceeded_at;
  checkpoint_time_ = sim_->time();
}

}  // namespace cablenet
