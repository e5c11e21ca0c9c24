// Physics of the foil (elements/foil/README.md, docs/model.md M40) in steady tows of its three
// configurations (tests/support/foil_topologies.hpp; ship towards -x at U = 2.5 m/s, no current):
//  - a paravane's cable carries exactly its weight, drag and lift 1/2 rho A CL U^2 to starboard,
//    and leaves it at the angles those set;
//  - a bird on a neutrally buoyant lead-in and streamer holds its commanded depth, off by the
//    bias its PD law needs for the lift the cables ask of it, and the streamer behind stays level;
//  - a hydrodynamic depressor pulls its cable's end down by its lift.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "elements/foil/lift_curve.hpp"
#include "tests/support/fixtures.hpp"
#include "tests/support/foil_topologies.hpp"

namespace {

using cablenet::testing::kFoilRho;
using cablenet::testing::kFoilTowSpeed;
using cablenet::testing::Run;

std::string fmt(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", x);
  return b;
}

void note(const std::string& line) {
  if (std::getenv("CABLENET_VALIDATION_VERBOSE")) std::printf("%s\n", line.c_str());
}

/// The force [N, inertial] the cables exert on a node: the sum of its ports' pulls (M20).
Eigen::Vector3d cable_force(Run& run, const std::string& node) {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const cablenet::CablePort& p : run.node(node).ports())
    f += cablenet::to_eigen(cablenet::port_pull(p, run.sim->view().cur(p.node)));
  return f;
}

/// CL of the stalling table at +-15 deg, by hand (Fritsch-Carlson, elements/foil/lift_curve.cpp):
/// at 10 deg the tangent is the mean of the secants 0.09 and 0.04 /deg, 0.065 /deg; at 20 deg
/// the secants change sign (0.04, -0.02 /deg), so 0. Midway the Hermite basis is (1/2, 1/8, 1/2,
/// -1/8): CL = 0.45 + 0.125 * 10 * 0.065 + 0.65 = 1.18125 (no slope limit: (0.065/0.04)^2 < 9).
constexpr double kCl15 = 1.18125;

}  // namespace

TEST_CASE("foil: a towed paravane's cable carries its weight, drag and lift 1/2 rho A CL U^2 sideways",
          "[validation]") {
  Run run(cablenet::testing::paravane_tow(15.0));
  const double q = 0.5 * kFoilRho * kFoilTowSpeed * kFoilTowSpeed;  // [Pa]
  const double lift = q * 4.0 * kCl15, drag = q * 0.3 * 4.0, weight = 1000.0;
  // Equilibrium: pull + W k + drag (+x, against the motion) + lift (to starboard of a -x motion:
  // k x (-i) = -j) = 0.
  const Eigen::Vector3d pull = cable_force(run, "paravane");
  const Eigen::Vector3d expected(-drag, lift, -weight);
  // Measured: |pull - expected| = 4e-4 N of 15.6 kN (2.6e-8): the steady velocity is -U to the
  // solver's tolerance (3e-8 m/s), and the lift and drag scale with it; 1e-6 relative is 40x that.
  note("paravane: pull " + fmt(pull.x()) + " " + fmt(pull.y()) + " " + fmt(pull.z()) + ", error " +
       fmt((pull - expected).norm()));
  CHECK((pull - expected).norm() < 1e-6 * expected.norm());
  // The cable leaves the paravane towards the ship at atan(L / D) from the tow line in plan
  // view and dips at atan(W / sqrt(L^2 + D^2)) below the horizontal (the same balance, as angles).
  const Eigen::Vector3d t = -pull.normalized();  // the cable's tangent at the paravane, towards it
  const double plan = std::atan2(-t.y(), t.x()), dip = std::atan2(t.z(), std::hypot(t.x(), t.y()));
  note("paravane: plan angle error " + fmt(std::abs(plan - std::atan2(lift, drag))) + " rad, dip error " +
       fmt(std::abs(dip - std::atan2(weight, std::hypot(lift, drag)))) + " rad");
  // Measured: 6e-9 rad in plan, 4e-9 rad in dip (the force's 2.6e-8); 1e-7 rad.
  CHECK(std::abs(plan - std::atan2(lift, drag)) < 1e-7);
  CHECK(std::abs(dip - std::atan2(weight, std::hypot(lift, drag))) < 1e-7);
  // And it is out to starboard (-y for a -x tow), behind the ship.
  CHECK(run.node("paravane").position().y() < -100.0);
  CHECK(run.node("paravane").position().x() > 100.0);
}

