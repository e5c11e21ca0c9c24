#pragma once
// The water's wave motion: a sum of linear (Airy) deep-water wave components, each with its
// own amplitude, period, direction and phase, started by a C1 ramp (docs/model.md M44). It gives
// the water's velocity and its acceleration at a fixed point, which cables and bodies read at
// the positions the solver predicts for a step (M36).
#include <Eigen/Core>
#include <vector>

namespace cablenet {

/// One regular component (docs/model.md M44).
struct WaveComponent {
  double amplitude = 0.0;  ///< a, the surface elevation's amplitude [m]
  double period = 0.0;     ///< T at a fixed point [s]; omega = 2 pi / T, k = omega^2 / g
  double direction = 0.0;  ///< beta, the direction the waves travel towards, from +x to +y [rad]
  double phase = 0.0;      ///< phi: the elevation is a cos(k (x cos beta + y sin beta) - omega t + phi)
};

struct Waves {
  std::vector<WaveComponent> components;
  double ramp_time = 0.0;  ///< the sea starts smoothly over this time [s] (M21's ramp)
  double gravity = 9.81;   ///< g of the dispersion relation [m/s^2]

  bool calm() const;
  /// The water's velocity [m/s] and its acceleration at a fixed point, dU/dt [m/s^2], at the
  /// inertial position r (z down) and time t (M44). Above the mean surface (z < 0) the kinematics
  /// of z = 0 hold.
  void kinematics(const Eigen::Vector3d& r, double t, Eigen::Vector3d& velocity,
                  Eigen::Vector3d& acceleration) const;
  /// The surface elevation (up) at horizontal position (x, y) and time t [m].
  double elevation(double x, double y, double t) const;
};

}  // namespace cablenet
