#pragma once
// The towed 6-DOF vehicle "vehicle6dof" (model.md section 10, tow-point coupling M8, M29,
// body frame 1.3): Gertler & Hagen rigid-body equations with diagonal added mass,
// cross-flow drag by Gauss-Legendre quadrature, hydrostatics, the tow force of every
// attached cable end, an optional Munk term and a control-surface hook.
//
// Unknowns (block "state", 9): nu = (u, v, w, p, q, r) [m/s, rad/s, body frame] and the
// Euler angles Theta = (roll, pitch, yaw) [rad]. Equations: per tow point 3 ("tow point
// coupling", algebraic, model.md M8), 6 "dynamics" rows (trapezoidal, section 1; in
// steady mode the roll-moment row pins the roll, section 6) and 3 "kinematics" rows (5.4).
// A vehicle has one anonymous tow point or a list of named ones (a bridle), one cable end
// each; port i acts at tow point ports()[i].attachment (the builder's binding order).
// Forces of fins, thrusters, controllers: body components (body_component.hpp).
#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/dual.hpp"
#include "core/element.hpp"
#include "core/environment.hpp"
#include "core/frames.hpp"
#include "core/old_level_cache.hpp"
#include "core/params.hpp"
#include "elements/vehicle6dof/body_component.hpp"

namespace cablenet {

/// A named tow point (JSON `tow_points`), the attachment of one cable end.
struct TowPoint {
  std::string id;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< r_T [m, body frame]
};

/// How the added mass enters the equations of motion (elements/vehicle6dof/README.md,
/// "Added mass: two forms"). Both put it in M_tot; they differ in its velocity terms.
enum class AddedMassForm {
  kPotential,  ///< potential flow (Kirchhoff): only M_A nu_dot, plus -C_A(nu) nu if `munk_terms`
  kInertial,   ///< like rigid mass at the origin: -A (omega x V), -omega x (A_rot omega) always
};

/// Everything that defines a vehicle, in SI units and body axes (model.md M12, section 10).
/// `defaults()` fills it from the geometry as model.md 10.7 does.
struct VehicleParams {
  double length = 2.0;          ///< L [m]; the quadrature runs over x in [-L/2, L/2]
  double diameter = 0.3;        ///< Dv [m]
  double water_density = 1025;  ///< rho [kg/m^3] used by the cross-flow drag
  double gravity = 9.81;        ///< g [m/s^2]: the displaced water's mass is B/g (model.md M45)
  double mass = 0.0;            ///< m [kg] (rigid body, without added mass)
  double weight = 0.0;          ///< W [N], acts at the centre of gravity
  double buoyancy = 0.0;        ///< B [N], acts at the centre of buoyancy
  Eigen::Vector3d centre_of_gravity = Eigen::Vector3d::Zero();   ///< (xG, yG, zG) [m]
  Eigen::Vector3d centre_of_buoyancy = Eigen::Vector3d::Zero();  ///< (xB, yB, zB) [m]
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();             ///< (Ix, Iy, Iz) [kg m^2] about the origin
  Eigen::Vector3d products = Eigen::Vector3d::Zero();            ///< (Ixy, Iyz, Ixz) [kg m^2]
  /// (X_udot, Y_vdot, Z_wdot) [kg], (K_pdot, M_qdot, N_rdot) [kg m^2]; <= 0 (model.md M25).
  std::array<double, 6> added_mass{};
  double x_uu = 0.0;          ///< axial drag X_uu [kg/m] (> 0, magnitude; X_H = -X_uu u|u|)
  double crossflow_cd = 1.2;  ///< CDv, on the projected area Dv dx
  Eigen::Vector3d tow_point = Eigen::Vector3d(-1.0, 0.0, 0.0);  ///< r_T [m, body frame]
  /// Named tow points (a bridle), one cable end each; empty: the one anonymous `tow_point`.
  std::vector<TowPoint> tow_points;
  AddedMassForm added_mass_form = AddedMassForm::kPotential;  ///< JSON `added_mass_form`
  int quadrature_points = 16;              ///< Gauss-Legendre points of the cross-flow integrals
  bool munk_terms = false;                 ///< add -C_A(nu) nu (model.md M26; potential form)
  std::array<double, 6> control_forces{};  ///< constant (X_C, Y_C, Z_C) [N], (K_C, M_C, N_C) [N m]
  double steady_roll = 0.0;                ///< roll pinned by the steady solve [rad]

