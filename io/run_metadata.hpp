#pragma once
// What a run records about itself: the input's hash, every setting used, and the
// atomic file write used for whole-file outputs.
#include <filesystem>
#include <string>
#include <string_view>

#include "core/params.hpp"
#include "topologies/loader/topology.hpp"

namespace cablenet {

/// 64-bit FNV-1a of the bytes, as 16 hex digits (identifies the input exactly).
std::string fnv1a64_hex(std::string_view bytes);
/// Every setting of a run, as JSON (recorded in summary.json).
Json settings_json(const RunSettings& s);
/// Writes to FILE.tmp then renames over FILE, so readers see the old or the new file, never half.
void write_file_atomically(const std::filesystem::path& file, const std::string& text);

}  // namespace cablenet
