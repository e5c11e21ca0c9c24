// Physics of the 6-DOF vehicle (model.md section 10): the steady tow balance, the 5.5 defaults,
// kinematics against dE/dt = -S(omega) E, closed-form cross-flow integrals, the rigid-body
// terms against Newton-Euler, the trapezoidal surge step, position bookkeeping and JSON.
#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "core/registry.hpp"
#include "elements/vehicle6dof/vehicle6dof.hpp"
#include "solver/jacobian_check.hpp"
#include "tests/support/vehicle_rig.hpp"

namespace cablenet {

void register_vehicle_elements(ElementRegistry& registry);  // elements/vehicle6dof

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

using Rig = testing::VehicleRig;

VehicleParams defaults() { return testing::default_vehicle(); }
using testing::matrix_e;

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d s;
  s << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return s;
}

/// A vehicle with every hydrodynamic and hydrostatic term switched off (rigid body only).
VehicleParams rigid_only(bool munk) {
  VehicleParams p = defaults();
  p.x_uu = 0.0;
  p.crossflow_cd = 0.0;
  p.centre_of_gravity = p.centre_of_buoyancy = {0.07, -0.03, 0.05};
  p.products = {0.4, -0.3, 0.6};
  p.munk_terms = munk;
  if (!munk) p.added_mass = {};
  return p;
}

}  // namespace

TEST_CASE("vehicle6dof steady tow balance (model.md section 5)", "[unit]") {
  const VehicleParams p = defaults();
  Rig rig(p);
  const double v0 = 6.28;
  const double tension = p.x_uu * v0 * v0;
  CHECK(tension == Approx(1214.0).margin(1.0));  // model.md section 10.7: 1214 N at 6.28 m/s

  // The element's own steady guess: u = -V0, rates and angles zero, external force X_uu V0^2 i.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(rig.n());
  rig.vehicle.guess({-v0, 0, 0}, x.data(), rig.ev->dofs().unknown_offsets());
  CHECK(rig.state(x)[kU] == -v0);
  const Eigen::Vector3d fext = rig.vehicle.steady_external_force({-v0, 0, 0});
  CHECK(fext.x() == Approx(tension).epsilon(1e-12));
  CHECK(std::abs(fext.y()) + std::abs(fext.z()) < 1e-12);

  // Cable end at the tow point with t = +i (theta = phi = 0), moving with the vehicle.
  rig.node(x)[kTension] = tension;
  rig.node(x)[kVt] = -v0;
  const Environment env;
  for (double inv_dt : {0.0, 0.05}) {
    const TimeLevels steady{Mode::kSteady, 0, 0, inv_dt, 1.0, 0.0};
    const Eigen::VectorXd r = rig.ev->residual(steady, env, x, x);
    CHECK(r.cwiseAbs().maxCoeff() < 1e-10);
  }
  // The same state is an exact transient equilibrium too.
  const TimeLevels step{Mode::kTransient, 0, 0.3, 1 / 0.3, 0.5, 0.5};
  CHECK(rig.ev->residual(step, env, x, x).cwiseAbs().maxCoeff() < 1e-10);

  // 1% more tension: the surge row is off by 1% of T, nothing else.
  Eigen::VectorXd off = x;
  rig.node(off)[kTension] *= 1.01;
  const Eigen::VectorXd r = rig.ev->residual({Mode::kSteady, 0, 0, 0, 1, 0}, env, off, off);
  CHECK(std::abs(r[rig.row(rig.vehicle.dynamics_block(), 0)]) == Approx(0.01 * tension).epsilon(1e-9));
  for (int k = 1; k < 6; ++k) CHECK(std::abs(r[rig.row(rig.vehicle.dynamics_block(), k)]) < 1e-9);

  // A pinned roll (model.md section 5): the guess carries it; in steady mode the roll-moment row is
  // 1000 (roll - steady_roll) and the kinematic roll row still reads p + ...; in transient
  // mode both rows are the equations of motion again.
  VehicleParams rolled = p;
  rolled.steady_roll = 5 * kDeg;
  Rig rr(rolled);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(rr.n());
  rr.vehicle.guess({-v0, 0, 0}, y.data(), rr.ev->dofs().unknown_offsets());
  CHECK(rr.state(y)[kRoll] == Approx(5 * kDeg));
  rr.node(y)[kTension] = tension;
  rr.node(y)[kVt] = -v0;
  CHECK(rr.ev->residual({Mode::kSteady, 0, 0, 0, 1, 0}, env, y, y).cwiseAbs().maxCoeff() < 1e-10);
  rr.state(y)[kRoll] = 0.0;
  rr.state(y)[kP] = 0.02;
  const int pin_row = rr.row(rr.vehicle.dynamics_block(), 3);
  const int roll_row = rr.row(rr.vehicle.kinematics_block(), 0);
  const Eigen::VectorXd rs = rr.ev->residual({Mode::kSteady, 0, 0, 0, 1, 0}, env, y, y);
  CHECK(rs[pin_row] == Approx(-1000 * 5 * kDeg).epsilon(1e-12));
  CHECK(rs[roll_row] == Approx(-0.02).epsilon(1e-12));
  Eigen::VectorXd y_old = y;
  rr.state(y_old)[kRoll] = -0.03;
  rr.state(y_old)[kP] = 0.0;
  const Eigen::VectorXd rt = rr.ev->residual(step, env, y, y_old);
  CHECK(rt[roll_row] == Approx(0.03 / 0.3 - 0.5 * 0.02).epsilon(1e-12));
  CHECK(rt[pin_row] == Approx((p.inertia.x() - p.added_mass[3]) * 0.02 / 0.3).epsilon(1e-12));
}

