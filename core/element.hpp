#pragma once
// The one plug-in interface (docs/architecture.md, "The element interface"): an element declares blocks,
// evaluates its equations into a sink, and reports its outputs. Topology nodes (ship, anchor, junction,
// bodies) derive from NodeElement and are wired to cables through ports.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/blocks.hpp"
#include "core/eval.hpp"
#include "core/frames.hpp"

namespace cablenet {

class Diagnostics;

class Element {
 public:
  /// `id`: the user's name; `where`: JSON pointer of its definition (for messages).
  Element(std::string id, std::string where) : id_(std::move(id)), where_(std::move(where)) {}
  virtual ~Element() = default;
  Element(const Element&) = delete;
  Element& operator=(const Element&) = delete;

  const std::string& id() const { return id_; }
  const std::string& where() const { return where_; }
  virtual std::string_view type() const = 0;

  /// Declares unknown and equation blocks. Called once, after all ports are bound.
  virtual void declare(BlockRegistry& blocks) = 0;
  /// Adds this element's residual rows (and Jacobian entries when the sink wants them).
  virtual void evaluate(const EvalContext& ctx, ResidualSink& sink) const = 0;
  /// Called once a step (or the steady solve) is accepted: update states kept outside
  /// the Newton unknowns, such as integrated positions.
  virtual void accept(const EvalContext& /*ctx*/) {}
  /// Checkpoints (docs/outputs.md): appends every state accept() changes (anything kept
  /// outside the Newton unknowns), bit for bit. The count must not depend on the values.
  virtual void save_state(std::vector<double>& /*out*/) const {}
  /// Reads back exactly what save_state() wrote, in order, advancing `in`.
  virtual void load_state(const double*& /*in*/) {}
  /// The three-stage scheme (docs/model.md 1.1, M47) starts each stage from a linear
  /// combination of these values at the earlier stages: the quantities whose rate accept()
  /// integrates (a vehicle's tow point, not its centre, which a turn of the body moves
  /// nonlinearly). The default is save_state(); the count must be load_stage_state()'s.
  virtual void save_stage_state(std::vector<double>& out) const { save_state(out); }
  virtual void load_stage_state(const double*& in) { load_state(in); }

