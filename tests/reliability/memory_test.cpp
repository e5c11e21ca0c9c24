// Memory (docs/reliability.md, "Memory"): the loader estimates a run's peak memory from the
// topology and refuses, before allocating anything, a problem that does not fit; sizes that
// fit (30 000 segments) are accepted. The estimate is checked against the measured peak
// resident memory of a real run: conservative, and within 2x.
#include <catch2/catch.hpp>
#include <cstdlib>

#include "tests/reliability/results_checks.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"
#include "topologies/loader/memory_estimate.hpp"

namespace {

using cablenet::Json;

/// examples/single_tow.json with `segments` segments, writing into `out`.
Json single_tow(const Json& segments, const std::string& out = "results/unused") {
  Json j = cablenet::testing::read_json_file("examples/single_tow.json");
  j["cables"][0]["segments"] = segments;
  j["output"]["directory"] = out;
  return j;
}

std::string write(const cablenet::testing::TempDir& dir, const std::string& name, const Json& j) {
  return dir.file(name, j.dump(1));
}

}  // namespace

TEST_CASE("The memory estimate counts unknowns and nonzeros as the solver builds them", "[reliability]") {
  // 30 segments: 31 nodes x 6 unknowns; 72 nonzeros per segment (6 rows x 12 columns),
  // checked against the assembled pattern of the same topology.
  const Json j = single_tow(30);
  const cablenet::MemoryEstimate e = cablenet::estimate_memory(j);
  cablenet::testing::Run run(j);
  CHECK(e.segments == 30.0);
  CHECK(e.unknowns == run.sim->assembler().dofs().unknowns());
  CHECK(e.nonzeros >= run.sim->assembler().pattern().nonzeros());
  CHECK(e.nonzeros - run.sim->assembler().pattern().nonzeros() < 1000.0);  // only node rows are bounded
  CHECK(e.pointer == "/cables/0/segments");
  // The shipped two-part tow: the vehicle's own 9 unknowns come from the element itself
  // (NodeElement::own_unknown_count), as they would for a plug-in's body; exact again.
  const Json tow = cablenet::testing::read_json_file("topologies/two_part_tow.json");
  cablenet::testing::Run two_part(tow);
  CHECK(cablenet::estimate_memory(tow).unknowns == two_part.sim->assembler().dofs().unknowns());
  CHECK(cablenet::count_nodes(two_part.topology.model->nodes).own_unknowns == 9.0);

  // Linear in the segment count, and absurd counts are estimated, not overflowed.
  const cablenet::MemoryEstimate big = cablenet::estimate_memory(single_tow(1e12));
  CHECK(big.segments == 1e12);
  CHECK(big.bytes > 1e15);
  Json graded = single_tow(1);
  graded["cables"][0].erase("segments");
  graded["cables"][0]["grading"] = {{"segments", 2e8}, {"ratio", 2.0}};
  CHECK(cablenet::estimate_memory(graded).pointer == "/cables/0/grading/segments");
  CHECK(cablenet::estimate_memory(graded).segments == 2e8);
}

TEST_CASE("The memory estimate is conservative and within 2x of a measured run", "[reliability]") {
  // Peak resident memory of a real run (steady state + one step) at 3000 segments; the
  // estimate must not be below it (or a run that fits could be refused too late) and not
  // more than twice it (or runs that fit would be refused).
#if defined(__SANITIZE_ADDRESS__)
  WARN("AddressSanitizer build: its shadow memory makes resident sizes incomparable; not checked");
  return;
#endif
  cablenet::testing::TempDir dir;
  const Json j = single_tow(3000, (dir.path / "res").string());
  const std::string file = write(dir, "tow3000.json", j);
  const cablenet::testing::MeasuredRun r =
      cablenet::testing::measured_cablenet({"run", file, "--duration", "0.3", "--quiet"});
  REQUIRE(r.exit_code == 0);
  const double estimate = cablenet::estimate_memory(j).bytes;
  CAPTURE(r.peak_rss, estimate);
  CHECK(estimate >= r.peak_rss);
  CHECK(estimate <= 2.0 * r.peak_rss);

  // 30 000 segments: estimated well below 300 MB (measured 127 MB, docs/reliability.md).
  CHECK(cablenet::estimate_memory(single_tow(30000)).bytes < 300e6);
}

TEST_CASE("30 000 segments are accepted by cablenet validate", "[reliability]") {
  cablenet::testing::TempDir dir;
  const std::string file = write(dir, "tow30000.json", single_tow(30000));
  const auto r = cablenet::testing::run_cablenet("validate " + file);
  CAPTURE(r.output);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.output, Catch::Contains("valid (2 nodes, 1 cables, 180006 unknowns)"));
}