TEST_CASE("vehicle6dof steady guess: force and body velocity at a pinned roll", "[unit]") {
  // An axisymmetric vehicle: the steady external force on it in a rigid tow cannot depend
  // on the roll it is pinned at, and the guess's body velocity is [E] U at that roll.
  VehicleParams p = defaults();
  p.weight *= 1.1;
  VehicleParams rolled = p;
  rolled.steady_roll = 30 * kDeg;
  Rig a(p), b(rolled);
  const Eigen::Vector3d U(-6.0, 1.0, 0.5);
  const Eigen::Vector3d fa = a.vehicle.steady_external_force(U), fb = b.vehicle.steady_external_force(U);
  CHECK((fa - fb).norm() < 1e-9 * fa.norm());
  CHECK(fa.z() < 0.2 * p.weight);  // heave: submerged weight 0.1 W down, cross-flow drag up
  CHECK(fa.y() < 0.0);             // sway drag opposes the lateral velocity
  Eigen::VectorXd x = Eigen::VectorXd::Zero(b.n());
  b.vehicle.guess(U, x.data(), b.ev->dofs().unknown_offsets());
  const double att[3] = {30 * kDeg, 0, 0};
  const Eigen::Vector3d vb = matrix_e(att) * U;
  for (int i = 0; i < 3; ++i) CHECK(b.state(x)[i] == Approx(vb[i]).margin(1e-12));
}

TEST_CASE("vehicle6dof pure steady Jacobian: the roll pin leaves no vehicle unknown unconstrained",
          "[unit]") {
  // model.md section 5: the default vehicle's roll-moment row is identically zero in a steady tow;
  // the pin replaces it, and p keeps its kinematic row, so every vehicle column is non-empty
  // and the vehicle rows lose only the two pitch/yaw modes of zero drag slope.
  const VehicleParams p = defaults();
  Rig rig(p);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(rig.n());
  rig.vehicle.guess({-6.28, 0, 0}, x.data(), rig.ev->dofs().unknown_offsets());
  rig.node(x)[kTension] = p.x_uu * 6.28 * 6.28;
  rig.node(x)[kVt] = -6.28;
  Eigen::MatrixXd j;
  rig.ev->residual({Mode::kSteady, 0, 0, 0, 1, 0}, Environment{}, x, x, j);
  const int c0 = rig.ev->dofs().unknown_offsets()[rig.vehicle.state_block().id];
  for (int c = 0; c < kVehicleUnknowns; ++c) CHECK(j.col(c0 + c).norm() > 0.5);
  Eigen::FullPivLU<Eigen::MatrixXd> lu(j);
  lu.setThreshold(1e-10);
  CHECK(lu.rank() == 10);
}