 private:
  std::string id_;
  std::string where_;
};

/// Local layout of a cable node's unknowns (model.md section 2.1).
enum CableUnknown : int { kTension = 0, kVt, kVn, kVb, kTheta, kPhi, kCableUnknowns };

enum class CableEnd { kStart, kEnd };

class CableBase;
struct ClosurePath;

/// A cable end as seen by what is attached to it.
struct CablePort {
  const CableBase* cable = nullptr;
  CableEnd end = CableEnd::kStart;
  UnknownBlock node;                                    ///< the 6 unknowns of the end node
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();  ///< [C]: the cable's angle frame
  const ClosurePath* closure = nullptr;  ///< steady closure replacing this end's velocity condition
  /// Which of the node's named attachment points (NodeElement::attachment_points) this end
  /// is bound to; 0 for nodes whose cable ends all meet at one point.
  int attachment = 0;
  /// The cable pulls on what is at its start with +T t, at its end with -T t (model.md M20).
  double pull_sign() const { return end == CableEnd::kStart ? 1.0 : -1.0; }
  /// `first`, then each block the closure reads (if this end has one) not in it: the reads of
  /// the equation block that holds this end's condition, which the closure may replace.
  std::vector<UnknownBlock> condition_reads(std::vector<UnknownBlock> first) const;
};

/// Geometric closure of model.md section 6 / docs/model.md: along a path of cables,
/// sum of signed chords = target separation. Built by the topology builder.
class NodeElement;

struct ClosurePath {
  struct Leg {
    const CableBase* cable;
    double sign;  ///< +1 when the path runs from the cable's start to its end
  };
  /// A passage through a body from one of its ports to another (their attachment points may
  /// differ: a vehicle's bridle), adding sign * (attachment of `to` - attachment of `from`).
  struct BodyLeg {
    const NodeElement* node;
    int from_port, to_port;
    double sign;
  };
  std::vector<Leg> legs;
  std::vector<BodyLeg> bodies;
  /// The prescribed nodes the loop's two forest paths start from (the roots of the closing
  /// cable's start and end); the target is their separation at the evaluated time. Null in
  /// rigs that set `target` themselves.
  const NodeElement* start_root = nullptr;
  const NodeElement* end_root = nullptr;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< required sum of signed chords [m] without roots
  Eigen::Vector3d target_at(double t) const;
  std::vector<UnknownBlock> reads() const;
  /// Adds gain (sum of signed chords - target at t_new) to rows 0..2 of `eq`: the closure (M9)
  /// itself in a steady problem (gain 1), its drift correction in a time step (M37).
  void evaluate(const EvalContext& ctx, ResidualSink& sink, EquationBlock eq, double gain = 1.0) const;
};

/// Gain of the loop-closure drift correction in a time step (docs/model.md M37): the closure
/// error is pulled back over one step, 1/dt [1/s].
inline double closure_drift_gain(const TimeLevels& tl) { return tl.inv_dt; }

/// A cable's steady span between two placed ends (CableBase::steady_span, docs/model.md 5.1, M31).
struct SteadySpan {
  Eigen::Vector3d start_force = Eigen::Vector3d::Zero();  ///< T t at the start [N]: the pull on what is there
  Eigen::Vector3d end_force =
      Eigen::Vector3d::Zero();  ///< T t at the end; what is there is pulled by -end_force
  Eigen::Matrix3d start_stiffness = Eigen::Matrix3d::Zero();  ///< d start_force / d chord [N/m]
  Eigen::Matrix3d end_stiffness = Eigen::Matrix3d::Zero();    ///< d end_force / d chord [N/m]
  int iterations = 0;                                         ///< Newton iterations of the search
};

/// Start of CableBase::steady_span's `why` when the span has no taut shape at all (a slack
/// cable: no steady state this cable model can represent).
inline constexpr const char* kSlackSpan = "slack: ";

/// What a cable offers to nodes, to closures and to the builder.
class CableBase : public Element {
 public:
  using Element::Element;
  virtual CablePort port(CableEnd end) const = 0;
  virtual const std::vector<UnknownBlock>& node_blocks() const = 0;
  virtual double length() const = 0;  ///< unstretched [m]
  /// The longest the cable can be stretched before it breaks [m] (the steady start refuses a
  /// span that needs more, topologies/loader/steady_feasibility.cpp).
  virtual double max_length() const { return length(); }
  /// Scale of the cable's tension [N] (the Newton scale of its T unknowns and force rows).
  virtual double tension_scale() const { return 1000.0; }
  /// Unstretched length of every segment [m], start to end.
  virtual const std::vector<double>& segment_lengths() const = 0;
  /// Adds sign * (R_end - R_start) (trapezoidal shape, model.md M5) to rows 0..2 of eq.
  virtual void add_chord(const EvalContext& ctx, ResidualSink& sink, EquationBlock eq, double sign) const = 0;
  /// Positions [m] and tensions [N] of every mesh node, from the start position.
  virtual void shape(const StateView& state, const Eigen::Vector3d& start,
                     std::vector<Eigen::Vector3d>& positions, std::vector<double>& tensions) const = 0;
  /// Steady-start guess: integrate the steady equations along the cable from `from`,
  /// where the attached body needs the cable to pull on it with `pull` [N, inertial],
  /// for a rigid tow at velocity U, with `from_depth` the depth of that end (the drag sees the
  /// flow U minus the current, docs/model.md M34). Writes every node's 6 unknowns and returns
  /// the pull the cable then exerts on what is attached at its other end.
  virtual Eigen::Vector3d guess_from(CableEnd from, const Eigen::Vector3d& pull, const Eigen::Vector3d& U,
                                     double from_depth, double* x, const std::vector<int>& offsets) const = 0;
  /// Guess for a cable hanging between two known points at rest (a catenary).
  virtual void guess_between(const Eigen::Vector3d& start, const Eigen::Vector3d& end, double* x,
                             const std::vector<int>& offsets) const = 0;
  /// The steady shape of the cable between two placed ends in a rigid tow at U (docs/model.md
  /// M31): the force T t at the start for which the steady equations, integrated from the
  /// start, reach the end `chord` (end - start) [m] away, with the stiffness of the span.
  /// `start_depth`: the start's depth (where the current is read, M34). `start_force_hint`
  /// warm-starts the search. nullopt (with `why` set, if given) where the element offers no
  /// such solve or none was found.
  virtual std::optional<SteadySpan> steady_span(const Eigen::Vector3d& /*chord*/,
                                                const Eigen::Vector3d& /*U*/, double /*start_depth*/,
                                                const Eigen::Vector3d* /*start_force_hint*/,
                                                std::string* /*why*/) const {
    return std::nullopt;
  }
  /// Writes every node's unknowns for the span steady_span found (its start_force).
  virtual void write_span(const Eigen::Vector3d& /*start_force*/, const Eigen::Vector3d& /*U*/,
                          double /*start_depth*/, double* /*x*/, const std::vector<int>& /*offsets*/) const {}
  /// The water at every mesh node, start to end, for the coming step (its velocity and
  /// acceleration at both levels, inertial), held until the next call (docs/model.md M36, M44:
  /// the solver sets it from the nodes' predicted positions).
  virtual void set_water(const std::vector<WaterLevels>& /*per_node*/) {}
  /// A current's velocity at every mesh node (the same at both levels, no acceleration).
  void set_water_velocity(const std::vector<Eigen::Vector3d>& per_node) {
    std::vector<WaterLevels> w;
    w.reserve(per_node.size());
    for (const Eigen::Vector3d& u : per_node) w.push_back(WaterLevels::steady(u));
    set_water(w);
  }
  /// [C]: the frame the cable measures its angles in (docs/model.md M11). The ports bound to
  /// its ends carry a copy (Model::refresh_port_frames).
  virtual Eigen::Matrix3d angle_frame() const { return Eigen::Matrix3d::Identity(); }
  /// After the first guess (docs/model.md 5.1, "The angle frame"): a cable whose frame the
  /// topology leaves to the program, and whose guessed tangents come near the frame's pole,
  /// takes a pole away from its shape and re-expresses its unknowns in x (tangents, tensions
  /// and velocities unchanged). True when it changed its frame.
  virtual bool turn_pole_away(double* /*x*/, const std::vector<int>& /*offsets*/) { return false; }
  /// Slack check after a converged step (docs/reliability.md, "Slack cables"): T <= 0 makes
  /// the cable rows singular (T multiplies the angle derivatives, model.md M14). Describes the
  /// first mesh node whose tension is at or below `slack_tension` [N] (or not finite) as
  /// "cable 'ID' mesh node J (s = S m of L m) has tension T N", or nullopt when none is.
  virtual std::optional<std::string> slack_report(const StateView& /*state*/,
                                                  double /*slack_tension*/) const {
    return std::nullopt;
  }
  /// The largest axial strain e T = T / EA over the cable's mesh nodes in `state` (model.md 2.1:
  /// a segment stretches by the factor 1 + e T, M5); 0 for an element without axial stiffness. The
  /// results writer warns above kStrainWarning (docs/reliability.md, "Implausible strain").
  virtual double max_strain(const StateView& /*state*/) const { return 0.0; }
};

/// Axial strain above which a run warns (log and summary.json "warnings"): 1%, where steel
/// wire is near its break and a synthetic rope is well past a working load; a strain above it
/// usually means a cable too short for its span or an EA given in the wrong unit.
inline constexpr double kStrainWarning = 0.01;

/// Tension [N] at or below which a cable node counts as slack: 1 mN, far below any working
/// tension, 100x above Newton's resolution of T (tolerance 1e-8 x a tension scale of at least
/// 1000 N), and positive so that a node sitting at exactly zero counts (docs/reliability.md).
inline constexpr double kSlackTension = 1e-3;

/// A topology node: ship, anchor, junction, depressor, drogue, vehicle.
class NodeElement : public Element {
 public:
  using Element::Element;

