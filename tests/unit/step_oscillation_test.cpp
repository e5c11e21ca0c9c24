// The step-to-step oscillation a failure message names (solver/step_oscillation.hpp): found in
// an alternating history, at its amplitude and where it is largest against its scale; not in a
// smooth history, however fast it turns.
#include "solver/step_oscillation.hpp"

#include <catch2/catch.hpp>
#include <cmath>

namespace cablenet {
namespace {

/// Levels n .. n-3 of x_i(t) = a_i sin(w t) + c_i (-1)^k, k the level, t = k dt (dt = 1).
struct History {
  Eigen::VectorXd levels[4];
  std::array<const Eigen::VectorXd*, 4> view() const {
    return {&levels[0], &levels[1], &levels[2], &levels[3]};
  }
};

History history(const Eigen::VectorXd& a, double w, const Eigen::VectorXd& c, int n = 100) {
  History h;
  for (int back = 0; back < 4; ++back) {
    const int k = n - back;
    h.levels[back] = a * std::sin(w * k) + c * (k % 2 == 0 ? 1.0 : -1.0);
  }
  return h;
}

}  // namespace

TEST_CASE("step oscillation: the alternating unknown and its amplitude", "[unit]") {
  const std::vector<double> scales{1.0, 10.0, 1.0, 1e5};
  const Eigen::VectorXd a = Eigen::Vector4d(1.0, 5.0, 0.2, 3e4);
  const Eigen::VectorXd none = Eigen::Vector4d::Zero();
  SECTION("a smooth history has none, at any level, resolved by 5 steps a period or more") {
    for (double w : {0.001, 0.1, 1.0, 2.0 * 3.14159265358979 / 5.0})
      for (int n = 10; n < 60; ++n) {
        INFO("w dt = " << w << ", level " << n);
        CHECK_FALSE(step_oscillation(history(a, w, none, n).view(), scales).has_value());
      }
  }
  SECTION("a drift with a chatter is found where the chatter is largest against its scale") {
    // Unknown 2 chatters by 1e-3 of its scale; unknown 3 more in its own unit (0.05) but less
    // against its scale (5e-7 of 1e5).
    const History h = history(a, 0.001, Eigen::Vector4d(0.0, 0.0, 1e-3, 0.05));
    const auto o = step_oscillation(h.view(), scales);
    REQUIRE(o.has_value());
    CHECK(o->unknown == 2);
    // +-c about the mean; the drift is the sine's, 0.2 w cos(0.1) per step.
    CHECK(o->alternating == Approx(1e-3).epsilon(1e-3));
    CHECK(o->drift == Approx(0.2 * 0.001 * std::cos(0.1)).epsilon(1e-2));
  }
  SECTION("a chatter below the floor, or smaller than the drift, is not reported") {
    CHECK_FALSE(step_oscillation(history(a, 0.001, Eigen::Vector4d(0.0, 0.0, 1e-8, 0.0)).view(), scales));
    // Up 1, down 0.2, up 1: the changes alternate in sign, but the wiggle (third difference / 8
    // = 0.3) is smaller than the drift ((x_n + x_n-1 - x_n-2 - x_n-3) / 4 = 0.4): not reported.
    // Up 1, down 0.6, up 1: wiggle 0.4, drift 0.2: reported.
    const auto steps = [](double down) {
      History h;
      for (Eigen::VectorXd& level : h.levels) level = Eigen::Vector4d::Zero();
      h.levels[2][0] = 1.0, h.levels[1][0] = 1.0 - down, h.levels[0][0] = 2.0 - down;
      return h;
    };
    CHECK_FALSE(step_oscillation(steps(0.2).view(), scales));
    const auto reported = step_oscillation(steps(0.6).view(), scales);
    REQUIRE(reported.has_value());
    CHECK(reported->alternating == Approx(0.4));
    CHECK(reported->drift == Approx(0.2));
  }
}

}  // namespace cablenet
