#pragma once
// Point bodies on cable ends: a ball depressor (model.md M23), a junction of k cables with an
// optional lumped body (model.md M7; a clump weight or a float is the same element) and a
// drogue that ends a cable's free tail (model.md section 3.5). One class, three registered types.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/dual.hpp"
#include "core/element.hpp"
#include "core/vec3.hpp"
#include "elements/point_body/point_body_component.hpp"

namespace cablenet {

class ElementRegistry;

/// Physical parameters of a point body.
struct PointBodyParams {
  double mass = 0.0;              ///< m, dry mass [kg]
  double added_mass = 0.0;        ///< ma [kg]
  double weight_in_water = 0.0;   ///< W, net downward force (+k) [N]; negative = buoyant
  double drag_area = 0.0;         ///< CdA [m^2]: drag = -1/2 rho CdA |V| V
  double water_density = 1025.0;  ///< rho [kg/m^3]
  double gravity = 9.81;          ///< g [m/s^2]: the displaced water's mass is m - W/g
};

class PointBody : public NodeElement {
 public:
  static constexpr int kMaxPorts = 64;

  /// `type`: the registered type name; the body accepts min_ports..max_ports cable ends.
  PointBody(std::string id, std::string where, std::string type, const PointBodyParams& params, int min_ports,
            int max_ports);

  std::string_view type() const override { return type_; }
  int min_ports() const override { return min_ports_; }
  int max_ports() const override { return max_ports_; }
  const PointBodyParams& params() const { return params_; }

  /// W k - 1/2 rho CdA |U| U plus the components' forces [N, inertial] (weight, buoyancy, drag
  /// and lift moving at U through the water, at the steady depth).
  Eigen::Vector3d steady_external_force(const Eigen::Vector3d& U) const override;

  /// Adds a force component (a foil's lift; point_body_component.hpp), evaluated at both time
  /// levels of the force balance with the body's own terms.
  void add_component(std::unique_ptr<PointBodyComponent> component);
  const std::vector<std::unique_ptr<PointBodyComponent>>& components() const { return components_; }
  /// True when a component reads the depth (the steady solve then iterates it, model.md 5.2).
  bool reads_depth() const override { return reads_depth_; }
  /// The first component's steady_depth_hint().
  std::optional<double> steady_depth_hint() const override;

  /// "port a continuity" for each port a >= 1 (reads ports a and 0, plus a's closure path)
  /// and "force balance" (reads every port), scale max(1000 N, |W|).
  void declare(BlockRegistry& blocks) override;
  /// Velocity continuity V_a(new) - V_0(new) = 0 (model.md M7; steady closure instead when
  /// the port has one) and the force balance (model.md M7, M23, section 1):
  ///   (m + ma) (V_0(new) - V_0(old)) / dt - [w_new f(new) + w_old f(old)] = 0,
  ///   f = sum_a port_pull(a) + W k - 1/2 rho CdA |V_r| V_r + (rho Vol + ma) dU/dt,  V_r = V_0 - U,
  /// or -f(new) = 0 when m + ma = 0 (algebraic, model.md section 1).
  void evaluate(const EvalContext& ctx, ResidualSink& sink) const override;

  void set_water(const WaterLevels& water) override { water_ = water; }
  /// The water's velocity at the body at the new level, as last set (model.md M36) [m/s].
  V3<double> water_velocity() const { return make_v3<double>(water_.velocity_new); }
  /// rho Vol + ma: the mass the water's acceleration pushes, the displaced water's m - W/g
  /// (never below 0) and the added mass (model.md M45) [kg].
  double water_inertia() const;

  EquationBlock force_equation() const { return force_eq_; }
  /// Continuity block of port a >= 1 (valid after declare()).
  EquationBlock continuity_equation(int a) const { return continuity_eqs_.at(a - 1); }

  /// W k - 1/2 rho CdA |V| V for any scalar, V the velocity through the water (model.md M16:
  /// finite derivative at V = 0; M34).
  template <class S>
  V3<S> body_force(const V3<S>& v) const {
    const S speed = norm3_safe(v.x, v.y, v.z);
    V3<S> f = (-drag_factor_ * speed) * v;
    f.z += params_.weight_in_water;
    return f;
  }

  /// body_force of the level's velocity through the water plus every component's force.
  template <class S>
  V3<S> level_force(const PointBodyLevel<S>& level) const {
    V3<S> f = body_force(level.water);
    for (const auto& c : components_) c->add(level, f);
    return f;
  }

 private:
  std::string type_;
  PointBodyParams params_;
  int min_ports_, max_ports_;
  double drag_factor_;  ///< 1/2 rho CdA [kg/m]
  WaterLevels water_;   ///< the water at the body through the step (model.md M36, M44)
  EquationBlock force_eq_;
  std::vector<EquationBlock> continuity_eqs_;  ///< ports 1..k-1
  std::vector<std::unique_ptr<PointBodyComponent>> components_;
  bool reads_depth_ = false;  ///< a component reads the depth
};

/// Registers "ball_depressor", "junction" and "drogue" (called from elements/register_builtin.cpp).
void register_point_body_elements(ElementRegistry& registry);

}  // namespace cablenet
