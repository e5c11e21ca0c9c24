#include "io/results.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "core/build_info.hpp"
#include "core/diagnostics.hpp"
#include "core/out_of_memory.hpp"
#include "elements/prescribed/prescribed_node.hpp"
#include "io/format_number.hpp"
#include "io/harmonic_fit.hpp"
#include "io/output_error.hpp"
#include "io/run_metadata.hpp"
#include "io/vtk_snapshot.hpp"
#include "io/wave_resolution.hpp"
#include "solver/steady_start.hpp"

namespace cablenet {

namespace fs = std::filesystem;

double detrended_half_range(const std::vector<double>& t, const std::vector<double>& v) {
  const std::size_t n = t.size();
  if (n < 2) return 0.0;
  double st = 0, sv = 0, stt = 0, stv = 0;
  for (std::size_t i = 0; i < n; ++i) {
    st += t[i];
    sv += v[i];
    stt += t[i] * t[i];
    stv += t[i] * v[i];
  }
  const double den = n * stt - st * st;
  const double slope = den != 0.0 ? (n * stv - st * sv) / den : 0.0;
  const double icpt = (sv - slope * st) / n;
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = v[i] - (icpt + slope * t[i]);
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  return 0.5 * (hi - lo);
}

namespace {

std::string safe_name(const std::string& id) {
  std::string s;
  for (char c : id)
    s += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  return s;
}

/// Buffered output is handed to the files when it passes this size or this age, so a run
/// makes a few write calls a second instead of several per step (docs/outputs.md).
constexpr std::size_t kFlushBytes = 64 * 1024;
constexpr double kFlushSeconds = 0.5;
/// A flush makes one write call per file, and a write costs the kernel about 1 us however short
/// it is (the file's lock, its time stamps, the page cache). With 64 KB shared by all the files, a
/// model with many of them flushed every other step in writes of a hundred bytes or so (the
/// seismic spread at 12 streamers: 548 files, 274 writes per step, the writer's cost per unknown
/// growing 16 -> 29 ns from 1 to 12 streamers); the size therefore grows with the number of
/// files, so that a write carries this much on average (docs/performance.md, "Step cost against
/// the number of streamers").
constexpr std::size_t kFlushBytesPerFile = 4 * 1024;

/// The buffered size at which flush_if_due hands the rows of `files` files to them.
std::size_t flush_bytes(std::size_t files) { return std::max(kFlushBytes, kFlushBytesPerFile * files); }

/// Appends ",v" (first: "v"). format_g10 gives the same text as the stream's
/// setprecision(10) general format (= to_chars(general, 10)), byte for byte, in about a sixth of
/// to_chars' instructions (the histories are written every step; io/format_number.hpp).
void put(std::string& out, double v, const char* what, bool first = false) {
  if (!std::isfinite(v))
    throw SolverError(std::string("a non-finite value reached the output (") + what + ")");
  char buf[kFormatG10Buffer + 1];
  buf[0] = ',';
  char* end = format_g10(buf + 1, v);
  out.append(first ? buf + 1 : buf, end);
}

void put_int(std::string& out, long v) {
  char buf[24];
  buf[0] = ',';
  const auto end = std::to_chars(buf + 1, buf + sizeof buf, v).ptr;
  out.append(buf, end);
}

/// Hands `pending` to `f` (then empty); OutputError when the write fails.
void drain(std::string& pending, OutputFile& f) {
  if (!pending.empty() && f.is_open()) f.write(pending);
  pending.clear();
}

/// What in the current state would put a non-finite number into the outputs ("" when
/// nothing would): checked before any byte of a step is written, so that a step is written
/// whole or not at all (docs/reliability.md, "Solver faults"). Shapes, tensions and position
/// gaps are functions of the solver state and the node positions checked here.
std::string non_finite_output(const Model& m, const Simulation& sim, double dt) {
  if (!std::isfinite(dt)) return "time step";
  if (!std::isfinite(sim.time())) return "time";
  if (!std::isfinite(sim.last_residual())) return "scaled residual";
  if (!sim.state().allFinite()) return "solver state";
  const StateView state = sim.view();
  std::vector<double> extra;
  for (const auto& n : m.nodes) {
    if (!n->position().allFinite()) return "position of node '" + n->id() + "'";
    if (!n->velocity(state).allFinite()) return "velocity of node '" + n->id() + "'";
    extra.clear();
    n->extra_values(state, extra);
    for (double e : extra)
      if (!std::isfinite(e)) return "state of node '" + n->id() + "'";
  }
  return "";
}

/// A new CSV holding its header line.
OutputFile open_csv(const fs::path& p, const std::string& header) {
  OutputFile f(p.string(), OutputFile::Mode::kTruncate);
  f.write(header);
  return f;
}

Json stats(const std::vector<double>& v) {
  if (v.empty()) return Json::object();
  double lo = v.front(), hi = v.front(), sum = 0;
  for (double x : v) {
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    sum += x;
  }
  return Json{{"min", lo}, {"mean", sum / v.size()}, {"max", hi}};
}

Json vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

}  // namespace

std::string safe_file_name(const std::string& id) { return safe_name(id); }

ResultsWriter::ResultsWriter(const Topology& topology, Simulation& sim, std::string directory)
    : topology_(&topology), sim_(&sim), dir_(std::move(directory)), vtk_(dir_) {
  shape_times_ = topology.settings.output.shape_times;
  std::sort(shape_times_.begin(), shape_times_.end());
}

ResultsWriter::~ResultsWriter() {
  try {
    flush_files();  // e.g. an exception that skipped finish(): keep the rows recorded so far
  } catch (...) {
  }
}

void ResultsWriter::flush_files() {
  for (auto& n : nodes_) drain(n.pending, n.csv);
  for (auto& c : cables_) drain(c.pending, c.csv);
  drain(shapes_pending_, shapes_);
  drain(solver_pending_, solver_);
  pending_bytes_ = 0;
  last_flush_ = std::chrono::steady_clock::now();
}

void ResultsWriter::flush_if_due() {
  // The first step is written at once (a reader, e.g. tests/cli/interrupt_test.cpp, waits
  // for the first rows), later ones when the buffers are large or half a second old.
  // Every node and cable has its CSV, and shapes.csv and solver.csv come with them.
  if (steps_ <= 1 || pending_bytes_ >= flush_bytes(nodes_.size() + cables_.size() + 2) ||
      std::chrono::duration<double>(std::chrono::steady_clock::now() - last_flush_).count() >= kFlushSeconds)
    flush_files();
}

std::vector<Eigen::Vector3d> ResultsWriter::reconstructed_positions() const {
  // Position of each node's parent-link attachment reconstructed from its root along
  // the cables (model.md M5), to compare with the node's time-integrated position.
  const Model& m = *topology_->model;
  std::vector<Eigen::Vector3d> rec(m.nodes.size());
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> tensions;
  const StateView state = sim_->view();
  auto offset_of_port = [&](int node, int port) {
    const NodeElement* n = m.nodes[node].get();
    return Eigen::Vector3d(n->port_position(port) - n->port_position(own_port(m, node)));
  };
  walk_forest(
      m, [&](int i) { rec[i] = m.nodes[i]->port_position(0); },
      [&](const ForestEdge& e) {
        const Eigen::Vector3d parent_port = rec[e.parent] + offset_of_port(e.parent, e.parent_port);
        e.link->cable->shape(state, Eigen::Vector3d::Zero(), positions, tensions);
        rec[e.node] = e.node_at_end ? Eigen::Vector3d(parent_port + positions.back())
                                    : Eigen::Vector3d(parent_port - positions.back());
      });
  return rec;
}

void ResultsWriter::begin(const SteadyReport& steady) {
  run_ = new_run_identity(*topology_);
  steady_ = steady;
  steady_state_ = sim_->state();
  const Model& m = *topology_->model;
  if (const Json waves = wave_resolution_warning(m.env.waves, topology_->settings.dt);
      !waves.is_null() && strain_.warn)
    strain_.warn(describe_wave_resolution(waves));
  // The memory the whole run's histories need is taken before any file is touched: when it is
  // not there, the folder stays as it was (no header-only CSVs beside an earlier run's summary).
  nodes_.resize(m.nodes.size());
  cables_.resize(m.cables.size());
  reserve_tracks();
  create_results_folder(dir_);  // made already by the folder lock (apps/commands.cpp)
  clear_earlier_run();          // the first change to the folder: touched_ from then on
  touched_ = true;
  create_results_folder(fs::path(dir_) / "nodes");
  create_results_folder(fs::path(dir_) / "cables");
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    std::string header = "t [s],x [m],y [m],z [m],vx [m/s],vy [m/s],vz [m/s]";
    for (const auto& c : m.nodes[i]->extra_columns()) header += ',' + c;
    header += ",position_gap [m]\n";
    nodes_[i].csv = open_csv(fs::path(dir_) / "nodes" / (safe_name(m.nodes[i]->id()) + ".csv"), header);
  }
  for (std::size_t c = 0; c < m.cables.size(); ++c)
    cables_[c].csv = open_csv(fs::path(dir_) / "cables" / (safe_name(m.cables[c]->id()) + ".csv"),
                              "t [s],tension_start [N],tension_end [N]\n");
  shapes_ =
      open_csv(fs::path(dir_) / "shapes.csv", "t [s],cable,mesh_node,s [m],x [m],y [m],z [m],tension [N]\n");
  solver_ = open_csv(fs::path(dir_) / "solver.csv", "t [s],dt [s],newton_iterations,scaled_residual\n");
  discard_tracks();
  steady_positions_.clear();
  for (const auto& n : m.nodes) steady_positions_.push_back(n->position());
  write_histories(true);
  strain_.reset(m.cables.size());
  strain_.check(m, sim_->view(), sim_->time());  // the steady state
  write_shapes(sim_->time());
  next_shape_ = sim_->time() + topology_->settings.output.shape_interval;
  flush_files();
}

