// The mode analysis (solver/linear_modes.hpp, docs/model.md section 8) against a pendulum: a
// ball towed slowly on a short cable swings sideways at sqrt(K / M), damped by its drag.
#include "solver/linear_modes.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "tests/support/fixtures.hpp"

namespace {

using cablenet::Json;
using cablenet::testing::Run;

constexpr double kRho = 1025.0, kG = 9.81, kSpeed = 1.0, kLength = 5.0;

/// The steel tow's cable, 5 m in 5 segments, to the paper's 2 t ball at 1 m/s.
Json pendulum() {
  Json j = cablenet::testing::steel_ball_tow(5);
  j["nodes"][0]["motion"]["velocity"] = {-kSpeed, 0.0, 0.0};
  j["cables"][0]["length"] = kLength;
  return j;
}

}  // namespace

TEST_CASE("linear modes: a towed ball swings sideways at its pendulum frequency (model.md section 8)",
          "[validation]") {
  Run run(pendulum(), "pendulum");
  const cablenet::LinearModes modes = cablenet::linear_modes(*run.topology.model, run.sim->state(), 0.0);
  // The ball: mass W/g + rho Vol, added mass rho Vol / 2, drag 0.5 rho Cd A V^2 (Cd 0.5).
  const double d = 0.85, vol = M_PI * d * d * d / 6.0, w = 19620.0;
  const double ball_mass = w / kG + kRho * vol + 0.5 * kRho * vol;
  const double drag = 0.5 * kRho * 0.5 * M_PI * d * d / 4.0 * kSpeed * kSpeed;
  // The cable (2.7 kg/m, 20 mm, EA 2e7 N) by Rayleigh's quotient with the straight shape of the
  // swing: a third of its mass and normal added mass joins the ball's; the tension restoring it
  // is the mean along the cable (the ball's plus half the cable's weight in water), over its
  // stretched length.
  const double cable_area = M_PI * 0.02 * 0.02 / 4.0;
  const double cable_mass = (2.7 + kRho * cable_area) * kLength / 3.0;
  const double cable_weight = (2.7 - kRho * cable_area) * kG * kLength;
  const double t_ball = std::hypot(w, drag), t_mean = t_ball + 0.5 * cable_weight;
  const double stretched = kLength * (1.0 + t_mean / 2.0e7);
  const double m = ball_mass + cable_mass;
  const double omega = std::sqrt(t_mean / (stretched * m));
  // Damping: the ball's drag, linearised across the flow (0.5 rho Cd A V per m/s sideways),
  // and the cable's normal drag the same way (normal drag coefficient 2.0), a third of it.
  const double damping = drag / kSpeed + 0.5 * kRho * 2.0 * 0.02 * kSpeed * kLength / 3.0;
  const double decay = -damping / (2.0 * m);
  // The mode nearest that frequency.
  const cablenet::LinearMode* swing = nullptr;
  for (const cablenet::LinearMode& mode : modes.resolved)
    if (mode.rate.imag() > 0.0 &&
        (!swing || std::abs(mode.rate.imag() - omega) < std::abs(swing->rate.imag() - omega)))
      swing = &mode;
  REQUIRE(swing);
  INFO("sideways swing " << swing->rate << " 1/s against " << omega << " rad/s, decay " << decay << " 1/s");
  // Measured: 0.037% below (Rayleigh's quotient, with the straight shape, is from above) and
  // 0.2% in the decay. The ball's added mass moves the frequency by 3.3%, the cable's share
  // and the stretch by 0.05% each; the cable's drag is a fifth of the decay.
  CHECK(swing->rate.imag() == Approx(omega).epsilon(1e-3));
  CHECK(swing->rate.real() == Approx(decay).epsilon(0.01));
}
