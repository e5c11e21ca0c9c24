#pragma once
// The checkpoint file DIR/checkpoint.bin of `cablenet run` and `run --resume DIR`
// (docs/outputs.md, "Checkpoints and --resume"): the full state of a run between two
// steps, with what identifies the run (run id, topology path and hash, data files' hashes,
// effective settings, the hash of every results file up to its length).
//
// Format (version 8): the 8 bytes "CBLNCKPT", a little-endian uint32 format version, a
// uint64 payload length, the payload, and the 16 hex digits of the payload's FNV-1a 64
// (io/run_metadata: the standard 64-bit FNV-1a, offset basis 14695981039346656037). In the payload every
// integer is a little-endian uint64, every real a little-endian IEEE-754 double (its bits, so values come
// back exactly), every string or array a uint64 count followed by its elements. Written atomically
// (write_file_atomically).
#include <filesystem>
#include <string>

#include "io/results.hpp"
#include "solver/simulation_checkpoint.hpp"

namespace cablenet {

// 2: with the reused factorisation; 3: the summary's samples in checkpoint-tracks.bin;
// 4: every hash (topology, tracks, checksum) the standard FNV-1a 64, whose offset basis
// versions 1 to 3 had one digit short of (a version-3 file is refused, naming both versions);
// 5: the run's identity (run id, data files' and plug-ins' hashes) and each file's hash up to
// its length; 6: each cable's angle frame (chosen after the first guess, docs/model.md 5.1)
// and the --set overrides; 7: output.vtk as the run took it (--vtk) and the VTK snapshots' times;
// 8: the factorisation's refactorised values only when it was refactorised (before, the pivots'
// values were written twice when it was not)
inline constexpr std::uint32_t kCheckpointVersion = 8;
inline constexpr const char* kCheckpointFile = "checkpoint.bin";

struct RunCheckpoint {
  std::string version;         ///< cablenet version that wrote it
  std::string commit;          ///< and its commit
  std::string topology_file;   ///< absolute path of the topology file
  std::string topology_label;  ///< the path as the command line gave it (the summary's input.file)
  std::string topology_hash;   ///< fnv1a64_hex of its bytes at the start of the run
  std::string overrides;       ///< overrides_json() of its --set changes, as JSON text
  std::string settings;        ///< settings_json() of the run, output directory left out
  std::string command;         ///< the command line that started the run
  double duration = 0.0;       ///< [s] effective, after command-line overrides
  double dt = 0.0;             ///< [s]
  double alpha = 0.5;
  bool vtk = false;              ///< output.vtk, effective (--vtk)
  long outer_step = 0;           ///< requested steps the run loop has done
  double next_checkpoint = 0.0;  ///< [s] simulated time of the next checkpoint
  double wall_seconds = 0.0;     ///< [s] of wall time spent up to the checkpoint
  SimulationCheckpoint sim;
  ResultsCheckpoint results;
};

/// The settings of a run as the checkpoint records them (output directory left out: the
/// folder may be moved and resumed where it is).
std::string checkpoint_settings(const RunSettings& s);

/// The whole file's bytes (write_checkpoint writes the same bytes without holding them).
std::string encode_checkpoint(const RunCheckpoint& c);
/// Decodes and verifies; InputError "LABEL: ..." when truncated, corrupt or of another version.
RunCheckpoint decode_checkpoint(const std::string& bytes, const std::string& label);

/// Writes the file atomically (a reader sees the previous checkpoint or this one), streaming
/// the encoding: it never holds more than a block of it besides the checkpoint itself.
void write_checkpoint(const std::filesystem::path& file, const RunCheckpoint& c);
/// Reads and verifies; InputError naming the file when it is missing, truncated or corrupt.
RunCheckpoint read_checkpoint(const std::filesystem::path& file);

}  // namespace cablenet