void ResultsWriter::reserve_tracks() {
  // One sample per step and the one at t = 0: reserved once, so that the tracks neither
  // copy themselves as they grow nor hold twice the memory they need.
  const auto samples = static_cast<std::size_t>(topology_->settings.steps()) + 1;
  building("the results writer's per-step histories (the summary's samples)", [&] {
    for (NodeTrack& n : nodes_)
      for (std::vector<double>* v : {&n.t, &n.x, &n.y, &n.z}) v->reserve(samples);
    for (CableTrack& c : cables_)
      for (std::vector<double>* v : {&c.t, &c.t_start, &c.t_end}) v->reserve(samples);
  });
}

bool ResultsWriter::shape_due(double t) const {
  const double eps = 1e-9 * std::max(1.0, std::abs(t));
  const double interval = topology_->settings.output.shape_interval;
  if (interval > 0 && t >= next_shape_ - eps) return true;
  return next_shape_time_ < shape_times_.size() && t >= shape_times_[next_shape_time_] - eps;
}

void ResultsWriter::record_step(double dt) {
  // No NaN or Inf in any output: a step that would write one is not written at all, and the
  // run stops as a solver failure (exit 3) with the files ending at the last good step.
  if (const std::string bad = non_finite_output(*topology_->model, *sim_, dt); !bad.empty()) {
    std::ostringstream m;
    m << "the step to t = " << sim_->time() << " s gave a non-finite " << bad
      << "; it is not written, and the results end at the previous step";
    throw SolverError(m.str());
  }
  ++steps_;
  const double t = sim_->time();
  line_.clear();
  put(line_, t, "time", true);
  put(line_, dt, "dt");
  put_int(line_, sim_->last_iterations());
  put(line_, sim_->last_residual(), "residual");
  line_ += '\n';
  solver_pending_ += line_;
  pending_bytes_ += line_.size();
  write_histories(false);
  strain_.check(*topology_->model, sim_->view(), t);
  if (shape_due(t)) {
    write_shapes(t);
    const double interval = topology_->settings.output.shape_interval;
    while (interval > 0 && next_shape_ <= t + 1e-9 * std::max(1.0, t)) next_shape_ += interval;
    while (next_shape_time_ < shape_times_.size() &&
           shape_times_[next_shape_time_] <= t + 1e-9 * std::max(1.0, t))
      ++next_shape_time_;
  }
  flush_if_due();
}

