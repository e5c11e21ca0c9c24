// The shipped towed array in a 180 deg turn (topologies/towed_array_turn.json, the full 1 km,
// 500-segment file: it runs in about a second). During the turn the array's tail cuts inside
// the ship's circle; once the ship runs straight again, the whole array comes back onto the
// ship's track.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "core/params.hpp"
#include "elements/cable/cable.hpp"
#include "elements/prescribed/motion.hpp"
#include "elements/prescribed/prescribed_node.hpp"
#include "elements/prescribed/schedule.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/process.hpp"

namespace {

using cablenet::Json;
using cablenet::ScheduleLeg;
using cablenet::testing::Run;

/// Every node's max_position_gap [m] of `cablenet run FILE --duration D` (summary.json).
Json max_gaps(const cablenet::testing::TempDir& dir, const std::string& file, const std::string& name,
              double duration) {
  const std::string out = (dir.path / name).string();
  const auto r = cablenet::testing::run_cablenet("run " + file + " --out " + out + " --quiet --duration " +
                                                 std::to_string(duration));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  std::ifstream in(out + "/summary.json");
  const Json summary = Json::parse(in);  // named: a range-for would not keep a temporary alive
  Json gaps;
  for (const auto& [id, node] : summary["nodes"].items()) gaps[id] = node["max_position_gap [m]"];
  return gaps;
}

}  // namespace

TEST_CASE("towed array turn: the tail cuts inside the turn and returns to the track", "[validation]") {
  Run run(cablenet::testing::read_json_file("topologies/towed_array_turn.json"));
  const auto& ship = dynamic_cast<const cablenet::PrescribedNode&>(run.node("ship"));
  const auto& legs = dynamic_cast<const cablenet::ScheduleMotion&>(ship.motion()).legs();
  // The turn and its circle, from the file's schedule (M39).
  const ScheduleLeg* turn = nullptr;
  for (const ScheduleLeg& l : legs)
    if (l.kind == ScheduleLeg::Kind::kTurn) turn = &l;
  REQUIRE(turn);
  const double radius = turn->speed / std::abs(turn->turn_rate);
  const double side = turn->turn_rate > 0.0 ? 1.0 : -1.0;  // starboard: centre towards +90 deg
  const Eigen::Vector3d start = ship.base() + turn->origin;
  const Eigen::Vector2d centre(start.x() - side * radius * std::sin(turn->heading),
                               start.y() + side * radius * std::cos(turn->heading));
  // The straight run after the turn: a line through the ship along its final heading.
  const double psi_end = turn->heading_at(turn->end);
  const Eigen::Vector2d along(std::cos(psi_end), std::sin(psi_end));
  const Eigen::Vector2d on_track = (ship.base() + turn->position(turn->end)).head<2>();
  const auto off_track = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d d = p.head<2>() - on_track;
    return std::abs(d.x() * along.y() - d.y() * along.x());
  };

  const double dt = run.topology.settings.dt, duration = run.topology.settings.duration;
  const auto steps = static_cast<int>(std::lround(duration / dt));
  double closest = 1e300, ship_off_circle = 0.0;
  for (int n = 1; n <= steps; ++n) {
    run.sim->step(dt);
    const double t = n * dt;
    const Eigen::Vector3d tail = run.node("drogue").position();
    closest = std::min(closest, (tail.head<2>() - centre).norm());
    if (t > turn->start && t < turn->end)
      ship_off_circle = std::max(ship_off_circle,
                                 std::abs((run.node("ship").position().head<2>() - centre).norm() - radius));
  }
  REQUIRE(run.sim->time() == Approx(duration));
  // Sanity: the ship itself was on its circle.
  CHECK(ship_off_circle < 1e-9 * radius);
  // The tail cut inside the ship's circle: by about half the radius here (212 m of 400 m);
  // 0.9 R asks for a cut far beyond anything numerical.
  INFO("radius " << radius << " m; closest tail approach to the turn's centre " << closest << " m");
  CHECK(closest < 0.9 * radius);
  // At the end (1400 s, 3.5 array lengths of run, after the turn) every mesh node of the
  // array, the drogue and the depressor are within 5% of the radius of the ship's track.
  double worst = off_track(run.node("drogue").position());
  for (const Eigen::Vector3d& p : run.shape("array")) worst = std::max(worst, off_track(p));
  worst = std::max(worst, off_track(run.node("depressor").position()));
  INFO("largest distance from the ship's track at the end " << worst << " m (" << 100.0 * worst / radius
                                                            << "% of the radius)");
  CHECK(worst < 0.05 * radius);
  // Behind the ship, not beside it: the tail trails the ship by about the array's length.
  CHECK((run.node("drogue").position() - run.node("ship").position()).head<2>().dot(along) < -900.0);
}