  /// Binds a cable end. Called by the builder before declare().
  void attach(const CablePort& port) { ports_.push_back(port); }
  const std::vector<CablePort>& ports() const { return ports_; }
  std::vector<CablePort>& ports_mutable() { return ports_; }
  /// Number of cable ends this kind of node accepts.
  virtual int min_ports() const { return 1; }
  virtual int max_ports() const { return 1; }

  /// Prescribed-motion nodes (ship, anchor) fix their position as a function of time.
  virtual bool prescribed() const { return false; }
  virtual Eigen::Vector3d prescribed_position(double /*t*/) const { return position_; }
  /// Velocity of the rigid steady tow this node imposes (prescribed nodes) [m/s].
  virtual Eigen::Vector3d steady_velocity() const { return Eigen::Vector3d::Zero(); }
  /// Records a problem in `diag` when the node's input data end before a run of `duration`
  /// [s] does (a time series without "beyond_end": "hold"). Called by the loader.
  virtual void check_run_length(double /*duration*/, Diagnostics& /*diag*/) const {}

  /// Steady-start guess: external force [N, inertial] on the node moving at velocity U
  /// through the water (weight, buoyancy, drag; U is the tow velocity minus the current,
  /// docs/model.md M34). The cables must balance it.
  virtual Eigen::Vector3d steady_external_force(const Eigen::Vector3d& /*U*/) const {
    return Eigen::Vector3d::Zero();
  }
  /// How many unknowns of its own (beyond its cables') the node will declare: asked by the
  /// loader's memory estimate before any cable exists (docs/reliability.md, "Memory").
  virtual int own_unknown_count() const { return 0; }
  /// Writes the guess of the node's own unknowns (if any) for a rigid tow at velocity U.
  virtual void guess(const Eigen::Vector3d& /*U*/, double* /*x*/, const std::vector<int>& /*offsets*/) const {
  }