void ResultsWriter::write_histories(bool force) {
  const Model& m = *topology_->model;
  const double t = sim_->time();
  const StateView state = sim_->view();
  const bool write = force || steps_ % topology_->settings.output.history_every == 0;
  const std::vector<Eigen::Vector3d> rec = reconstructed_positions();
  std::vector<double> extra;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    const NodeElement& n = *m.nodes[i];
    NodeTrack& tr = nodes_[i];
    const Eigen::Vector3d p = n.position();
    const double gap = (n.port_position(own_port(m, static_cast<int>(i))) - rec[i]).norm();
    tr.max_gap = std::max(tr.max_gap, gap);
    tr.t.push_back(t);
    tr.x.push_back(p.x());
    tr.y.push_back(p.y());
    tr.z.push_back(p.z());
    if (!write) continue;
    const Eigen::Vector3d v = n.velocity(state);
    std::string& o = line_;
    o.clear();
    put(o, t, "time", true);
    for (int k = 0; k < 3; ++k) put(o, p[k], "position");
    for (int k = 0; k < 3; ++k) put(o, v[k], "velocity");
    extra.clear();
    n.extra_values(state, extra);
    for (double e : extra) put(o, e, "body state");
    put(o, gap, "position gap");
    o += '\n';
    tr.pending += o;
    pending_bytes_ += o.size();
  }
  for (std::size_t c = 0; c < m.cables.size(); ++c) {
    const CableBase& cable = *m.cables[c];
    const double t0 = state.cur(cable.port(CableEnd::kStart).node)[kTension];
    const double t1 = state.cur(cable.port(CableEnd::kEnd).node)[kTension];
    CableTrack& tr = cables_[c];
    tr.t.push_back(t);
    tr.t_start.push_back(t0);
    tr.t_end.push_back(t1);
    if (!write) continue;
    line_.clear();
    put(line_, t, "time", true);
    put(line_, t0, "tension");
    put(line_, t1, "tension");
    line_ += '\n';
    tr.pending += line_;
    pending_bytes_ += line_.size();
  }
}

