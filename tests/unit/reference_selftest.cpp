// Self-tests of the independent reference solutions in tests/validation/reference/.
// They check the references against closed forms of model.md section 5 and textbook catenaries, and
// against each other (a drag-free tow is an elastic catenary), so that the validation tests
// can trust them. No framework code is involved.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <vector>

#include "tests/validation/reference/catenary.hpp"
#include "tests/validation/reference/critical_angle.hpp"
#include "tests/validation/reference/steady_tow.hpp"

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kRho = 1025.0, kG = 9.81;
const double kArea = M_PI * 0.02 * 0.02 / 4.0;

/// The paper's primary cable (docs/model.md section 11), length set by the caller.
ref::RefCable primary_cable(double length, double EA = 2.0e7, double Ct = 0.02) {
  return {length, 2.7, 0.02, Ct, 2.0, EA};
}
double primary_weight() { return (2.7 - kRho * kArea) * kG; }  // 23.328 N/m

}  // namespace

TEST_CASE("reference: critical angle and gradient of the paper's primary cable", "[unit]") {
  const double w = primary_weight();
  CHECK(w == Approx(23.328).epsilon(1e-4));
  const double phi_c = ref::critical_angle(w, kRho, 0.02, 2.0, 6.28);
  CHECK(phi_c / kDeg == Approx(9.709).margin(5e-4));  // model.md M18
  // Definition: w c = q s^2 at the critical angle.
  const double q = 0.5 * kRho * 0.02 * 2.0 * 6.28 * 6.28;
  CHECK(w * std::cos(phi_c) == Approx(q * std::sin(phi_c) * std::sin(phi_c)).epsilon(1e-12));
  const double dT = ref::critical_tension_gradient(w, kRho, 0.02, 0.02, 2.0, 6.28);
  CHECK(dT == Approx(-28.61).margin(5e-3));  // model.md section 5
  // Weightless cable: horizontal; buoyant cable: rises by the mirror angle.
  CHECK(ref::critical_angle(0.0, kRho, 0.02, 2.0, 6.28) == 0.0);
  CHECK(ref::critical_angle(-w, kRho, 0.02, 2.0, 6.28) == Approx(-phi_c).epsilon(1e-14));
}

TEST_CASE("reference: Ct = 0, e ~ 0 tow matches the closed-form tension ratio", "[unit]") {
  const double w = primary_weight(), V0 = 6.28;
  const ref::RefCable cable = primary_cable(300.0, 1e15, 0.0);
  const ref::RefEnv env;
  // Far-end angles above and below the critical angle (9.709 deg): both sides converge to it.
  for (double phi_N_deg : {40.0, 75.0, 3.0}) {
    const double TN = 5000.0, phi_N = phi_N_deg * kDeg;
    const auto r = ref::integrate_cable_up(cable, env, V0, TN * std::cos(phi_N), TN * std::sin(phi_N), 20000);
    REQUIRE(r.s.size() == 20001u);
    CHECK(r.s.front() == 0.0);
    CHECK(r.s.back() == 300.0);
    CHECK(r.phi.back() == Approx(phi_N).epsilon(1e-14));
    double worst = 0.0;
    for (std::size_t i = 0; i < r.s.size(); i += 500) {
      const double closed =
          ref::log_tension_ratio_no_tangential_drag(w, kRho, 0.02, 2.0, V0, phi_N, r.phi[i]);
      worst = std::max(worst, std::fabs(r.T[i] / (TN * std::exp(closed)) - 1.0));
    }
    INFO("phi_N = " << phi_N_deg << " deg, worst relative error " << worst);
    CHECK(worst < 1e-6);
    // Geometry: the cable's chord is shorter than its length (e ~ 0) and it trails aft.
    CHECK(std::hypot(r.dx, r.dz) < 300.0);
    CHECK(r.dx > 0.0);
    CHECK(r.x.front() == 0.0);
    CHECK(r.z.back() == Approx(r.dz).epsilon(1e-14));
  }
}

