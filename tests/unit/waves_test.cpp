// The water's wave motion (docs/model.md M44): linear deep-water Airy waves. The field must be
// a potential flow (divergence- and curl-free), satisfy the linear surface conditions, travel at
// the phase speed of the dispersion relation, decay as e^{-kz}, and its acceleration must be
// the time derivative of its velocity (the ramp's rate included).
#include "core/waves.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/environment.hpp"

namespace cablenet {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;

/// Two components crossing at 60 deg, so that every test sees both directions.
Waves two_component_sea(double ramp_time) {
  Waves w;
  w.gravity = kG;
  w.ramp_time = ramp_time;
  w.components = {{1.2, 10.0, 30.0 * kPi / 180.0, 0.4}, {0.5, 6.0, -30.0 * kPi / 180.0, -1.1}};
  return w;
}

Eigen::Vector3d velocity(const Waves& w, const Eigen::Vector3d& r, double t) {
  Eigen::Vector3d u, a;
  w.kinematics(r, t, u, a);
  return u;
}

Eigen::Vector3d acceleration(const Waves& w, const Eigen::Vector3d& r, double t) {
  Eigen::Vector3d u, a;
  w.kinematics(r, t, u, a);
  return a;
}

// Central differences in space with h = 1e-3 m against wave numbers <= 0.11 1/m: truncation
// (k h)^2/6 ~ 2e-9 of the gradients (~0.1 1/s), rounding 1e-16/1e-3: bound 1e-8 1/s.
TEST_CASE("the wave field is a potential flow: no divergence, no curl", "[waves]") {
  const Waves w = two_component_sea(0.0);
  const double h = 1e-3;
  for (const Eigen::Vector3d& r : {Eigen::Vector3d(3.0, -7.0, 8.0), Eigen::Vector3d(-40.0, 25.0, 0.5),
                                   Eigen::Vector3d(120.0, 60.0, 30.0)}) {
    for (double t : {0.0, 2.3, 17.9}) {
      Eigen::Matrix3d grad;  // grad(i, j) = d u_i / d x_j
      for (int j = 0; j < 3; ++j) {
        const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(j);
        grad.col(j) = (velocity(w, r + e, t) - velocity(w, r - e, t)) / (2.0 * h);
      }
      CHECK(std::abs(grad.trace()) < 1e-8);
      CHECK(std::abs(grad(0, 1) - grad(1, 0)) < 1e-8);
      CHECK(std::abs(grad(0, 2) - grad(2, 0)) < 1e-8);
      CHECK(std::abs(grad(1, 2) - grad(2, 1)) < 1e-8);
      CHECK(grad.norm() > 0.01);  // the field does vary: the checks above are not vacuous
    }
  }
}

// At the mean surface the water rises as the surface does, d eta / dt = -U_z (z down: the
// linear kinematic condition); the dynamic condition is the dispersion relation omega^2 = g k,
// checked as a single component's elevation travelling at the deep-water phase speed g / omega.
TEST_CASE("the surface rises with the water and travels at the phase speed", "[waves]") {
  const Waves w = two_component_sea(0.0);
  const double ht = 1e-4;
  for (double t : {0.0, 4.1, 33.3}) {
    for (const auto& [x, y] : {std::pair{0.0, 0.0}, std::pair{55.0, -12.0}}) {
      const double deta_dt = (w.elevation(x, y, t + ht) - w.elevation(x, y, t - ht)) / (2.0 * ht);
      // Truncation (omega ht)^2/6 ~ 2e-9 of ~1 m/s.
      CHECK(deta_dt == Approx(-velocity(w, {x, y, 0.0}, t).z()).margin(1e-7));
    }
  }
  Waves one;
  one.gravity = kG;
  one.components = {{0.8, 8.0, 0.7, 0.2}};
  const double c = kG / (2.0 * kPi / 8.0);  // g / omega, deep water
  const double travel = 13.0;
  const double dx = c * travel * std::cos(0.7), dy = c * travel * std::sin(0.7);
  for (double t : {0.0, 5.5})
    CHECK(one.elevation(10.0 + dx, -3.0 + dy, t + travel) ==
          Approx(one.elevation(10.0, -3.0, t)).margin(1e-12));
}

TEST_CASE("the orbital velocity decays as e^{-kz} and is a circle of radius a omega", "[waves]") {
  Waves one;
  one.gravity = kG;
  one.components = {{1.0, 10.0, 0.0, 0.0}};
  const double omega = 2.0 * kPi / 10.0, k = omega * omega / kG;
  for (double z : {0.0, 8.0, 40.0}) {
    for (double t : {0.0, 1.0, 3.7}) {
      const Eigen::Vector3d u = velocity(one, {0.0, 0.0, z}, t);
      CHECK(u.norm() == Approx(omega * std::exp(-k * z)).epsilon(1e-13));
      CHECK(u.y() == 0.0);
    }
  }
  // Under a crest (t = 0, x = 0: eta = a) the water moves with the waves, horizontally.
  const Eigen::Vector3d crest = velocity(one, {0.0, 0.0, 8.0}, 0.0);
  CHECK(crest.x() == Approx(omega * std::exp(-k * 8.0)).epsilon(1e-13));
  CHECK(std::abs(crest.z()) < 1e-15);
  // Above the mean surface the kinematics of z = 0 hold.
  CHECK((velocity(one, {3.0, 0.0, -0.5}, 1.0) - velocity(one, {3.0, 0.0, 0.0}, 1.0)).norm() == 0.0);
}

TEST_CASE("the acceleration is the time derivative of the velocity, through the ramp", "[waves]") {
  const Waves w = two_component_sea(25.0);
  const double ht = 1e-4;
  for (double t : {0.5, 12.5, 24.0, 40.0}) {
    const Eigen::Vector3d r(17.0, -4.0, 6.0);
    const Eigen::Vector3d fd = (velocity(w, r, t + ht) - velocity(w, r, t - ht)) / (2.0 * ht);
    // Truncation (omega ht)^2/6 of ~1 m/s^2 and the ramp's (pi ht / T_r)^2/6: < 1e-8.
    CHECK((acceleration(w, r, t) - fd).norm() < 1e-7);
  }
  // Calm at t = 0 (where the steady start is), the full sea after the ramp.
  CHECK(velocity(w, {1.0, 2.0, 3.0}, 0.0).norm() == 0.0);
  CHECK(acceleration(w, {1.0, 2.0, 3.0}, 0.0).norm() == 0.0);
  Waves unramped = w;
  unramped.ramp_time = 0.0;
  CHECK((velocity(w, {1.0, 2.0, 3.0}, 30.0) - velocity(unramped, {1.0, 2.0, 3.0}, 30.0)).norm() == 0.0);
}

TEST_CASE("the environment adds the waves to the current at each level of a step", "[waves]") {
  Environment env;
  env.current = Current::uniform({0.3, -0.2, 0.0});
  env.waves = two_component_sea(0.0);
  const Eigen::Vector3d r(5.0, 6.0, 7.0);
  const WaterLevels w = env.water_at(r, 10.0, 10.5);
  CHECK((w.velocity_old - velocity(env.waves, r, 10.0) - env.current.at_depth(7.0)).norm() < 1e-15);
  CHECK((w.velocity_new - velocity(env.waves, r, 10.5) - env.current.at_depth(7.0)).norm() < 1e-15);
  CHECK((w.acceleration_new - acceleration(env.waves, r, 10.5)).norm() < 1e-14);  // the turned phase
  CHECK(!env.still());
  CHECK(env.moving_water());
}

}  // namespace
}  // namespace cablenet