  /// The model.md 10.7 defaults for a neutrally buoyant solid cylinder of this size.
  static VehicleParams defaults(double length, double diameter, const Environment& env);
};

/// Constant mass matrix M_tot (model.md M24, M25): the acceleration terms of the rigid
/// body (with the xG, yG, zG couplings and the products of inertia) plus the diagonal
/// added mass moved left. Rows surge..yaw, columns (u, v, w, p, q, r) rates; symmetric.
Eigen::Matrix<double, 6, 6> vehicle_mass_matrix(const VehicleParams& p);

/// Reads the JSON keys of elements/vehicle6dof/README.md (angles in degrees), validates
/// them and records every problem in p's diagnostics. Does not call p.finish().
/// p reads through vehicle_keys() (or a table that extends it); one without a table is given
/// the vehicle's.
VehicleParams parse_vehicle_params(Params& p, const Environment& env);

/// The vehicle's key declarations (elements/vehicle6dof/vehicle_keys.cpp).
std::vector<KeySpec> vehicle_key_specs();
/// The keys that exclude each other (JSON Schema).
Json vehicle_key_conditions();
/// The key table of a body built on the vehicle: the vehicle's keys, then `more` (its own);
/// the schema names it "node_" + type.
std::shared_ptr<const KeyTable> vehicle_keys(const std::string& type, std::string description,
                                             std::vector<KeySpec> more = {});

/// Not final: a body built on the vehicle (a towfish with a fin, a vehicle with a thruster)
/// adds its forces as body components (add_component) and gives its own type() name
/// (VehicleBody, register_vehicle_body: vehicle_body.hpp).
class Vehicle6Dof : public NodeElement {
 public:
  Vehicle6Dof(std::string id, std::string where, const VehicleParams& params);

  std::string_view type() const override { return "vehicle6dof"; }
  /// One cable end per tow point.
  int min_ports() const override { return static_cast<int>(tow_points_.size()); }
  int max_ports() const override { return static_cast<int>(tow_points_.size()); }
  /// The ids of `tow_points`, in their JSON order; empty for the single anonymous `tow_point`.
  std::vector<std::string> attachment_points() const override { return tow_point_ids_; }

  void declare(BlockRegistry& blocks) override;
  void evaluate(const EvalContext& ctx, ResidualSink& sink) const override;
  /// Caches the Euler angles; in transient mode integrates the centre position
  /// trapezoidally, dR/dt = [E]^T (u, v, w) (model.md M19, M28).
  void accept(const EvalContext& ctx) override;
  /// Checkpoints: the integrated position, then the cached attitude (6 values).
  void save_state(std::vector<double>& out) const override;
  /// The tow point (integrated by accept()) and the attitude, for the Runge-Kutta stages.
  void save_stage_state(std::vector<double>& out) const override;
  void load_stage_state(const double*& in) override;
  void load_state(const double*& in) override;