TEST_CASE("reference: a long cable's top angle approaches the critical angle", "[unit]") {
  const double w = primary_weight(), V0 = 6.28;
  const ref::RefEnv env;
  for (double phi_N_deg : {60.0, 1.0}) {
    const double phi_N = phi_N_deg * kDeg;
    // Inextensible: the classical critical angle.
    const auto r = ref::integrate_cable_up(primary_cable(3000.0, 1e15), env, V0, 1000.0 * std::cos(phi_N),
                                           1000.0 * std::sin(phi_N), 30000);
    CHECK(r.phi0 == Approx(ref::critical_angle(w, kRho, 0.02, 2.0, V0)).epsilon(1e-8));
    // Along the critical part the tension gradient is the closed form.
    const double dT = (r.T[0] - r.T[10]) / (r.s[0] - r.s[10]);
    CHECK(dT == Approx(ref::critical_tension_gradient(w, kRho, 0.02, 0.02, 2.0, V0)).epsilon(1e-6));
    // Elastic (EA 2e7): the normal drag grows by sqrt(1+eT), shifting the angle slightly.
    const auto re = ref::integrate_cable_up(primary_cable(3000.0, 2e7), env, V0, 1000.0 * std::cos(phi_N),
                                            1000.0 * std::sin(phi_N), 30000);
    // The elastic shift is about -phi e T / 4 = -1.8e-4 rad here. The fixed point drifts with
    // T along the cable and the angle lags it by (dphi_c/ds) / (relaxation rate ~ 275/T)
    // ~ 2e-5 rad, which the margin covers.
    const double stretch = std::sqrt(1.0 + re.T0 / 2e7);
    const double phi_c_elastic = ref::critical_angle(w, kRho, 0.02, 2.0, V0, stretch);
    CHECK(re.phi0 == Approx(phi_c_elastic).margin(3e-5));
    CHECK(r.phi0 - phi_c_elastic > 1.5e-4);  // the shift is resolved and well above the lag
  }
}

TEST_CASE("reference: requested samples are hit exactly and match dense output", "[unit]") {
  const ref::RefEnv env;
  const ref::RefCable cable = primary_cable(300.0);
  const double Fx = 3000.0, Fz = 18000.0;
  const auto dense = ref::integrate_cable_up(cable, env, 6.28, Fx, Fz, 20000);
  const std::vector<double> want{300.0, 0.0, 17.3, 150.0, 299.99};
  const auto r = ref::integrate_cable_up(cable, env, 6.28, Fx, Fz, 20000, want);
  REQUIRE(r.s.size() == want.size());
  CHECK(r.s == std::vector<double>{0.0, 17.3, 150.0, 299.99, 300.0});
  for (std::size_t i = 0; i < r.s.size(); ++i) {
    const auto p = ref::interpolate(dense, r.s[i]);
    CHECK(r.T[i] == Approx(p.T).epsilon(1e-10));
    CHECK(r.phi[i] == Approx(p.phi).epsilon(1e-10));
    CHECK(r.x[i] == Approx(p.x).margin(1e-8));
    CHECK(r.z[i] == Approx(p.z).margin(1e-8));
  }
  CHECK(r.T0 == Approx(dense.T0).epsilon(1e-11));
  CHECK(r.dz == Approx(dense.dz).epsilon(1e-11));
  // RK4 convergence: halving the steps changes the answer by far less than 1e-9.
  const auto coarse = ref::integrate_cable_up(cable, env, 6.28, Fx, Fz, 10000);
  CHECK(std::fabs(coarse.T0 - dense.T0) < 1e-9 * dense.T0);
  CHECK(std::fabs(coarse.dz - dense.dz) < 1e-9 * 300.0);
}

TEST_CASE("reference: drag-free tow equals the elastic catenary (references agree)", "[unit]") {
  // Ct = Cn = 0: the steady-tow ODE reduces to the static elastic catenary, so the cable from
  // the ship to a ball with end force (Fx, Fz) is a catenary through the two end points whose
  // tension vector at B is that force. EA is small so that stretch matters (eT ~ 5 %).
  const ref::RefEnv env;
  const ref::RefCable cable{250.0, 2.7, 0.02, 0.0, 0.0, 2.0e5};
  const double w = (2.7 - kRho * kArea) * kG;
  const auto tow = ref::single_tow(cable, env, 5.0, ref::sphere_ball(0.6, 3000.0, 0.8));
  const double Fx = 0.5 * kRho * 0.8 * M_PI * 0.36 / 4.0 * 25.0;
  CHECK(tow.TN == Approx(std::hypot(Fx, 3000.0)).epsilon(1e-14));
  const auto cat = ref::solve_catenary(250.0, w, 2.0e5, {tow.layback, 0.0, tow.depth});
  const auto tB = cat.tension_vector(250.0);
  CHECK(tB[0] == Approx(Fx).epsilon(1e-8));
  CHECK(tB[1] == 0.0);
  CHECK(tB[2] == Approx(3000.0).epsilon(1e-8));
  CHECK(cat.tension(0.0) == Approx(tow.T0).epsilon(1e-8));
  CHECK(cat.inclination(0.0) == Approx(tow.phi0).epsilon(1e-8));
  for (std::size_t i = 0; i < tow.cable.s.size(); i += 2500) {
    const auto p = cat.position(tow.cable.s[i]);
    CHECK(p[0] == Approx(tow.cable.x[i]).margin(1e-7));
    CHECK(p[2] == Approx(tow.cable.z[i]).margin(1e-7));
    CHECK(cat.tension(tow.cable.s[i]) == Approx(tow.cable.T[i]).epsilon(1e-8));
  }
}

