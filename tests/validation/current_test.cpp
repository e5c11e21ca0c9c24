// Validation of the water current (docs/model.md M34-M36): a tow in still water against the
// same ship moving with the water (Galilean consistency), a sheared current's steady shape
// against an independent integration of the steady cable equations written here, a drogue's
// tail trailing along the flow through the water, and the order in dt of the predicted depth
// (M36).
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "elements/point_body/point_body.hpp"
#include "elements/vehicle6dof/vehicle6dof.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/time_order.hpp"

namespace {

using cablenet::CableEnd;
using cablenet::Json;
using cablenet::testing::Run;

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------- Galilean consistency

/// The shipped two-part tow with a tight Newton tolerance, towed at its 6.28 m/s in still
/// water, or held at speed 0 in a uniform current of +6.28 m/s i (the same motion through the
/// water). The encounter frequency is given: the wave path's own (M22) is computed from the
/// speed over ground.
Json two_part_tow(bool moving_water) {
  Json j = cablenet::testing::read_json_file("topologies/two_part_tow.json");
  Json& m = j["nodes"][0]["motion"];
  const double v0 = m["speed"];
  const double k = std::pow(2.0 * kPi / 6.0, 2) / 9.81;
  m["encounter_frequency"] = k * v0 + 2.0 * kPi / 6.0;
  if (moving_water) {
    m["speed"] = 0.0;
    j["environment"]["current"] = {{"velocity", {v0, 0.0, 0.0}}};
  }
  j["simulation"]["newton"] = {{"tolerance", 1e-11}};
  return j;
}

/// Largest difference of the two runs: shapes relative to the ship over the total cable
/// length, tensions over the largest tension, and the vehicle's attitude [rad].
struct Difference {
  double shape = 0.0, tension = 0.0, attitude = 0.0;
};

Difference compare(Run& a, Run& b) {
  Difference d;
  double length = 0.0, t_max = 0.0;
  for (const auto& link : a.topology.model->links) length += link.cable->length();
  const Eigen::Vector3d ship_a = a.node("ship").position(), ship_b = b.node("ship").position();
  for (const auto& link : a.topology.model->links) {
    const std::string id = link.cable->id();
    const auto pa = a.shape(id), pb = b.shape(id);
    const auto& blocks_a = a.cable(id).node_blocks();
    const auto& blocks_b = b.cable(id).node_blocks();
    for (std::size_t k = 0; k < pa.size(); ++k) {
      d.shape = std::max(d.shape, ((pa[k] - ship_a) - (pb[k] - ship_b)).norm());
      const double ta = a.sim->view().cur(blocks_a[k])[cablenet::kTension];
      const double tb = b.sim->view().cur(blocks_b[k])[cablenet::kTension];
      t_max = std::max(t_max, std::abs(ta));
      d.tension = std::max(d.tension, std::abs(ta - tb));
    }
  }
  d.shape /= length;
  d.tension /= t_max;
  const auto& va = dynamic_cast<const cablenet::Vehicle6Dof&>(a.node("vehicle"));
  const auto& vb = dynamic_cast<const cablenet::Vehicle6Dof&>(b.node("vehicle"));
  d.attitude = (va.attitude() - vb.attitude()).cwiseAbs().maxCoeff();
  return d;
}

}  // namespace

TEST_CASE("uniform current: a tow in still water and the ship moving with the water agree (model.md M34)",
          "[validation]") {
  Run still(two_part_tow(false), "still water");
  Run moving(two_part_tow(true), "moving water");
  // The discrete equations are the same functions of T, theta, phi and the velocities through
  // the water (docs/model.md 4.1), so the runs differ by rounding only: measured 1e-13..1e-12
  // relative, far inside the brief's 1e-9.
  constexpr double kTolerance = 1e-9;
  Difference d = compare(still, moving);
  INFO("steady: shape " << d.shape << ", tension " << d.tension << ", attitude " << d.attitude << " rad");
  CHECK(d.shape < kTolerance);
  CHECK(d.tension < kTolerance);
  CHECK(d.attitude < kTolerance);
  // 60 s of the head-sea wave path (ship heave, surge and sway) at the shipped dt.
  const double dt = still.topology.settings.dt;
  for (int k = 0; k < 200; ++k) {
    still.sim->step(dt);
    moving.sim->step(dt);
  }
  d = compare(still, moving);
  INFO("after 60 s in waves: shape " << d.shape << ", tension " << d.tension << ", attitude " << d.attitude);
  CHECK(d.shape < kTolerance);
  CHECK(d.tension < kTolerance);
  CHECK(d.attitude < kTolerance);
  // The water really moves: the ship of the second run stays where it started (but for the
  // wave path's surge and sway of at most 8.1 m), the first has gone 60 * 6.28 m.
  CHECK(std::abs(moving.node("ship").position().x() - still.node("ship").position().x() - 6.28 * 60.0) <
        1e-6);
}

