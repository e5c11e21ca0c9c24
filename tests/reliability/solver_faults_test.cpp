// Solver faults (docs/reliability.md, "Solver faults"): a manoeuvre the system cannot
// follow stops the run with exit 3 and a message naming the time, the equation with the
// largest residual and the step sizes tried, while every result up to the last converged
// step stays complete and finite. The failure is forced physically (the ship's prescribed
// motion), never by starving Newton of iterations. Also: the results writer never writes a
// non-finite number, whole steps or nothing.
#include <catch2/catch.hpp>
#include <regex>

#include "io/results.hpp"
#include "tests/reliability/results_checks.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"

namespace {

using cablenet::testing::check_csv;
using cablenet::testing::check_results_folder;
using cablenet::testing::number_after;
using cablenet::testing::source_path;

struct FaultCase {
  const char* file;       ///< under tests/reliability/cases/
  const char* failure;    ///< Newton's reason, as printed
  double manoeuvre_time;  ///< [s] when the impossible motion starts
};

}  // namespace

TEST_CASE("An impossible manoeuvre stops the run with exit 3, a precise message and intact results",
          "[reliability]") {
  const FaultCase c = GENERATE(FaultCase{"teleport_ship.json", "the residual is not finite", 3.0},
                               FaultCase{"sprint_ship.json", "no convergence in 25 iterations", 3.0});
  CAPTURE(c.file);
  cablenet::testing::TempDir dir;
  const std::string out = (dir.path / "res").string();
  const std::string topology = source_path(std::string("tests/reliability/cases/") + c.file);

  // Control: up to just before the manoeuvre the same tow runs normally.
  const auto control = cablenet::testing::run_cablenet("run " + topology + " --quiet --duration 2.8 --out " +
                                                       (dir.path / "control").string());
  REQUIRE(control.exit_code == 0);

  const auto r = cablenet::testing::run_cablenet("run " + topology + " --quiet --out " + out);
  CAPTURE(r.output);
  CHECK(r.exit_code == 3);
  // The message: simulated time, the step, Newton's reason, the equation with the largest
  // residual (element type, id, block, row name), every step size tried.
  const double t_fail = number_after(r.output, "Newton did not converge at t = ");
  const double t_target = number_after(r.output, " s to ");
  CHECK(t_fail >= c.manoeuvre_time);
  CHECK(t_fail < c.manoeuvre_time + 0.2);
  CHECK(t_target == Approx(c.manoeuvre_time + 0.2));
  CHECK_THAT(r.output, Catch::Contains(c.failure));
  // "largest residual in cable 'tow' segment 4, tangential momentum (scaled ...)".
  CHECK(std::regex_search(r.output, std::regex("largest residual in (cable|ball_depressor) '(tow|depressor)' "
                                               "[a-z0-9 ]+, [a-z ]*[a-z]( \\(/[a-z0-9/]+\\))? \\((scaled [0-9]|not finite\\))")));
  CHECK_THAT(r.output, !Catch::Contains("scaled inf") && !Catch::Contains("scaled nan"));
  CHECK_THAT(r.output, Catch::Contains("Tried dt = 0.2 0.1 0.05 0.025 0.0125 0.00625 0.003125 s"));
  CHECK_THAT(r.output, Catch::Contains("Results up to t = "));

  // Results: complete rows, finite numbers, the histories end at the last converged step
  // (the steady tow up to the manoeuvre), summary.json says it did not complete.
  const std::vector<std::string> problems = check_results_folder(out);
  CAPTURE(problems);
  CHECK(problems.empty());
  for (const char* f : {"/nodes/ship.csv", "/nodes/depressor.csv", "/cables/tow.csv", "/solver.csv"}) {
    const cablenet::testing::CsvCheck csv = check_csv(out + f, "tension_start [N]");
    CAPTURE(f);
    CHECK(csv.last_time == Approx(c.manoeuvre_time));
    CHECK(csv.last_time <= t_fail);
    CHECK(csv.rows >= 15);
  }
  // Before the manoeuvre the tow is steady: the top tension is the steady one throughout.
  const cablenet::testing::CsvCheck tow = check_csv(out + "/cables/tow.csv", "tension_start [N]");
  REQUIRE(!tow.column.empty());
  for (double T : tow.column) CHECK(T == Approx(tow.column.front()).epsilon(1e-6));
  const auto summary = cablenet::testing::read_summary(out);
  CHECK(summary["completed"] == false);
  CHECK_THAT(summary["stop_reason"].get<std::string>(), Catch::Contains("Newton did not converge"));
  CHECK(summary["time_reached"].get<double>() <= t_fail + 1e-9);
  // Sub-steps taken before the halvings ran out are rolled back: the run ends where its
  // histories end.
  CHECK(summary["time_reached"].get<double>() == Approx(c.manoeuvre_time));
  CHECK(summary["solver"]["step_retries"].get<long>() >= 6);
}

TEST_CASE("The results writer refuses a step with a non-finite value and writes nothing of it",
          "[reliability]") {
  // A run of the single tow; its fourth step is recorded with dt = NaN, which must not reach
  // any file: the step is refused whole (SolverError) and the files end at step three.
  cablenet::Json j = cablenet::testing::read_json_file("examples/single_tow.json");
  j["simulation"]["duration"] = 1.2;
  cablenet::testing::Run run(j);
  cablenet::testing::TempDir dir;
  const std::string out = (dir.path / "res").string();
  cablenet::ResultsWriter writer(run.topology, *run.sim, out);
  writer.begin(cablenet::SteadyReport{});
  for (int k = 0; k < 3; ++k) {
    run.sim->step(0.3);
    writer.record_step(0.3);
  }
  run.sim->step(0.3);
  CHECK_THROWS_AS(writer.record_step(NAN), cablenet::SolverError);
  CHECK_THROWS_WITH(writer.record_step(INFINITY), Catch::Contains("non-finite time step"));
  writer.finish(false, "test: a non-finite step", 0.0, "test");

  const std::vector<std::string> problems = check_results_folder(out);
  CAPTURE(problems);
  CHECK(problems.empty());
  for (const char* f : {"/nodes/ship.csv", "/nodes/depressor.csv", "/cables/primary.csv"}) {
    const cablenet::testing::CsvCheck csv = check_csv(out + f);
    CAPTURE(f);
    CHECK(csv.rows == 4);  // the steady state and three steps
    CHECK(csv.last_time == Approx(0.9));
  }
  CHECK(check_csv(out + "/solver.csv").rows == 3);
  CHECK(cablenet::testing::read_summary(out)["completed"] == false);
}
