#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/vec3.hpp"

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

/// The water the system moves in. Inertial frame: k (z) points down (model.md M11).
struct Environment {
  double water_density = 1025.0;  ///< rho [kg/m^3]
  double gravity = 9.81;          ///< g [m/s^2]
  Current current;                ///< the water's velocity (none: still water)
};

}  // namespace cablenet