TEST_CASE("vehicle6dof defaults equal the model.md section 10.7 table", "[unit]") {
  const Environment env;
  Diagnostics diag;
  const Json empty = Json::object();
  Params params(empty, "/nodes/3", diag);
  const VehicleParams parsed = parse_vehicle_params(params, env);
  params.finish();
  CHECK(diag.ok());
  for (const VehicleParams& p : {defaults(), parsed}) {
    CHECK(p.mass == Approx(144.91).margin(0.005));
    CHECK(p.weight == Approx(p.buoyancy).epsilon(1e-14));  // neutral
    CHECK(p.inertia.x() == Approx(1.630).margin(0.0005));
    CHECK(p.inertia.y() == Approx(49.12).margin(0.005));
    CHECK(p.inertia.z() == Approx(49.12).margin(0.005));
    CHECK(p.added_mass[0] == Approx(-5.59).margin(0.005));
    CHECK(p.added_mass[1] == Approx(-144.91).margin(0.005));
    CHECK(p.added_mass[2] == Approx(-144.91).margin(0.005));
    CHECK(p.added_mass[3] == 0.0);
    CHECK(p.added_mass[4] == Approx(-48.30).margin(0.005));
    CHECK(p.added_mass[5] == Approx(-48.30).margin(0.005));
    CHECK(p.x_uu == Approx(30.79).margin(0.005));
    CHECK(p.crossflow_cd == 1.2);
    CHECK(p.tow_point.isApprox(Eigen::Vector3d(-1, 0, 0)));
    CHECK(p.quadrature_points == 16);
  }
  // M_tot = diag(m - X_udot, ..., Iz - N_rdot) for the default vehicle.
  Vehicle6Dof v("v", "", parsed);
  CHECK(v.mass_matrix()(0, 0) == Approx(144.91 + 5.59).margin(0.01));
  CHECK(v.mass_matrix()(4, 4) == Approx(49.12 + 48.30).margin(0.01));
  CHECK((v.mass_matrix() - Eigen::Matrix<double, 6, 6>(v.mass_matrix().diagonal().asDiagonal())).norm() ==
        0.0);
}

TEST_CASE("vehicle6dof Euler rates give dE/dt = -S(omega) E (model.md M28)", "[unit]") {
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> ang(-70 * kDeg, 70 * kDeg), rate(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    double x[kVehicleUnknowns] = {0, 0, 0, rate(gen), rate(gen), rate(gen), ang(gen), ang(gen), ang(gen)};
    double k[3];
    Vehicle6Dof::euler_rates(x, k);
    const double h = 1e-5;
    double ap[3], am[3];
    for (int i = 0; i < 3; ++i) {
      ap[i] = x[kRoll + i] + h * k[i];
      am[i] = x[kRoll + i] - h * k[i];
    }
    const Eigen::Matrix3d de = (matrix_e(ap) - matrix_e(am)) / (2 * h);
    const Eigen::Matrix3d expected = -skew({x[kP], x[kQ], x[kR]}) * matrix_e(x + kRoll);
    CHECK((de - expected).cwiseAbs().maxCoeff() < 1e-8);
  }
}

TEST_CASE("vehicle6dof cross-flow integrals against closed forms (model.md M25)", "[unit]") {
  VehicleParams p = defaults();
  const double c = 0.5 * p.water_density * p.crossflow_cd * p.diameter, half = 0.5 * p.length;
  Vehicle6Dof v("v", "", p);
  double f[4];
  // Pure heave: Z_H = -1/2 rho CDv Dv L w|w|, exactly.
  v.crossflow(0.0, 0.7, 0.0, 0.0, f);
  CHECK(f[1] == Approx(-c * p.length * 0.49).epsilon(1e-13));
  CHECK(f[0] == 0.0);
  CHECK(std::abs(f[2]) < 1e-12);
  // Pure pitch rate: Z_H = 0 and M_H = -c q|q| Int x^2|x| dx = -c q|q| (L/2)^4 / 2.
  const double q = -0.4;
  v.crossflow(0.0, 0.0, q, 0.0, f);
  CHECK(std::abs(f[1]) < 1e-12);
  CHECK(f[2] == Approx(-c * q * std::abs(q) * std::pow(half, 4) / 2).epsilon(1e-4));
  // Pure yaw rate: the mirror image, N_H = -c r|r| (L/2)^4 / 2.
  v.crossflow(0.0, 0.0, 0.0, 0.4, f);
  CHECK(f[3] == Approx(-c * 0.16 * std::pow(half, 4) / 2).epsilon(1e-4));
  // Heave and pitch with the stagnation point inside the body (a kink at x = w/q):
  // Int (w - x q)|w - x q| dx = (|w + q L/2|^3 - |w - q L/2|^3) / (3 q).
  const double w = 0.3;
  const double exact =
      -c * (std::pow(std::abs(w + q * half), 3) - std::pow(std::abs(w - q * half), 3)) / (3 * q);
  v.crossflow(0.0, w, q, 0.0, f);
  const double err16 = std::abs(f[1] - exact);
  CHECK(err16 < 1e-3 * std::abs(exact));
  p.quadrature_points = 128;
  Vehicle6Dof fine("v", "", p);
  fine.crossflow(0.0, w, q, 0.0, f);
  CHECK(std::abs(f[1] - exact) < 0.2 * err16);  // the quadrature converges to the closed form
  // Pure sway: Y_H = -c L v|v|, and the sway drag does not leak into heave.
  v.crossflow(-1.1, 0.0, 0.0, 0.0, f);
  CHECK(f[0] == Approx(c * p.length * 1.21).epsilon(1e-13));
  CHECK(f[1] == 0.0);
}

