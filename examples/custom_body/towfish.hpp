#pragma once
// The towfish of examples/custom_body (README.md there): the paper's 6-DOF vehicle plus a
// depth-keeping fin, a body component (elements/vehicle6dof/body_component.hpp) written once as
// a template, so cablenet evaluates it with doubles and with Dual<9> for its exact Jacobian.
#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <vector>

#include "core/registry.hpp"
#include "elements/vehicle6dof/body_component.hpp"

namespace towfish {

/// A horizontal fin (a flat plate of lift slope CL_alpha) on a PD depth controller. All SI,
/// body frame; the body is towed nose first towards -x, as the paper's vehicle is (tow point at
/// x = -1 m), so the water meets the fin from -x.
struct DepthKeepingFin {
  double commanded_depth = 0.0;                        ///< z_c [m, positive down]
  double depth_gain = 0.0;                             ///< K_p [rad/m]
  double rate_gain = 0.0;                              ///< K_d [rad s/m]
  double max_deflection = 0.0;                         ///< delta_max [rad], the smooth limit's asymptote
  double area = 0.0;                                   ///< A [m^2], planform of the fins together
  double lift_slope = 0.0;                             ///< CL_alpha [1/rad]
  double water_density = 1025.0;                       ///< rho [kg/m^3]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< r_f, the fin's centre of pressure [m]

  bool reads_depth() const { return true; }
  /// Where the steady depth iteration starts: the controller's linear range.
  double steady_depth_hint() const { return commanded_depth; }

  /// delta = delta_max tanh((K_p (z - z_c) + K_d dz/dt) / delta_max) [rad]: the PD law with a
  /// smooth limit, so the Jacobian stays continuous where a clamp would jump. delta > 0 lifts
  /// the body (too deep, or sinking: lift up).
  template <class S>
  S deflection(const cablenet::BodyLevel<S>& body) const {
    using std::tanh;
    const S command = depth_gain * (body.depth - commanded_depth) + rate_gain * body.depth_rate;
    return max_deflection * tanh(command / max_deflection);
  }

  /// Adds the fin's force and its moment r_f x F. The plate's normal n = (-sin delta, 0,
  /// cos delta) (delta turns it about the body's y axis); the normal force is the flat plate's
  /// F = -1/2 rho A CL_alpha |v_f| (v_f . n) n, v_f = (u, v, w)_water + omega x r_f the fin's
  /// velocity through the water: for small angles the lift 1/2 rho A CL_alpha U^2 alpha with
  /// the angle of attack alpha = delta + w_f / U (deflection plus the flow's inclination).
  template <class S>
  void operator()(const cablenet::BodyLevel<S>& body, S* f) const {
    using std::cos;
    using std::sin;
    const S* x = body.water;
    const cablenet::V3<S> om{x[cablenet::kP], x[cablenet::kQ], x[cablenet::kR]};
    const cablenet::V3<double> rf{position.x(), position.y(), position.z()};
    const cablenet::V3<S> vf =
        cablenet::V3<S>{x[cablenet::kU], x[cablenet::kV], x[cablenet::kW]} + cross(om, rf);
    const S delta = deflection(body);
    const cablenet::V3<S> n{-sin(delta), S(0.0), cos(delta)};
    const S speed = cablenet::norm3_safe(vf.x, vf.y, vf.z);
    const S normal = vf.x * n.x + vf.z * n.z;  // v_f . n (n.y = 0)
    const S pressure = (-0.5 * water_density * area * lift_slope) * (speed * normal);
    const cablenet::V3<S> force = pressure * n;
    const cablenet::V3<S> moment = cross(rf, force);
    for (int i = 0; i < 3; ++i) {
      f[i] += force[i];
      f[3 + i] += moment[i];
    }
  }
};

/// Registers the node type "towfish" (the vehicle6dof keys plus the fin's, README.md).
void register_towfish(cablenet::ElementRegistry& registry);

}  // namespace towfish