namespace {

// ---------------------------------------------------------------- independent steady integration

/// The sheared profile of these tests (m, m/s): strong at the surface, weaker and turning
/// with depth, still below 120 m.
const Json kProfile =
    Json::parse(R"([[0.0, [0.8, 0.3, 0.0]], [40.0, [0.4, 0.4, 0.0]], [120.0, [0.0, 0.0, 0.0]]])");

Eigen::Vector3d profile_at(const Json& profile, double z) {
  // Linear between rows, held beyond the ends (written here, not the framework's Current).
  std::vector<double> depths;
  std::vector<Eigen::Vector3d> u;
  for (const Json& row : profile) {
    depths.push_back(row[0]);
    u.emplace_back(row[1][0], row[1][1], row[1][2]);
  }
  if (z <= depths.front()) return u.front();
  if (z >= depths.back()) return u.back();
  std::size_t k = 0;
  while (z > depths[k + 1]) ++k;
  const double f = (z - depths[k]) / (depths[k + 1] - depths[k]);
  return u[k] + f * (u[k + 1] - u[k]);
}

/// A steel cable type (m, d, Ct, Cn, EA) in the water of a current profile.
struct Steel {
  double m = 2.7, d = 0.02, ct = 0.02, cn = 2.0, ea = 2.0e7;
  double rho = 1025.0, g = 9.81;
  Json profile = kProfile;
  double w() const { return (m - rho * kPi * d * d / 4.0) * g; }
};

/// dF/ds and dR/ds of the steady cable in a rigid tow at U through a current U_c(z): the
/// drag of model.md M3 on the flow U - U_c(z), split along and across the tangent.
void steady_rates(const Steel& c, const Eigen::Vector3d& U, const Eigen::Vector3d& F,
                  const Eigen::Vector3d& R, Eigen::Vector3d& dF, Eigen::Vector3d& dR) {
  const double T = F.norm();
  const Eigen::Vector3d t = F / T;
  const Eigen::Vector3d flow = U - profile_at(c.profile, R.z());
  const double sq = std::sqrt(1.0 + T / c.ea);
  const double vt = flow.dot(t);
  const Eigen::Vector3d vperp = flow - vt * t;
  const Eigen::Vector3d drag = -(0.5 * c.rho * kPi * c.d * c.ct * vt * std::abs(vt) * sq) * t -
                               (0.5 * c.rho * c.d * c.cn * vperp.norm() * sq) * vperp;
  dF = -(c.w() * Eigen::Vector3d::UnitZ() + drag);
  dR = (1.0 + T / c.ea) * t;
}

/// Fine-step RK4 of the steady equations from s = s0 (force F, position R) to s1, recording
/// (F, R) at the requested arclengths `at` (in the direction of the march).
struct Profile {
  std::vector<Eigen::Vector3d> force, position;
};
Profile integrate(const Steel& c, const Eigen::Vector3d& U, Eigen::Vector3d F, Eigen::Vector3d R, double s0,
                  const std::vector<double>& at) {
  Profile out;
  constexpr double kStep = 0.02;  // [m]; RK4's error at 0.02 m is far below the 1e-3 bound
  double s = s0;
  for (double target : at) {
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(target - s) / kStep)));
    const double h = (target - s) / n;
    for (int i = 0; i < n; ++i) {
      Eigen::Vector3d f1, r1, f2, r2, f3, r3, f4, r4;
      steady_rates(c, U, F, R, f1, r1);
      steady_rates(c, U, F + 0.5 * h * f1, R + 0.5 * h * r1, f2, r2);
      steady_rates(c, U, F + 0.5 * h * f2, R + 0.5 * h * r2, f3, r3);
      steady_rates(c, U, F + h * f3, R + h * r3, f4, r4);
      F += (h / 6.0) * (f1 + 2.0 * f2 + 2.0 * f3 + f4);
      R += (h / 6.0) * (r1 + 2.0 * r2 + 2.0 * r3 + r4);
    }
    s = target;
    out.force.push_back(F);
    out.position.push_back(R);
  }
  return out;
}