TEST_CASE("vehicle6dof rigid-body terms match Newton-Euler about the origin (model.md M24)", "[unit]") {
  const VehicleParams p = rigid_only(false);
  Vehicle6Dof v("v", "", p);
  const Eigen::Vector3d rg = p.centre_of_gravity;
  Eigen::Matrix3d io;
  io << p.inertia.x(), -p.products.x(), -p.products.z(), -p.products.x(), p.inertia.y(), -p.products.y(),
      -p.products.z(), -p.products.y(), p.inertia.z();
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> d(-2.0, 2.0);
  for (int trial = 0; trial < 10; ++trial) {
    double x[kVehicleUnknowns];
    for (double& xi : x) xi = d(gen);
    x[kPitch] *= 0.5;
    Eigen::Matrix<double, 6, 1> nudot;
    for (int i = 0; i < 6; ++i) nudot[i] = d(gen);
    double f[6];
    v.body_forces(x, 0.0, f);  // = -C(nu) nu here
    const Eigen::Vector3d vel(x[kU], x[kV], x[kW]), om(x[kP], x[kQ], x[kR]);
    const Eigen::Vector3d vd = nudot.head<3>(), omd = nudot.tail<3>();
    const Eigen::Vector3d force = p.mass * (vd + om.cross(vel) + omd.cross(rg) + om.cross(om.cross(rg)));
    const Eigen::Vector3d moment = io * omd + om.cross(io * om) + p.mass * rg.cross(vd + om.cross(vel));
    const Eigen::Matrix<double, 6, 1> lhs =
        v.mass_matrix() * nudot - Eigen::Map<Eigen::Matrix<double, 6, 1>>(f);
    CHECK((lhs.head<3>() - force).norm() < 1e-10 * (1 + force.norm()));
    CHECK((lhs.tail<3>() - moment).norm() < 1e-10 * (1 + moment.norm()));
  }
  // With the Munk terms the added-mass Coriolis forces do no work: nu . (-C_A nu) = 0.
  Vehicle6Dof munk("v", "", rigid_only(true));
  for (int trial = 0; trial < 10; ++trial) {
    double x[kVehicleUnknowns];
    for (double& xi : x) xi = d(gen);
    double f[6];
    munk.body_forces(x, 0.0, f);
    double power = 0.0, scale = 0.0;
    for (int i = 0; i < 6; ++i) {
      power += x[i] * f[i];
      scale += std::abs(x[i] * f[i]);
    }
    CHECK(std::abs(power) < 1e-12 * scale);
    CHECK(scale > 1.0);
  }
}