  /// Inertial velocity of the centre, [E]^T (u, v, w) [m/s].
  Eigen::Vector3d velocity(const StateView& state) const override;
  /// Force [N, inertial] on the vehicle moving rigidly at inertial velocity U at the guess
  /// attitude (roll = steady_roll, pitch = yaw = 0), zero rates: hydrodynamics,
  /// hydrostatics and the (constant) control force.
  Eigen::Vector3d steady_external_force(const Eigen::Vector3d& U) const override;
  /// (u, v, w) = [E] U at the guess attitude, rates 0, roll = steady_roll, pitch = yaw = 0.
  void guess(const Eigen::Vector3d& U, double* x, const std::vector<int>& offsets) const override;
  int own_unknown_count() const override { return kVehicleUnknowns; }
  /// R + [E]^T r_T(i) with the cached attitude [m].
  Eigen::Vector3d port_position(int i) const override;
  /// Sets R = p - [E]^T r_T(i) with the cached attitude.
  void place(int i, const Eigen::Vector3d& p) override;
  /// The state block: the offset between two tow points turns with the attitude.
  std::vector<UnknownBlock> offset_reads() const override { return {state_}; }
  /// Adds sign [E]^T (r_T(to) - r_T(from)) at the current attitude to rows 0..2 of eq
  /// (a steady closure through the bridle, docs/model.md M9), exact Jacobian by autodiff.
  void add_port_offset(const EvalContext& ctx, ResidualSink& sink, EquationBlock eq, int from, int to,
                       double sign) const override;
  /// r_T [m, body frame] of the tow point port i is bound to (CablePort::attachment); before
  /// any port is bound, tow point i.
  const Eigen::Vector3d& tow_point(int i) const;

  std::vector<std::string> extra_columns() const override;
  /// Appends u, v, w [m/s], p, q, r [deg/s], roll, pitch, yaw [deg].
  void extra_values(const StateView& state, std::vector<double>& out) const override;

  /// Adds a body component (a fin, a thruster, a controller; body_component.hpp) to the
  /// control term of M24. Components add up, after the constant `control_forces`, which stay.
  void add_component(std::unique_ptr<BodyComponent> component);
  const std::vector<std::unique_ptr<BodyComponent>>& components() const { return components_; }
  /// True when a component reads the depth (the steady solve then iterates it).
  bool reads_depth() const override { return reads_depth_; }
  /// The first component's steady_depth_hint().
  std::optional<double> steady_depth_hint() const override;
  /// The depth of the body's origin at the new level of a transient step [m], the one accept()
  /// then places it at: tow point 0 integrated with the scheme's weights and its velocity
  /// [E]^T (V + omega x r_T) from the body's own unknowns (equal to the cable end's by the
  /// coupling M8), minus the new attitude's arm, z of [E]^T r_T (model.md M19, M28).
  /// x: new unknowns (over ground), x_old: old ones; in steady mode steady_depth().
  template <class S>
  S level_depth(const S* x, const double* x_old, const TimeLevels& tl) const;
  /// d(depth)/dt, the z-component of [E]^T (u, v, w) [m/s] (model.md M19, M28).
  template <class S>
  static S depth_rate(const S* x) {
    return body_to_inertial(x[kRoll], x[kPitch], x[kYaw], V3<S>{x[kU], x[kV], x[kW]}).z;
  }

  const VehicleParams& params() const { return params_; }
  UnknownBlock state_block() const { return state_; }
  EquationBlock dynamics_block() const { return dynamics_; }
  EquationBlock kinematics_block() const { return kinematics_; }
  EquationBlock coupling_block(int port) const { return coupling_[port]; }
  /// Constant mass matrix M_tot (rigid body incl. xG, yG, zG couplings and products of
  /// inertia, plus the diagonal added mass), rows surge..yaw, columns u..r (model.md M24).
  const Eigen::Matrix<double, 6, 6>& mass_matrix() const { return mass_; }
  const Eigen::Vector3d& attitude() const { return angles_; }  ///< cached (roll, pitch, yaw) [rad]