/// A ship at 3 m/s towing 300 m of steel cable to a 2 t ball depressor in the sheared current.
Json sheared_tow(int segments) {
  Json j = cablenet::testing::steel_ball_tow(segments);
  j["environment"] = {{"current", {{"profile", kProfile}}}};
  j["simulation"] = {{"duration", 10.0}, {"dt", 0.2}, {"newton", {{"tolerance", 1e-11}}}};
  return j;
}

/// Errors of the steady tow against the integration from the ball up (relative to L): the
/// shape, the tension, and where the integration reaches the surface against the ship.
struct ShapeError {
  double shape = 0.0, tension = 0.0, top = 0.0;
};

ShapeError sheared_tow_error(int segments) {
  Run run(sheared_tow(segments), "sheared tow");
  const auto& ball = dynamic_cast<const cablenet::PointBody&>(run.node("ball"));
  const Eigen::Vector3d U(-3.0, 0.0, 0.0);
  const Eigen::Vector3d R_ball = ball.position();
  // The ball's external force at the flow through the water at its depth (model.md M7, M23, M34),
  // held by the cable's end: T t there equals it (M20: the end pulls with -T t).
  const Eigen::Vector3d flow = U - profile_at(kProfile, R_ball.z());
  const double cda = 0.5 * kPi * 0.85 * 0.85 / 4.0;
  const Eigen::Vector3d f_ball = 19620.0 * Eigen::Vector3d::UnitZ() - 0.5 * 1025.0 * cda * flow.norm() * flow;
  const auto& ds = run.cable("tow").segment_lengths();
  std::vector<double> s(ds.size() + 1, 300.0);
  for (int k = static_cast<int>(ds.size()) - 1; k >= 0; --k) s[k] = s[k + 1] - ds[k];
  std::vector<double> at(s.rbegin() + 1, s.rend());  // from the ball up, mesh node N-1 .. 0
  const Profile ref = integrate(Steel{}, U, f_ball, R_ball, 300.0, at);
  const auto p = run.shape("tow");
  const auto& blocks = run.cable("tow").node_blocks();
  ShapeError e;
  const double t_ref = ref.force.back().norm();
  for (std::size_t i = 0; i < at.size(); ++i) {
    const std::size_t k = at.size() - 1 - i;  // mesh node of at[i]
    e.shape = std::max(e.shape, (p[k] - ref.position[i]).norm() / 300.0);
    e.tension =
        std::max(e.tension,
                 std::abs(run.sim->view().cur(blocks[k])[cablenet::kTension] - ref.force[i].norm()) / t_ref);
  }
  e.top = (ref.position.back() - run.node("ship").position()).norm() / 300.0;
  return e;
}

}  // namespace

TEST_CASE("sheared current: the steady tow against an independent integration of the steady equations",
          "[validation]") {
  // The steady box scheme is second order in dS (docs/validation.md); the reference is RK4 at
  // 0.02 m. Both meshes are inside the brief's 0.1%, and the error falls about fourfold with dS
  // halved, so what remains is the scheme's truncation, not the current's treatment.
  const ShapeError coarse = sheared_tow_error(30), fine = sheared_tow_error(60);
  INFO("30 segments: shape " << coarse.shape << ", tension " << coarse.tension << ", top " << coarse.top);
  INFO("60 segments: shape " << fine.shape << ", tension " << fine.tension << ", top " << fine.top);
  constexpr double kBound = 1e-3;
  CHECK(fine.shape < kBound);
  CHECK(fine.tension < kBound);
  CHECK(fine.top < kBound);
  CHECK(coarse.shape < kBound);
  CHECK(coarse.top / fine.top > 3.0);
}