  /// Names of the distinct points cable ends attach to (a vehicle's tow points), in the order
  /// a cable's `from_point` / `to_point` key refers to them; empty: every end meets at one
  /// point and no key is needed. The builder binds each cable end to one of them
  /// (CablePort::attachment).
  virtual std::vector<std::string> attachment_points() const { return {}; }
  /// Unknown blocks that add_port_offset reads (none for a node whose ports share a point).
  virtual std::vector<UnknownBlock> offset_reads() const { return {}; }
  /// Adds sign * (attachment point of port `to` - attachment point of port `from`) [m,
  /// inertial] to rows 0..2 of `eq`: a closure through a body with several attachment
  /// points (docs/model.md, "Geometric closure"). Zero where the ports share a point.
  virtual void add_port_offset(const EvalContext& /*ctx*/, ResidualSink& /*sink*/, EquationBlock /*eq*/,
                               int /*from*/, int /*to*/, double /*sign*/) const {}

  /// Position of the point where port `i` attaches [m].
  virtual Eigen::Vector3d port_position(int /*i*/) const { return position_; }
  /// Sets the node's position from the position of port i's attachment point.
  virtual void place(int /*i*/, const Eigen::Vector3d& p) { position_ = p; }
  /// Reference position of the node (body centre) [m] and its velocity [m/s].
  const Eigen::Vector3d& position() const { return position_; }
  virtual Eigen::Vector3d velocity(const StateView& state) const;

