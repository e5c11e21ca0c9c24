#pragma once
// The Ablow & Schechter cable (model.md sections 2, 3, 3.1, 3.2): N segments, N+1 mesh
// nodes of 6 unknowns (T, vt, vn, vb, theta, phi), one 6-row box-scheme equation block
// per segment. Momentum rows keep the box form of model.md M2 (with the off-centring
// weights of core/eval.hpp); the compatibility rows use the inertial (vector) form of
// model.md M4, so rigid translation is an exact discrete steady state.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/element.hpp"
#include "core/environment.hpp"

namespace cablenet {

class ElementRegistry;

/// Physical properties of a cable (model.md section 2.1), per unit UNSTRETCHED length.
struct CableProperties {
  double mass_per_length = 0.0;  ///< m [kg/m]
  double diameter = 0.0;         ///< d [m]; A = pi d^2 / 4
  double tangential_drag = 0.0;  ///< Ct (multiplies pi d, model.md M3) [-]
  double normal_drag = 0.0;      ///< Cn [-]
  double axial_stiffness = 0.0;  ///< EA [N]; e = 1/EA
  double breaking_load = 0.0;    ///< [N]; 0: not given (max_length() then assumes kDefaultBreakingStrain)
};

/// Strain at break assumed where a cable type gives no breaking load: generous (synthetic
/// ropes break at 15-25%, steel wire at 1-2%), so that no feasible span is refused.
inline constexpr double kDefaultBreakingStrain = 0.25;

/// Model variants of model.md M14 and the angle reference frame of model.md M11.
struct CableOptions {
  /// Paper's T-dot column of N (Ntt, Nbt, Nnt != 0), model.md M14 / section 12.1.
  bool paper_tdot_terms = false;
  /// Added mass on the normal acceleration instead of d/dt(rho A V_N), model.md M14.
  bool normal_acceleration_added_mass = false;
  /// [C]: columns are the angle frame's axes in inertial components (proper rotation).
  Eigen::Matrix3d angle_frame = Eigen::Matrix3d::Identity();
  /// The topology set `angle_frame`: the cable keeps it (no turn_pole_away).
  bool angle_frame_given = false;
};

/// Proper rotation [C] (orthonormal, det +1) whose third column is pole/|pole| and which
/// is the identity for pole = +k. `pole` must be nonzero.
Eigen::Matrix3d angle_frame_from_pole(const Eigen::Vector3d& pole);

/// The water at a mesh node at one time level, in the cable's angle frame ([C]^T U, [C]^T dU/dt;
/// model.md M34, M36, M44).
struct CableNodeWater {
  V3<double> velocity;
  V3<double> acceleration;
};

class Cable final : public CableBase {
 public:
  /// Throws std::invalid_argument for non-physical properties (m, d, EA <= 0, Ct or
  /// Cn < 0), no segments, or a non-positive segment length (the JSON factory checks
  /// its own keys first and never reaches this with bad input).
  Cable(std::string id, std::string where, CableProperties props, std::vector<double> segment_lengths,
        const Environment& env, CableOptions opts = {});
  ~Cable() override;  // cable.cpp, where OldCache is complete

  std::string_view type() const override { return "cable"; }
  void declare(BlockRegistry& blocks) override;
  void evaluate(const EvalContext& ctx, ResidualSink& sink) const override;

  CablePort port(CableEnd end) const override;
  const std::vector<UnknownBlock>& node_blocks() const override { return nodes_; }
  double length() const override { return length_; }
  /// L (1 + breaking_load / EA), or L (1 + kDefaultBreakingStrain) without a breaking load.
  double max_length() const override;
  void add_chord(const EvalContext& ctx, ResidualSink& sink, EquationBlock eq, double sign) const override;
  void shape(const StateView& state, const Eigen::Vector3d& start, std::vector<Eigen::Vector3d>& positions,
             std::vector<double>& tensions) const override;
  Eigen::Vector3d guess_from(CableEnd from, const Eigen::Vector3d& pull, const Eigen::Vector3d& U,
                             double from_depth, double* x, const std::vector<int>& offsets) const override;
  void guess_between(const Eigen::Vector3d& start, const Eigen::Vector3d& end, double* x,
                     const std::vector<int>& offsets) const override;
  /// Shooting on the steady force ODE (cable_span.cpp, docs/model.md M31).
  std::optional<SteadySpan> steady_span(const Eigen::Vector3d& chord, const Eigen::Vector3d& U,
                                        double start_depth, const Eigen::Vector3d* start_force_hint,
                                        std::string* why) const override;
  void write_span(const Eigen::Vector3d& start_force, const Eigen::Vector3d& U, double start_depth, double* x,
                  const std::vector<int>& offsets) const override;
  /// The water's velocity at every mesh node [m/s, inertial] (model.md M36).
  void set_water(const std::vector<WaterLevels>& inertial) override;
  /// The water's velocity field the cable was built in (docs/model.md M34).
  const Current& current() const { return current_; }
  /// Slack check over every mesh node (cable_slack.cpp, docs/reliability.md).
  std::optional<std::string> slack_report(const StateView& state, double slack_tension) const override;
  /// max_j T_j / EA over the mesh nodes (cable_strain.cpp).
  double max_strain(const StateView& state) const override;
  Eigen::Matrix3d angle_frame() const override { return opts_.angle_frame; }
  /// cable_angle_frame.cpp (docs/model.md 5.1, "The angle frame").
  bool turn_pole_away(double* x, const std::vector<int>& offsets) override;
  /// The angle frame (9 values): turn_pole_away may have changed it.
  void save_state(std::vector<double>& out) const override;
  void load_state(const double*& in) override;