TEST_CASE("vehicle6dof surge step is the trapezoidal rule with M_tot", "[unit]") {
  const VehicleParams p = defaults();
  Rig rig(p);
  // Free surge decay: (m - X_udot)(u1 - u0)/dt = -X_uu (u1|u1| + u0|u0|)/2, u < 0 throughout:
  // a (u1 - u0) = b (u1^2 + u0^2) with a = M/dt, b = X_uu/2 -> the root near u0.
  const double dt = 0.3, u0 = -3.0, m = p.mass - p.added_mass[0], a = m / dt, b = 0.5 * p.x_uu;
  const double u1 = (a - std::sqrt(a * a - 4 * b * (a * u0 + b * u0 * u0))) / (2 * b);
  Eigen::VectorXd xo = Eigen::VectorXd::Zero(rig.n()), x = xo;
  rig.state(xo)[kU] = u0;
  rig.state(x)[kU] = u1;
  const Environment env;
  const Eigen::VectorXd r = rig.ev->residual({Mode::kTransient, 0, dt, 1 / dt, 0.5, 0.5}, env, x, xo);
  CHECK(std::abs(r[rig.row(rig.vehicle.dynamics_block(), 0)]) < 1e-10);
  CHECK(u1 > u0);
  CHECK(u1 < 0.0);
  // With the cable pulling at both levels and an off-centred weight alpha = 0.6:
  // M (u1 - u0)/dt = alpha (X_H1 - T1) + (1 - alpha)(X_H0 - T0), t = +i, cable end.
  rig.node(x)[kTension] = 300.0;
  rig.node(xo)[kTension] = 200.0;
  const double alpha = 0.6;
  const Eigen::VectorXd ra =
      rig.ev->residual({Mode::kTransient, 0, dt, 1 / dt, alpha, 1 - alpha}, env, x, xo);
  const double expected =
      m * (u1 - u0) / dt - alpha * (p.x_uu * u1 * u1 - 300.0) - (1 - alpha) * (p.x_uu * u0 * u0 - 200.0);
  CHECK(ra[rig.row(rig.vehicle.dynamics_block(), 0)] == Approx(expected).epsilon(1e-12));
  // The pitch kinematic row: (theta1 - theta0)/dt = (q0 + q1)/2 at zero roll.
  rig.state(xo)[kQ] = 0.1;
  rig.state(x)[kQ] = 0.2;
  rig.state(x)[kPitch] = 0.15 * dt;
  const Eigen::VectorXd r2 = rig.ev->residual({Mode::kTransient, 0, dt, 1 / dt, 0.5, 0.5}, env, x, xo);
  CHECK(std::abs(r2[rig.row(rig.vehicle.kinematics_block(), 1)]) < 1e-12);
}

TEST_CASE("vehicle6dof position bookkeeping: place, port_position and accept", "[unit]") {
  VehicleParams p = defaults();
  p.steady_roll = 10 * kDeg;
  Rig rig(p);
  Vehicle6Dof& v = rig.vehicle;
  v.place(0, {5.0, 1.0, 80.0});
  CHECK((v.port_position(0) - Eigen::Vector3d(5.0, 1.0, 80.0)).norm() < 1e-12);
  CHECK((v.position() - Eigen::Vector3d(6.0, 1.0, 80.0)).norm() < 1e-12);  // roll about x: r_T unchanged

  // A transient step: the tow point moves with the cable end's velocity, trapezoidally
  // (docs/model.md section 4), and the centre follows from the new attitude. Cable end along +i
  // (theta = phi = 0) moving at vt = -2 (new level) and 1 (old level).
  Eigen::VectorXd x = Eigen::VectorXd::Zero(rig.n());
  double* s = rig.state(x);
  s[kU] = -2.0;
  s[kW] = 0.5;
  s[kYaw] = 90 * kDeg;
  rig.node(x)[kVt] = -2.0;
  rig.node(x)[kVn] = 0.5;  // n = +k for phi = 0
  Eigen::VectorXd xo = Eigen::VectorXd::Zero(rig.n());
  rig.node(xo)[kVt] = 1.0;
  const StateView view(rig.ev->dofs().unknown_offsets(), x.data(), xo.data());
  EvalContext ctx{{Mode::kTransient, 0, 0.5, 2.0, 0.6, 0.4}, nullptr, &rig.blocks, view};
  const Eigen::Vector3d tow0 = v.port_position(0);
  v.accept(ctx);
  const Eigen::Vector3d expected_step =
      0.5 * (0.6 * Eigen::Vector3d(-2.0, 0.0, 0.5) + 0.4 * Eigen::Vector3d(1, 0, 0));
  CHECK((v.port_position(0) - tow0 - expected_step).norm() < 1e-12);
  CHECK((v.velocity(view) - Eigen::Vector3d(0.0, -2.0, 0.5)).norm() < 1e-12);
  CHECK(v.attitude().z() == Approx(90 * kDeg));
  // The tow point now sits 1 m ahead of the centre along the yawed body x-axis (-j).
  CHECK((v.port_position(0) - v.position() - Eigen::Vector3d(0.0, -1.0, 0.0)).norm() < 1e-12);
  // A steady accept caches the attitude but does not move the body.
  const Eigen::Vector3d r1 = v.position();
  ctx.time = {Mode::kSteady, 0, 0, 0, 1, 0};
  v.accept(ctx);
  CHECK(v.position() == r1);

  std::vector<double> out;
  v.extra_values(view, out);
  REQUIRE(out.size() == v.extra_columns().size());
  CHECK(out[0] == -2.0);
  CHECK(out[8] == Approx(90.0));
}

