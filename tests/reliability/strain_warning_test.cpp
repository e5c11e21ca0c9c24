// The implausible-strain warning (docs/reliability.md, "Implausible strain"): a cable whose
// strain T/EA passes 1% in the steady state or at any step is named once on stderr and in
// summary.json's "warnings" with its pointer, its largest strain and the time it first passed
// the bound; a cable just under the bound gives no warning.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/element.hpp"
#include "tests/reliability/results_checks.hpp"
#include "tests/support/process.hpp"
#include "tests/support/results_folder.hpp"

namespace fs = std::filesystem;
using cablenet::testing::run_cablenet;
using cablenet::testing::slurp;
using cablenet::testing::TempDir;

namespace {

/// A ship towing a 2 t (in water) ball depressor on 100 m of cable of axial stiffness `ea`
/// [N] at 2 m/s, 3 s: the top tension is about 20 kN, so EA 1e6 N stretches it about 2%.
std::string tow_with_stiffness(const TempDir& dir, double ea) {
  const nlohmann::json j = cablenet::testing::depressor_tow(
      "soft_tow", {{"type", "constant_velocity"}, {"velocity", {-2.0, 0.0, 0.0}}}, ea);
  return dir.file("tow.json", j.dump(2));
}

struct Outcome {
  cablenet::testing::ProcessResult run;
  nlohmann::json summary;
  double max_tension = 0.0;  ///< [N] over both ends and the whole run (the summary's statistics)
};

Outcome run_tow(const TempDir& dir, double ea, const std::string& name) {
  Outcome o;
  const fs::path out = dir.path / name;
  o.run = run_cablenet("run " + tow_with_stiffness(dir, ea) + " --out " + out.string() + " --quiet");
  o.summary = nlohmann::json::parse(slurp(out / "summary.json"));
  const auto& tow = o.summary["cables"]["tow"];
  o.max_tension =
      std::max(tow["tension_start [N]"]["max"].get<double>(), tow["tension_end [N]"]["max"].get<double>());
  return o;
}

}  // namespace

TEST_CASE("a cable stretched 2% is warned about once, in the log and the summary; 0.95% is not",
          "[reliability]") {
  TempDir dir;
  const double ea = 1.0e6;
  const Outcome soft = run_tow(dir, ea, "soft");
  INFO(soft.run.output);
  REQUIRE(soft.run.exit_code == 0);  // a warning, not a refusal: the run completes
  CHECK(soft.summary["completed"] == true);
  // The largest tension of a hanging tow is at its top (the cable's weight adds up the way up),
  // so the largest strain over the mesh is the largest end tension over EA, exactly.
  const double strain = soft.max_tension / ea;
  REQUIRE(strain > 0.015);
  REQUIRE(strain < 0.03);
  const nlohmann::json& w = soft.summary["warnings"];
  REQUIRE(w.size() == 1);
  CHECK(w[0]["cable"] == "tow");
  CHECK(w[0]["pointer"] == "/cables/0");
  CHECK(w[0]["max_strain"].get<double>() == Approx(strain).epsilon(1e-12));
  CHECK(w[0]["bound"].get<double>() == cablenet::kStrainWarning);
  CHECK(w[0]["first_exceeded [s]"].get<double>() == 0.0);  // already in the steady state
  // One line on stderr for the cable, however many steps exceed the bound (all ten here).
  const std::string line = "cablenet: warning: cable 'tow' (/cables/0) is stretched ";
  const std::size_t at = soft.run.output.find(line);
  REQUIRE(at != std::string::npos);
  CHECK(soft.run.output.find(line, at + 1) == std::string::npos);
  CHECK(soft.run.output.find("at t = 0 s, above the 1% a real cable bears") != std::string::npos);

  // A stiffness for 0.95% at that tension: the tension barely changes with the stretch, so the
  // run stays under the bound (checked from its own summary) and says nothing.
  const double under_ea = soft.max_tension / 0.0095;
  const Outcome stiff = run_tow(dir, under_ea, "stiff");
  INFO(stiff.run.output);
  REQUIRE(stiff.run.exit_code == 0);
  const double under = stiff.max_tension / under_ea;
  REQUIRE(under > 0.009);
  REQUIRE(under < cablenet::kStrainWarning);
  CHECK(stiff.summary["warnings"].empty());
  CHECK(stiff.run.output.find("warning") == std::string::npos);
}
