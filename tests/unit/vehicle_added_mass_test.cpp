// The vehicle's two added-mass forms (elements/vehicle6dof/README.md, "Added mass: two
// forms"): the same equations without rotation, the analytic difference A_lin (omega x V),
// omega x (A_rot omega) with it, and the centripetal force of a steady turn in each form.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "elements/vehicle6dof/vehicle6dof.hpp"
#include "tests/support/vehicle_rig.hpp"

namespace cablenet {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

using Rig = testing::VehicleRig;

VehicleParams with_form(VehicleParams p, AddedMassForm form) {
  p.added_mass_form = form;
  return p;
}

/// An anisotropic added mass (a1 != a2 != a3, a4 != a5 != a6) on an off-centre vehicle.
VehicleParams anisotropic() {
  VehicleParams p = testing::default_vehicle();
  p.centre_of_gravity = {0.05, -0.01, 0.04};
  p.products = {0.3, -0.2, 0.4};
  p.added_mass = {-5.59, -144.91, -120.0, -0.8, -48.3, -40.0};
  return p;
}

/// The inertial form's extra velocity terms: [A_lin (omega x V); omega x (A_rot omega)].
Eigen::Matrix<double, 6, 1> inertial_terms(const VehicleParams& p, const double* s) {
  const Eigen::Vector3d vel(s[kU], s[kV], s[kW]), om(s[kP], s[kQ], s[kR]);
  const auto& am = p.added_mass;
  const Eigen::Vector3d a_lin(-am[0], -am[1], -am[2]), a_rot(-am[3], -am[4], -am[5]);
  Eigen::Matrix<double, 6, 1> c;
  c.head<3>() = a_lin.cwiseProduct(om.cross(vel));
  c.tail<3>() = om.cross(a_rot.cwiseProduct(om));
  return c;
}

}  // namespace

TEST_CASE("vehicle6dof added-mass forms: identical equations without rotation (a steady tow)", "[unit]") {
  // omega = 0 at both levels: the forms differ only in terms proportional to omega, so every
  // residual row is the same, bit for bit, in every mode, accelerating or not.
  const VehicleParams p = anisotropic();
  Rig pot(with_form(p, AddedMassForm::kPotential)), ine(with_form(p, AddedMassForm::kInertial));
  CHECK(pot.vehicle.mass_matrix() == ine.vehicle.mass_matrix());  // M_tot is common to both
  std::mt19937 gen(37);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  const Environment env;
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(pot.n()), xo = x;
    for (Eigen::VectorXd* level : {&x, &xo}) {
      double* s = pot.state(*level);
      s[kU] = -6.0 + d(gen);
      s[kV] = 0.5 * d(gen);
      s[kW] = 0.5 * d(gen);
      for (int i = kRoll; i <= kYaw; ++i) s[i] = 20 * kDeg * d(gen);
      double* y = pot.node(*level);
      y[kTension] = 1200.0 * (1.0 + 0.2 * d(gen));
      y[kVt] = -6.0 + d(gen);
      y[kTheta] = 10 * kDeg * d(gen);
      y[kPhi] = 10 * kDeg * d(gen);
    }
    for (const TimeLevels& t :
         {TimeLevels{Mode::kTransient, 1.0, 1.3, 1 / 0.3, 0.5, 0.5}, TimeLevels{Mode::kSteady, 0, 0, 0, 1, 0},
          TimeLevels{Mode::kSteady, 0, 0, 0.1, 1, 0}})
      CHECK(pot.ev->residual(t, env, x, xo) == ine.ev->residual(t, env, x, xo));
  }
  // The steady tow of model.md 2.5 is an exact equilibrium of both.
  const double v0 = 6.28;
  Eigen::VectorXd tow = Eigen::VectorXd::Zero(pot.n());
  const VehicleParams def = testing::default_vehicle();
  Rig a(with_form(def, AddedMassForm::kPotential)), b(with_form(def, AddedMassForm::kInertial));
  a.state(tow)[kU] = -v0;
  a.node(tow)[kTension] = def.x_uu * v0 * v0;
  a.node(tow)[kVt] = -v0;
  for (Rig* rig : {&a, &b})
    CHECK(rig->ev->residual({Mode::kSteady, 0, 0, 0, 1, 0}, env, tow, tow).cwiseAbs().maxCoeff() < 1e-10);
}

