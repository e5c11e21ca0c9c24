// A vehicle with several named tow points (a bridle, elements/vehicle6dof/README.md): the
// steady balance of a symmetric bridle, equality with one tow point where the bridle's
// points coincide, per-port positions through CablePort::attachment, and the JSON keys.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <stdexcept>

#include "elements/vehicle6dof/vehicle6dof.hpp"
#include "tests/support/vehicle_rig.hpp"

namespace cablenet {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

using Rig = testing::VehicleRig;
using testing::default_vehicle;
using testing::matrix_e;

/// A cable end (theta, phi = 0 frame, identity [C]) with tangent angle theta, tension T and
/// the inertial velocity V written in its (t, n, b) components.
void set_end(double* y, double tension, double theta, double phi, const Eigen::Vector3d& v) {
  const CableFrame<double> f = cable_frame(theta, phi);
  y[kTension] = tension;
  y[kTheta] = theta;
  y[kPhi] = phi;
  y[kVt] = v.dot(to_eigen(f.t));
  y[kVn] = v.dot(to_eigen(f.n));
  y[kVb] = v.dot(to_eigen(f.b));
}

}  // namespace

TEST_CASE("vehicle6dof symmetric bridle in a steady tow: zero yaw moment, the drag balanced", "[unit]") {
  // Tow points 0.2 m either side of the nose, legs meeting 1.5 m ahead: each leg pulls at
  // the angle a = atan(0.2/1.5) off the axis with T_leg = X_uu V0^2 / (2 cos a).
  VehicleParams p = default_vehicle();
  p.tow_points = {{"port", {-1.0, -0.2, 0.0}}, {"starboard", {-1.0, 0.2, 0.0}}};
  Rig rig(p, CableEnd::kEnd, Eigen::Matrix3d::Identity(), {0, 1});
  const double v0 = 6.28, a = std::atan2(0.2, 1.5);
  const double leg = p.x_uu * v0 * v0 / (2 * std::cos(a));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(rig.n());
  rig.vehicle.guess({-v0, 0, 0}, x.data(), rig.ev->dofs().unknown_offsets());
  // At the vehicle the cable's tangent runs from the apex to the tow point: theta = -a on
  // the port leg (y < 0), +a on the starboard leg; both ends move with the vehicle.
  set_end(rig.node(x, 0), leg, -a, 0.0, {-v0, 0, 0});
  set_end(rig.node(x, 1), leg, a, 0.0, {-v0, 0, 0});
  const Environment env;
  for (double inv_dt : {0.0, 0.05}) {
    const Eigen::VectorXd r = rig.ev->residual({Mode::kSteady, 0, 0, inv_dt, 1.0, 0.0}, env, x, x);
    CHECK(r.cwiseAbs().maxCoeff() < 1e-10);
  }
  const TimeLevels step{Mode::kTransient, 0, 0.3, 1 / 0.3, 0.5, 0.5};
  CHECK(rig.ev->residual(step, env, x, x).cwiseAbs().maxCoeff() < 1e-10);

  // Each leg alone turns the vehicle: N = -+(T_leg sin a + 0.2 T_leg cos a); together zero.
  double fp[6], fs[6];
  rig.vehicle.tow_wrench(0, rig.state(x), rig.node(x, 0), fp);
  rig.vehicle.tow_wrench(1, rig.state(x), rig.node(x, 1), fs);
  const double n_leg = leg * (std::sin(a) + 0.2 * std::cos(a));
  CHECK(fp[5] == Approx(-n_leg).epsilon(1e-12));
  CHECK(fs[5] == Approx(n_leg).epsilon(1e-12));
  CHECK(std::abs(fp[5] + fs[5]) < 1e-12 * n_leg);
  CHECK(fp[0] + fs[0] == Approx(-p.x_uu * v0 * v0).epsilon(1e-12));
  CHECK(std::abs(fp[1] + fs[1]) < 1e-12 * leg);
  for (int k : {2, 3, 4}) CHECK(std::abs(fp[k] + fs[k]) < 1e-12 * leg);
  // The yaw row is the tow wrench's sum (no drag at zero yaw rate and sway): exactly zero.
  const Eigen::VectorXd r = rig.ev->residual({Mode::kSteady, 0, 0, 0, 1, 0}, env, x, x);
  CHECK(std::abs(r[rig.row(rig.vehicle.dynamics_block(), 5)]) < 1e-12 * n_leg);
}