namespace {

/// A neutrally buoyant 500 m cable towed at V on the surface, ending on a drogue, in a
/// uniform cross-current Vc (+j).
Json drogue_tow(double V, double Vc) {
  return {{"environment", {{"current", {{"velocity", {0.0, Vc, 0.0}}}}}},
          {"cable_types",
           {{"neutral",
             {{"neutrally_buoyant", true},
              {"diameter", 0.03},
              {"tangential_drag", 0.01},
              {"normal_drag", 1.5},
              {"axial_stiffness", 1.0e7}}}}},
          {"nodes",
           {{{"id", "ship"},
             {"type", "ship"},
             {"motion", {{"type", "constant_velocity"}, {"velocity", {-V, 0.0, 0.0}}}}},
            {{"id", "drogue"}, {"type", "drogue"}, {"drag_coefficient", 1.0}, {"area", 0.5}}}},
          {"cables",
           {{{"id", "array"},
             {"cable_type", "neutral"},
             {"from", "ship"},
             {"to", "drogue"},
             {"length", 500.0},
             {"segments", 50}}}},
          {"simulation", {{"duration", 60.0}, {"dt", 0.5}}}};
}

/// Angle of the cable's tail in the horizontal plane, from the ship's track (+i astern) [deg].
double tail_angle(Run& run) {
  const auto p = run.shape("array");
  const Eigen::Vector3d d = p.back() - p[p.size() - 6];  // the last 50 m
  return std::atan2(d.y(), d.x()) * 180.0 / kPi;
}

}  // namespace

TEST_CASE("cross-current: a neutrally buoyant tail on a drogue trails at atan(Vc/V)", "[validation]") {
  const double V = 2.0, Vc = 0.5;
  Run run(drogue_tow(V, Vc), "drogue in a cross-current");
  const double expected = std::atan(Vc / V) * 180.0 / kPi;  // 14.04 deg
  constexpr double kBound = 0.2;                            // [deg], the brief's
  INFO("steady tail angle " << tail_angle(run) << " deg, expected " << expected << " (difference "
                            << tail_angle(run) - expected << " deg)");
  CHECK(std::abs(tail_angle(run) - expected) < kBound);
  // And so it stays: a minute of the time scheme keeps it there.
  for (int k = 0; k < 120; ++k) run.sim->step(0.5);
  INFO("after 60 s " << tail_angle(run) << " deg");
  CHECK(std::abs(tail_angle(run) - expected) < kBound);
  // In still water it would trail straight astern (the current is what turns it).
  CHECK(std::abs(expected) > 10.0 * kBound);
}

namespace {

/// The sheared tow on the head-sea wave path at 3 m/s: the ship heaves and sways, the cable
/// moves through the profile's depths. Returns the positions of the ball and of the cable's
/// middle mesh node at t = 30 s.
std::pair<Eigen::Vector3d, Eigen::Vector3d> sheared_waves(double dt) {
  Json j = sheared_tow(30);
  j["nodes"][0]["motion"] = {{"type", "wave_path"}, {"speed", 3.0},           {"wave_amplitude", 2.0},
                             {"wave_period", 8.0},  {"sway_amplitude", 10.0}, {"sway_period", 40.0}};
  j["simulation"]["dt"] = dt;
  j["simulation"]["newton"] = {{"tolerance", 1e-12}, {"jacobian", "exact"}};
  Run run(j, "sheared tow in waves");
  const int n = static_cast<int>(std::lround(30.0 / dt));
  for (int k = 0; k < n; ++k) run.sim->step(dt);
  return {run.node("ball").position(), run.shape("tow")[15]};
}

}  // namespace

TEST_CASE("sheared current: the scheme with the predicted depth is second order in dt (model.md M36)",
          "[validation]") {
  // Position errors against dt = 0.025 s (measured: ball 1.35e-3 m at dt 0.2 s, 3.2e-4 m at
  // 0.1 s; orders 2.04 and 2.07, mid-cable 2.03 and 2.06). This bounds the order of the whole
  // scheme in a sheared current; it does not isolate the predictor: read at the old depth
  // (z* = z_old) this case measured order 2.2 as well, the lag's error being below the box
  // scheme's own here (docs/model.md 4.1). Positions, not tensions: the top tension carries
  // the undamped axial mode of the centred scheme (model.md 8) and converges irregularly.
  cablenet::testing::check_second_order_in_dt([](double dt) { return sheared_waves(dt); });
}