void ResultsWriter::write_shapes(double t) {
  const Model& m = *topology_->model;
  std::vector<CableShape> shapes(m.links.size());
  for (std::size_t i = 0; i < m.links.size(); ++i) {
    const CableLink& link = m.links[i];
    shapes[i].cable = link.cable;
    link.cable->shape(sim_->view(), link.start->port_position(link.start_port), shapes[i].positions,
                      shapes[i].tensions);
  }
  for (const CableShape& shape : shapes) {
    const std::vector<double>& seg = shape.cable->segment_lengths();
    double s = 0.0;
    for (std::size_t j = 0; j < shape.positions.size(); ++j) {
      if (j > 0) s += seg[j - 1];
      line_.clear();
      put(line_, t, "time", true);
      line_ += ',';
      line_ += shape.cable->id();
      put_int(line_, static_cast<long>(j));
      put(line_, s, "arclength");
      for (int k = 0; k < 3; ++k) put(line_, shape.positions[j][k], "shape");
      put(line_, shape.tensions[j], "tension");
      line_ += '\n';
      shapes_pending_ += line_;
      pending_bytes_ += line_.size();
    }
  }
  // The same numbers as the rows above, at full precision (docs/outputs.md).
  if (topology_->settings.output.vtk)
    vtk_.write(t, cables_polydata(m, sim_->view(), shapes), bodies_polydata(m, sim_->view()));
  ++shapes_written_;
}