TEST_CASE("towed array turn from a velocity table: every position gap stays at the schedule's level",
          "[validation]") {
  // The shipped turn, its ship driven instead by the schedule's own velocity tabulated every
  // second (knots inside every 2 s step). Issue: pointwise imposition let the track drift 0.05 m
  // in a turn; M38 keeps the cable end on the path but for the bounded quadrature error of a
  // step holding a knot (g), and the ship's cable ends are placed on that track
  // (PrescribedNode::port_position), so no node's reconstruction differs from its own motion
  // by more than the schedule run's (the solver's tolerance, 1e-7 m here; 1e-5 m at the
  // drogue, 1 km of cable away). Before port_position followed the track: 2.6e-3 m.
  Json topo = cablenet::testing::read_json_file("topologies/towed_array_turn.json");
  const Json schedule = topo["nodes"][0]["motion"];
  cablenet::Diagnostics diag;
  cablenet::Params p(schedule, "/nodes/0/motion", diag);
  cablenet::Environment env;
  const auto law = cablenet::parse_motion(p, cablenet::BuildContext{&env, nullptr, ""});
  REQUIRE(diag.ok());
  const double duration = 800.0;  // the turn is 200-703 s
  std::string table = "t,vx,vy,vz\n";
  for (int k = 0; k <= static_cast<int>(duration) + 2; ++k) {
    const Eigen::Vector3d v = law->velocity(k);
    char row[160];
    std::snprintf(row, sizeof row, "%d,%.17g,%.17g,%.17g\n", k, v.x(), v.y(), v.z());
    table += row;
  }
  cablenet::testing::TempDir dir;
  dir.file("velocity.csv", table);
  const std::string with_schedule = dir.file("schedule.json", topo.dump());
  topo["nodes"][0]["motion"] = {{"type", "time_series"}, {"file", "velocity.csv"}, {"quantity", "velocity"}};
  const std::string with_table = dir.file("table.json", topo.dump());
  const Json reference = max_gaps(dir, with_schedule, "schedule", duration);
  const Json tabled = max_gaps(dir, with_table, "table", duration);
  for (const auto& [id, gap] : tabled.items()) {
    INFO(id << ": largest gap " << gap << " m from the table, " << reference[id] << " m from the schedule");
    CHECK(gap.get<double>() <= 1.5 * reference[id].get<double>() + 1e-8);
  }
}

TEST_CASE("towed array turn in a swell: the tow point's track is on its heave (M39a) at every level",
          "[validation]") {
  // The shipped turn with the schedule's heave: 0.5 m at 12 s, ramped in over 24 s, at dt = 2 s
  // (omega dt = 1.05). The ship's cable end velocity is an unknown, imposed through M6; its
  // trapezoidal track is on the path only if the heave's velocity is the exact derivative of its
  // position (a velocity off by 1% would put the track 1% of the heave off, a phase error of
  // the schedule's heave would show at once).
  Json topo = cablenet::testing::read_json_file("topologies/towed_array_turn.json");
  const double amplitude = 0.5, period = 12.0;
  topo["nodes"][0]["motion"]["heave"] = {{"amplitude", amplitude}, {"period", period}, {"ramp_time", 24.0}};
  Run run(topo);
  const auto& ship = dynamic_cast<const cablenet::PrescribedNode&>(run.node("ship"));
  const cablenet::CableBase* lead_in = nullptr;
  for (const auto& link : run.topology.model->links)
    if (link.cable->id() == "lead_in") lead_in = link.cable;
  REQUIRE(lead_in);
  const auto end_velocity = [&] {
    const double* y = run.sim->view().cur(lead_in->node_blocks().front());
    const cablenet::CableFrame<double> f = cablenet::cable_frame(y[cablenet::kTheta], y[cablenet::kPhi]);
    return Eigen::Vector3d(
        lead_in->angle_frame() *
        cablenet::to_eigen(cablenet::from_local(f, y[cablenet::kVt], y[cablenet::kVn], y[cablenet::kVb])));
  };
  const double dt = run.topology.settings.dt, alpha = run.topology.settings.solver.alpha;
  double track = ship.base().z() + ship.motion().position(0.0).z(), worst = 0.0, highest = 0.0;
  Eigen::Vector3d v_old = end_velocity();
  for (int n = 1; n * dt <= 300.0; ++n) {
    run.sim->step(dt);
    const Eigen::Vector3d v_new = end_velocity();
    track += dt * (alpha * v_new.z() + (1.0 - alpha) * v_old.z());  // M6
    v_old = v_new;
    const double zeta = ship.base().z() + ship.motion().position(n * dt).z();
    worst = std::max(worst, std::abs(track - zeta));
    highest = std::max(highest, std::abs(zeta - ship.base().z()));
  }
  INFO("the tow point's track: largest distance from its heave " << worst << " m");
  CHECK(highest == Approx(amplitude).epsilon(0.01));  // the swell was there
  CHECK(worst < 1e-9 * amplitude);
}