  /// Phi without the tow force (model.md M24-M27): hydrodynamics, hydrostatics, control
  /// (constant `control_forces` and the components, at `body`), optional Munk terms, minus the
  /// non-acceleration rigid-body terms; the hull terms read body.water. f: 6 generalized forces
  /// [N, N m, body frame] (written, not added).
  template <class S>
  void body_forces(const BodyLevel<S>& body, S* f) const;
  /// body_forces as a steady evaluation at time t sees them: x (through the water, also taken
  /// as over ground), at steady_depth() (the steady guess's forces; tests).
  template <class S>
  void body_forces(const S* x, double t, S* f) const;
  /// body_forces without the control term, from the unknowns through the water.
  template <class S>
  void hull_forces(const S* x, S* f) const;
  /// Cross-flow drag (Y_H, Z_H, M_H, N_H) of model.md M25 by Gauss-Legendre quadrature.
  template <class S>
  void crossflow(const S& v, const S& w, const S& q, const S& r, S* yzmn) const;
  /// Tow force [E] port_pull and moment r_T x F_T of port i (model.md M29) [body frame].
  template <class S>
  void tow_wrench(int i, const S* x, const S* y, S* f) const;
  /// Euler-angle rates K(nu, Theta) of model.md M28 [rad/s].
  template <class S>
  static void euler_rates(const S* x, S* k);
  /// The water at the vehicle through the step (model.md M36, M44) [inertial].
  void set_water(const WaterLevels& water) override { water_ = water; }
  /// The 9 unknowns with (u, v, w) replaced by the velocity through the water,
  /// (u, v, w) - [E] U (model.md M35), U the water's velocity at x's level; a copy of x in
  /// still water.
  template <class S>
  void through_water(const S* x, const Eigen::Vector3d& water, S* out) const;
  /// The stage form of through_water(x) - through_water(x_old) (model.md M47): its change at x
  /// along d = x - x_old, the water changing from water_old to water_new: d(u, v, w) + omega_d x
  /// [E] U - [E] (U_new - U_old), omega_d the body rotation of the Euler angles' change (seen
  /// from the turning body a fixed U turns by -omega_d x [E] U).
  template <class S>
  void stage_change_through_water(const S* x, const S* d, const Eigen::Vector3d& water_new,
                                  const Eigen::Vector3d& water_old, S* out) const;
  /// What the water's acceleration a (inertial) does to the vehicle beyond the relative form's
  /// M_tot (a, 0) (model.md M45): (B/g - m) [E] a at the centre, (B/g r_B - m r_G) x [E] a.
  template <class S>
  void water_push(const S* x, const Eigen::Vector3d& a, S* out) const;

 private:
  template <class S>
  void rigid_body_terms(const S* x, S* c) const;
  void evaluate_dynamics(const EvalContext& ctx, ResidualSink& sink) const;
  void evaluate_port(const EvalContext& ctx, ResidualSink& sink, int i) const;
  void evaluate_kinematics(const EvalContext& ctx, ResidualSink& sink) const;
  /// Throws std::logic_error unless every port is bound to its own tow point.
  void check_attachments() const;

  /// An old-level generalized force (6 values), keyed on the vehicle's old unknowns, the
  /// old unknowns of a cable end, the old time, the old depth and the water's velocity
  /// (core/old_level_cache.hpp).
  static constexpr std::size_t kOldKey = std::size_t(kVehicleUnknowns) + std::size_t(kCableUnknowns) + 8;
  using OldForces = OldLevelCache<kOldKey, std::array<double, 6>>;
  /// The key: the vehicle's old unknowns x, a cable end's old unknowns y (null: zeros), t, depth
  /// and the water's velocity.
  std::array<double, kOldKey> old_key(const double* x, const double* y, double t, double depth) const;

  VehicleParams params_;
  mutable OldForces old_body_;
  mutable std::vector<OldForces> old_tow_;  ///< per port
  Eigen::Matrix<double, 6, 6> mass_;
  std::vector<double> quad_x_, quad_w_;                     ///< nodes [m] and weights [m] on [-L/2, L/2]
  double crossflow_coef_ = 0.0;                             ///< 1/2 rho CDv Dv [kg/m^3 * m]
  std::vector<Eigen::Vector3d> tow_points_;                 ///< r_T per tow point [m, body frame]
  std::vector<std::string> tow_point_ids_;                  ///< their ids; empty for the anonymous one
  ConstantForce constant_control_;                          ///< JSON `control_forces`, always applied
  std::vector<std::unique_ptr<BodyComponent>> components_;  ///< added by add_component
  bool reads_depth_ = false;                                ///< a component reads the depth
  Eigen::Vector3d angles_ = Eigen::Vector3d::Zero();
  WaterLevels water_;  ///< the water here through the step (M36, M44)

