// The "schedule" motion law (model.md M39): legs integrated in closed form, position
// continuous and velocity its derivative; the track it reports; its validation messages.
#include "elements/prescribed/schedule.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "core/registry.hpp"

namespace cablenet {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::unique_ptr<MotionLaw> schedule_from(const Json& j, Diagnostics& diag) {
  Environment env;
  BuildContext ctx{&env, nullptr, ""};
  Params p(j, "/nodes/0/motion", diag);
  return parse_motion(p, ctx);
}

/// 100 s straight at 2 m/s heading 0, a 180 deg starboard turn at 1 deg/s, a slowdown to
/// 1 m/s at 0.05 m/s^2 starting at t = 300 s (a straight gap before it), then straight on.
const Json kManoeuvre = {{"type", "schedule"},
                         {"speed", 2.0},
                         {"heading", 0.0},
                         {"legs",
                          {{{"type", "straight"}, {"duration", 100.0}},
                           {{"type", "turn"}, {"rate", 1.0}, {"angle", 180.0}},
                           {{"type", "speed_change"}, {"to_speed", 1.0}, {"rate", 0.05}, {"start", 300.0}}}}};

/// Messages of every problem, for CHECKs on wording.
std::string all(const Diagnostics& d) {
  std::string s;
  for (const auto& p : d.problems()) s += p.pointer + ": " + p.message + "\n";
  return s;
}

}  // namespace

TEST_CASE("schedule: velocity is the derivative of a continuous position", "[unit]") {
  Diagnostics diag;
  auto law = schedule_from(kManoeuvre, diag);
  REQUIRE(diag.ok());
  // Central differences with h = 1e-4 s have a truncation error |r'''| h^2/6 ~ 1e-10 m/s for
  // these accelerations (<= 0.05 m/s^2, turn rate 0.017 rad/s), and round-off ~ 1e-16 x 600 m / h.
  const double h = 1e-4;
  double worst = 0.0;
  for (double t = -5.0; t < 600.0; t += 0.37) {
    const Eigen::Vector3d fd = (law->position(t + h) - law->position(t - h)) / (2.0 * h);
    worst = std::max(worst, (fd - law->velocity(t)).norm());
  }
  CHECK(worst < 1e-8);
  // Continuity across every leg boundary (100, 280, 300, 320 s), to round-off.
  for (double tb : {100.0, 280.0, 300.0, 320.0}) {
    INFO("t = " << tb);
    CHECK((law->position(tb + 1e-9) - law->position(tb - 1e-9)).norm() < 1e-6);
    CHECK((law->velocity(tb + 1e-9) - law->velocity(tb - 1e-9)).norm() < 1e-6);
  }
  CHECK(law->position(0.0).norm() == 0.0);
}

TEST_CASE("schedule: a turn at a rate is a half circle of radius V/w", "[unit]") {
  Diagnostics diag;
  auto law = schedule_from(kManoeuvre, diag);
  REQUIRE(diag.ok());
  const double radius = 2.0 / (kPi / 180.0);  // V / w = 114.6 m
  // Starboard (heading increasing: towards +y) from (200, 0): centre (200, R).
  const Eigen::Vector3d centre(200.0, radius, 0.0);
  for (double t = 100.0; t <= 280.0; t += 10.0)
    CHECK((law->position(t) - centre).norm() == Approx(radius).epsilon(1e-12));
  CHECK((law->position(280.0) - Eigen::Vector3d(200.0, 2.0 * radius, 0.0)).norm() < 1e-9);
  CHECK((law->velocity(280.0) - Eigen::Vector3d(-2.0, 0.0, 0.0)).norm() < 1e-12);
  // Straight on to 300 s, then 20 s of slowing down: 20 s x mean 1.5 m/s.
  CHECK(law->position(320.0).x() == Approx(200.0 - 40.0 - 30.0).epsilon(1e-12));
  CHECK(law->velocity(500.0).x() == Approx(-1.0).epsilon(1e-12));
}

