#pragma once
// Prescribed-motion topology nodes: a ship's tow point (types "ship") and a fixed point
// ("anchor"). The node owns no unknowns; per attached cable end it imposes the end's
// velocity (model.md M6), or in a steady solve between fixed points the geometric
// closure that replaces it (model.md M9).
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/element.hpp"
#include "elements/prescribed/motion.hpp"

namespace cablenet {

class ElementRegistry;

class PrescribedNode : public NodeElement {
 public:
  static constexpr int kMaxPorts = 64;

  /// `type`: "ship" or "anchor"; `base` [m, inertial]: position(t) = base + motion.position(t).
  PrescribedNode(std::string id, std::string where, std::string type, const Eigen::Vector3d& base,
                 std::unique_ptr<MotionLaw> motion);

  std::string_view type() const override { return type_; }
  int min_ports() const override { return 1; }
  int max_ports() const override { return kMaxPorts; }
  bool prescribed() const override { return true; }
  /// base + r(t) [m, inertial].
  Eigen::Vector3d prescribed_position(double t) const override;
  /// Tow velocity of the steady start: dr/dt at t = 0 [m/s, inertial].
  Eigen::Vector3d steady_velocity() const override;
  /// A motion whose data end before `duration` (MotionLaw::horizon) is a problem at its pointer.
  void check_run_length(double duration, Diagnostics& diag) const override;

  const MotionLaw& motion() const { return *motion_; }
  /// The motion law's wave-frequency excitation [rad/s], if any (MotionLaw).
  std::optional<double> excitation_frequency() const { return motion_->excitation_frequency(); }
  const Eigen::Vector3d& base() const { return base_; }
  /// Equation block "port a velocity" (valid after declare()).
  EquationBlock port_equation(int a) const { return eqs_.at(a); }

  /// One 3-row block per port, reading the port's end node (and its closure path, if any).
  void declare(BlockRegistry& blocks) override;
  /// Where cable end `a` is attached: the prescribed position, or under a velocity series the
  /// port's integrated track, r(t) - g (M38). The cables, their shapes and the bodies behind
  /// them follow the track; on a level right after a knot of the series it is off the path
  /// by the bounded g of M38, so a reconstruction from r(t) would report g as a position gap.
  Eigen::Vector3d port_position(int a) const override;
  /// Sets the position; for a velocity series also updates every port's track gap (M38).
  void accept(const EvalContext& ctx) override;
  /// The position, then (velocity series only) every port's track gap: 3 values per port.
  void save_state(std::vector<double>& out) const override;
  void load_state(const double*& in) override;
  /// Transient (model.md M6, path-consistent):
  ///   w_new V(new) + w_old V(old) - (r(t_new) - r(t_old)) / dt = 0,  V = [C][D](vt, vn, vb);
  /// a velocity series: the deadbeat tracking condition of model.md M38 instead;
  /// steady: V(new) - steady_velocity() = 0, or the port's closure residual when it has one.
  void evaluate(const EvalContext& ctx, ResidualSink& sink) const override;

 private:
  std::string type_;
  Eigen::Vector3d base_;
  std::unique_ptr<MotionLaw> motion_;
  std::vector<EquationBlock> eqs_;  ///< one per port
  /// Velocity series: per port, r(t) minus the port's trapezoidally integrated track at the
  /// last accepted level [m] (g of model.md M38); empty for every other law.
  std::vector<Eigen::Vector3d> track_gap_;
};

/// Registers "ship" and "anchor" (called from elements/register_builtin.cpp).
void register_prescribed_elements(ElementRegistry& registry);

}  // namespace cablenet