TEST_CASE("vehicle6dof bridle with coincident tow points equals the single tow point", "[unit]") {
  // Two cable ends along the same direction at one point, tensions 0.3 T and 0.7 T, are one
  // cable end of tension T: every vehicle row equals the single-tow-point vehicle's.
  VehicleParams single = default_vehicle();
  single.centre_of_gravity = {0.05, -0.01, 0.04};
  single.products = {0.3, -0.2, 0.4};
  single.tow_point = {-1.0, 0.05, -0.08};
  VehicleParams bridle = single;
  bridle.tow_points = {{"a", single.tow_point}, {"b", single.tow_point}};
  Rig one(single), two(bridle, CableEnd::kEnd, Eigen::Matrix3d::Identity(), {1, 0});
  std::mt19937 gen(31);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  const Environment env;
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd x1 = Eigen::VectorXd::Zero(one.n()), xo1 = x1;
    Eigen::VectorXd x2 = Eigen::VectorXd::Zero(two.n()), xo2 = x2;
    for (Eigen::VectorXd* level : {&x1, &xo1}) {
      double* s = one.state(*level);
      s[kU] = -6.0 + d(gen);
      for (int i = kV; i <= kR; ++i) s[i] = 0.4 * d(gen);
      for (int i = kRoll; i <= kYaw; ++i) s[i] = 30 * kDeg * d(gen);
      double* y = one.node(*level);
      y[kTension] = 1000.0 * (1.0 + 0.3 * d(gen));
      y[kVt] = -6.0 + d(gen);
      y[kVn] = 0.5 * d(gen);
      y[kVb] = 0.5 * d(gen);
      y[kTheta] = 20 * kDeg * d(gen);
      y[kPhi] = 20 * kDeg * d(gen);
    }
    for (auto [from, to] : {std::pair{&x1, &x2}, std::pair{&xo1, &xo2}}) {
      std::copy(one.state(*from), one.state(*from) + kVehicleUnknowns, two.state(*to));
      for (int k = 0; k < 2; ++k)
        std::copy(one.node(*from), one.node(*from) + kCableUnknowns, two.node(*to, k));
      two.node(*to, 0)[kTension] = 0.3 * one.node(*from)[kTension];
      two.node(*to, 1)[kTension] = 0.7 * one.node(*from)[kTension];
    }
    for (const TimeLevels& t :
         {TimeLevels{Mode::kTransient, 1.0, 1.3, 1 / 0.3, 0.5, 0.5}, TimeLevels{Mode::kSteady, 0, 0, 0, 1, 0},
          TimeLevels{Mode::kSteady, 0, 0, 0.1, 1, 0}}) {
      const Eigen::VectorXd r1 = one.ev->residual(t, env, x1, xo1), r2 = two.ev->residual(t, env, x2, xo2);
      for (int k = 0; k < 6; ++k) {
        const double v1 = r1[one.row(one.vehicle.dynamics_block(), k)];
        CHECK(r2[two.row(two.vehicle.dynamics_block(), k)] == Approx(v1).margin(1e-10 * (1 + std::abs(v1))));
      }
      for (int k = 0; k < 3; ++k) {
        CHECK(r2[two.row(two.vehicle.kinematics_block(), k)] ==
              r1[one.row(one.vehicle.kinematics_block(), k)]);
        const double c1 = r1[one.row(one.vehicle.coupling_block(0), k)];
        for (int port = 0; port < 2; ++port)
          CHECK(r2[two.row(two.vehicle.coupling_block(port), k)] == Approx(c1).margin(1e-12));
      }
    }
  }
}

