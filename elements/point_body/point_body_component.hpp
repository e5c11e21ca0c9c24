#pragma once
// Composable point-body components (elements/point_body/README.md, "Components"): a force on a
// point body -- a foil's lift, a controller -- written ONCE as a template over the scalar type,
// as the 6-DOF vehicle's body components are (elements/vehicle6dof/body_component.hpp), so the
// body evaluates it with doubles (the old level, residual-only evaluations) and with Dual<6>
// (derivatives with respect to port 0's six cable-end unknowns: its exact Jacobian).
//
//   struct Push {
//     double force;
//     bool reads_depth() const { return false; }
//     template <class S>
//     void operator()(const cablenet::PointBodyLevel<S>& body, cablenet::V3<S>& f) const { f.x += force; }
//   };
//   body.add_component(cablenet::make_point_body_component(Push{50.0}));
#include <memory>
#include <optional>
#include <utility>

#include "core/dual.hpp"
#include "core/element.hpp"
#include "core/eval.hpp"
#include "core/templated_component.hpp"
#include "core/vec3.hpp"

namespace cablenet {

/// What a component sees of its point body at one time level. S is double or Dual<6>.
template <class S>
struct PointBodyLevel {
  V3<S> velocity;  ///< V_0, the body's velocity over ground [m/s, inertial] (port 0's cable end)
  V3<S> water;     ///< V_0 - U_c, its velocity through the water (model.md M34): what lift reads
  /// z of the body [m, positive down]: in a transient step at the new level the exact depth
  /// accept() then places it at, z_old + dt (w_new V_z,new + w_old V_z,old) (model.md M5); at the
  /// old level the placed depth; in a steady solve the depth the solver assumes (a constant,
  /// iterated to the placed depth, docs/model.md section 5.2).
  S depth;
  S depth_rate;            ///< dz/dt = V_0,z of this level [m/s]
  double t;                ///< time of this level [s]
  bool new_level;          ///< true at the new level (the unknowns), false at the old one (values)
  const TimeLevels* time;  ///< t_old, t_new, dt(), w_new, w_old, the mode (steady())
};

/// A force model on a point body. Implement it through make_point_body_component: the two
/// overloads then cannot differ (core/templated_component.hpp).
class PointBodyComponent {
 public:
  using Dual6 = Dual<kCableUnknowns>;
  template <class S>
  using Level = PointBodyLevel<S>;
  template <class S>
  using Out = V3<S>&;
  using DualScalar = Dual6;
  virtual ~PointBodyComponent() = default;
  /// ADDS the force [N, inertial] on the body to f.
  virtual void add(const PointBodyLevel<double>& body, V3<double>& f) const = 0;
  virtual void add(const PointBodyLevel<Dual6>& body, V3<Dual6>& f) const = 0;
  /// True when the force depends on `depth`: the steady solve then iterates the depth the body
  /// assumes until it is the depth the body is placed at (solver/steady_depth.hpp).
  virtual bool reads_depth() const = 0;
  /// The depth [m] a depth controller aims at, where the steady depth iteration starts
  /// (NodeElement::steady_depth_hint); F's `steady_depth_hint()` if it has one.
  virtual std::optional<double> steady_depth_hint() const = 0;
};

/// Wraps a functor F with `template <class S> void operator()(const PointBodyLevel<S>&, V3<S>& f)
/// const` (adding to f) and `bool reads_depth() const`.
template <class F>
std::unique_ptr<PointBodyComponent> make_point_body_component(F f) {
  return std::make_unique<TemplatedComponent<PointBodyComponent, F>>(std::move(f));
}

}  // namespace cablenet
