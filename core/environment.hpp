#pragma once
#include <Eigen/Core>

namespace cablenet {

/// The water the system moves in. Inertial frame: k (z) points down (model.md M11).
struct Environment {
  double water_density = 1025.0;  ///< rho [kg/m^3]
  double gravity = 9.81;          ///< g [m/s^2]
};

}  // namespace cablenet