  UnknownBlock state_;
  std::vector<EquationBlock> coupling_;
  EquationBlock dynamics_, kinematics_;
};

/// Gauss-Legendre nodes and weights on [-1, 1] (n >= 1).
void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights);

// ---------------------------------------------------------------------------------------
// Templates: the residual physics, written once for double and Dual<W>.

template <class S>
void Vehicle6Dof::crossflow(const S& v, const S& w, const S& q, const S& r, S* yzmn) const {
  // Local cross-flow of the body point (x, 0, 0) is (v + x r, w - x q) (model.md M25).
  // hypot_safe: Ucf is exactly zero in a steady tow (model.md M16).
  S fy(0.0), fz(0.0), mz(0.0), ny(0.0);
  for (std::size_t k = 0; k < quad_x_.size(); ++k) {
    const double xk = quad_x_[k], wk = quad_w_[k];
    const S cy = v + xk * r;
    const S cz = w - xk * q;
    const S ucf = hypot_safe(cy, cz);
    const S ay = (wk * ucf) * cy;
    const S az = (wk * ucf) * cz;
    fy += ay;
    fz += az;
    mz += xk * az;
    ny += xk * ay;
  }
  const double c = crossflow_coef_;
  yzmn[0] = -c * fy;  // Y_H
  yzmn[1] = -c * fz;  // Z_H
  yzmn[2] = c * mz;   // M_H = -Int x f_z
  yzmn[3] = -c * ny;  // N_H = Int x f_y
}

template <class S>
void Vehicle6Dof::rigid_body_terms(const S* x, S* c) const {
  // The non-acceleration terms of the left sides of model.md M24 (Gertler & Hagen).
  const S &u = x[kU], &v = x[kV], &w = x[kW], &p = x[kP], &q = x[kQ], &r = x[kR];
  const double m = params_.mass;
  const double xg = params_.centre_of_gravity.x(), yg = params_.centre_of_gravity.y(),
               zg = params_.centre_of_gravity.z();
  const double ix = params_.inertia.x(), iy = params_.inertia.y(), iz = params_.inertia.z();
  const double ixy = params_.products.x(), iyz = params_.products.y(), ixz = params_.products.z();
  // Velocity-dependent parts of the three "acceleration of G" brackets reused by K, M, N.
  const S ax = w * q - v * r;  // from u_dot - v r + w q
  const S ay = u * r - w * p;  // from v_dot + u r - w p
  const S az = v * p - u * q;  // from w_dot - u q + v p
  c[0] = m * (ax - xg * (q * q + r * r) + yg * (p * q) + zg * (p * r));
  c[1] = m * (ay + xg * (p * q) - yg * (p * p + r * r) + zg * (q * r));
  c[2] = m * (az + xg * (p * r) + yg * (q * r) - zg * (p * p + q * q));
  c[3] =
      (iz - iy) * (q * r) + ixy * (p * r) - iyz * (q * q - r * r) - ixz * (p * q) + m * (yg * az - zg * ay);
  c[4] =
      (ix - iz) * (p * r) - ixy * (q * r) + iyz * (p * q) + ixz * (p * p - r * r) - m * (xg * az - zg * ax);
  c[5] =
      (iy - ix) * (p * q) - ixy * (p * p - q * q) - iyz * (p * r) + ixz * (q * r) + m * (xg * ay - yg * ax);
}

template <class S>
void Vehicle6Dof::body_forces(const BodyLevel<S>& body, S* f) const {
  hull_forces(body.water, f);
  constant_control_(body, f);
  for (const auto& c : components_) c->add(body, f);
}

template <class S>
void Vehicle6Dof::body_forces(const S* x, double t, S* f) const {
  static const TimeLevels kSteady{Mode::kSteady, 0.0, 0.0, 0.0, 1.0, 0.0};
  const double depth = steady_depth();
  double x_values[kVehicleUnknowns];
  for (int i = 0; i < kVehicleUnknowns; ++i) x_values[i] = value_of(x[i]);
  body_forces(BodyLevel<S>{x, x, S(depth), depth_rate(x), t, true, x_values, depth, &kSteady}, f);
}