TEST_CASE("foil: a bird on a neutrally buoyant streamer holds its commanded depth within its PD bias",
          "[validation]") {
  constexpr double kCommanded = 8.0, kGain = 20.0, kMaxDeflection = 20.0;  // m, deg/m, deg
  Run run(cablenet::testing::bird_tow(kGain));
  const double z = run.node("bird").position().z();
  // The lift the cables ask of the bird: L_z = -F_z (it is weightless; its drag is horizontal in
  // a steady tow). Lift up is -z: CL = F_z / (q A), on the linear table CL = 0.05 alpha[deg].
  const Eigen::Vector3d f = cable_force(run, "bird");
  const double q = 0.5 * kFoilRho * kFoilTowSpeed * kFoilTowSpeed;
  const double cl = f.z() / (q * cablenet::testing::kBirdArea), alpha = cl / 0.05;
  // The PD law at rest (dz/dt = 0): alpha = delta_max tanh(K_p (z - z_c) / delta_max).
  const double bias = kMaxDeflection / kGain * std::atanh(alpha / kMaxDeflection);
  note("bird: depth " + fmt(z) + " m, cable force z " + fmt(f.z()) + " N, alpha " + fmt(alpha) +
       " deg, predicted bias " + fmt(bias) + " m, off it by " + fmt(std::abs(z - (kCommanded + bias))) +
       " m, tail off by " + fmt(std::abs(run.node("tail").position().z() - z)) + " m");
  // The lead-in rises to the ship: the bird must pull down (alpha < 0) and rides a little high.
  CHECK(alpha < 0.0);
  CHECK(z < kCommanded);
  CHECK(std::abs(z - kCommanded) < 0.5);
  // Measured: |z - (z_c + bias)| = 5e-14 m (the steady solve places such bodies to round-off,
  // docs/model.md 5.2; 1.2e-8 m, at the 1e-8 m the depth iteration asks for, without that
  // polish); 1e-6 m leaves room for either.
  CHECK(std::abs(z - (kCommanded + bias)) < 1e-6);
  // The streamer behind is neutrally buoyant and straight: its tail is at the bird's depth
  // (measured 1e-11 m).
  CHECK(std::abs(run.node("tail").position().z() - z) < 1e-6);
}

TEST_CASE("foil: a hydrodynamic depressor pulls its cable end down by its lift", "[validation]") {
  Run run(cablenet::testing::depressor_tow(-15.0));
  Run flat(cablenet::testing::depressor_tow(0.0));
  const double q = 0.5 * kFoilRho * kFoilTowSpeed * kFoilTowSpeed;
  const double lift = q * 1.0 * kCl15;  // down: CL(-15 deg) = -CL(15 deg) on the symmetric table
  // Neutral, so the cable holds it up by exactly its lift (pull up: -z), and back by its drag.
  const Eigen::Vector3d pull = cable_force(run, "depressor");
  note("depressor: pull z " + fmt(pull.z()) + " N against lift " + fmt(lift) + " N; depth " +
       fmt(run.node("depressor").position().z()) + " m, at zero angle " +
       fmt(flat.node("depressor").position().z()) + " m");
  // Measured: 3e-5 N of 3.8 kN (8e-9; the paravane's reason: the steady velocity); 1e-6 relative.
  CHECK(std::abs(-pull.z() - lift) < 1e-6 * lift);
  CHECK(std::abs(pull.y()) < 1e-6 * lift);
  CHECK(std::abs(-cable_force(flat, "depressor").z()) < 1e-6 * lift);  // no lift at zero angle
  // Pulled deep: the same wire without lift hangs shallower behind the ship.
  CHECK(run.node("depressor").position().z() > flat.node("depressor").position().z() + 10.0);
}

