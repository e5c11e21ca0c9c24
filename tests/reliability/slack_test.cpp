// Slack cables (docs/reliability.md, "Slack cables"): T <= 0 makes the cable equations
// singular (T multiplies the angle derivatives, model.md M14), and the scheme has no
// regularisation, so a run stops cleanly at the first step with a slack node: exit 3, a
// message naming cable, node, arclength, time and tension, and outputs free of NaN/Inf.
#include <catch2/catch.hpp>
#include <cmath>

#include "elements/cable/cable.hpp"
#include "tests/reliability/results_checks.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"

namespace {

using cablenet::testing::check_csv;
using cablenet::testing::number_after;

/// A 4-segment cable with its blocks declared, and a state vector for it.
struct SlackRig {
  cablenet::BlockRegistry blocks;
  cablenet::Cable cable{
      "rope", "/cables/0", {2.7, 0.02, 0.02, 2.0, 2e7}, {10.0, 10.0, 20.0, 20.0}, cablenet::Environment{}};
  std::vector<int> offsets;
  std::vector<double> x;
  SlackRig() {
    cable.declare(blocks);
    for (int j = 0; j <= 4; ++j) offsets.push_back(6 * j);
    x.assign(30, 0.0);
  }
  void tensions(std::initializer_list<double> T) {
    int j = 0;
    for (double t : T) x[6 * j++ + cablenet::kTension] = t;
  }
  std::optional<std::string> report() const {
    return cable.slack_report(cablenet::StateView(offsets, x.data(), x.data()), cablenet::kSlackTension);
  }
};

}  // namespace

TEST_CASE("Cable::slack_report names the slackest node, its arclength and tension", "[reliability]") {
  SlackRig rig;
  rig.tensions({500.0, 200.0, 10.0, 1.0, 0.01});  // taut: every node above 1 mN
  CHECK_FALSE(rig.report().has_value());

  rig.tensions({500.0, 200.0, -3.5, 0.0, 0.01});  // nodes 2 and 3 slack, node 2 the slackest
  REQUIRE(rig.report().has_value());
  CHECK_THAT(*rig.report(),
             Catch::Contains("cable 'rope' mesh node 2 (s = 20 m of 60 m) has tension -3.5 N"));
  CHECK_THAT(*rig.report(), Catch::Contains("2 of its 5 nodes"));

  rig.tensions({500.0, 200.0, 10.0, 1.0, 0.001});  // exactly at the threshold counts as slack
  REQUIRE(rig.report().has_value());
  CHECK_THAT(*rig.report(), Catch::Contains("mesh node 4 (s = 60 m"));

  rig.tensions({500.0, NAN, -3.5, 1.0, 1.0});  // a non-finite tension is the worst of all
  REQUIRE(rig.report().has_value());
  CHECK_THAT(*rig.report(), Catch::Contains("mesh node 1 (s = 10 m"));
}

TEST_CASE("A ship reversing towards its drogue slackens the rope: clean stop, exit 3, finite outputs",
          "[reliability]") {
  cablenet::testing::TempDir dir;
  const std::string out = (dir.path / "res").string();
  const std::string topology = cablenet::testing::source_path("tests/reliability/cases/slack_drogue.json");
  const auto r = cablenet::testing::run_cablenet("run " + topology + " --quiet --out " + out);
  CAPTURE(r.output);
  CHECK(r.exit_code == 3);
  // Where and when: cable, node, arclength, tension, time; and why the run cannot go on.
  CHECK_THAT(r.output, Catch::Contains("slack cable at t = "));
  CHECK_THAT(r.output, Catch::Contains("cable 'tow_rope' mesh node "));
  CHECK_THAT(r.output, Catch::Contains(" m of 60 m) has tension "));
  CHECK_THAT(r.output, Catch::Contains("cannot continue through slack"));
  CHECK_THAT(r.output, Catch::Contains("no regularisation"));
  const double t_slack = number_after(r.output, "slack cable at t = ");
  const double tension = number_after(r.output, " m) has tension ");
  CHECK(tension <= cablenet::kSlackTension);
  // The rope stays taut while the ship tows at constant speed (to 5 s) and only loses its
  // tension once the ship has decelerated (it reverses between 5 and 7 s).
  CHECK(t_slack > 5.0);
  CHECK(t_slack < 12.0);

  const std::vector<std::string> problems = cablenet::testing::check_results_folder(out);
  CAPTURE(problems);
  CHECK(problems.empty());
  // Every recorded step is taut: both end tensions and every shape tension above the threshold.
  for (const char* column : {"tension_start [N]", "tension_end [N]"}) {
    const cablenet::testing::CsvCheck c = check_csv(out + "/cables/tow_rope.csv", column);
    CHECK(c.last_time < t_slack);
    CHECK(c.last_time == Approx(t_slack - 0.2).margin(0.2));
    for (double T : c.column) CHECK(T > cablenet::kSlackTension);
  }
  const cablenet::testing::CsvCheck shapes = check_csv(out + "/shapes.csv", "tension [N]");
  REQUIRE(!shapes.column.empty());
  for (double T : shapes.column) CHECK(T > cablenet::kSlackTension);
  CHECK(shapes.last_time < t_slack);
  const auto summary = cablenet::testing::read_summary(out);
  CHECK(summary["completed"] == false);
  CHECK_THAT(summary["stop_reason"].get<std::string>(), Catch::Contains("slack cable"));
  CHECK(summary["time_reached"].get<double>() < t_slack);
}

TEST_CASE("A steady state with a slack cable is refused before any step", "[reliability]") {
  // A weightless 100 m cable between anchors 80 m apart in still water: nothing pulls it taut,
  // so it has no steady shape with tension (a real cable would hang slack, which this model
  // cannot represent). The steady start's first guess finds that before any Newton iteration.
  cablenet::testing::TempDir dir;
  const std::string out = (dir.path / "res").string();
  const std::string topology = cablenet::testing::source_path("tests/reliability/cases/steady_slack.json");
  const auto r = cablenet::testing::run_cablenet("run " + topology + " --quiet --out " + out);
  CAPTURE(r.output);
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.output, Catch::Contains("slack cable in the steady state: cable 'loose' (/cables/0): it weighs "
                                       "nothing in water and is longer (100 m) than the 80 m between its ends"));
  CHECK_THAT(r.output, Catch::Contains("no regularisation"));
  CHECK_FALSE(std::filesystem::exists(out));  // nothing was written, so nothing non-finite either
}
