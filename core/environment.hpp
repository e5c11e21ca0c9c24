#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/vec3.hpp"
#include "core/waves.hpp"

namespace cablenet {

/// The water's own velocity, constant in time (docs/model.md M34): uniform, or a table of depth
/// -> velocity, linear in between and held beyond its first and last depth. Inertial frame
/// (z = depth, down).
struct Current {
  std::vector<double> depths;               ///< increasing [m]; empty for a uniform current
  std::vector<Eigen::Vector3d> velocities;  ///< one per depth, or the one uniform velocity [m/s]

  static Current uniform(const Eigen::Vector3d& u) { return Current{{}, {u}}; }
  /// No current at all (still water): elements skip the relative velocity.
  bool still() const {
    for (const Eigen::Vector3d& v : velocities)
      if (v != Eigen::Vector3d::Zero()) return false;
    return true;
  }
  /// The velocity changes with depth, so it depends on where the nodes are (M36).
  bool sheared() const { return velocities.size() > 1; }

  /// Velocity of the water at depth z (M34), for any scalar (double or Dual<W>), so that a
  /// residual kernel differentiates it exactly where z is an unknown.
  template <class S>
  V3<S> at(const S& z) const {
    if (velocities.empty()) return {S(0.0), S(0.0), S(0.0)};
    if (velocities.size() == 1) return make_v3<S>(velocities[0]);
    const double zv = value_of(z);
    if (zv <= depths.front()) return make_v3<S>(velocities.front());
    if (zv >= depths.back()) return make_v3<S>(velocities.back());
    const std::size_t k =
        static_cast<std::size_t>(std::upper_bound(depths.begin(), depths.end(), zv) - depths.begin()) - 1;
    const S f = (z - depths[k]) / (depths[k + 1] - depths[k]);
    const Eigen::Vector3d& a = velocities[k];
    const Eigen::Vector3d d = velocities[k + 1] - a;
    return {a.x() + f * d.x(), a.y() + f * d.y(), a.z() + f * d.z()};
  }
  Eigen::Vector3d at_depth(double z) const { return to_eigen(at(z)); }

 private:
  static double value_of(double z) { return z; }
  template <class S>
  static double value_of(const S& z) {
    return z.v;
  }
};

/// The water at one point through one time step (docs/model.md M36, M44): its velocity at the
/// old and the new level, and its acceleration at a fixed point dU/dt at both (zero in a
/// current, which is constant in time). Inertial frame [m/s, m/s^2].
struct WaterLevels {
  Eigen::Vector3d velocity_old = Eigen::Vector3d::Zero(), velocity_new = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_old = Eigen::Vector3d::Zero(), acceleration_new = Eigen::Vector3d::Zero();
  /// A current: the same velocity at both levels, no acceleration.
  static WaterLevels steady(const Eigen::Vector3d& u) {
    return {u, u, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  }
};

/// The water the system moves in. Inertial frame: k (z) points down (model.md M11).
struct Environment {
  double water_density = 1025.0;  ///< rho [kg/m^3]
  double gravity = 9.81;          ///< g [m/s^2]
  Current current;                ///< the water's velocity (none: still water)
  Waves waves;                    ///< the water's wave motion (none: calm)

  /// Neither current nor waves: elements may skip the relative velocity.
  bool still() const { return current.still() && waves.calm(); }
  /// The water's velocity depends on where the nodes are, so the solver reads it at
  /// predicted positions every step (M36).
  bool moving_water() const { return current.sheared() || !waves.calm(); }
  /// The water at inertial position r for a step: the current (M34) plus, unless `step` is
  /// null, the waves' velocity and acceleration at each level (M44).
  WaterLevels water_at(const Eigen::Vector3d& r, const WaveStep* step) const {
    WaterLevels w = WaterLevels::steady(current.at_depth(r.z()));
    if (step) step->add(r, w.velocity_old, w.acceleration_old, w.velocity_new, w.acceleration_new);
    return w;
  }
  /// The same for one point of a step from t_old to t_new.
  WaterLevels water_at(const Eigen::Vector3d& r, double t_old, double t_new) const {
    const WaveStep step(waves, t_old, t_new);
    return water_at(r, &step);
  }
};

}  // namespace cablenet