template <class S>
S Vehicle6Dof::level_depth(const S* x, const double* x_old, const TimeLevels& tl) const {
  if (tl.steady()) return S(steady_depth());
  if (ports().empty()) return S(position_.z());  // accept() integrates nothing then
  const Eigen::Vector3d& rt = tow_point(0);
  const V3<double> rtv{rt.x(), rt.y(), rt.z()};
  auto tow_point_zdot = [&](const auto* y) {
    using T = std::decay_t<decltype(y[0])>;
    const V3<T> vb{y[kU], y[kV], y[kW]}, om{y[kP], y[kQ], y[kR]};
    return body_to_inertial(y[kRoll], y[kPitch], y[kYaw], vb + cross(om, rtv)).z;
  };
  const S arm = body_to_inertial(x[kRoll], x[kPitch], x[kYaw], make_v3<S>(rt)).z;
  return port_position(0).z() + tl.dt() * (tl.w_new * tow_point_zdot(x) + tl.w_old * tow_point_zdot(x_old)) -
         arm;
}

template <class S>
void Vehicle6Dof::hull_forces(const S* x, S* f) const {
  using std::cos;
  using std::sin;
  const S &u = x[kU], &v = x[kV], &w = x[kW], &p = x[kP], &q = x[kQ], &r = x[kR];
  // Hydrodynamics (model.md M25); the added-mass terms are in M_tot.
  S cf[4];
  crossflow(v, w, q, r, cf);
  f[0] = -params_.x_uu * signed_square(u);
  f[1] = cf[0];
  f[2] = cf[1];
  f[3] = S(0.0);
  f[4] = cf[2];
  f[5] = cf[3];
  // Hydrostatics (model.md M27); theta = pitch, phi = roll.
  const S sph = sin(x[kRoll]), cph = cos(x[kRoll]), sth = sin(x[kPitch]), cth = cos(x[kPitch]);
  const double wb = params_.weight - params_.buoyancy;
  const Eigen::Vector3d gw =
      params_.weight * params_.centre_of_gravity - params_.buoyancy * params_.centre_of_buoyancy;
  f[0] += -wb * sth;
  f[1] += wb * (cth * sph);
  f[2] += wb * (cth * cph);
  f[3] += gw.y() * (cth * cph) - gw.z() * (cth * sph);
  f[4] += -gw.x() * (cth * cph) - gw.z() * sth;
  f[5] += gw.x() * (cth * sph) + gw.y() * sth;
  // Velocity terms of the added mass (README "Added mass: two forms"), with the added-mass
  // momenta p1 = A_lin V, p2 = A_rot omega (a_i = -X_udot, ...):
  //  potential, `munk_terms` (model.md M25): -C_A(nu) nu = -(omega x p1), -(V x p1 + omega x p2);
  //  inertial, always: -A_lin (omega x V), -(omega x p2), as the rigid mass's -m (omega x V).
  const bool inertial = params_.added_mass_form == AddedMassForm::kInertial;
  if (params_.munk_terms || inertial) {
    const auto& am = params_.added_mass;
    const V3<S> vel{u, v, w}, om{p, q, r};
    const V3<S> p1{-am[0] * u, -am[1] * v, -am[2] * w};
    const V3<S> p2{-am[3] * p, -am[4] * q, -am[5] * r};
    const V3<S> turn = cross(om, vel);
    const V3<S> force = inertial ? V3<S>{-am[0] * turn.x, -am[1] * turn.y, -am[2] * turn.z} : cross(om, p1);
    const V3<S> moment = inertial ? cross(om, p2) : cross(vel, p1) + cross(om, p2);
    for (int i = 0; i < 3; ++i) {
      f[i] -= force[i];
      f[3 + i] -= moment[i];
    }
  }
  // Rigid-body non-acceleration terms move to the right (model.md M24).
  S c[6];
  rigid_body_terms(x, c);
  for (int i = 0; i < 6; ++i) f[i] -= c[i];
}

