#pragma once
// What the --resume fuzz target (tests/fuzz/resume_fuzz.cpp) and its seeds' replay
// (tests/reliability/resume_fuzz_seeds_test.cpp) share: a fixed small run, and how a fuzz input
// turns one file of that run's folder into a damaged one.
//
// A fuzz input is an edit script, not a file: the checkpoint names the absolute path of its
// topology file, which differs on every machine (and may not be committed), so the target
// writes the run once and the input says which file to damage and how:
//   byte 0        flags: bits 2-3 choose the file (kResumeTargets: 0 checkpoint.bin,
//                 1 checkpoint-tracks.bin, 2 summary.json, 3 nodes/depressor.csv); bit 0
//                 re-seals a checkpoint.bin after the edits (the header's payload length and the
//                 FNV-1a 64 checksum recomputed), so the damage reaches the decoder and the
//                 resume's consistency checks instead of stopping at the checksum (the other
//                 files have no seal of their own: the checkpoint's hashes of them catch edits);
//                 bit 1 cuts the file to the length in bytes 1-4 (little-endian uint32, modulo
//                 its length + 1) before the edits
//   then          5-byte edits: a little-endian uint32 offset (modulo the length) and a byte
//                 XORed into the byte there
// The empty script and "\x00" leave the folder whole: the run resumes. Scripts written before
// the file choice (bits 2-3 zero) damage checkpoint.bin, as they did.
#include <array>
#include <cstdint>
#include <string>

#include "io/fnv1a64.hpp"

namespace cablenet::fuzz {

/// The run whose folder is resumed: a ship towing a depressor on 4 segments for 1.5 s in
/// 0.3 s steps, a checkpoint every 0.6 s (0, 0.6, 1.2: resuming redoes the last steps).
inline std::string resume_fuzz_topology() {
  return R"({
  "name": "resume_fuzz",
  "cable_types": {"steel": {"mass_per_length": 2.7, "diameter": 0.02, "tangential_drag": 0.02,
                            "normal_drag": 2.0, "axial_stiffness": 2.0e7}},
  "nodes": [
    {"id": "ship", "type": "ship", "motion": {"type": "constant_velocity", "velocity": [-2.0, 0.0, 0.0]}},
    {"id": "depressor", "type": "ball_depressor", "diameter": 0.85, "weight_in_water": 19620.0}
  ],
  "cables": [{"id": "tow", "cable_type": "steel", "from": "ship", "to": "depressor", "length": 100.0,
              "segments": 4}],
  "simulation": {"duration": 1.5, "dt": 0.3},
  "output": {"shape_interval": 0.6, "checkpoint_interval": 0.6, "checkpoint_wall_interval": 0.0}
}
)";
}

inline std::uint32_t read_u32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= std::uint32_t(static_cast<unsigned char>(s[at + i])) << (8 * i);
  return v;
}

/// The files of the run's folder an edit script may damage, by bits 2-3 of its flag byte.
inline constexpr std::array<const char*, 4> kResumeTargets = {"checkpoint.bin", "checkpoint-tracks.bin",
                                                              "summary.json", "nodes/depressor.csv"};

/// The file of the results folder that `edits` damages (format above).
inline const char* resume_target(const std::string& edits) {
  const unsigned flags = edits.empty() ? 0u : static_cast<unsigned char>(edits[0]);
  return kResumeTargets[(flags >> 2) & 3u];
}

/// The pristine bytes of resume_target(edits) with the edit script `edits` applied (format
/// above).
inline std::string mutated_file(std::string bytes, const std::string& edits) {
  if (edits.empty()) return bytes;
  const unsigned flags = static_cast<unsigned char>(edits[0]);
  const bool checkpoint = ((flags >> 2) & 3u) == 0;
  std::size_t at = 1;
  if ((flags & 2u) && edits.size() >= 5) {
    bytes.resize(read_u32(edits, 1) % (bytes.size() + 1));
    at = 5;
  }
  for (; at + 5 <= edits.size() && !bytes.empty(); at += 5)
    bytes[read_u32(edits, at) % bytes.size()] ^= edits[at + 4];
  // Header: 8 bytes magic, 4 version, 8 payload length; then the payload and 16 hex digits.
  constexpr std::size_t kHeader = 20, kChecksum = 16;
  if (checkpoint && (flags & 1u) && bytes.size() >= kHeader + kChecksum) {
    const std::uint64_t length = bytes.size() - kHeader - kChecksum;
    for (int i = 0; i < 8; ++i) bytes[12 + i] = static_cast<char>((length >> (8 * i)) & 0xffu);
    bytes.replace(kHeader + length, kChecksum, fnv1a64_hex(std::string_view(bytes).substr(kHeader, length)));
  }
  return bytes;
}

}  // namespace cablenet::fuzz
