#pragma once
// What a run records about itself: the input's hash, every setting used, and the
// atomic file write used for whole-file outputs.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "core/params.hpp"
#include "topologies/loader/topology.hpp"

namespace cablenet {

/// 64-bit FNV-1a of the bytes, as 16 hex digits (identifies the input exactly).
std::string fnv1a64_hex(std::string_view bytes);
/// FNV-1a 64 of `bytes` continued from `state` (the hash of what came before them), so a
/// file's hash can be kept up to date as it is appended to. The standard constants (Fowler,
/// Noll, Vo): offset basis 14695981039346656037, prime 1099511628211; fnv1a64_hex("a") is
/// af63dc4c8601ec8c (tests/unit/fnv1a64_test.cpp).
inline constexpr std::uint64_t kFnv1a64Offset = 14695981039346656037ull;
inline constexpr std::uint64_t kFnv1a64Prime = 1099511628211ull;
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t state = kFnv1a64Offset);
/// Every setting of a run, as JSON (recorded in summary.json).
Json settings_json(const RunSettings& s);
/// Writes to FILE.tmp then renames over FILE, so readers see the old or the new file, never half.
/// OutputError (io/output_error.hpp) when a write, the close or the rename fails; FILE.tmp is
/// then removed.
void write_file_atomically(const std::filesystem::path& file, const std::string& text);

}  // namespace cablenet
