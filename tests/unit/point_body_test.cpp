// Point bodies (model.md M7, M23, section 3.5): the sphere defaults of the paper's depressor, the
// steady force balance of a rigid tow, the junction sign rule, velocity continuity and the
// trapezoidal momentum update of a body with mass.
#include "elements/point_body/point_body.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/registry.hpp"
#include "solver/jacobian_check.hpp"
#include "tests/support/fake_cable_ends.hpp"

namespace cablenet {
namespace {

using Ends = testing::FakeCableEnds;

std::unique_ptr<NodeElement> build(const Json& j, Diagnostics& diag) {
  ElementRegistry registry;
  register_point_body_elements(registry);
  Environment env;
  BuildContext ctx{&env, nullptr, ""};
  Params p(j, "/nodes/1", diag);
  p.accept("id");
  const std::string type = p.string("type");
  return (*registry.node(type))("body", p, ctx);
}

/// Cable-end unknowns whose end pulls `pull` [N, inertial] on the body and moves at V,
/// for a port with angle frame C at the given end: pull = sign T [C] t (model.md M20).
Eigen::Matrix<double, 6, 1> end_state(const Eigen::Vector3d& pull, const Eigen::Vector3d& V,
                                      const CablePort& port) {
  const Eigen::Vector3d t = port.frame.transpose() * (port.pull_sign() * pull.normalized());
  Eigen::Matrix<double, 6, 1> y;
  y[kTension] = pull.norm();
  y[kTheta] = std::atan2(t.y(), t.x());
  y[kPhi] = std::asin(t.z());
  const CableFrame<double> f = cable_frame(y[kTheta], y[kPhi]);
  const V3<double> v{V.x(), V.y(), V.z()};
  const V3<double> vl = apply_transpose(port.frame, v);
  y[kVt] = dot(vl, f.t);
  y[kVn] = dot(vl, f.n);
  y[kVb] = dot(vl, f.b);
  return y;
}

/// A body with fake cable ends bound at the given ends and frames.
struct Rig {
  Ends ends;
  std::unique_ptr<NodeElement> body;
  BlockRegistry blocks;
  Rig(std::unique_ptr<NodeElement> b, const std::vector<CableEnd>& which,
      const std::vector<Eigen::Matrix3d>& frames)
      : ends(static_cast<int>(which.size())), body(std::move(b)) {
    ends.declare(blocks);
    for (std::size_t a = 0; a < which.size(); ++a) {
      CablePort port;
      port.end = which[a];
      port.node = ends.nodes[a];
      port.frame = frames[a];
      body->attach(port);
    }
    body->declare(blocks);
  }
  Eigen::VectorXd residual(const TimeLevels& tl, const Eigen::VectorXd& x,
                           const Eigen::VectorXd& x_old) const {
    DenseEvaluator ev(blocks, {&ends, body.get()});
    return ev.residual(tl, Environment{}, x, x_old);
  }
};

const TimeLevels kSteady{Mode::kSteady, 0.0, 0.0, 0.0, 1.0, 0.0};
const Json kBall = {{"type", "ball_depressor"}, {"diameter", 0.85}, {"weight_in_water", 19620.0}};

Eigen::Matrix3d tilted() {
  return Eigen::AngleAxisd(1.5707963267948966, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

}  // namespace

TEST_CASE("ball depressor: the paper's sphere defaults", "[unit]") {
  Diagnostics diag;
  auto node = build(kBall, diag);
  REQUIRE(diag.ok());
  const auto& b = dynamic_cast<const PointBody&>(*node).params();
  // model.md M23: Vol = 0.32156 m^3, m0 = w0/g + rho Vol = 2329.6 kg, added mass 0.5 rho Vol = 164.8 kg.
  CHECK(b.mass == Approx(2329.6).margin(0.05));
  CHECK(b.added_mass == Approx(164.8).margin(0.05));
  CHECK(b.drag_area == Approx(0.5 * 0.56745).margin(1e-5));
  CHECK(b.weight_in_water == 19620.0);
  CHECK(node->min_ports() == 1);
  CHECK(node->max_ports() == 1);
}

TEST_CASE("ball depressor: rigid tow is a steady force balance", "[unit]") {
  Diagnostics diag;
  auto node = build(kBall, diag);
  REQUIRE(diag.ok());
  const auto& ball = dynamic_cast<const PointBody&>(*node);
  const Eigen::Vector3d U(-6.28, 0.4, 0.0);
  // External force W k - 1/2 rho CdA |U| U (model.md M17: T_DN t_DN = 1/2 rho C_DD S_D V0^2 i + w0 k).
  const Eigen::Vector3d F = ball.steady_external_force(U);
  const double c = 0.5 * 1025.0 * 0.5 * 0.56745;
  CHECK((F - Eigen::Vector3d(c * U.norm() * 6.28, -c * U.norm() * 0.4, 19620.0)).norm() < 0.2);

  for (const Eigen::Matrix3d& frame : std::vector<Eigen::Matrix3d>{Eigen::Matrix3d::Identity(), tilted()}) {
    Rig rig(build(kBall, diag), {CableEnd::kEnd}, {frame});
    const CablePort& port = rig.body->ports()[0];
    // The cable must pull -(W k - drag) on the ball.
    Eigen::VectorXd x = end_state(-F, U, port);
    REQUIRE((to_eigen(port_pull(port, x.data())) + F).norm() < 1e-9);
    REQUIRE((to_eigen(port_velocity(port, x.data())) - U).norm() < 1e-12);
    CHECK(rig.residual(kSteady, x, x).norm() < 1e-9);
    // Pseudo-steady and transient with nothing changing: still balanced.
    CHECK(rig.residual({Mode::kSteady, 0, 0, 1.0 / 20.0, 1.0, 0.0}, x, x).norm() < 1e-9);
    CHECK(rig.residual({Mode::kTransient, 0, 0.3, 1.0 / 0.3, 0.55, 0.45}, x, x).norm() < 1e-9);
    // 100 N more tension leaves -(-100 N t) = 100 N t unbalanced (residual = -f).
    Eigen::VectorXd x2 = x;
    x2[kTension] += 100.0;
    const Eigen::Vector3d expected = 100.0 * F.normalized();
    CHECK((rig.residual(kSteady, x2, x2) - expected).norm() < 1e-9);
  }
}

TEST_CASE("junction: force balance sign rule and velocity continuity", "[unit]") {
  // model.md M7: T_D0 t_D0 + T_S0 t_S0 - T_PN t_PN = 0 for the massless two-part junction.
  Diagnostics diag;
  auto j = build({{"type", "junction"}}, diag);
  REQUIRE(diag.ok());
  CHECK(j->min_ports() == 2);
  CHECK(j->max_ports() == 64);
  const std::vector<Eigen::Matrix3d> frames = {Eigen::Matrix3d::Identity(), tilted(),
                                               Eigen::Matrix3d::Identity()};
  Rig rig(std::move(j), {CableEnd::kEnd, CableEnd::kStart, CableEnd::kStart}, frames);
  const auto& ports = rig.body->ports();
  const Eigen::Vector3d U(-6.28, 0.0, 0.1);
  const Eigen::Vector3d pull_d(300.0, -20.0, 19000.0);  // D pulls down on the junction
  const Eigen::Vector3d pull_s(-1500.0, 10.0, 0.0);     // S pulls aft... seen as force on J
  const Eigen::Vector3d pull_p = -(pull_d + pull_s);    // P must balance both
  Eigen::VectorXd x(18);
  x << end_state(pull_p, U, ports[0]), end_state(pull_d, U, ports[1]), end_state(pull_s, U, ports[2]);
  // P's end pulls -T t: its tangent points from the junction towards the ship.
  const CableFrame<double> fp = cable_frame(x[kTheta], x[kPhi]);
  CHECK(to_eigen(fp.t).dot(pull_p) < 0.0);
  CHECK(rig.residual(kSteady, x, x).norm() < 1e-9);
  // Continuity: a different velocity on port 2 shows up in its own rows only.
  Eigen::VectorXd x2 = x;
  x2.segment<6>(12) = end_state(pull_s, U + Eigen::Vector3d(0.0, 0.2, 0.0), ports[2]);
  const Eigen::VectorXd r = rig.residual(kSteady, x2, x2);
  CHECK(r.segment<3>(0).norm() < 1e-9);                                     // port 1 continuity
  CHECK((r.segment<3>(3) - Eigen::Vector3d(0.0, 0.2, 0.0)).norm() < 1e-9);  // port 2 continuity
  CHECK(r.segment<3>(6).norm() < 1e-9);  // massless, no drag: the force balance ignores V
}

TEST_CASE("point body with mass: trapezoidal momentum update", "[unit]") {
  // (m + ma)(V_new - V_old)/dt = w_new f(new) + w_old f(old), f = pull + W k (no drag).
  PointBodyParams p;
  p.mass = 100.0;
  p.added_mass = 20.0;
  p.weight_in_water = 500.0;
  Rig rig(std::make_unique<PointBody>("clump", "/nodes/2", "junction", p, 2, 64),
          {CableEnd::kEnd, CableEnd::kStart}, {Eigen::Matrix3d::Identity(), tilted()});
  const auto& ports = rig.body->ports();
  const double dt = 0.3, wn = 0.55, wo = 0.45;
  const Eigen::Vector3d pull_old(-200.0, 50.0, -300.0), pull_new(-260.0, 40.0, -380.0);
  const Eigen::Vector3d pull2(10.0, 0.0, -30.0);
  const Eigen::Vector3d W(0.0, 0.0, 500.0);
  const Eigen::Vector3d v_old(-1.0, 0.5, 0.2);
  const Eigen::Vector3d f_old = pull_old + pull2 + W, f_new = pull_new + pull2 + W;
  const Eigen::Vector3d v_new = v_old + dt * (wn * f_new + wo * f_old) / 120.0;
  Eigen::VectorXd x(12), x_old(12);
  x << end_state(pull_new, v_new, ports[0]), end_state(pull2, v_new, ports[1]);
  x_old << end_state(pull_old, v_old, ports[0]), end_state(pull2, v_old, ports[1]);
  const TimeLevels tl{Mode::kTransient, 1.0, 1.0 + dt, 1.0 / dt, wn, wo};
  CHECK(rig.residual(tl, x, x_old).norm() < 1e-9);
  // Without the update the residual is the momentum change that is missing.
  Eigen::VectorXd x_stale(12);
  x_stale << end_state(pull_new, v_old, ports[0]), end_state(pull2, v_old, ports[1]);
  const Eigen::VectorXd r = rig.residual(tl, x_stale, x_old);
  CHECK((r.segment<3>(3) + (wn * f_new + wo * f_old)).norm() < 1e-9);
  // Pure steady: the mass drops out and the residual is -f(new).
  CHECK((rig.residual(kSteady, x, x_old).segment<3>(3) + f_new).norm() < 1e-9);
}

// In waves (docs/model.md M45) the water's acceleration a pushes the displaced water's mass and
// the added mass: (m + ma) dV/dt = pull + W k + (rho Vol + ma) a (+ drag on V - U). A neutrally
// buoyant sphere (m = rho Vol) without a pull therefore accelerates exactly with the water, and
// a heavy one by (rho Vol + ma)/(m + ma) of it; the residual vanishes at those velocities.
TEST_CASE("sphere in an accelerating sea: the Morison inertia force", "[unit]") {
  const double dt = 0.4, wn = 0.55, wo = 0.45;
  const Eigen::Vector3d a_old(0.3, -0.1, 0.4), a_new(0.5, 0.2, 0.1);  // the water's dU/dt [m/s^2]
  const Eigen::Vector3d U_old(1.0, -0.5, 0.2);
  const Eigen::Vector3d U_new = U_old + dt * (wn * a_new + wo * a_old);  // the water's velocity
  const double volume = 3.14159265358979323846 * 0.85 * 0.85 * 0.85 / 6.0, rho = 1025.0;
  for (const double W : {0.0, 19620.0}) {
    Diagnostics diag;
    auto ball = build(
        {{"type", "ball_depressor"}, {"diameter", 0.85}, {"weight_in_water", W}, {"drag_coefficient", 0.0}},
        diag);
    REQUIRE(diag.ok());
    ball->set_water({U_old, U_new, a_old, a_new});
    Rig rig(std::move(ball), {CableEnd::kEnd}, {Eigen::Matrix3d::Identity()});
    const double m = W / 9.81 + rho * volume, ma = 0.5 * rho * volume;
    // The cable end's pull, different at the two levels.
    const Eigen::Vector3d pull_old(-20.0, 5.0, -W - 30.0), pull_new(-26.0, 4.0, -W - 38.0);
    const Eigen::Vector3d Wk(0.0, 0.0, W);
    const Eigen::Vector3d push_old = (rho * volume + ma) * a_old, push_new = (rho * volume + ma) * a_new;
    const Eigen::Vector3d V_new =
        U_old + dt * (wn * (pull_new + Wk + push_new) + wo * (pull_old + Wk + push_old)) / (m + ma);
    Eigen::VectorXd x(6), x_old(6);
    x << end_state(pull_new, V_new, rig.body->ports()[0]);
    x_old << end_state(pull_old, U_old, rig.body->ports()[0]);
    const TimeLevels tl{Mode::kTransient, 5.0, 5.0 + dt, 1.0 / dt, wn, wo};
    INFO("weight in water " << W << " N");
    CHECK(rig.residual(tl, x, x_old).norm() < 1e-9 * (m + ma));
    if (W == 0.0) {
      // Neutral: apart from the pull's share it moves exactly as the water does.
      const Eigen::Vector3d pull_share = dt * (wn * pull_new + wo * pull_old) / (m + ma);
      CHECK((V_new - pull_share - U_new).norm() < 1e-12);
    }
  }
}

TEST_CASE("drogue: drag balances the tail tension", "[unit]") {
  Diagnostics diag;
  auto d = build({{"type", "drogue"}, {"drag_coefficient", 1.2}, {"area", 0.5}}, diag);
  REQUIRE(diag.ok());
  const Eigen::Vector3d U(-3.0, 0.0, 0.0);
  const Eigen::Vector3d F = d->steady_external_force(U);
  CHECK((F - Eigen::Vector3d(0.5 * 1025.0 * 0.6 * 9.0, 0.0, 0.0)).norm() < 1e-9);
  CHECK(d->steady_external_force(Eigen::Vector3d::Zero()).norm() == 0.0);
  Rig rig(std::move(d), {CableEnd::kEnd}, {Eigen::Matrix3d::Identity()});
  const Eigen::VectorXd x = end_state(-F, U, rig.body->ports()[0]);
  CHECK(rig.residual(kSteady, x, x).norm() < 1e-9);
}

TEST_CASE("point body JSON: required and unknown keys are reported", "[unit]") {
  Diagnostics diag;
  build({{"type", "ball_depressor"}, {"weight_in_water", 100.0}, {"drag_coeficient", 0.4}}, diag);
  REQUIRE(diag.problems().size() == 2);
  CHECK(diag.problems()[0].pointer == "/nodes/1/diameter");
  CHECK_THAT(diag.problems()[1].message, Catch::Contains("drag_coefficient"));
  Diagnostics d2;
  build({{"type", "ball_depressor"}, {"diameter", 0.2}, {"weight_in_water", -500.0}}, d2);
  REQUIRE(d2.problems().size() == 1);  // a float this light needs an explicit mass
  CHECK(d2.problems()[0].pointer == "/nodes/1/weight_in_water");
  Diagnostics d3;
  build({{"type", "drogue"}, {"area", 0.5}, {"mass", -1.0}}, d3);
  CHECK(d3.problems().size() == 2);  // drag_coefficient missing, mass negative
}

}  // namespace cablenet