void ResultsWriter::finish(bool completed, const std::string& stop_reason, double wall_seconds,
                           const std::string& command_line) {
  if (shapes_written_ > 0 && !shape_due(sim_->time()) &&
      non_finite_output(*topology_->model, *sim_, 0.0).empty())
    write_shapes(sim_->time());  // the final shape, unless the state is not finite
  flush_files();                 // every history complete on disk before the summary says where it ends
  close_files();                 // and every close checked: "completed" is never said over a failed write
  const Model& m = *topology_->model;
  const RunSettings& rs = topology_->settings;
  const SolverStats& st = sim_->stats();
  Json summary = summary_head(command_line);
  summary["completed"] = completed;
  if (!stop_reason.empty()) summary["stop_reason"] = stop_reason;
  summary["time_reached"] = sim_->time();
  if (checkpoint_time_ >= 0.0)
    summary["checkpoint"] = {{"file", "checkpoint.bin"}, {"time [s]", checkpoint_time_}};
  if (!resumed_at_.empty()) summary["resumed_from [s]"] = resumed_at_;
  wall_seconds += earlier_wall_;  // a resumed run reports the whole run's wall time
  summary["settings"] = settings_json(rs);
  summary["model"] = {{"unknowns", sim_->assembler().dofs().unknowns()},
                      {"nonzeros", sim_->assembler().pattern().nonzeros()},
                      {"cables", m.cables.size()},
                      {"nodes", m.nodes.size()}};

  // Steady state.
  Json steady;
  steady["pseudo_steps"] = steady_.pseudo_steps;
  steady["newton_iterations"] = steady_.newton_iterations;
  steady["scaled_residual"] = steady_.residual;
  const StateView s0(sim_->assembler().dofs().unknown_offsets(), steady_state_.data(), steady_state_.data());
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    steady["nodes"][m.nodes[i]->id()] = {{"position [m]", vec(steady_positions_[i])},
                                         {"depth [m]", steady_positions_[i].z()}};
  for (const auto& c : m.cables)
    steady["cables"][c->id()] = {{"tension_start [N]", s0.cur(c->port(CableEnd::kStart).node)[kTension]},
                                 {"tension_end [N]", s0.cur(c->port(CableEnd::kEnd).node)[kTension]},
                                 {"angle_frame_pole", vec(Eigen::Vector3d(c->angle_frame().col(2)))},
                                 {"length [m]", c->length()}};
  summary["steady_state"] = steady;

  // Time-history statistics. Heave amplitude: half the peak-to-peak of the detrended
  // vertical displacement over the second half of the run (docs/outputs.md). Its part at
  // the wave encounter frequency: the amplitude of a least-squares sinusoid (io/harmonic_fit).
  const std::optional<double> wave_omega = wave_excitation_frequency(m);
  summary["wave_excitation_frequency [rad/s]"] = wave_omega ? Json(*wave_omega) : Json(nullptr);
  Json nodes = Json::object();
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    const NodeTrack& tr = nodes_[i];
    const double t_end = tr.t.empty() ? 0.0 : tr.t.back();
    const double t_from = tr.t.empty() ? 0.0 : tr.t.front() + 0.5 * (t_end - tr.t.front());
    std::vector<double> wt, wz, wx, wy;
    for (std::size_t k = 0; k < tr.t.size(); ++k)
      if (tr.t[k] >= t_from) {
        wt.push_back(tr.t[k]);
        wz.push_back(tr.z[k]);
        wx.push_back(tr.x[k]);
        wy.push_back(tr.y[k]);
      }
    Json depth = stats(tr.z);
    const std::optional<HarmonicFit> wave_heave =
        wave_omega ? fit_harmonic(wt, wz, *wave_omega) : std::nullopt;
    nodes[m.nodes[i]->id()] = {
        {"type", std::string(m.nodes[i]->type())},
        {"depth [m]", depth},
        {"heave_amplitude [m]", detrended_half_range(wt, wz)},
        {"heave_amplitude_wave_frequency [m]", wave_heave ? Json(wave_heave->amplitude()) : Json(nullptr)},
        {"surge_amplitude [m]", detrended_half_range(wt, wx)},
        {"sway_amplitude [m]", detrended_half_range(wt, wy)},
        {"statistics_window [s]", Json::array({t_from, t_end})},
        {"max_position_gap [m]", tr.max_gap}};
    // A ship's schedule: the track it was given, leg by leg (docs/outputs.md).
    if (const auto* ship = dynamic_cast<const PrescribedNode*>(m.nodes[i].get()))
      if (Json track = ship->motion().describe(ship->base()); !track.is_null())
        nodes[m.nodes[i]->id()]["track"] = std::move(track);
  }
  summary["nodes"] = nodes;
  Json cables = Json::object();
  for (std::size_t c = 0; c < m.cables.size(); ++c)
    cables[m.cables[c]->id()] = {{"tension_start [N]", stats(cables_[c].t_start)},
                                 {"tension_end [N]", stats(cables_[c].t_end)}};
  summary["cables"] = cables;
  Json warnings = strain_.warnings(m);
  if (Json waves = wave_resolution_warning(m.env.waves, topology_->settings.dt); !waves.is_null())
    warnings.push_back(std::move(waves));
  summary["warnings"] = std::move(warnings);
  summary["solver"] = {{"steps", st.steps},
                       {"newton_iterations_mean", st.steps ? double(st.newton_iterations) / st.steps : 0.0},
                       {"newton_iterations_max", st.max_iterations},
                       {"step_retries", st.retries},
                       {"worst_scaled_residual", st.worst_residual},
                       {"wall_time [s]", wall_seconds},
                       {"simulated_per_wall_second", wall_seconds > 0 ? (sim_->time()) / wall_seconds : 0.0},
                       {"klu_full_factorisations", sim_->klu_full_factorisations()},
                       {"klu_refactorisations", sim_->klu_refactorisations()}};
  write_file_atomically(fs::path(dir_) / "summary.json", summary.dump(2) + "\n");
}