TEST_CASE("foil lift curve: C1, monotone, exact on linear data", "[unit]") {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const std::vector<double> a{-40 * kDeg, -20 * kDeg, -10 * kDeg, 0.0, 10 * kDeg, 20 * kDeg, 40 * kDeg};
  const cablenet::LiftCurve curve(a, {-0.9, -1.3, -0.9, 0.0, 0.9, 1.3, 0.9});
  using D = cablenet::Dual<1>;
  auto slope = [&](double x) { return curve(D::variable(x, 0)).d[0]; };
  for (std::size_t k = 0; k < a.size(); ++k) {
    CHECK(curve(a[k]) == Approx(curve.values()[k]).margin(1e-15));  // through the points
    // C1: the slope just left and right of a point agree (to the step times the curvature,
    // measured below 1e-5 /rad at a step of 1e-9 rad).
    CHECK(std::abs(slope(a[k] - 1e-9) - slope(a[k] + 1e-9)) < 1e-5);
  }
  // Monotone between points where the data are: on [10, 20] deg CL rises, on [20, 40] it falls.
  for (double x = 10.0; x < 20.0; x += 0.5) CHECK(curve((x + 0.5) * kDeg) >= curve(x * kDeg));
  for (double x = 20.0; x < 40.0; x += 0.5) CHECK(curve((x + 0.5) * kDeg) <= curve(x * kDeg));
  CHECK(curve(15.0 * kDeg) == Approx(1.18125).epsilon(1e-14));
  // Two points: the straight line, beyond the table too.
  const cablenet::LiftCurve line({-0.5, 0.5}, {-1.0, 1.0});
  for (double x : {-0.9, -0.3, 0.0, 0.2, 0.7}) CHECK(line(x) == Approx(2.0 * x).margin(1e-15));
}

namespace {

/// The bird of bird_tow behind a ship heaving 1 m (head sea, 8 s, no sway or surge), its depth
/// over the last 60 s of 120 s at dt 0.25 s: {mean, max - min} [m], and its steady depth.
struct Heave {
  double steady, mean, range;
};

Heave bird_heave(bool controlled, double fixed_angle = 0.0) {
  nlohmann::json j = cablenet::testing::bird_tow();
  j["nodes"][0]["motion"] = {{"type", "wave_path"},  {"speed", kFoilTowSpeed}, {"wave_amplitude", 1.0},
                             {"wave_period", 8.0},   {"sea", "head"},          {"sway_amplitude", 0.0},
                             {"sway_period", 100.0}, {"surge_ratio", 0.0},     {"heave_ratio", 1.0}};
  if (!controlled) {
    j["nodes"][1].erase("depth_control");
    j["nodes"][1]["angle"] = fixed_angle;
  }
  Run run(j);
  Heave h{run.node("bird").position().z(), 0.0, 0.0};
  double lo = INFINITY, hi = -INFINITY, sum = 0.0;
  int n = 0;
  for (int k = 1; k <= 480; ++k) {
    run.sim->step(0.25);
    if (k < 240) continue;
    const double z = run.node("bird").position().z();
    lo = std::min(lo, z);
    hi = std::max(hi, z);
    sum += z;
    ++n;
  }
  h.mean = sum / n;
  h.range = hi - lo;
  return h;
}

}  // namespace

TEST_CASE("foil: a bird's PD law holds its depth behind a heaving ship, where a fixed wing drifts",
          "[validation]") {
  // The fixed wing is set at the angle the PD bird holds in the steady tow: both start at the
  // same steady depth (measured: 2.5e-6 m apart, the fixed one solved to the plain tolerance).
  const Heave pd = bird_heave(true);
  // The steady angle is the law's at the steady depth: 20 deg tanh(20 deg/m (z - 8 m) / 20 deg) (M40).
  const double angle = 20.0 * std::tanh(20.0 * (pd.steady - 8.0) / 20.0);
  const Heave fixed = bird_heave(false, angle);
  note("heave: PD steady " + fmt(pd.steady) + " mean " + fmt(pd.mean) + " range " + fmt(pd.range) +
       "; fixed steady " + fmt(fixed.steady) + " mean " + fmt(fixed.mean) + " range " + fmt(fixed.range));
  CHECK(std::abs(fixed.steady - pd.steady) < 1e-4);
  // Measured: the PD bird's mean moves 0.086 m, its range is 0.025 m; the fixed wing's mean
  // rises 1.4 m and it heaves 0.16 m. Bounds at about twice the PD's figures and half the
  // fixed wing's: the law must both hold the mean and cut the heave.
  CHECK(std::abs(pd.mean - pd.steady) < 0.2);
  CHECK(std::abs(fixed.mean - fixed.steady) > 0.7);
  CHECK(pd.range < 0.05);
  CHECK(pd.range < 0.3 * fixed.range);
}
