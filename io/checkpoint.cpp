#include "io/checkpoint.hpp"

#include <fstream>
#include <memory>
#include <stdexcept>

#include "core/diagnostics.hpp"
#include "io/binary_codec.hpp"
#include "io/output_file.hpp"
#include "io/run_metadata.hpp"

namespace cablenet {

namespace {

constexpr char kMagic[8] = {'C', 'B', 'L', 'N', 'C', 'K', 'P', 'T'};
constexpr std::size_t kHeader = 8 + 4 + 8;  // magic, version, payload length
constexpr std::size_t kChecksum = 16;       // hex digits of FNV-1a 64

using binary::Decoder;
using binary::Encoder;
using binary::Truncated;

void encode_sim(Encoder& e, const SimulationCheckpoint& s) {
  e.put(s.time);
  e.put(s.last_dt);
  e.put(s.have_prev);
  e.put(s.stats.steps);
  e.put(s.stats.newton_iterations);
  e.put(s.stats.max_iterations);
  e.put(s.stats.retries);
  e.put(s.stats.worst_residual);
  e.put(s.last_iterations);
  e.put(s.last_residual);
  e.put(s.klu_full_factorisations);
  e.put(s.klu_refactorisations);
  e.put(s.x);
  e.put(s.x_old);
  e.put(s.x_prev);
  e.put(s.x_guess);
  e.put(s.newton.factor_valid);
  e.put(static_cast<int>(s.newton.factor_time.mode));
  for (double v : {s.newton.factor_time.t_old, s.newton.factor_time.t_new, s.newton.factor_time.inv_dt,
                   s.newton.factor_time.w_new, s.newton.factor_time.w_old})
    e.put(v);
  // The values a refactorisation factorised, only when there was one (else they are the
  // pivots' values: written once, half the file at 30 000 segments).
  const KluSolver::Memory& klu = s.newton.klu;
  const std::vector<double> none;
  e.put(klu.pivot_values ? *klu.pivot_values : none);
  e.put(klu.refactored);
  e.put(klu.refactored && klu.values ? *klu.values : none);
  e.put(static_cast<std::uint64_t>(s.elements.size()));
  for (const auto& el : s.elements) {
    e.put(el.id);
    e.put(el.type);
    e.put(el.values);
  }
}

SimulationCheckpoint decode_sim(Decoder& d) {
  SimulationCheckpoint s;
  s.time = d.f64();
  s.last_dt = d.f64();
  s.have_prev = d.boolean();
  s.stats.steps = d.i64();
  s.stats.newton_iterations = d.i64();
  s.stats.max_iterations = d.i32();
  s.stats.retries = d.i64();
  s.stats.worst_residual = d.f64();
  s.last_iterations = d.i32();
  s.last_residual = d.f64();
  s.klu_full_factorisations = d.i32();
  s.klu_refactorisations = d.i32();
  s.x = d.vector();
  s.x_old = d.vector();
  s.x_prev = d.vector();
  s.x_guess = d.vector();
  s.newton.factor_valid = d.boolean();
  s.newton.factor_time.mode = d.i32() == static_cast<int>(Mode::kSteady) ? Mode::kSteady : Mode::kTransient;
  for (double* v : {&s.newton.factor_time.t_old, &s.newton.factor_time.t_new, &s.newton.factor_time.inv_dt,
                    &s.newton.factor_time.w_new, &s.newton.factor_time.w_old})
    *v = d.f64();
  KluSolver::Memory& klu = s.newton.klu;
  klu.pivot_values = std::make_shared<const std::vector<double>>(d.reals());
  klu.refactored = d.boolean();
  klu.values = klu.refactored ? std::make_shared<const std::vector<double>>(d.reals()) : klu.pivot_values;
  if (!klu.refactored && d.count(8) != 0) throw Truncated{};  // values of no refactorisation
  s.elements.resize(d.count(24));                             // each has at least three counts
  for (auto& el : s.elements) {
    el.id = d.str();
    el.type = d.str();
    el.values = d.reals();
  }
  return s;
}

void encode_results(Encoder& e, const ResultsCheckpoint& r) {
  e.put(r.steady.pseudo_steps);
  e.put(r.steady.newton_iterations);
  e.put(r.steady.residual);
  e.put(r.steady_state);
  e.put(static_cast<std::uint64_t>(r.steady_positions.size()));
  for (const auto& p : r.steady_positions) e.put(p);
  e.put(r.steps);
  e.put(r.next_shape);
  e.put(r.next_shape_time);
  e.put(r.shapes_written);
  e.put(r.resumed_at);
  e.put(r.max_gaps);
  e.put(r.max_strains);
  e.put(r.strain_exceeded_at);
  e.put(r.track_samples);
  e.put(r.tracks_hash);
  e.put(static_cast<std::uint64_t>(r.files.size()));
  for (const auto& f : r.files) {
    e.put(f.path);
    e.put(f.bytes);
    e.put(f.hash);
  }
  e.put(r.vtk_times);
  e.put(r.run.run_id);
  for (const std::vector<HashedFile>* list : {&r.run.data_files, &r.run.plugins}) {
    e.put(static_cast<std::uint64_t>(list->size()));
    for (const HashedFile& f : *list) {
      e.put(f.path);
      e.put(f.hash);
    }
  }
}

ResultsCheckpoint decode_results(Decoder& d) {
  ResultsCheckpoint r;
  r.steady.pseudo_steps = d.i32();
  r.steady.newton_iterations = d.i32();
  r.steady.residual = d.f64();
  r.steady_state = d.vector();
  r.steady_positions.resize(d.count(24));
  for (auto& p : r.steady_positions) p = d.vec3();
  r.steps = d.i64();
  r.next_shape = d.f64();
  r.next_shape_time = d.u64();
  r.shapes_written = d.i32();
  r.resumed_at = d.reals();
  r.max_gaps = d.reals();
  r.max_strains = d.reals();
  r.strain_exceeded_at = d.reals();
  r.track_samples = d.u64();
  r.tracks_hash = d.u64();
  r.files.resize(d.count(24));
  for (auto& f : r.files) {
    f.path = d.str();
    f.bytes = d.u64();
    f.hash = d.u64();
  }
  r.vtk_times = d.reals();
  r.run.run_id = d.str();
  for (std::vector<HashedFile>* list : {&r.run.data_files, &r.run.plugins}) {
    list->resize(d.count(16));
    for (HashedFile& f : *list) {
      f.path = d.str();
      f.hash = d.str();
    }
  }
  return r;
}

}  // namespace

std::string checkpoint_settings(const RunSettings& s) {
  Json j = settings_json(s);
  j["output"].erase("directory");
  return j.dump();
}

namespace {

/// The payload: everything between the header and the checksum.
void encode_payload(Encoder& p, const RunCheckpoint& c) {
  p.put(c.version);
  p.put(c.commit);
  p.put(c.topology_file);
  p.put(c.topology_label);
  p.put(c.topology_hash);
  p.put(c.overrides);
  p.put(c.settings);
  p.put(c.command);
  p.put(c.duration);
  p.put(c.dt);
  p.put(c.alpha);
  p.put(c.vtk);
  p.put(c.outer_step);
  p.put(c.next_checkpoint);
  p.put(c.wall_seconds);
  encode_sim(p, c.sim);
  encode_results(p, c.results);
}

void encode_header(Encoder& e, std::uint64_t payload_length) {
  for (char m : kMagic) e.raw(static_cast<unsigned char>(m), 1);
  e.raw(kCheckpointVersion, 4);
  e.put(payload_length);
}

}  // namespace

std::string encode_checkpoint(const RunCheckpoint& c) {
  Encoder payload;
  encode_payload(payload, c);
  Encoder e;
  encode_header(e, payload.size());
  std::string& bytes = e.bytes();
  bytes += payload.bytes();
  bytes += fnv1a64_hex(payload.bytes());
  return std::move(bytes);
}

RunCheckpoint decode_checkpoint(const std::string& bytes, const std::string& label) {
  auto refuse = [&](const std::string& why) {
    return InputError(label + ": " + why + "; cannot resume from it");
  };
  if (bytes.size() < kHeader || bytes.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0)
    throw refuse("not a cablenet checkpoint");
  Decoder head(bytes, sizeof kMagic, kHeader);
  const std::uint64_t version = head.raw(4);
  if (version != kCheckpointVersion)
    throw refuse("checkpoint format version " + std::to_string(version) + ", this cablenet reads version " +
                 std::to_string(kCheckpointVersion));
  const std::uint64_t length = head.u64();
  if (bytes.size() - kHeader < kChecksum || length != bytes.size() - kHeader - kChecksum)
    throw refuse("truncated or damaged (" + std::to_string(bytes.size()) + " bytes, the header announces " +
                 std::to_string(length + kHeader + kChecksum) + ")");
  const std::string_view all(bytes);
  if (fnv1a64_hex(all.substr(kHeader, length)) != all.substr(kHeader + length))
    throw refuse("corrupt (its checksum does not match its contents)");
  RunCheckpoint c;
  try {
    Decoder d(bytes, kHeader, kHeader + length);
    c.version = d.str();
    c.commit = d.str();
    c.topology_file = d.str();
    c.topology_label = d.str();
    c.topology_hash = d.str();
    c.overrides = d.str();
    c.settings = d.str();
    c.command = d.str();
    c.duration = d.f64();
    c.dt = d.f64();
    c.alpha = d.f64();
    c.vtk = d.boolean();
    c.outer_step = d.i64();
    c.next_checkpoint = d.f64();
    c.wall_seconds = d.f64();
    c.sim = decode_sim(d);
    c.results = decode_results(d);
    if (!d.done()) throw Truncated{};
  } catch (const Truncated&) {
    throw refuse("its contents do not have the expected layout");
  }
  // Its texts go into summary.json and messages: a damaged one (invalid UTF-8, which the JSON
  // writer throws on) is refused here (found by tests/fuzz/resume_fuzz.cpp).
  std::vector<const std::string*> texts = {&c.version,        &c.commit,        &c.topology_file,
                                           &c.topology_label, &c.topology_hash, &c.overrides,
                                           &c.settings,       &c.command,       &c.results.run.run_id};
  for (const auto& f : c.results.files) texts.push_back(&f.path);
  for (const auto* list : {&c.results.run.data_files, &c.results.run.plugins})
    for (const HashedFile& f : *list) texts.insert(texts.end(), {&f.path, &f.hash});
  for (const auto& el : c.sim.elements) texts.insert(texts.end(), {&el.id, &el.type});
  for (const std::string* t : texts) {
    try {
      (void)Json(*t).dump();
    } catch (const Json::exception&) {
      throw refuse("a text in it is not valid UTF-8 (damaged)");
    }
  }
  return c;
}

void write_checkpoint(const std::filesystem::path& file, const RunCheckpoint& c) {
  // Streamed to the file: the encoding collected in memory first would be one more copy of
  // the factorisation's matrices (docs/performance.md, "Memory at 30 000 segments"). The
  // header announces the payload's length, so a first pass only counts it.
  Encoder counter([](std::string_view) {});
  encode_payload(counter, c);
  const std::uint64_t length = counter.size();
  write_file_atomically(file, [&](OutputFile& out) {
    Encoder header([&](std::string_view b) { out.write(b); });
    encode_header(header, length);
    header.flush();
    std::uint64_t hash = kFnv1a64Offset;
    Encoder payload([&](std::string_view b) {
      hash = fnv1a64(b, hash);
      out.write(b);
    });
    encode_payload(payload, c);
    payload.flush();
    if (payload.size() != length) throw std::logic_error("a checkpoint's two encodings differ in length");
    out.write(hex64(hash));
  });
}

RunCheckpoint read_checkpoint(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError(file.string() +
                     ": missing; a run writes it every output.checkpoint_interval seconds of simulated time");
  // Read at its length into one string (a string stream would hold it twice more).
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  std::string bytes(size > 0 ? static_cast<std::size_t>(size) : 0u, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!in) throw InputError(file.string() + ": cannot be read; cannot resume from it");
  return decode_checkpoint(bytes, file.string());
}

}  // namespace cablenet