template <class S>
void Vehicle6Dof::tow_wrench(int i, const S* x, const S* y, S* f) const {
  // F_T = [E] port_pull (= -[E][D](T,0,0) at a cable end), M_T = r_T x F_T (model.md M29).
  const V3<S> pull = port_pull(ports()[i], y);
  const V3<S> fb = inertial_to_body(x[kRoll], x[kPitch], x[kYaw], pull);
  const Eigen::Vector3d& rt = tow_point(i);
  const V3<double> rtv{rt.x(), rt.y(), rt.z()};
  const V3<S> mb = cross(rtv, fb);
  for (int k = 0; k < 3; ++k) {
    f[k] = fb[k];
    f[3 + k] = mb[k];
  }
}

template <class S>
void Vehicle6Dof::through_water(const S* x, const Eigen::Vector3d& water, S* out) const {
  for (int i = 0; i < kVehicleUnknowns; ++i) out[i] = x[i];
  if (water == Eigen::Vector3d::Zero()) return;
  const V3<S> wb = inertial_to_body(x[kRoll], x[kPitch], x[kYaw], make_v3<S>(water));
  out[kU] = x[kU] - wb.x;
  out[kV] = x[kV] - wb.y;
  out[kW] = x[kW] - wb.z;
}

template <class S>
void Vehicle6Dof::stage_change_through_water(const S* x, const S* d, const Eigen::Vector3d& water_new,
                                             const Eigen::Vector3d& water_old, S* out) const {
  for (int i = 0; i < kVehicleUnknowns; ++i) out[i] = d[i];
  if (water_new == Eigen::Vector3d::Zero() && water_old == Eigen::Vector3d::Zero()) return;
  using std::cos;
  using std::sin;
  const S sph = sin(x[kRoll]), cph = cos(x[kRoll]), sth = sin(x[kPitch]), cth = cos(x[kPitch]);
  // Body rotation of the Euler angles' change (the inverse of the Euler rates of model.md M28).
  const V3<S> omega{d[kRoll] - d[kYaw] * sth, d[kPitch] * cph + d[kYaw] * cth * sph,
                    d[kYaw] * cth * cph - d[kPitch] * sph};
  const V3<S> wb = inertial_to_body(x[kRoll], x[kPitch], x[kYaw], make_v3<S>(water_new));
  const V3<S> dwb = inertial_to_body(x[kRoll], x[kPitch], x[kYaw], make_v3<S>(water_new - water_old));
  const V3<S> turn = cross(omega, wb);  // [E] U seen from the turning body changes by -omega x [E] U
  out[kU] = d[kU] + turn.x - dwb.x;
  out[kV] = d[kV] + turn.y - dwb.y;
  out[kW] = d[kW] + turn.z - dwb.z;
}

template <class S>
void Vehicle6Dof::water_push(const S* x, const Eigen::Vector3d& a, S* out) const {
  for (int i = 0; i < 6; ++i) out[i] = S(0.0);
  if (a == Eigen::Vector3d::Zero()) return;
  const V3<S> ab = inertial_to_body(x[kRoll], x[kPitch], x[kYaw], make_v3<S>(a));
  const double displaced = params_.buoyancy / params_.gravity;
  const double net = displaced - params_.mass;
  const Eigen::Vector3d arm =
      displaced * params_.centre_of_buoyancy - params_.mass * params_.centre_of_gravity;
  const V3<S> moment = cross(make_v3<double>(arm), ab);
  out[0] = net * ab.x;
  out[1] = net * ab.y;
  out[2] = net * ab.z;
  out[3] = moment.x;
  out[4] = moment.y;
  out[5] = moment.z;
}

template <class S>
void Vehicle6Dof::euler_rates(const S* x, S* k) {
  using std::cos;
  using std::sin;
  const S sph = sin(x[kRoll]), cph = cos(x[kRoll]), sth = sin(x[kPitch]), cth = cos(x[kPitch]);
  const S qr = x[kQ] * sph + x[kR] * cph;  // singular at pitch = +-90 deg (model.md M28)
  k[0] = x[kP] + qr * sth / cth;
  k[1] = x[kQ] * cph - x[kR] * sph;
  k[2] = qr / cth;
}

}  // namespace cablenet
