// The warning about waves the time step resolves poorly (docs/reliability.md, "Waves shorter than
// the time step resolves"): components with fewer than 8 steps a period are counted with their
// share of the sea's variance, in the log and in summary.json, and the run goes on.
#include "io/wave_resolution.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/reliability/results_checks.hpp"
#include "tests/support/process.hpp"
#include "tests/support/results_folder.hpp"

namespace fs = std::filesystem;
using cablenet::testing::run_cablenet;
using cablenet::testing::slurp;
using cablenet::testing::TempDir;

TEST_CASE("wave components under 8 steps a period are counted with their share of the sea", "[reliability]") {
  cablenet::Waves w;
  w.components = {{1.0, 10.0, 0.0, 0.0}, {0.5, 6.0, 1.0, 0.0}, {0.0, 1.0, 0.0, 0.0}};
  // dt 0.75 s: 13.3 and 8 steps a period; the calm component does not count.
  CHECK(cablenet::wave_resolution_warning(w, 0.75).is_null());
  // dt 1 s: the 6 s component has 6 steps, a fifth of the variance (0.125 of 0.625).
  const cablenet::Json one = cablenet::wave_resolution_warning(w, 1.0);
  REQUIRE(!one.is_null());
  CHECK(one["components_under_bound"] == 1);
  CHECK(one["components"] == 2);
  CHECK(one["shortest_period [s]"] == 6.0);
  CHECK(one["variance_share"].get<double>() == Approx(0.2).epsilon(1e-14));
  CHECK(one["pointer"] == "/environment/waves");
  CHECK(cablenet::describe_wave_resolution(one).find("a dt of 0.75 s resolves them all") !=
        std::string::npos);
  CHECK(cablenet::wave_resolution_warning(w, 2.0)["variance_share"] == 1.0);
}

TEST_CASE("a run in waves too short for its dt warns in the log and the summary, and completes",
          "[reliability]") {
  TempDir dir;
  nlohmann::json j = cablenet::testing::depressor_tow(
      "tow_in_short_waves", {{"type", "constant_velocity"}, {"velocity", {-2.0, 0.0, 0.0}}}, 2.0e7);
  j["environment"] = {{"waves", {{"components", {{{"amplitude", 0.2}, {"period", 2.0}}}}}}};
  const std::string file = dir.file("tow.json", j.dump(2));
  for (const bool fine : {false, true}) {
    const fs::path out = dir.path / (fine ? "fine" : "coarse");
    // The fixture's dt 0.3 s gives 6.7 steps a period; 0.25 s gives 8.
    const auto run = run_cablenet("run " + file + " --out " + out.string() + (fine ? " --dt 0.25" : ""));
    INFO(run.output);
    REQUIRE(run.exit_code == 0);
    const nlohmann::json summary = nlohmann::json::parse(slurp(out / "summary.json"));
    CHECK(summary["completed"] == true);
    const bool warned =
        run.output.find("1 of the 1 wave components have fewer than 8 steps") != std::string::npos;
    CHECK(warned == !fine);
    CHECK(summary["warnings"].size() == (fine ? 0u : 1u));
  }
}
