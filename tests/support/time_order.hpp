#pragma once
// The observed order in dt of a tow's positions (tests/validation: current_test, waves_test):
// the errors of two positions (a body and a mesh node) against a fine run, at dt 0.4, 0.2 and
// 0.1 s, must fall at second order, log2 of successive error ratios in [1.8, 2.3].
#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <cmath>
#include <utility>

namespace cablenet::testing {

struct TimeOrder {
  std::pair<Eigen::Vector3d, Eigen::Vector3d> reference;  ///< the positions at dt 0.025 s
  double error_ball = 0.0, error_mid = 0.0;               ///< the errors at dt 0.1 s [m]
};

/// `positions(dt)` returns the two positions of a run at that dt; checks the orders against
/// positions(0.025) and returns that reference with the errors at dt 0.1 s.
template <class Positions>
TimeOrder check_second_order_in_dt(Positions positions) {
  const std::pair<Eigen::Vector3d, Eigen::Vector3d> ref = positions(0.025);
  double prev_ball = 0.0, prev_mid = 0.0;
  for (double dt : {0.4, 0.2, 0.1}) {
    const std::pair<Eigen::Vector3d, Eigen::Vector3d> r = positions(dt);
    const double e_ball = (r.first - ref.first).norm(), e_mid = (r.second - ref.second).norm();
    INFO("dt " << dt << ": ball position error " << e_ball << " m, mid-cable " << e_mid << " m");
    if (prev_ball > 0.0) {
      const double order_ball = std::log2(prev_ball / e_ball), order_mid = std::log2(prev_mid / e_mid);
      INFO("observed order: ball " << order_ball << ", mid-cable " << order_mid);
      CHECK(order_ball > 1.8);
      CHECK(order_ball < 2.3);
      CHECK(order_mid > 1.8);
      CHECK(order_mid < 2.3);
    }
    prev_ball = e_ball;
    prev_mid = e_mid;
  }
  return {ref, prev_ball, prev_mid};
}

}  // namespace cablenet::testing