namespace {

/// One leg of the shipped moored buoy in its current, against the independent integration:
/// the start force is shot (Newton on central differences) until the integration from the
/// leg's start reaches its end where the run put it. Returns the pull on the float [N].
struct LegError {
  double shape = 0.0, tension = 0.0;
  Eigen::Vector3d pull_on_float = Eigen::Vector3d::Zero();
};

LegError check_leg(Run& run, const cablenet::CableLink& link, const cablenet::NodeElement& buoy,
                   const Steel& c) {
  const double L = link.cable->length();
  const Eigen::Vector3d a = link.start->port_position(link.start_port),
                        b = link.end->port_position(link.end_port);
  const auto& ds = link.cable->segment_lengths();
  std::vector<double> s{0.0};
  for (double d : ds) s.push_back(s.back() + d);
  const std::vector<double> at(s.begin() + 1, s.end());
  const Eigen::Vector3d U = Eigen::Vector3d::Zero();  // anchored: at rest
  auto reach = [&](const Eigen::Vector3d& F0) { return integrate(c, U, F0, a, 0.0, {L}).position.back(); };
  // Start from the straight chord carrying half the weight; the run's numbers are not used.
  Eigen::Vector3d F0 = 5000.0 * (b - a).normalized() + 0.5 * c.w() * L * Eigen::Vector3d::UnitZ();
  for (int it = 0; it < 50 && (reach(F0) - b).norm() > 1e-10 * L; ++it) {
    Eigen::Matrix3d J;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[k] = 1e-4 * std::max(1.0, F0.norm());
      J.col(k) = (reach(F0 + e) - reach(F0 - e)) / (2.0 * e[k]);
    }
    Eigen::Vector3d step = J.fullPivLu().solve(b - reach(F0));
    if (step.norm() > 0.5 * F0.norm()) step *= 0.5 * F0.norm() / step.norm();
    F0 += step;
  }
  const Profile ref = integrate(c, U, F0, a, 0.0, at);
  LegError e;
  std::vector<Eigen::Vector3d> p;
  std::vector<double> t;
  link.cable->shape(run.sim->view(), a, p, t);
  const double t_ref = std::max(F0.norm(), ref.force.back().norm());
  e.shape = (p[0] - a).norm() / L;
  e.tension = std::abs(t[0] - F0.norm()) / t_ref;
  for (std::size_t i = 0; i < at.size(); ++i) {
    e.shape = std::max(e.shape, (p[i + 1] - ref.position[i]).norm() / L);
    e.tension = std::max(e.tension, std::abs(t[i + 1] - ref.force[i].norm()) / t_ref);
  }
  // The cable pulls on what is at its start with +T t, at its end with -T t (model.md M20).
  e.pull_on_float = link.end == &buoy ? Eigen::Vector3d(-ref.force.back()) : F0;
  return e;
}

}  // namespace

TEST_CASE("topologies/moored_buoy_current.json: each leg and the float against the independent integration",
          "[validation][slow]") {
  const std::string file = "topologies/moored_buoy_current.json";
  Run run(cablenet::testing::read_json_file(file), file);
  const auto& buoy = dynamic_cast<const cablenet::PointBody&>(run.node("float"));
  Steel c;
  c.profile = run.topology.source["environment"]["current"]["profile"];
  // The file's 40 segments of 3 m: measured shape 8.6e-6 of L, tension 4.4e-4 of the largest,
  // falling fourfold per halving of dS (20/40/80 segments: tension 1.75e-3, 4.4e-4, 1.1e-4), the
  // box scheme's O(dS^2) truncation; the brief's 0.1% holds at the shipped mesh.
  constexpr double kBound = 1e-3;
  // The float's balance: buoyancy, its drag in the current at its depth (M7, M34), the legs' pulls.
  const Eigen::Vector3d flow = -profile_at(c.profile, buoy.position().z());
  Eigen::Vector3d sum = Eigen::Vector3d(0.0, 0.0, buoy.params().weight_in_water) -
                        0.5 * 1025.0 * buoy.params().drag_area * flow.norm() * flow;
  for (const auto& link : run.topology.model->links) {
    const LegError e = check_leg(run, link, buoy, c);
    INFO(link.cable->id() << ": shape " << e.shape << ", tension " << e.tension);
    CHECK(e.shape < kBound);
    CHECK(e.tension < kBound);
    sum += e.pull_on_float;
  }
  // The steady start iterated shape and depths (M36): solved again, it reports the passes.
  const int passes = run.sim->solve_steady().depth_passes;
  INFO("depth passes of the steady start: " << passes);
  CHECK(passes >= 1);
  CHECK(passes < 50);
  INFO("float at " << buoy.position().transpose() << ", force imbalance " << sum.transpose() << " N");
  CHECK(sum.norm() < kBound * std::abs(buoy.params().weight_in_water));
  // The current moves the float across, downstream of where it sits in still water (y = 0 by
  // symmetry; 0.70 m here, its lines held taut by 20 kN).
  CHECK(buoy.position().y() > 0.5);
}