void ResultsWriter::close_files() {
  for (auto& n : nodes_) n.csv.close();
  for (auto& c : cables_) c.csv.close();
  shapes_.close();
  solver_.close();
  tracks_file_.close();
}

Json ResultsWriter::summary_head(const std::string& command_line) const {
  Json summary;
  summary["cablenet"] = {{"version", cablenet::build_version()}, {"commit", cablenet::build_commit()}};
  summary["input"] = {{"file", topology_->file},
                      {"name", topology_->name},
                      {"hash_fnv1a64", fnv1a64_hex(topology_->source_text)}};
  Json data = Json::array();
  for (const HashedFile& f : run_.data_files) data.push_back({{"file", f.path}, {"hash_fnv1a64", f.hash}});
  summary["input"]["data_files"] = data;
  Json plugins = Json::array();
  for (const PluginRecord& p : topology_->plugins)
    plugins.push_back({{"file", p.path},
                       {"hash_fnv1a64", p.hash},
                       {"name", p.name},
                       {"version", p.version},
                       {"types", p.types}});
  summary["input"]["plugins"] = plugins;
  summary["input"]["overrides"] = overrides_json(topology_->overrides);  // --set, applied to the file
  // The CSVs carry no run id of their own (every reader takes their first line as the header):
  // this one names the run all the folder's files belong to, as checkpoint.bin does.
  summary["run_id"] = run_.run_id;
  summary["command"] = command_line;
  return summary;
}