// A refused problem allocates nothing for its mesh: the process stays near its start-up size
// (about 10 MB). AddressSanitizer's shadow memory alone is about 100 MB of resident memory.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kRefusalPeakRss = 300e6;
#else
constexpr double kRefusalPeakRss = 100e6;
#endif

TEST_CASE("A problem too large for the machine is refused with the estimate, before allocating",
          "[reliability]") {
  cablenet::testing::TempDir dir;
  SECTION("900 000 segments with 1 GB available") {
    // Within the cable's own limit (1e6 segments), about 4 GB to run (estimated 5.5 GB):
    // refused in well under a second and without the ~0.9 GB that even building the model
    // for `validate` takes (measured 895 MB, 12 s).
    const std::string file = write(dir, "big.json", single_tow(900000));
    const cablenet::testing::MeasuredRun r =
        cablenet::testing::measured_cablenet({"validate", file}, {"CABLENET_MEMORY_AVAILABLE=1e9"});
    CAPTURE(r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains(file + ": /cables/0/segments: estimated memory "));
    CHECK_THAT(r.output, Catch::Contains(" GB exceeds the 1.00 GB available (CABLENET_MEMORY_AVAILABLE)"));
    CHECK_THAT(r.output, Catch::Contains("900000 segments in all make 5400006 unknowns"));
    const double gb = cablenet::testing::number_after(r.output, "estimated memory ");
    CHECK(gb == Approx(cablenet::estimate_memory(single_tow(900000)).bytes / 1e9).epsilon(0.01));
    CHECK(r.peak_rss < kRefusalPeakRss);
    CHECK(r.wall_seconds < 10.0);
  }
  SECTION("absurd counts: 2e8 and 1e12 segments, with the machine's own memory") {
    for (const Json& n : {Json(200000000), Json(1e12)}) {
      const std::string file = write(dir, "absurd.json", single_tow(n));
      const cablenet::testing::MeasuredRun r = cablenet::testing::measured_cablenet({"run", file, "--quiet"});
      CAPTURE(n, r.output);
      CHECK(r.exit_code == 2);
      CHECK_THAT(r.output, Catch::Contains(": /cables/0/segments: estimated memory "));
      CHECK_THAT(r.output, Catch::Contains("available (MemAvailable in /proc/meminfo)"));
      CHECK(r.peak_rss < kRefusalPeakRss);
      CHECK(r.wall_seconds < 10.0);
    }
  }
}

TEST_CASE("CABLENET_MEMORY_AVAILABLE overrides MemAvailable; malformed values are ignored", "[reliability]") {
  const char* before = std::getenv("CABLENET_MEMORY_AVAILABLE");
  const std::string saved = before ? before : "";
  setenv("CABLENET_MEMORY_AVAILABLE", "2.5e9", 1);
  CHECK(cablenet::available_memory().bytes == 2.5e9);
  CHECK(cablenet::available_memory().source == "CABLENET_MEMORY_AVAILABLE");
  // check_memory() compares the estimate with what is available, nothing else.
  const Json j = single_tow(900000);
  const double need = cablenet::estimate_memory(j).bytes;
  for (const double avail : {need * 1.001, need * 0.999}) {
    setenv("CABLENET_MEMORY_AVAILABLE", std::to_string(avail).c_str(), 1);
    cablenet::Diagnostics diag("big.json");
    cablenet::Params root(j, "", diag);
    CHECK(cablenet::check_memory(root, {2.0, 1.0, 0.0}) == (avail > need));  // the ship, the depressor
    CHECK(diag.ok() == (avail > need));
    if (!diag.ok()) CHECK(diag.problems()[0].pointer == "/cables/0/segments");
  }
  setenv("CABLENET_MEMORY_AVAILABLE", "lots", 1);
  const cablenet::AvailableMemory fallback = cablenet::available_memory();
  CHECK(fallback.source == "MemAvailable in /proc/meminfo");
  CHECK(fallback.bytes > 1e8);
  if (before)
    setenv("CABLENET_MEMORY_AVAILABLE", saved.c_str(), 1);
  else
    unsetenv("CABLENET_MEMORY_AVAILABLE");
  CHECK(cablenet::format_gigabytes(1.234e9) == "1.23 GB");
  CHECK(cablenet::format_gigabytes(123.4e9) == "123 GB");
}
