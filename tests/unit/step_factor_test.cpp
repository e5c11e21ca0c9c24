// A step's factor on a mode y' = lambda y (solver/linear_modes.hpp): the box scheme's (M43)
// and the three-stage scheme's stability function (M47).
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>

#include "solver/linear_modes.hpp"

using cablenet::step_factor;
using cablenet::TimeScheme;
using namespace std::complex_literals;

TEST_CASE("step factor: the box scheme's is (1 + (1 - alpha) z) / (1 - alpha z) (model.md M43)", "[unit]") {
  // The trapezoid (alpha 1/2) keeps an oscillation's amplitude; off-centred it damps it, and
  // it maps a growing mode past 1/alpha to an alternation.
  CHECK(std::abs(step_factor(2.0i, TimeScheme::kBox, 0.5)) == Approx(1.0).epsilon(1e-15));
  CHECK(std::abs(step_factor(1e6i, TimeScheme::kBox, 0.51)) == Approx(0.49 / 0.51).epsilon(1e-9));
  CHECK(step_factor(3.0, TimeScheme::kBox, 0.51).real() == Approx((1.0 + 0.49 * 3.0) / (1.0 - 0.51 * 3.0)));
}

TEST_CASE("step factor: sdirk3's is third order and L-stable (model.md M47)", "[unit]") {
  // Third order: the error of one step against e^z is O(z^4), 16 times larger at twice z.
  const auto error = [](double z) {
    return std::abs(step_factor(z, TimeScheme::kSdirk3, 0.5) - std::exp(z));
  };
  CHECK(error(0.02) / error(0.01) == Approx(16.0).epsilon(0.03));
  // L-stable: a stiff decay is damped to nothing, an oscillation of 8 steps a period loses 6%
  // a period; a growing mode is held back past sigma dt = 8.30 and passes zero at 1.504.
  CHECK(std::abs(step_factor(-1e8, TimeScheme::kSdirk3, 0.5)) < 1e-7);
  CHECK(std::pow(std::abs(step_factor(2.0i * M_PI / 8.0, TimeScheme::kSdirk3, 0.5)), 8) ==
        Approx(0.940236).epsilon(1e-6));
  CHECK(std::abs(step_factor(8.29752658, TimeScheme::kSdirk3, 0.5)) == Approx(1.0).epsilon(1e-5));
  CHECK(std::abs(step_factor(1.5038134254, TimeScheme::kSdirk3, 0.5)) < 1e-3);
}