void ResultsWriter::clear_earlier_run() {
  // An earlier run's summary beside this run's files would describe results that are not
  // there (and say "completed": true over a run that may fail); its checkpoint no longer
  // matches the files. They go before any file is written, or the run does not start. The
  // summary goes first: when it cannot be removed (an immutable file, a read-only folder),
  // nothing has been changed yet and the earlier run stays whole (abandon() says so).
  std::vector<fs::path> stale;
  for (const char* name : {"summary.json", "summary.json.tmp", "checkpoint.bin", "checkpoint.bin.tmp"})
    stale.push_back(fs::path(dir_) / name);
  // The histories of nodes and cables this model does not have (an earlier run's
  // nodes/vehicle.csv beside a single tow's results) would pass for this run's.
  const Model& m = *topology_->model;
  std::set<std::string> own;
  for (const auto& n : m.nodes) own.insert("nodes/" + safe_name(n->id()) + ".csv");
  for (const auto& c : m.cables) own.insert("cables/" + safe_name(c->id()) + ".csv");
  for (const char* sub : {"nodes", "cables"}) {
    std::error_code ec;
    for (fs::directory_iterator it(fs::path(dir_) / sub, ec), end; !ec && it != end; it.increment(ec))
      if (it->path().extension() == ".csv" &&
          !own.count(std::string(sub) + "/" + it->path().filename().string()))
        stale.push_back(it->path());
  }
  for (const fs::path& p : stale)
    if (remove_output(p.string(), "the earlier run's")) touched_ = true;
  touched_ = true;
  vtk_.clear_earlier_run();
}

std::string ResultsWriter::abandon(const std::string& stop_reason,
                                   const std::vector<ResultsCheckpoint::File>* on_disk, double on_disk_time,
                                   const std::string& command_line) noexcept {
  if (!touched_) {
    std::error_code ignored;
    return " Nothing in " + dir_ + " was written or removed." +
           (fs::exists(fs::path(dir_) / "summary.json", ignored)
                ? " The earlier run's results there stay as they were."
                : "");
  }
  // Nothing more reaches the files: the buffered rows are dropped and every file closed.
  for (auto& n : nodes_) n.pending.clear();
  for (auto& c : cables_) c.pending.clear();
  shapes_pending_.clear();
  solver_pending_.clear();
  pending_bytes_ = 0;
  for (auto& n : nodes_) n.csv = OutputFile();
  for (auto& c : cables_) c.csv = OutputFile();
  shapes_ = OutputFile();
  solver_ = OutputFile();
  tracks_file_ = OutputFile();
  std::string left;
  try {
    for (const char* name : {"summary.json.tmp", "checkpoint.bin.tmp"}) {
      std::error_code ignored;
      fs::remove(fs::path(dir_) / name, ignored);
    }
    bool resumable = on_disk != nullptr;
    if (resumable) {
      // Cutting a file never needs space, so this works on a full disk too.
      try {
        for (const auto& f : *on_disk) resize_output((fs::path(dir_) / f.path).string(), f.bytes);
      } catch (const OutputError& e) {
        resumable = false;
        left = std::string(" ") + e.what() + ".";
      }
    }
    Json summary = summary_head(command_line);
    summary["completed"] = false;
    summary["stop_reason"] = stop_reason;
    summary["results_incomplete"] = !resumable;
    if (resumable) {
      summary["time_reached"] = on_disk_time;
      summary["checkpoint"] = {{"file", "checkpoint.bin"}, {"time [s]", on_disk_time}};
    }
    std::string summary_state;
    try {
      write_file_atomically(fs::path(dir_) / "summary.json", summary.dump(2) + "\n");
      summary_state = "summary.json says \"completed\": false and why";
    } catch (const OutputError& e) {
      std::error_code ignored;
      fs::remove(fs::path(dir_) / "summary.json", ignored);
      summary_state = std::string("summary.json could not be written either (") + e.what() + ")";
    }
    std::ostringstream m;
    if (resumable)
      m << " Every results file in " << dir_ << " was cut back to the checkpoint at t = " << on_disk_time
        << " s and " << summary_state << "; once the cause is fixed, 'cablenet run --resume " << dir_
        << "' continues from there.";
    else
      m << left << " The results in " << dir_ << " are incomplete (no checkpoint to go back to); "
        << summary_state << ".";
    return m.str();
  } catch (...) {
    return " The results in " + dir_ + " are incomplete.";
  }
}

}  // namespace cablenet
