// Out of memory (docs/reliability.md, "Memory"): a failed allocation in building the model, the
// Jacobian pattern, the KLU analysis or factorisation, or the results writer's histories says
// "cablenet: out of memory while building <what>" with exit 3, never a raw std::bad_alloc or a
// KLU status; under an address-space limit the memory estimate refuses what cannot fit first.
#include <catch2/catch.hpp>

#include "tests/reliability/results_checks.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"
#include "tests/support/results_folder.hpp"

namespace {

namespace fs = std::filesystem;
using cablenet::Json;
using cablenet::testing::measured_cablenet;

/// examples/single_tow.json with `segments` segments and a short run, written into `dir`.
std::string single_tow_file(const cablenet::testing::TempDir& dir, double segments) {
  Json j = cablenet::testing::read_json_file("examples/single_tow.json");
  j["cables"][0]["segments"] = segments;
  j["simulation"]["duration"] = 0.6;
  j["output"]["directory"] = (dir.path / "res").string();
  return dir.file("tow.json", j.dump(1));
}

bool has(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

}  // namespace

TEST_CASE("a failed allocation names what was being built, with exit 3", "[reliability]") {
  cablenet::testing::TempDir dir;
  const std::string file = single_tow_file(dir, 30);
  // Each step fails as its allocation would (CABLENET_FAULT_ALLOC, core/out_of_memory.hpp).
  const std::vector<std::pair<std::string, std::string>> steps = {
      {"the model", "the model (its elements and cable meshes)"},
      {"the Jacobian pattern",
       "the Jacobian pattern (the unknowns' numbering, the sparse matrix and its values)"},
      {"the KLU symbolic analysis", "the KLU symbolic analysis of the Jacobian"},
      {"the solver's state vectors", "the solver's state vectors"},
      {"the KLU factorisation", "the KLU factorisation of the Jacobian"},
      {"the results writer", "the results writer's per-step histories (the summary's samples)"}};
  for (const auto& [fault, what] : steps) {
    const auto r = measured_cablenet({"run", file, "--quiet"}, {"CABLENET_FAULT_ALLOC=" + fault});
    INFO(fault << ": " << r.output);
    CHECK(r.exit_code == 3);
    CHECK(has(r.output, "cablenet: out of memory while building " + what +
                            " (a memory or address-space limit, or a model too large for this machine)"));
    CHECK_FALSE(has(r.output, "bad_alloc"));
  }
}

TEST_CASE("out of memory as the results writer starts leaves the folder as it was", "[reliability]") {
  // Issue 16: it used to leave header-only CSVs and no summary beside (or instead of) an earlier
  // run's results. The histories' memory is now taken before any file is touched.
  cablenet::testing::TempDir dir;
  const std::string file = single_tow_file(dir, 30);
  const fs::path out = dir.path / "res";
  const std::vector<std::string> fault = {"CABLENET_FAULT_ALLOC=the results writer"};
  SECTION("a new folder: none is left") {
    const auto r = measured_cablenet({"run", file, "--quiet"}, fault);
    INFO(r.output);
    CHECK(r.exit_code == 3);
    CHECK(has(r.output, "cablenet: out of memory while building the results writer's per-step histories"));
    CHECK(has(r.output, "cablenet: Nothing in " + out.string() + " was written or removed."));
    CHECK_FALSE(fs::exists(out));
  }
  SECTION("a folder holding an earlier run: its files, summary and checkpoint unchanged") {
    REQUIRE(measured_cablenet({"run", file, "--quiet"}).exit_code == 0);
    const auto files = cablenet::testing::result_files(out);
    const std::string summary = cablenet::testing::slurp(out / "summary.json");
    const std::string checkpoint = cablenet::testing::slurp(out / "checkpoint.bin");
    const auto r = measured_cablenet({"run", file, "--quiet"}, fault);
    INFO(r.output);
    CHECK(r.exit_code == 3);
    CHECK(cablenet::testing::result_files(out) == files);
    CHECK(cablenet::testing::slurp(out / "summary.json") == summary);
    CHECK(cablenet::testing::slurp(out / "checkpoint.bin") == checkpoint);
  }
}

TEST_CASE("out of memory once the results are begun: summary.json says completed false and why",
          "[reliability]") {
  // The first checkpoint (t = 0) fails to allocate after the writer wrote the headers and the
  // steady state: there is no checkpoint to go back to, so the folder is marked incomplete.
  cablenet::testing::TempDir dir;
  const std::string file = single_tow_file(dir, 30);
  const fs::path out = dir.path / "res";
  const auto r = measured_cablenet({"run", file, "--quiet"}, {"CABLENET_FAULT_ALLOC=a checkpoint"});
  INFO(r.output);
  CHECK(r.exit_code == 3);
  const std::string what = "out of memory while building a checkpoint (a copy of the solver state)";
  CHECK(has(r.output, "cablenet: " + what));
  CHECK(has(r.output, "summary.json says \"completed\": false and why"));
  const auto summary = cablenet::testing::read_summary(out);
  CHECK(summary["completed"] == false);
  CHECK(summary["stop_reason"] == what);
  CHECK(summary["results_incomplete"] == true);
  CHECK_FALSE(cablenet::testing::has_tmp_file(out));
  CHECK_FALSE(fs::exists(out / "checkpoint.bin"));
  CHECK(cablenet::testing::check_results_folder(out).empty());  // every row whole and finite
}

#if defined(__SANITIZE_ADDRESS__)
TEST_CASE("an address-space limit: the estimate refuses first, and what it lets through says out of memory",
          "[reliability]") {
  WARN("AddressSanitizer build: its shadow memory needs far more address space than any limit; not checked");
}
#else
TEST_CASE("an address-space limit: the estimate refuses first, and what it lets through says out of memory",
          "[reliability]") {
  cablenet::testing::TempDir dir;
  constexpr rlim_t kLimit = 1ull << 30;  // ulimit -v 1048576
  SECTION("10^6 segments (issue 16 item 5: accepted, then 'KLU symbolic analysis failed' after 15 s)") {
    const std::string file = single_tow_file(dir, 1e6);
    const auto r = measured_cablenet({"run", file, "--quiet"}, {}, 0, kLimit);
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK(has(r.output, file + ": /cables/0/segments: estimated memory "));
    CHECK(has(r.output, "available (the address-space limit (ulimit -v) less what the process maps)"));
    CHECK(r.wall_seconds < 10.0);  // refused before building anything
  }
  SECTION(
      "a model the estimate is told fits (CABLENET_MEMORY_AVAILABLE) but that cannot be built in the limit") {
    const std::string file = single_tow_file(dir, 1e6);
    const auto r = measured_cablenet({"run", file, "--quiet"}, {"CABLENET_MEMORY_AVAILABLE=1e12"}, 0, kLimit);
    INFO(r.output);
    CHECK(r.exit_code == 3);
    CHECK(has(r.output, "cablenet: out of memory while building "));
    CHECK_FALSE(has(r.output, "KLU symbolic analysis failed"));
    CHECK_FALSE(has(r.output, "bad_alloc"));
  }
}
#endif