TEST_CASE("vehicle6dof hydrostatics: moments of W at G and B at B in the body frame (model.md M27)",
          "[unit]") {
  VehicleParams p = rigid_only(false);
  p.weight = 1500.0;
  p.buoyancy = 1400.0;
  p.centre_of_gravity = {0.1, -0.02, 0.06};
  p.centre_of_buoyancy = {-0.05, 0.01, -0.03};
  Vehicle6Dof v("v", "", p);
  std::mt19937 gen(9);
  std::uniform_real_distribution<double> ang(-40 * kDeg, 40 * kDeg);
  for (int trial = 0; trial < 10; ++trial) {
    double x[kVehicleUnknowns] = {0, 0, 0, 0, 0, 0, ang(gen), ang(gen), ang(gen)};
    double f[6];
    v.body_forces(x, 0.0, f);  // at rest: hydrostatics only
    const Eigen::Matrix3d e = matrix_e(x + kRoll);
    const Eigen::Vector3d fw = e * Eigen::Vector3d(0, 0, p.weight),
                          fb = e * Eigen::Vector3d(0, 0, -p.buoyancy);
    const Eigen::Vector3d force = fw + fb;
    const Eigen::Vector3d moment = p.centre_of_gravity.cross(fw) + p.centre_of_buoyancy.cross(fb);
    for (int i = 0; i < 3; ++i) {
      CHECK(f[i] == Approx(force[i]).margin(1e-9));
      CHECK(f[3 + i] == Approx(moment[i]).margin(1e-9));
    }
  }
  // Bottom-heavy (G below B, z down): a roll or pitch is met by a restoring moment.
  VehicleParams keel = defaults();
  keel.centre_of_gravity = {0, 0, 0.05};
  Vehicle6Dof k("v", "", keel);
  double x[kVehicleUnknowns] = {0, 0, 0, 0, 0, 0, 10 * kDeg, 5 * kDeg, 0};
  double f[6];
  k.body_forces(x, 0.0, f);
  CHECK(f[3] < 0.0);
  CHECK(f[4] < 0.0);
}

TEST_CASE("vehicle6dof Munk terms equal -C_A(nu) nu of Fossen's added-mass matrix (model.md M25)", "[unit]") {
  const VehicleParams with = rigid_only(true);
  VehicleParams without = with;
  without.munk_terms = false;
  Vehicle6Dof a("v", "", with), b("v", "", without);
  std::mt19937 gen(13);
  std::uniform_real_distribution<double> d(-2.0, 2.0);
  for (int trial = 0; trial < 10; ++trial) {
    double x[kVehicleUnknowns];
    for (double& xi : x) xi = d(gen);
    double fa[6], fb[6];
    a.body_forces(x, 0.0, fa);
    b.body_forces(x, 0.0, fb);
    const auto& am = with.added_mass;
    const Eigen::Vector3d vel(x[kU], x[kV], x[kW]), om(x[kP], x[kQ], x[kR]);
    const Eigen::Vector3d p1(-am[0] * vel.x(), -am[1] * vel.y(), -am[2] * vel.z());
    const Eigen::Vector3d p2(-am[3] * om.x(), -am[4] * om.y(), -am[5] * om.z());
    // C_A = [0, -S(p1); -S(p1), -S(p2)] with S(a) b = a x b, so -C_A nu = [p1 x om; p1 x V + p2 x om].
    const Eigen::Vector3d force = p1.cross(om), moment = p1.cross(vel) + p2.cross(om);
    for (int i = 0; i < 3; ++i) {
      CHECK(fa[i] - fb[i] == Approx(force[i]).margin(1e-9));
      CHECK(fa[3 + i] - fb[3 + i] == Approx(moment[i]).margin(1e-9));
    }
  }
  // The classic Munk moment: in a flow (u, 0, w) the pitch moment is (a3 - a1) u w.
  double x[kVehicleUnknowns] = {-6.28, 0, 0.1, 0, 0, 0, 0, 0, 0};
  double fa[6], fb[6];
  a.body_forces(x, 0.0, fa);
  b.body_forces(x, 0.0, fb);
  CHECK(fa[4] - fb[4] == Approx((with.added_mass[0] - with.added_mass[2]) * -6.28 * 0.1).epsilon(1e-12));
}