  /// Output: extra column names (with units) and values beyond t, x, y, z, vx, vy, vz.
  virtual std::vector<std::string> extra_columns() const { return {}; }
  virtual void extra_values(const StateView& /*state*/, std::vector<double>& /*out*/) const {}

  /// The water at the node for the coming step (velocity and acceleration at both levels,
  /// inertial), held until the next call (docs/model.md M36, M44); drag and hydrodynamics read
  /// the velocity relative to it.
  virtual void set_water(const WaterLevels& /*water*/) {}
  /// A current's velocity at the node (the same at both levels, no acceleration).
  void set_water_velocity(const Eigen::Vector3d& u) { set_water(WaterLevels::steady(u)); }
  /// True for a body whose forces read its own depth (a depth-keeping fin): its steady
  /// equations then read the depth given by assume_steady_depth, which the steady solve
  /// iterates to the depth the body is placed at (docs/model.md 5.2, solver/steady_depth.hpp).
  virtual bool reads_depth() const { return false; }
  /// The depth [m] such a body's controller aims at (a commanded depth), if it has one: the
  /// first guess and the steady depth iteration start from it, where the controller is in its
  /// linear range (docs/model.md 5.2).
  virtual std::optional<double> steady_depth_hint() const { return std::nullopt; }
  /// Sets the depth [m] such a body's steady equations read.
  void assume_steady_depth(double z) { assumed_depth_ = z; }
  /// The depth [m] the steady equations read: the assumed one once set, else the placed one.
  double steady_depth() const { return assumed_depth_.value_or(position_.z()); }
  /// Integrates the position trapezoidally with the scheme's weights (model.md M5).
  void accept(const EvalContext& ctx) override;
  /// The integrated position (3 values); bodies with more state extend both.
  void save_state(std::vector<double>& out) const override {
    out.insert(out.end(), position_.data(), position_.data() + 3);
  }
  void load_state(const double*& in) override {
    position_ = Eigen::Vector3d(in[0], in[1], in[2]);
    in += 3;
  }

 protected:
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();

 private:
  std::optional<double> assumed_depth_;  ///< set by the steady solve (solver/steady_depth.hpp)
  std::vector<CablePort> ports_;
};

/// Inertial velocity of a port's cable end: [C][D](vt, vn, vb) (model.md M11, M20).
template <class S>
V3<S> port_velocity(const CablePort& p, const S* y) {
  const CableFrame<S> f = cable_frame(y[kTheta], y[kPhi]);
  return apply(p.frame, from_local(f, y[kVt], y[kVn], y[kVb]));
}

/// The port velocity's derivative at y along the unknowns' change d (model.md M47): the
/// stage form of V(new) - V(old). With t_theta = -cos(phi) b, t_phi = n, n_theta = sin(phi) b,
/// n_phi = -t, b_theta = cos(phi) t - sin(phi) n.
template <class S, class D>
V3<S> port_velocity_change(const CablePort& p, const S* y, const D* d) {
  const CableFrame<S> f = cable_frame(y[kTheta], y[kPhi]);
  const S cp = f.n.z, sp = f.t.z;
  const S vt = y[kVt], vn = y[kVn], vb = y[kVb];
  // d/dtheta of vt t + vn n + vb b, and d/dphi of it.
  const V3<S> by_theta = (vb * cp) * f.t + (-(vb * sp)) * f.n + (vn * sp - vt * cp) * f.b;
  const V3<S> by_phi = (-vn) * f.t + vt * f.n;
  return apply(p.frame, from_local(f, S(d[kVt]), S(d[kVn]), S(d[kVb])) + S(d[kTheta]) * by_theta +
                            S(d[kPhi]) * by_phi);
}

/// Force the cable exerts on what is attached at this port: pull_sign * T [C] t.
template <class S>
V3<S> port_pull(const CablePort& p, const S* y) {
  const CableFrame<S> f = cable_frame(y[kTheta], y[kPhi]);
  return apply(p.frame, (p.pull_sign() * y[kTension]) * f.t);
}

}  // namespace cablenet
