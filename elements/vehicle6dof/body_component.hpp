#pragma once
// Composable body components (elements/vehicle6dof/README.md, "Body components"; docs/model.md
// M24, control term): a force and moment on a 6-DOF body -- a fin, a thruster, a controller --
// written ONCE as a template over the scalar type, so the vehicle evaluates it with doubles (the
// old level, residual-only evaluations) and with Dual<9> (its exact Jacobian by forward-mode
// autodiff), as Ceres wraps a templated cost functor.
//
//   struct Thruster {
//     double thrust;
//     bool reads_depth() const { return false; }
//     template <class S>
//     void operator()(const cablenet::BodyLevel<S>& body, S* f) const { f[0] += thrust; }
//   };
//   vehicle.add_component(cablenet::make_body_component(Thruster{50.0}));
#include <array>
#include <memory>
#include <optional>
#include <utility>

#include "core/dual.hpp"
#include "core/eval.hpp"
#include "core/templated_component.hpp"

namespace cablenet {

/// Layout of the vehicle's "state" block.
enum VehicleUnknown : int { kU = 0, kV, kW, kP, kQ, kR, kRoll, kPitch, kYaw, kVehicleUnknowns };

/// What a component sees of its body at one time level. S is double or Dual<9> (derivatives
/// with respect to the body's 9 new-level unknowns).
template <class S>
struct BodyLevel {
  /// This level's 9 unknowns (layout VehicleUnknown): (u, v, w) [m/s], (p, q, r) [rad/s] in the
  /// body frame, over ground; (roll, pitch, yaw) [rad].
  const S* x;
  /// The same with (u, v, w) through the water, (u, v, w) - [E] U_c (model.md M35): what a fin's
  /// lift reads. Equal to x in still water.
  const S* water;
  /// z of the body's origin [m, inertial, positive down]: in a transient step at the new level
  /// an exact function of x and the old level (the depth the body is then placed at, README
  /// "Body components"); at the old level the placed depth; in a steady solve the depth the
  /// solver assumes (a constant, iterated to the placed depth, docs/model.md section 5.2).
  S depth;
  /// d(depth)/dt [m/s]: the z-component of [E]^T (u, v, w) of this level (model.md M19, M28).
  S depth_rate;
  double t;                ///< time of this level [s]
  bool new_level;          ///< true at the new level (the unknowns), false at the old one (values)
  const double* x_old;     ///< the old level's 9 unknowns (values; in a steady solve the last iterate)
  double depth_old;        ///< the old level's depth [m]
  const TimeLevels* time;  ///< t_old, t_new, dt(), the weights w_new, w_old, the mode (steady())
};

/// A force/moment model on a 6-DOF body. Implement it through make_body_component: the two
/// overloads then cannot differ (core/templated_component.hpp).
class BodyComponent {
 public:
  using Dual9 = Dual<kVehicleUnknowns>;
  template <class S>
  using Level = BodyLevel<S>;
  template <class S>
  using Out = S*;
  using DualScalar = Dual9;
  virtual ~BodyComponent() = default;
  /// ADDS the generalized force (X, Y, Z) [N], (K, M, N) [N m] in the body frame to f.
  virtual void add(const BodyLevel<double>& body, double* f) const = 0;
  virtual void add(const BodyLevel<Dual9>& body, Dual9* f) const = 0;
  /// True when the force depends on `depth`: the steady solve then iterates the depth the body
  /// assumes until it is the depth the body is placed at (solver/steady_depth.hpp).
  virtual bool reads_depth() const = 0;
  /// The depth [m] a depth controller aims at, where the steady depth iteration starts
  /// (NodeElement::steady_depth_hint); F's `steady_depth_hint()` if it has one.
  virtual std::optional<double> steady_depth_hint() const = 0;
};

/// Wraps a functor F with `template <class S> void operator()(const BodyLevel<S>&, S* f) const`
/// (adding to f) and `bool reads_depth() const`.
template <class F>
std::unique_ptr<BodyComponent> make_body_component(F f) {
  return std::make_unique<TemplatedComponent<BodyComponent, F>>(std::move(f));
}

/// A constant force and moment (the vehicle's JSON `control_forces`).
struct ConstantForce {
  std::array<double, 6> f{};
  bool reads_depth() const { return false; }
  template <class S>
  void operator()(const BodyLevel<S>&, S* out) const {
    for (int i = 0; i < 6; ++i) out[i] += f[i];
  }
};

}  // namespace cablenet