TEST_CASE("schedule: turns by radius and to a heading, port and starboard", "[unit]") {
  Diagnostics diag;
  const Json j = {
      {"type", "schedule"},
      {"speed", 3.0},
      {"heading", 90.0},
      {"legs",
       {{{"type", "turn"}, {"radius", 150.0}, {"to_heading", 0.0}},
        {{"type", "turn"}, {"radius", 150.0}, {"angle", 360.0}},
        {{"type", "turn"}, {"radius", 150.0}, {"to_heading", 270.0}, {"direction", "starboard"}}}}};
  auto law = schedule_from(j, diag);
  REQUIRE(diag.ok());
  const auto& s = dynamic_cast<const ScheduleMotion&>(*law);
  REQUIRE(s.legs().size() == 4);  // the three turns and the straight after them
  // Heading 90 -> 0 the shortest way is 90 deg to port: a quarter circle of 150 m at 3 m/s.
  CHECK(s.legs()[0].end == Approx(0.5 * kPi * 150.0 / 3.0).epsilon(1e-12));
  CHECK(s.legs()[0].turn_rate < 0.0);
  // Then a full circle to starboard: the ship ends where it started it.
  CHECK(s.legs()[1].end - s.legs()[1].start == Approx(2.0 * kPi * 150.0 / 3.0).epsilon(1e-12));
  CHECK((law->position(s.legs()[1].end) - law->position(s.legs()[1].start)).norm() < 1e-9);
  CHECK((law->position(s.legs()[0].end) - Eigen::Vector3d(150.0, 150.0, 0.0)).norm() < 1e-9);
  // Heading 0 to 270 to starboard is 270 deg the long way round (port would be 90).
  CHECK(s.legs()[2].turn_rate > 0.0);
  CHECK(s.legs()[2].end - s.legs()[2].start == Approx(1.5 * kPi * 150.0 / 3.0).epsilon(1e-12));
  CHECK(std::remainder(s.legs()[3].heading - 1.5 * kPi, 2.0 * kPi) == Approx(0.0).margin(1e-12));
}

TEST_CASE("schedule: the track lists every leg with its start state", "[unit]") {
  Diagnostics diag;
  auto law = schedule_from(kManoeuvre, diag);
  REQUIRE(diag.ok());
  const Json track = law->describe(Eigen::Vector3d(10.0, 0.0, 5.0));
  // straight, turn, the straight gap up to 300 s, slow-down, straight on.
  REQUIRE(track.size() == 5);
  CHECK(track[1]["leg"] == "turn");
  CHECK(track[1]["start [s]"].get<double>() == 100.0);
  CHECK(track[1]["end [s]"].get<double>() == Approx(280.0).epsilon(1e-12));
  CHECK(track[1]["position [m]"][0].get<double>() == Approx(210.0).epsilon(1e-12));
  CHECK(track[1]["position [m]"][2].get<double>() == 5.0);
  CHECK(track[1]["end_heading [deg]"].get<double>() == Approx(180.0).epsilon(1e-12));
  CHECK(track[3]["leg"] == "speed_change");
  CHECK(track[3]["end_speed [m/s]"].get<double>() == Approx(1.0).epsilon(1e-12));
  CHECK(track[4]["end [s]"].is_null());
}

TEST_CASE("schedule: bad legs are reported at their pointers", "[unit]") {
  const auto problems = [](const Json& legs, double speed = 2.0) {
    Diagnostics diag;
    schedule_from({{"type", "schedule"}, {"speed", speed}, {"legs", legs}}, diag);
    return all(diag);
  };
  CHECK_THAT(problems({{{"type", "turn"}, {"radius", 0.0}, {"angle", 90.0}}}),
             Catch::Contains("/nodes/0/motion/legs/0/radius"));
  CHECK_THAT(problems({{{"type", "turn"}, {"radius", -5.0}, {"angle", 90.0}}}), Catch::Contains("> 0"));
  CHECK_THAT(problems({{{"type", "turn"}, {"angle", 90.0}}}), Catch::Contains("exactly one of \"rate\""));
  CHECK_THAT(problems({{{"type", "turn"}, {"rate", 1.0}}}), Catch::Contains("exactly one of \"angle\""));
  CHECK_THAT(problems({{{"type", "turn"}, {"radius", 50.0}, {"angle", 90.0}}}, 0.0),
             Catch::Contains("needs the ship moving"));
  CHECK_THAT(problems({{{"type", "straight"}, {"duration", -1.0}}}), Catch::Contains("legs/0/duration"));
  CHECK_THAT(problems({{{"type", "speed_change"}, {"to_speed", 3.0}, {"duration", -2.0}}}),
             Catch::Contains("legs/0/duration"));
  CHECK_THAT(problems({{{"type", "straight"}, {"duration", 50.0}},
                       {{"type", "turn"}, {"rate", 1.0}, {"angle", 10.0}, {"start", 40.0}}}),
             Catch::Contains("legs/1/start: the leg starts at 40 s, before the previous leg ends at 50 s"));
  CHECK_THAT(problems({{{"type", "straight"}}, {{"type", "turn"}, {"rate", 1.0}, {"angle", 10.0}}}),
             Catch::Contains("legs/1: this leg has no \"start\""));
  CHECK_THAT(problems(Json::array()), Catch::Contains("/nodes/0/motion/legs: expected a non-empty array"));
  {
    Diagnostics diag;
    schedule_from({{"type", "schedule"}, {"speed", 2.0}}, diag);
    CHECK_THAT(all(diag), Catch::Contains("/nodes/0/motion/legs: expected a non-empty array"));
  }
  CHECK_THAT(problems({{{"type", "zigzag"}}}), Catch::Contains("legs/0/type"));
  CHECK_THAT(problems({{{"type", "straight"}, {"duration", 5.0}, {"speed", 3.0}}}),
             Catch::Contains("legs/0/speed: a straight leg keeps the speed") &&
                 Catch::Contains("\"type\": \"speed_change\", \"to_speed\""));
  // The unknown-key message lists every key a leg may have, "start" too.
  CHECK_THAT(problems({{{"type", "straight"}, {"duration", 5.0}, {"heading", 3.0}}}),
             Catch::Contains("legs/0/heading: unknown key \"heading\"; known keys: duration start type"));
  // An open straight leg ends at the next leg's explicit start: no problem.
  CHECK(
      problems({{{"type", "straight"}}, {{"type", "turn"}, {"rate", 1.0}, {"angle", 10.0}, {"start", 60.0}}})
          .empty());
}

