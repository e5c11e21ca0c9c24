#pragma once
// The hash cablenet records of its inputs and outputs (summary, checkpoint): the standard
// 64-bit FNV-1a (Fowler, Noll, Vo). Header-only, so the file writer (io/output_file) can keep
// a file's hash up to date without the run metadata's dependencies.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace cablenet {

/// The standard constants: offset basis 14695981039346656037, prime 1099511628211;
/// fnv1a64_hex("a") is af63dc4c8601ec8c (tests/unit/fnv1a64_test.cpp).
inline constexpr std::uint64_t kFnv1a64Offset = 14695981039346656037ull;
inline constexpr std::uint64_t kFnv1a64Prime = 1099511628211ull;

/// FNV-1a 64 of `bytes` continued from `state` (the hash of what came before them), so a
/// file's hash can be kept up to date as it is appended to.
inline std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t state = kFnv1a64Offset) {
  for (unsigned char c : bytes) {
    state ^= c;
    state *= kFnv1a64Prime;
  }
  return state;
}

/// A hash as the 16 lower-case hex digits the summary and checkpoint record.
inline std::string hex64(std::uint64_t value) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(value));
  return buf;
}

/// 64-bit FNV-1a of the bytes, as 16 hex digits (identifies the input exactly).
inline std::string fnv1a64_hex(std::string_view bytes) { return hex64(fnv1a64(bytes)); }

}  // namespace cablenet