TEST_CASE("vehicle6dof bridle: port_position, place and accept go through CablePort::attachment", "[unit]") {
  VehicleParams p = default_vehicle();
  const Eigen::Vector3d r_port(-1.0, -0.2, 0.05), r_star(-0.9, 0.25, -0.05);
  p.tow_points = {{"port", r_port}, {"starboard", r_star}};
  // Port 0 is bound to "starboard", port 1 to "port".
  Rig rig(p, CableEnd::kEnd, Eigen::Matrix3d::Identity(), {1, 0});
  Vehicle6Dof& v = rig.vehicle;
  CHECK(v.min_ports() == 2);
  CHECK(v.max_ports() == 2);
  CHECK(v.attachment_points() == std::vector<std::string>{"port", "starboard"});
  CHECK(v.tow_point(0) == r_star);
  CHECK(v.tow_point(1) == r_port);
  CHECK(rig.blocks.info(v.coupling_block(0)).name == "tow point coupling starboard");
  CHECK(rig.blocks.info(v.coupling_block(1)).name == "tow point coupling port");

  // Cache an attitude (a steady accept), then place by either port.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(rig.n());
  double* s = rig.state(x);
  s[kRoll] = 10 * kDeg;
  s[kPitch] = -20 * kDeg;
  s[kYaw] = 40 * kDeg;
  const StateView view(rig.ev->dofs().unknown_offsets(), x.data(), x.data());
  EvalContext ctx{{Mode::kSteady, 0, 0, 0, 1, 0}, nullptr, &rig.blocks, view};
  v.accept(ctx);
  const Eigen::Matrix3d et = matrix_e(s + kRoll).transpose();
  const Eigen::Vector3d where(5.0, 1.0, 80.0);
  v.place(0, where);
  CHECK((v.port_position(0) - where).norm() < 1e-12);
  CHECK((v.position() - (where - et * r_star)).norm() < 1e-12);
  CHECK((v.port_position(1) - (where + et * (r_port - r_star))).norm() < 1e-12);
  v.place(1, where);
  CHECK((v.port_position(1) - where).norm() < 1e-12);
  CHECK((v.position() - (where - et * r_port)).norm() < 1e-12);

  // A transient accept moves port 0's tow point with its cable end (both levels at rest but
  // for port 0's end: vt = -2 new, 1 old, t = +i), and the other follows rigidly.
  Eigen::VectorXd xo = x;
  rig.node(x, 0)[kVt] = -2.0;
  rig.node(xo, 0)[kVt] = 1.0;
  s[kYaw] = 50 * kDeg;
  const StateView step_view(rig.ev->dofs().unknown_offsets(), x.data(), xo.data());
  EvalContext step{{Mode::kTransient, 0, 0.5, 2.0, 0.6, 0.4}, nullptr, &rig.blocks, step_view};
  const Eigen::Vector3d tow0 = v.port_position(0);
  v.accept(step);
  CHECK((v.port_position(0) - tow0 - Eigen::Vector3d(0.5 * (0.6 * -2.0 + 0.4 * 1.0), 0, 0)).norm() < 1e-12);
  const Eigen::Matrix3d et_new = matrix_e(s + kRoll).transpose();
  CHECK((v.port_position(1) - v.port_position(0) - et_new * (r_port - r_star)).norm() < 1e-12);

  // Checkpoints: the same 6 values bring both tow points back.
  std::vector<double> saved;
  v.save_state(saved);
  CHECK(saved.size() == 6);
  const Eigen::Vector3d p0 = v.port_position(0), p1 = v.port_position(1);
  v.place(0, {0, 0, 0});
  const double* in = saved.data();
  v.load_state(in);
  CHECK(v.port_position(0) == p0);
  CHECK(v.port_position(1) == p1);
  std::vector<double> out;
  v.extra_values(step_view, out);
  CHECK(out.size() == v.extra_columns().size());
}

