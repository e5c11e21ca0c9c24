#pragma once
// The lift of a foil (a paravane, a bird, a hydrodynamic depressor; elements/foil/README.md,
// docs/model.md M40), a point-body component (elements/point_body/point_body_component.hpp)
// written once over the scalar type.
#include <cmath>
#include <memory>

#include "elements/foil/lift_curve.hpp"
#include "elements/point_body/point_body_component.hpp"

namespace cablenet {

/// How the foil's span axis s is set (README "Sign conventions").
enum class FoilSpan {
  kVertical,    ///< s = k (down): lift horizontal, to starboard of the motion for CL > 0 (a paravane)
  kHorizontal,  ///< s = k x v_r / |v_r|, across the flow: lift vertical, up for CL > 0 (a bird)
  kAxis,        ///< s a fixed unit vector of the inertial frame
};

/// A smooth PD law on depth (the bird's; the towfish fin's, examples/custom_body):
/// alpha = alpha_trim + delta_max tanh((K_p (z - z_c) + K_d dz/dt) / delta_max)   (model.md M40)
struct FoilDepthControl {
  double commanded_depth = 0.0;  ///< z_c [m, positive down]
  double depth_gain = 0.0;       ///< K_p [rad/m]
  double rate_gain = 0.0;        ///< K_d [rad s/m]
  double max_deflection = 0.0;   ///< delta_max [rad], the smooth limit's asymptote
  double trim_angle = 0.0;       ///< alpha_trim [rad], the angle at the commanded depth at rest
};

struct FoilLift {
  double half_rho_area = 0.0;  ///< 1/2 rho A [kg/m]
  std::shared_ptr<const LiftCurve> curve;
  FoilSpan span = FoilSpan::kVertical;
  V3<double> axis{0.0, 0.0, 1.0};  ///< s for FoilSpan::kAxis (unit)
  bool controlled = false;         ///< the angle from `control`, else `angle`
  double angle = 0.0;              ///< the fixed angle of attack [rad]
  FoilDepthControl control;

  bool reads_depth() const { return controlled; }
  /// The commanded depth: the law's linear range, where the steady iteration starts.
  std::optional<double> steady_depth_hint() const {
    return controlled ? std::optional<double>(control.commanded_depth) : std::nullopt;
  }

  /// The angle of attack [rad] at this level: fixed, or the PD law (M40), whose tanh keeps the
  /// Jacobian continuous where a clamp would jump. Too deep or sinking: the angle rises, and
  /// with the span "horizontal" the lift rises towards the surface.
  template <class S>
  S angle_of_attack(const PointBodyLevel<S>& body) const {
    if (!controlled) return S(angle);
    using std::tanh;
    const FoilDepthControl& c = control;
    const S command = c.depth_gain * (body.depth - c.commanded_depth) + c.rate_gain * body.depth_rate;
    return c.trim_angle + c.max_deflection * tanh(command * (1.0 / c.max_deflection));
  }

  /// Adds the lift L = 1/2 rho A CL(alpha) |v_r| (s x v_r) (M40): perpendicular to v_r and to
  /// s, of magnitude 1/2 rho A CL |v_r|^2 for a flow normal to the span (sin of the flow's angle
  /// to the span otherwise). Smooth at v_r = 0: |v_r| is norm3_safe (M16), and the horizontal
  /// span's (k x v_r) x v_r is a polynomial.
  template <class S>
  void operator()(const PointBodyLevel<S>& body, V3<S>& f) const {
    const V3<S>& v = body.water;
    const S cl = (*curve)(angle_of_attack(body));
    V3<S> dir;
    switch (span) {
      case FoilSpan::kVertical:
        dir = norm3_safe(v.x, v.y, v.z) * V3<S>{-v.y, v.x, S(0.0)};  // |v| (k x v)
        break;
      case FoilSpan::kHorizontal:
        dir = V3<S>{v.x * v.z, v.y * v.z, -(v.x * v.x + v.y * v.y)};  // (k x v) x v
        break;
      case FoilSpan::kAxis:
        dir = norm3_safe(v.x, v.y, v.z) * cross(axis, v);  // |v| (s x v)
        break;
    }
    f = f + (half_rho_area * cl) * dir;
  }
};

}  // namespace cablenet