TEST_CASE("reference: inextensible symmetric catenary matches the textbook", "[unit]") {
  const double L = 120.0, h = 100.0, w = 50.0;
  const auto c = ref::solve_catenary(L, w, 1e15, {h, 0.0, 0.0});
  // Textbook: L = (2H/w) sinh(w h / 2H), solved here independently by bisection on H.
  double lo = 1.0, hi = 1e7;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((2.0 * mid / w) * std::sinh(w * h / (2.0 * mid)) > L ? lo : hi) = mid;
  }
  const double H = 0.5 * (lo + hi), a = H / w;
  CHECK(c.H == Approx(H).epsilon(1e-9));
  CHECK(c.VA == Approx(-0.5 * w * L).epsilon(1e-9));  // symmetry: leaves A downwards
  // Sag at mid-span and the curve z(x) = a (cosh(h/2a) - cosh((x - h/2)/a)) (z down).
  const auto mid = c.position(0.5 * L);
  CHECK(mid[0] == Approx(0.5 * h).epsilon(1e-9));
  CHECK(mid[2] == Approx(a * (std::cosh(h / (2 * a)) - 1.0)).epsilon(1e-9));
  for (double s : {0.0, 7.0, 33.0, 81.0, 119.0}) {
    const auto p = c.position(s);
    CHECK(p[2] == Approx(a * (std::cosh(h / (2 * a)) - std::cosh((p[0] - h / 2) / a))).margin(1e-9));
    // Arclength from A of the textbook curve.
    CHECK(s == Approx(a * (std::sinh((p[0] - h / 2) / a) + std::sinh(h / (2 * a)))).margin(1e-9));
    CHECK(c.tension(s) == Approx(H * std::cosh((p[0] - h / 2) / a)).epsilon(1e-9));
  }
}

TEST_CASE("reference: elastic 3-D catenary satisfies its end conditions and balances", "[unit]") {
  struct Case {
    double L, w, EA;
    std::array<double, 3> AB;
  };
  // Level, B deeper, B higher, out-of-plane in 3-D, nearly taut, very slack, stretchy.
  const Case cases[] = {{120.0, 50.0, 1e6, {100.0, 0.0, 0.0}},     {300.0, 23.3, 2e7, {150.0, 0.0, 200.0}},
                        {300.0, 23.3, 2e7, {-120.0, 0.0, -180.0}}, {80.0, 10.0, 5e4, {30.0, -40.0, 20.0}},
                        {100.0, 10.0, 1e7, {-60.0, 79.0, 5.0}},    {500.0, 100.0, 1e8, {10.0, 5.0, 30.0}},
                        {100.0, 200.0, 1e5, {70.0, 20.0, -40.0}}};
  for (const auto& k : cases) {
    const auto c = ref::solve_catenary(k.L, k.w, k.EA, k.AB);
    const auto B = c.position(k.L);
    INFO("L " << k.L << " AB " << k.AB[0] << "," << k.AB[1] << "," << k.AB[2] << " H " << c.H << " VA "
              << c.VA << " iterations " << c.iterations);
    for (int i = 0; i < 3; ++i) CHECK(B[i] == Approx(k.AB[i]).margin(1e-9));
    CHECK(c.vertical(k.L) - c.VA == Approx(k.w * k.L).epsilon(1e-14));
    CHECK(c.H > 0.0);
    // Independent check: RK4 of the ODE dR/ds = (1 + T/EA) T t / T from A with (H, VA) must
    // land on B and reproduce position(s) (not just the closed form evaluated at L).
    const int n = 20000;
    const double ds = k.L / n;
    std::array<double, 3> R{0.0, 0.0, 0.0};
    auto rate = [&](double s) {
      const auto f = c.tension_vector(s);
      const double T = c.tension(s), g = (1.0 + T / k.EA) / T;
      return std::array<double, 3>{g * f[0], g * f[1], g * f[2]};
    };
    for (int j = 0; j < n; ++j) {
      const double s = j * ds;
      const auto k1 = rate(s), k2 = rate(s + 0.5 * ds), k4 = rate(s + ds);
      for (int i = 0; i < 3; ++i) R[i] += ds / 6.0 * (k1[i] + 4.0 * k2[i] + k4[i]);
    }
    for (int i = 0; i < 3; ++i) CHECK(R[i] == Approx(k.AB[i]).margin(1e-8));
    // Equilibrium of a piece [s1, s2]: tension vectors differ by its weight (z down).
    const auto t1 = c.tension_vector(0.3 * k.L), t2 = c.tension_vector(0.8 * k.L);
    CHECK(t2[2] - t1[2] == Approx(-k.w * 0.5 * k.L).epsilon(1e-12));
  }
}