TEST_CASE("vehicle6dof added-mass forms: the inertial form adds A_lin (omega x V), omega x (A_rot omega)",
          "[unit]") {
  // Dynamics rows are M_tot (nu_new - nu_old)/dt - [w_new Phi_new + w_old Phi_old] - tow; the
  // inertial form's Phi carries -C_in(nu), so the rows differ by w_new C_in(new) + w_old C_in(old).
  const VehicleParams p = anisotropic();
  Rig pot(with_form(p, AddedMassForm::kPotential)), ine(with_form(p, AddedMassForm::kInertial));
  std::mt19937 gen(41);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  const Environment env;
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(pot.n()), xo = x;
    for (Eigen::VectorXd* level : {&x, &xo}) {
      double* s = pot.state(*level);
      for (int i = 0; i < kRoll; ++i) s[i] = 2.0 * d(gen);
      for (int i = kRoll; i <= kYaw; ++i) s[i] = 30 * kDeg * d(gen);
      pot.node(*level)[kTension] = 500.0;
    }
    const TimeLevels t{Mode::kTransient, 1.0, 1.3, 1 / 0.3, 0.6, 0.4};
    const Eigen::VectorXd diff = ine.ev->residual(t, env, x, xo) - pot.ev->residual(t, env, x, xo);
    const Eigen::Matrix<double, 6, 1> expected =
        0.6 * inertial_terms(p, pot.state(x)) + 0.4 * inertial_terms(p, pot.state(xo));
    for (int k = 0; k < 6; ++k)
      CHECK(diff[pot.row(pot.vehicle.dynamics_block(), k)] == Approx(expected[k]).margin(1e-9));
    for (int k = 0; k < 3; ++k) {
      CHECK(diff[pot.row(pot.vehicle.kinematics_block(), k)] == 0.0);
      CHECK(diff[pot.row(pot.vehicle.coupling_block(0), k)] == 0.0);
    }
  }
}

TEST_CASE("vehicle6dof added-mass forms: centripetal force of a steady turn", "[unit]") {
  // A turn at surge u and yaw rate r with nu constant: the body accelerates towards the
  // centre at u r (the origin's acceleration omega x V = (0, u r, 0)). With the drag and the
  // hydrostatics off, the sway row is the force that turn needs:
  //   potential:             m u r          (the added mass only resists nu_dot)
  //   potential + Munk:      (m + a1) u r   (d/dt of the fluid momentum A V: omega x (a1 u i))
  //   inertial:              (m + a2) u r   (the added mass accelerated like rigid mass)
  // and every other row is zero (V x p1 = 0 for V along x, omega x (A_rot omega) = 0).
  VehicleParams p = testing::default_vehicle();
  p.x_uu = 0.0;
  p.crossflow_cd = 0.0;
  const double u = -6.28, r = 0.05, m = p.mass, a1 = -p.added_mass[0], a2 = -p.added_mass[1];
  VehicleParams munk = p;
  munk.munk_terms = true;
  struct Form {
    VehicleParams params;
    double sway;
  };
  const Form forms[] = {{with_form(p, AddedMassForm::kPotential), m * u * r},
                        {munk, (m + a1) * u * r},
                        {with_form(p, AddedMassForm::kInertial), (m + a2) * u * r}};
  const Environment env;
  for (const Form& f : forms) {
    Rig rig(f.params);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(rig.n());
    rig.state(x)[kU] = u;
    rig.state(x)[kR] = r;
    const Eigen::VectorXd res = rig.ev->residual({Mode::kTransient, 1.0, 1.3, 1 / 0.3, 0.5, 0.5}, env, x, x);
    for (int k = 0; k < 6; ++k)
      CHECK(res[rig.row(rig.vehicle.dynamics_block(), k)] == Approx(k == 1 ? f.sway : 0.0).margin(1e-9));
  }
  // For this slender body the two carried forms differ 26-fold in the added part.
  CHECK(a2 / a1 > 25.0);
}

TEST_CASE("vehicle6dof JSON added_mass_form", "[unit]") {
  const testing::VehicleFactory parse;
  {
    Diagnostics diag;
    auto node = parse(R"({})", diag);
    CHECK(diag.ok());
    CHECK(dynamic_cast<Vehicle6Dof&>(*node).params().added_mass_form == AddedMassForm::kPotential);
  }
  {
    Diagnostics diag;
    auto node = parse(R"({"added_mass_form": "inertial"})", diag);
    CHECK(diag.ok());
    CHECK(dynamic_cast<Vehicle6Dof&>(*node).params().added_mass_form == AddedMassForm::kInertial);
  }
  {
    Diagnostics diag;
    parse(R"({"added_mass_form": "inertia"})", diag);
    const std::string msg = diag.format();
    INFO(msg);
    CHECK(msg.find("/nodes/2/added_mass_form: unknown value \"inertia\"") != std::string::npos);
    CHECK(msg.find("did you mean \"inertial\"") != std::string::npos);
  }
  {
    Diagnostics diag;
    parse(R"({"added_mass_form": "inertial", "munk_terms": true})", diag);
    const std::string msg = diag.format();
    INFO(msg);
    CHECK(msg.find("/nodes/2/munk_terms: munk_terms adds the potential-flow added-mass terms") !=
          std::string::npos);
  }
}

}  // namespace cablenet