  /// Unstretched segment lengths dS_j [m], j = 0..N-1.
  const std::vector<double>& segment_lengths() const override { return segment_lengths_; }
  int segments() const { return static_cast<int>(segment_lengths_.size()); }
  const CableProperties& properties() const { return props_; }
  const CableOptions& options() const { return opts_; }
  /// Equation blocks "segment j" (valid after declare()).
  const std::vector<EquationBlock>& segment_blocks() const { return segment_eqs_; }
  /// Submerged weight per unit unstretched length w = (m - rho A) g [N/m] (> 0 sinks).
  double submerged_weight() const { return w_; }
  /// Reference tension T_ref = max(1000 N, |w| L) [N]: scale of T and of the momentum rows.
  double tension_scale() const override;

 private:
  /// Measures the angles in [C] = `frame` from now on: the water's velocity is re-expressed
  /// and the old-level cache (which holds frame components) is dropped.
  void set_angle_frame(const Eigen::Matrix3d& frame);
  /// Right side of the steady force ODE dF/ds = -(w k + F_D(U; t, T)), F = T t inertial.
  Eigen::Vector3d steady_rhs(const Eigen::Vector3d& F, const Eigen::Vector3d& U,
                             const Eigen::Vector3d& t_fallback) const;
  /// Writes node j's 6 unknowns for tension T, inertial tangent t, inertial velocity U;
  /// theta is unwrapped next to `theta_prev` (when given). Returns the theta written.
  double write_node(int j, double T, const Eigen::Vector3d& t, const Eigen::Vector3d& U,
                    const double* theta_prev, double* x, const std::vector<int>& offsets) const;
  void guess_straight(const Eigen::Vector3d& start, const Eigen::Vector3d& end, double* x,
                      const std::vector<int>& offsets) const;
  /// Where an integration of the steady equations (docs/model.md M31) ends.
  struct MarchResult {
    Eigen::Vector3d force;  ///< T t at the other end [N]
    Eigen::Vector3d chord;  ///< other end minus `from` end [m]
  };
  /// RK4 of the steady force ODE and of dR/ds = (1 + eT) t from end `from`, where T t = F
  /// (t pointing towards increasing s); writes every node's unknowns when x is given.
  /// `from_depth`: the depth of that end, where the current is read (M34).
  MarchResult march(CableEnd from, Eigen::Vector3d F, const Eigen::Vector3d& U, double from_depth, double* x,
                    const std::vector<int>* offsets) const;
  /// A first start force for steady_span: the inextensible catenary in still water (its
  /// vertical mirror for a buoyant cable), or a straight taut cable carrying its weight.
  Eigen::Vector3d span_start_force(const Eigen::Vector3d& chord) const;

  CableProperties props_;
  CableOptions opts_;
  std::vector<double> segment_lengths_;
  double length_ = 0.0;
  double rho_ = 0.0;   ///< water density [kg/m^3]
  double g_ = 0.0;     ///< gravity [m/s^2]
  Current current_;    ///< the water's velocity (model.md M34)
  bool still_ = true;  ///< neither current nor waves (model.md M34, M44)
  /// Per mesh node: the water there at the old and the new level, angle frame (M36, M44).
  std::vector<CableNodeWater> water_old_, water_new_;
  double w_ = 0.0;  ///< submerged weight per length [N/m]
  std::vector<UnknownBlock> nodes_;
  std::vector<EquationBlock> segment_eqs_;
  struct OldCache;  // cable.cpp: one node's old-level terms, reused while the old level stays
  /// Per mesh node, sized in declare(); evaluate() is logically const (a pure cache).
  mutable std::vector<OldCache> old_cache_;
};

/// Registers the "cable" type (elements/cable/README.md lists its JSON keys).
void register_cable_elements(ElementRegistry& registry);

}  // namespace cablenet