TEST_CASE("reference: two-part tow of the paper's case", "[unit]") {
  const ref::RefEnv env;
  const double V0 = 6.28;
  const ref::RefCable P = primary_cable(300.0), D = primary_cable(6.0);
  const ref::RefCable S{20.0, kRho * kArea, 0.02, 0.02, 2.0, 2.0e7};
  const ref::RefBall ball = ref::sphere_ball(0.85, 19620.0, 0.5);
  CHECK(ball.area == Approx(0.56745).epsilon(1e-4));
  const double Xuu = 0.5 * kRho * 0.85 * M_PI * 0.3 * 0.3 / 4.0;  // model.md section 10.7
  CHECK(Xuu == Approx(30.79).epsilon(1e-4));
  const auto r = ref::two_part_tow(P, D, S, env, V0, ball, Xuu);

  std::ostringstream msg;
  msg.precision(10);
  msg << "two-part tow (paper case, V0 6.28): T_P0 " << r.T_P0 << " T_PN " << r.T_PN << " T_D0 " << r.T_D0
      << " T_DN " << r.T_DN << " T_S0 " << r.T_S0 << " T_SN " << r.T_SN << " N; phi_P0 " << r.phi_P0 / kDeg
      << " phi_PN " << r.phi_PN / kDeg << " phi_D0 " << r.phi_D0 / kDeg << " phi_DN " << r.phi_DN / kDeg
      << " deg; junction depth " << r.junction_depth << " layback " << r.junction_layback << "; ball depth "
      << r.ball_depth << " layback " << r.ball_layback << "; vehicle depth " << r.vehicle_depth << " layback "
      << r.vehicle_layback << " m";
  WARN(msg.str());

  // Vehicle end: T_SN = X_uu V0^2 = 1214 N, horizontal; the weightless secondary stays
  // horizontal all along (phi = 0 is an equilibrium of its phi-equation, model.md section 5).
  CHECK(r.T_SN == Approx(Xuu * V0 * V0).epsilon(1e-14));
  CHECK(r.T_SN == Approx(1214.0).margin(1.0));
  double max_phi_S = 0.0;
  for (double phi : r.secondary.phi) max_phi_S = std::max(max_phi_S, std::fabs(phi));
  CHECK(max_phi_S < 1e-12);
  CHECK(r.vehicle_depth == Approx(r.junction_depth).margin(1e-9));
  // Along a horizontal cable only tangential drag acts: T' = -q_t sqrt(1+eT), so T_S0 ~
  // T_SN + 1/2 rho pi d Ct V0^2 L_S (stretch correction 1e-5).
  CHECK(r.T_S0 == Approx(r.T_SN + ref::tangential_drag_scale(kRho, 0.02, 0.02, V0) * 20.0).epsilon(2e-5));
  // Ball end: tension vector = (drag, weight).
  const double ball_drag = 0.5 * kRho * 0.5 * ball.area * V0 * V0;
  CHECK(r.T_DN == Approx(std::hypot(ball_drag, 19620.0)).epsilon(1e-14));
  CHECK(std::tan(r.phi_DN) == Approx(19620.0 / ball_drag).epsilon(1e-12));
  // Junction force balance (model.md M7): T_PN t_PN = T_D0 t_D0 + T_S0 t_S0.
  CHECK(r.T_PN * std::cos(r.phi_PN) ==
        Approx(r.T_D0 * std::cos(r.phi_D0) + r.T_S0 * std::cos(r.phi_S0)).epsilon(1e-13));
  CHECK(r.T_PN * std::sin(r.phi_PN) ==
        Approx(r.T_D0 * std::sin(r.phi_D0) + r.T_S0 * std::sin(r.phi_S0)).epsilon(1e-13));
  // Largest tension at the ship (paper Fig. 9), the primary relaxes towards the critical angle.
  CHECK(r.T_P0 > r.T_PN);
  CHECK(r.T_PN > r.T_DN);
  const double phi_c = ref::critical_angle(primary_weight(), kRho, 0.02, 2.0, V0);
  CHECK(std::fabs(r.phi_P0 - phi_c) < std::fabs(r.phi_PN - phi_c));
  // Ball below the junction by about the depressor cable's vertical extent (< 6 m).
  CHECK(r.ball_depth > r.junction_depth);
  CHECK(r.ball_depth - r.junction_depth < 6.0 * (1.0 + 2e-3));
  // model.md section 11: with the defaults, 300 m of primary puts the vehicle near the paper's
  // 86.3 m (the length for 86.3 m is within about 1 % of 300 m).
  CHECK(r.vehicle_depth == Approx(86.3).epsilon(0.02));
  const double L_86 = ref::primary_length_for_vehicle_depth(P, D, S, env, V0, ball, Xuu, 86.3, 200.0, 400.0);
  WARN("primary length for a vehicle depth of 86.3 m at 6.28 m/s: " << L_86 << " m");
  CHECK(L_86 == Approx(300.0).epsilon(0.015));
}