TEST_CASE("vehicle6dof tow force and moment: r_T x [E] pull, restoring in yaw (model.md M29)", "[unit]") {
  const VehicleParams p = defaults();
  Rig rig(p);
  const Vehicle6Dof& v = rig.vehicle;
  std::mt19937 gen(17);
  std::uniform_real_distribution<double> ang(-30 * kDeg, 30 * kDeg);
  for (int trial = 0; trial < 5; ++trial) {
    double s[kVehicleUnknowns] = {0, 0, 0, 0, 0, 0, ang(gen), ang(gen), ang(gen)};
    double y[kCableUnknowns] = {900.0, 0, 0, 0, ang(gen), ang(gen)};
    double f[6];
    v.tow_wrench(0, s, y, f);
    const CableFrame<double> cf = cable_frame(y[kTheta], y[kPhi]);
    const Eigen::Vector3d force = matrix_e(s + kRoll) * (-900.0 * to_eigen(cf.t));  // cable end: -T t
    const Eigen::Vector3d moment = p.tow_point.cross(force);
    for (int i = 0; i < 3; ++i) {
      CHECK(f[i] == Approx(force[i]).margin(1e-9));
      CHECK(f[3 + i] == Approx(moment[i]).margin(1e-9));
    }
  }
  // Straight tow with the vehicle yawed by +5 deg: the pull on the forward tow point
  // turns it back, N_T = -T |x_T| sin(psi).
  const double t = 1214.0, psi = 5 * kDeg;
  double s[kVehicleUnknowns] = {0, 0, 0, 0, 0, 0, 0, 0, psi};
  double y[kCableUnknowns] = {t, 0, 0, 0, 0, 0};  // t = +i at the cable end: pull -T i
  double f[6];
  v.tow_wrench(0, s, y, f);
  CHECK(f[5] == Approx(-t * std::sin(psi)).epsilon(1e-12));
}

TEST_CASE("vehicle6dof tow point coupling is the rigid-body velocity of the tow point (model.md M29, M28)",
          "[unit]") {
  // d/dt (R + [E]^T r_T) along the Euler rates K must equal [E]^T ((u,v,w) + omega x r_T):
  // a cable end moving with that velocity leaves the coupling rows at zero.
  VehicleParams p = defaults();
  p.tow_point = {-1.0, 0.1, -0.05};
  Rig rig(p);
  std::mt19937 gen(19);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  const Environment env;
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(rig.n());
    double* s = rig.state(x);
    for (int i = 0; i < kVehicleUnknowns; ++i) s[i] = (i < kRoll ? 1.0 : 0.5) * d(gen);
    double k[3];
    Vehicle6Dof::euler_rates(s, k);
    const double h = 1e-5;
    double ap[3], am[3];
    for (int i = 0; i < 3; ++i) {
      ap[i] = s[kRoll + i] + h * k[i];
      am[i] = s[kRoll + i] - h * k[i];
    }
    const Eigen::Vector3d centre = matrix_e(s + kRoll).transpose() * Eigen::Vector3d(s[kU], s[kV], s[kW]);
    const Eigen::Vector3d vt =
        centre + (matrix_e(ap).transpose() - matrix_e(am).transpose()) * p.tow_point / (2 * h);
    // Express that velocity as a cable end: t along it, vt = |V|, vn = vb = 0.
    double* y = rig.node(x);
    y[kTension] = 500.0;
    y[kVt] = vt.norm();
    y[kTheta] = std::atan2(vt.y(), vt.x());
    y[kPhi] = std::asin(vt.z() / vt.norm());
    const Eigen::VectorXd r = rig.ev->residual({Mode::kTransient, 0, 0.3, 1 / 0.3, 0.5, 0.5}, env, x, x);
    for (int i = 0; i < 3; ++i) CHECK(std::abs(r[rig.row(rig.vehicle.coupling_block(0), i)]) < 1e-8);
  }
}

