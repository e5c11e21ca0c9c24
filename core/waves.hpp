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

/// The waves through one time step, t_old to t_new, with everything that does not depend on
/// the position computed once: the kinematics of many points at both levels then cost one
/// sin/cos pair and one exponential per component and point (the new level's phase is the old
/// one's turned by omega dt).
class WaveStep {
 public:
  WaveStep(const Waves& waves, double t_old, double t_new);
  /// The waves' velocity and acceleration at r (z down) at the old and the new level, added to
  /// the four vectors (M44).
  void add(const Eigen::Vector3d& r, Eigen::Vector3d& velocity_old, Eigen::Vector3d& acceleration_old,
           Eigen::Vector3d& velocity_new, Eigen::Vector3d& acceleration_new) const;

 private:
  struct Part {
    double kx, ky, k;           ///< k cos beta, k sin beta, k [1/m]
    double cb, sb;              ///< cos beta, sin beta
    double speed, omega;        ///< a omega [m/s], omega [rad/s]
    double phase_old;           ///< phi - omega t_old [rad]
    double turn_cos, turn_sin;  ///< cos and sin of omega (t_new - t_old)
  };
  std::vector<Part> parts_;
  double ramp_old_, rate_old_, ramp_new_, rate_new_;  ///< rho and rho' at the two levels
};

}  // namespace cablenet