TEST_CASE("vehicle6dof bridle: a port bound to no free tow point is refused", "[unit]") {
  VehicleParams p = default_vehicle();
  p.tow_points = {{"port", {-1.0, -0.2, 0.0}}, {"starboard", {-1.0, 0.2, 0.0}}};
  for (const std::vector<int>& bad :
       {std::vector<int>{0, 0}, std::vector<int>{0, 2}, std::vector<int>{-1, 1}})
    CHECK_THROWS_AS(Rig(p, CableEnd::kEnd, Eigen::Matrix3d::Identity(), bad), std::logic_error);
}

TEST_CASE("vehicle6dof JSON tow_points: ids, positions and problems with their pointers", "[unit]") {
  const testing::VehicleFactory parse;
  {
    Diagnostics diag;
    auto node = parse(R"({"tow_points": [{"id": "port", "position": [-1.0, -0.2, 0.0]},
        {"id": "starboard", "position": [-1.0, 0.2, 0.0]}]})",
                      diag);
    INFO(diag.format());
    CHECK(diag.ok());
    CHECK(node->attachment_points() == std::vector<std::string>{"port", "starboard"});
    CHECK(node->min_ports() == 2);
    CHECK(node->max_ports() == 2);
    const auto* v = dynamic_cast<const Vehicle6Dof*>(node.get());
    REQUIRE(v);
    CHECK(v->params().tow_points[1].position == Eigen::Vector3d(-1.0, 0.2, 0.0));
  }
  {
    // The single tow_point: one anonymous tow point, no attachment names.
    Diagnostics diag;
    auto node = parse(R"({"tow_point": [-1.2, 0, 0]})", diag);
    CHECK(diag.ok());
    CHECK(node->attachment_points().empty());
    CHECK(node->max_ports() == 1);
  }
  struct Case {
    const char* json;
    std::vector<const char*> fragments;
  };
  const std::vector<Case> cases = {
      {R"({"tow_point": [-1, 0, 0], "tow_points": [{"id": "a", "position": [-1, 0, 0]}]})",
       {"/nodes/2/tow_points: give either tow_point or tow_points, not both"}},
      {R"({"tow_points": [{"id": "a", "position": [-1, 0, 0]}, {"id": "a", "position": [-1, 1, 0]}]})",
       {"/nodes/2/tow_points/1/id: tow point id \"a\" given twice"}},
      {R"({"tow_points": []})", {"/nodes/2/tow_points: expected a non-empty array"}},
      {R"({"tow_points": {"id": "a"}})", {"/nodes/2/tow_points: expected a non-empty array"}},
      {R"({"tow_points": [{"id": "a", "position": [-1, "x", 0]}]})", {"/nodes/2/tow_points/0/position/1"}},
      {R"({"tow_points": [{"id": "a", "position": [-1, 0]}]})",
       {"/nodes/2/tow_points/0/position: expected an array of 3 numbers"}},
      {R"({"tow_points": [{"id": "a"}]})", {"/nodes/2/tow_points/0/position: missing"}},
      {R"({"tow_points": [{"position": [-1, 0, 0]}]})", {"/nodes/2/tow_points/0/id: missing"}},
      {R"({"tow_points": [{"id": "", "position": [-1, 0, 0]}]})",
       {"/nodes/2/tow_points/0/id: expected a non-empty string"}},
      {R"({"tow_points": ["a"]})", {"/nodes/2/tow_points/0: expected an object"}},
      {R"({"tow_points": [{"id": "a", "positon": [-1, 0, 0]}]})",
       {"/nodes/2/tow_points/0/positon: unknown key", "did you mean \"position\""}},
  };
  for (const Case& c : cases) {
    Diagnostics diag;
    parse(c.json, diag);
    const std::string msg = diag.format();
    INFO(c.json << "\n" << msg);
    CHECK_FALSE(diag.ok());
    for (const char* fragment : c.fragments) CHECK(msg.find(fragment) != std::string::npos);
  }
}

}  // namespace cablenet