TEST_CASE("schedule: a heave rides on the track, ramped in, at its own frequency", "[unit]") {
  Json j = kManoeuvre;
  j["heave"] = {{"amplitude", 1.5}, {"period", 10.0}, {"phase", 30.0}, {"ramp_time", 40.0}};
  Diagnostics diag;
  auto law = schedule_from(j, diag);
  REQUIRE(diag.ok());
  auto flat = schedule_from(kManoeuvre, diag);
  REQUIRE(diag.ok());
  const double w = 2.0 * kPi / 10.0;
  REQUIRE(law->excitation_frequency().has_value());
  CHECK(*law->excitation_frequency() == Approx(w).epsilon(1e-15));
  CHECK_FALSE(flat->excitation_frequency().has_value());
  // The horizontal track is the schedule's; the vertical offset is M39a exactly, zero before
  // the ramp starts and the full swell after it.
  double worst_track = 0.0, worst_heave = 0.0, worst_rate = 0.0;
  const double h = 1e-4;  // central differences: truncation a w^3 h^2/6 ~ 6e-10 m/s
  for (double t = -5.0; t < 600.0; t += 0.37) {
    const Eigen::Vector3d r = law->position(t), r0 = flat->position(t);
    worst_track = std::max(worst_track, (r - r0).head<2>().norm());
    const double rho = t <= 0.0 ? 0.0 : t >= 40.0 ? 1.0 : 0.5 * (1.0 - std::cos(kPi * t / 40.0));
    worst_heave = std::max(worst_heave, std::abs(r.z() - rho * 1.5 * std::cos(w * t + kPi / 6.0)));
    const Eigen::Vector3d fd = (law->position(t + h) - law->position(t - h)) / (2.0 * h);
    worst_rate = std::max(worst_rate, (fd - law->velocity(t)).norm());
  }
  CHECK(worst_track == 0.0);
  CHECK(worst_heave < 1e-14);
  CHECK(worst_rate < 1e-8);
  // The ramp is C1: no jump of the velocity where it starts or ends.
  for (double tb : {0.0, 40.0}) CHECK((law->velocity(tb + 1e-9) - law->velocity(tb - 1e-9)).norm() < 1e-6);
}

TEST_CASE("schedule: a bad heave is reported at its pointer", "[unit]") {
  const auto problems = [](const Json& heave) {
    Json j = kManoeuvre;
    j["heave"] = heave;
    Diagnostics diag;
    schedule_from(j, diag);
    return all(diag);
  };
  CHECK_THAT(problems({{"amplitude", 1.0}}), Catch::Contains("/nodes/0/motion/heave/period"));
  CHECK_THAT(problems({{"amplitude", 1.0}, {"period", 0.0}}),
             Catch::Contains("/nodes/0/motion/heave/period"));
  CHECK_THAT(problems({{"amplitude", -1.0}, {"period", 8.0}}),
             Catch::Contains("/nodes/0/motion/heave/amplitude"));
  CHECK_THAT(problems({{"amplitude", 1.0}, {"period", 8.0}, {"height", 2.0}}),
             Catch::Contains("heave/height: unknown key"));
  CHECK_THAT(problems(3.0), Catch::Contains("/nodes/0/motion/heave"));
}

}  // namespace cablenet