TEST_CASE("vehicle6dof dynamics rows use the full Newton-Euler mass matrix", "[unit]") {
  // rigid_only: no drag, W = B at G = B. From rest to a small nu1 in dt, the surge..yaw rows
  // are M_NE nu1/dt - alpha Phi(nu1), with M_NE = [m I, -m S(rG); m S(rG), I_O] - diag(added).
  const VehicleParams p = rigid_only(true);
  Rig rig(p);
  Eigen::Matrix<double, 6, 6> mne = Eigen::Matrix<double, 6, 6>::Zero();
  mne.topLeftCorner<3, 3>() = p.mass * Eigen::Matrix3d::Identity();
  mne.topRightCorner<3, 3>() = -p.mass * skew(p.centre_of_gravity);
  mne.bottomLeftCorner<3, 3>() = p.mass * skew(p.centre_of_gravity);
  mne.bottomRightCorner<3, 3>() << p.inertia.x(), -p.products.x(), -p.products.z(), -p.products.x(),
      p.inertia.y(), -p.products.y(), -p.products.z(), -p.products.y(), p.inertia.z();
  for (int i = 0; i < 6; ++i) mne(i, i) -= p.added_mass[i];
  Eigen::VectorXd x = Eigen::VectorXd::Zero(rig.n()), xo = x;
  const double nu1[6] = {0.3, -0.2, 0.1, 0.05, -0.04, 0.03};
  std::copy(nu1, nu1 + 6, rig.state(x));
  const double dt = 0.3, alpha = 0.55;
  const Environment env;
  const Eigen::VectorXd r = rig.ev->residual({Mode::kTransient, 0, dt, 1 / dt, alpha, 1 - alpha}, env, x, xo);
  double phi[6];
  rig.vehicle.body_forces(rig.state(x), dt, phi);
  const Eigen::Matrix<double, 6, 1> expected = mne * Eigen::Map<const Eigen::Matrix<double, 6, 1>>(nu1) / dt -
                                               alpha * Eigen::Map<Eigen::Matrix<double, 6, 1>>(phi);
  for (int i = 0; i < 6; ++i)
    CHECK(r[rig.row(rig.vehicle.dynamics_block(), i)] == Approx(expected[i]).margin(1e-9));
}

TEST_CASE("vehicle6dof JSON: registry factory, units and problems", "[unit]") {
  ElementRegistry reg;
  register_vehicle_elements(reg);
  const NodeFactory* f = reg.node("vehicle6dof");
  REQUIRE(f);
  const Environment env;
  BuildContext bc;
  bc.env = &env;
  {
    Diagnostics diag;
    const Json j = Json::parse(R"({"length": 3.0, "diameter": 0.4, "steady_roll": 5,
        "control_forces": [1, 2, 3, 4, 5, 6], "X_uu": 12.5, "quadrature_points": 24,
        "added_mass": {"K_pdot": -0.5}, "tow_point": [-1.5, 0, 0.1]})");
    Params p(j, "/nodes/2", diag);
    auto node = (*f)("veh", p, bc);
    INFO(diag.format());
    CHECK(diag.ok());
    auto* v = dynamic_cast<Vehicle6Dof*>(node.get());
    REQUIRE(v);
    CHECK(v->type() == "vehicle6dof");
    CHECK(v->params().steady_roll == Approx(5 * kDeg));
    CHECK(v->params().x_uu == 12.5);
    CHECK(v->params().control_forces[5] == 6.0);
    CHECK(v->params().added_mass[3] == -0.5);
    CHECK(v->params().added_mass[1] == Approx(-1025 * 3.14159265358979 * 0.04 * 3.0).epsilon(1e-9));
    CHECK(v->params().tow_point.z() == 0.1);
  }
  {
    Diagnostics diag;
    const Json j = Json::parse(R"({"length": -1, "X_uu": 3, "axial_drag_coefficient": 0.8,
        "control_forces": [1, 2], "added_mass": {"X_udot": 4, "Y_vdotx": 1}, "inertia": [1, 0, 1],
        "quadrature_points": 4, "lenght": 2})");
    Params p(j, "/nodes/2", diag);
    (*f)("veh", p, bc);
    const std::string msg = diag.format();
    INFO(msg);
    for (const char* key :
         {"/nodes/2/length", "/nodes/2/X_uu", "/nodes/2/control_forces", "/nodes/2/added_mass/X_udot",
          "/nodes/2/added_mass/Y_vdotx", "/nodes/2/inertia", "/nodes/2/quadrature_points", "/nodes/2/lenght"})
      CHECK(msg.find(key) != std::string::npos);
  }
  {
    // A centre of gravity far off the axis makes the mass matrix indefinite.
    Diagnostics diag;
    const Json j = Json::parse(R"({"mass": 10, "added_mass": {"X_udot": 0, "Y_vdot": 0, "Z_wdot": 0,
        "K_pdot": 0, "M_qdot": 0, "N_rdot": 0}, "inertia": [0.01, 0.01, 0.01], "centre_of_gravity": [0, 0, 1]})");
    Params p(j, "/nodes/2", diag);
    (*f)("veh", p, bc);
    CHECK(diag.format().find("/nodes/2/centre_of_gravity") != std::string::npos);
  }
}

}  // namespace cablenet
