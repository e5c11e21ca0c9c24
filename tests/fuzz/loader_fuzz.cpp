// libFuzzer target: the bytes are a topology JSON text, driven through exactly what
// `cablenet validate` does (tests/fuzz/validate_entry.hpp). InputError is the expected outcome
// for bad input; any other exception aborts (libFuzzer reports it as a crash), and ASan/UBSan
// report memory errors, undefined behaviour and leaks. Run it with scripts/fuzz.sh
// (docs/reliability.md, "Fuzzing").
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "tests/fuzz/validate_entry.hpp"

namespace {

/// Inputs longer than this are skipped (scripts/fuzz.sh also passes -max_len): the shipped
/// topologies are 0.9 to 2.1 KB, mutations of small files reach every key, and longer inputs
/// only slow the search down.
constexpr std::size_t kMaxInputBytes = 4096;

/// Per-input work must stay bounded (libFuzzer -timeout, -rss_limit_mb). The loader refuses a
/// problem whose estimated memory exceeds what is available, before building anything
/// (topologies/loader/memory_estimate.*, docs/reliability.md "Memory"); the fuzzer pretends only
/// this much is available, so the refusal path is fuzzed too and accepted models stay small
/// (about 10 000 segments in all, or a fraction of a second per input under ASan).
constexpr const char* kFuzzMemoryAvailable = "64000000";  // [bytes]

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  setenv("CABLENET_MEMORY_AVAILABLE", kFuzzMemoryAvailable, /*overwrite=*/0);
  cablenet::builtin_registry();  // build the registry once, outside the timed inputs
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxInputBytes) return -1;  // -1: not added to the corpus
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    cablenet::fuzz::validate_text(text);
  } catch (const std::exception& e) {
    // Anything but InputError is a bug: say what it was, then crash so libFuzzer saves the input.
    std::fprintf(stderr, "loader_fuzz: unexpected exception: %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "loader_fuzz: unexpected non-std exception\n");
    std::abort();
  }
  return 0;
}
