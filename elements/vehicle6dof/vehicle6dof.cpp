#include "elements/vehicle6dof/vehicle6dof.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/autodiff.hpp"

namespace cablenet {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kForceScale = 1000.0;  ///< natural size of the dynamics rows [N, N m]

/// [E] of the given attitude as a matrix (model.md M12), from the one implementation.
Eigen::Matrix3d rotation_e(const Eigen::Vector3d& a) {
  Eigen::Matrix3d e;
  for (int c = 0; c < 3; ++c) {
    V3<double> unit{c == 0 ? 1.0 : 0.0, c == 1 ? 1.0 : 0.0, c == 2 ? 1.0 : 0.0};
    e.col(c) = to_eigen(inertial_to_body(a.x(), a.y(), a.z(), unit));
  }
  return e;
}

/// Attitude used by the steady-start guess: roll pinned, pitch = yaw = 0 (model.md section 5).
Eigen::Vector3d guess_attitude(const VehicleParams& p) { return {p.steady_roll, 0.0, 0.0}; }

}  // namespace

void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  nodes.assign(n, 0.0);
  weights.assign(n, 0.0);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      // Legendre recurrence for P_n(z) and its derivative.
      double p1 = 1.0, p2 = 0.0;
      for (int j = 0; j < n; ++j) {
        const double p3 = p2;
        p2 = p1;
        p1 = ((2.0 * j + 1.0) * z * p2 - j * p3) / (j + 1.0);
      }
      dp = n * (z * p1 - p2) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-15) break;
    }
    nodes[i] = -z;
    nodes[n - 1 - i] = z;
    weights[i] = weights[n - 1 - i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

VehicleParams VehicleParams::defaults(double length, double diameter, const Environment& env) {
  // model.md 10.7: a neutrally buoyant uniform solid circular cylinder.
  const double rho = env.water_density, g = env.gravity;
  const double a = 0.25 * kPi * diameter * diameter;  // section area pi (D/2)^2
  const double vol = a * length;
  const double rad2 = 0.25 * diameter * diameter;
  VehicleParams p;
  p.length = length;
  p.diameter = diameter;
  p.water_density = rho;
  p.gravity = g;
  p.mass = rho * vol;
  p.weight = p.mass * g;
  p.buoyancy = rho * g * vol;
  p.inertia = {0.5 * p.mass * rad2, p.mass * (3.0 * rad2 + length * length) / 12.0,
               p.mass * (3.0 * rad2 + length * length) / 12.0};
  const double strip = rho * a * length;  // slender-body added mass
  p.added_mass = {-0.0386 * rho * vol,
                  -strip,
                  -strip,
                  0.0,
                  -strip * length * length / 12.0,
                  -strip * length * length / 12.0};
  p.x_uu = 0.5 * rho * 0.85 * a;  // CDx = 0.85 on pi D^2/4
  p.crossflow_cd = 1.2;
  p.tow_point = {-0.5 * length, 0.0, 0.0};
  return p;
}

Eigen::Matrix<double, 6, 6> vehicle_mass_matrix(const VehicleParams& p) {
  const double m = p.mass;
  const double xg = p.centre_of_gravity.x(), yg = p.centre_of_gravity.y(), zg = p.centre_of_gravity.z();
  const double ixy = p.products.x(), iyz = p.products.y(), ixz = p.products.z();
  const auto& am = p.added_mass;
  Eigen::Matrix<double, 6, 6> mt;
  mt << m - am[0], 0, 0, 0, m * zg, -m * yg, 0, m - am[1], 0, -m * zg, 0, m * xg, 0, 0, m - am[2], m * yg,
      -m * xg, 0, 0, -m * zg, m * yg, p.inertia.x() - am[3], -ixy, -ixz, m * zg, 0, -m * xg, -ixy,
      p.inertia.y() - am[4], -iyz, -m * yg, m * xg, 0, -ixz, -iyz, p.inertia.z() - am[5];
  return mt;
}

Vehicle6Dof::Vehicle6Dof(std::string id, std::string where, const VehicleParams& params)
    : NodeElement(std::move(id), std::move(where)),
      params_(params),
      constant_control_{params.control_forces} {
  const VehicleParams& p = params_;
  mass_ = vehicle_mass_matrix(p);
  gauss_legendre(std::max(1, p.quadrature_points), quad_x_, quad_w_);
  for (std::size_t k = 0; k < quad_x_.size(); ++k) {
    quad_x_[k] *= 0.5 * p.length;
    quad_w_[k] *= 0.5 * p.length;
  }
  crossflow_coef_ = 0.5 * p.water_density * p.crossflow_cd * p.diameter;
  if (p.tow_points.empty()) {
    tow_points_ = {p.tow_point};
  } else {
    for (const TowPoint& t : p.tow_points) {
      tow_points_.push_back(t.position);
      tow_point_ids_.push_back(t.id);
    }
  }
  angles_ = guess_attitude(p);
}

void Vehicle6Dof::declare(BlockRegistry& blocks) {
  state_ = blocks.add_unknowns(*this, "state",
                               {"u [m/s]", "v [m/s]", "w [m/s]", "p [rad/s]", "q [rad/s]", "r [rad/s]",
                                "roll [rad]", "pitch [rad]", "yaw [rad]"},
                               std::vector<double>(kVehicleUnknowns, 1.0));
  coupling_.clear();
  old_body_ = OldForces{};
  old_tow_.assign(ports().size(), OldForces{});
  std::vector<UnknownBlock> dyn_reads{state_};
  check_attachments();
  for (std::size_t i = 0; i < ports().size(); ++i) {
    const CablePort& port = ports()[i];
    const std::vector<UnknownBlock> reads = port.condition_reads({state_, port.node});
    // Named after the tow point, so the block of a bridle leg does not depend on the order
    // the builder bound the cables in.
    const std::string name = tow_point_ids_.empty() ? std::string("tow point coupling")
                                                    : "tow point coupling " + tow_point_ids_[port.attachment];
    coupling_.push_back(blocks.add_equations(
        *this, name, {"body x velocity", "body y velocity", "body z velocity"}, {1.0, 1.0, 1.0}, reads));
    if (std::find(dyn_reads.begin(), dyn_reads.end(), port.node) == dyn_reads.end())
      dyn_reads.push_back(port.node);
  }
  dynamics_ = blocks.add_equations(*this, "dynamics", {"surge", "sway", "heave", "roll", "pitch", "yaw"},
                                   std::vector<double>(6, kForceScale), dyn_reads);
  kinematics_ = blocks.add_equations(*this, "kinematics", {"roll rate", "pitch rate", "yaw rate"},
                                     {1.0, 1.0, 1.0}, {state_});
}

void Vehicle6Dof::check_attachments() const {
  // The builder binds each cable end to one tow point (CablePort::attachment); a binding
  // outside the list, or two ends on one tow point, is a builder bug, not an input error.
  std::vector<bool> taken(tow_points_.size(), false);
  for (const CablePort& port : ports()) {
    const int a = port.attachment;
    if (a < 0 || a >= static_cast<int>(tow_points_.size()) || taken[a])
      throw std::logic_error("vehicle6dof '" + id() + "' (" + where() + "): cable end bound to tow point " +
                             std::to_string(a) + ", which is not free among its " +
                             std::to_string(tow_points_.size()) + " tow points");
    taken[a] = true;
  }
}

const Eigen::Vector3d& Vehicle6Dof::tow_point(int i) const {
  return tow_points_[i < static_cast<int>(ports().size()) ? ports()[i].attachment : i];
}

void Vehicle6Dof::add_port_offset(const EvalContext& ctx, ResidualSink& sink, EquationBlock eq, int from,
                                  int to, double sign) const {
  // sign [E]^T (r_T(to) - r_T(from)) at the current attitude: the inertial chord of the
  // passage through the body in a closure (docs/model.md M9).
  const Eigen::Vector3d d = sign * (tow_point(to) - tow_point(from));
  add_autodiff<kVehicleUnknowns>(ctx, sink, eq, {state_}, [&](const auto* x, auto* r) {
    using S = std::decay_t<decltype(x[0])>;
    const V3<S> offset = body_to_inertial(x[kRoll], x[kPitch], x[kYaw], make_v3<S>(d));
    for (int k = 0; k < 3; ++k) r[k] = offset[k];
  });
}

void Vehicle6Dof::evaluate(const EvalContext& ctx, ResidualSink& sink) const {
  evaluate_dynamics(ctx, sink);
  for (int i = 0; i < static_cast<int>(ports().size()); ++i) evaluate_port(ctx, sink, i);
  evaluate_kinematics(ctx, sink);
}

namespace {

constexpr std::array<double, 6> kNoForce{};

}  // namespace

std::array<double, Vehicle6Dof::kOldKey> Vehicle6Dof::old_key(const double* x, const double* y, double t,
                                                              double depth) const {
  std::array<double, kOldKey> key{};
  std::copy(x, x + kVehicleUnknowns, key.begin());
  if (y) std::copy(y, y + kCableUnknowns, key.begin() + kVehicleUnknowns);
  double* rest = key.data() + kVehicleUnknowns + kCableUnknowns;
  rest[0] = t;
  rest[1] = depth;
  std::copy(water_.velocity_old.data(), water_.velocity_old.data() + 3, rest + 2);
  std::copy(water_.acceleration_old.data(), water_.acceleration_old.data() + 3, rest + 5);
  return key;
}

std::optional<double> Vehicle6Dof::steady_depth_hint() const { return first_depth_hint(components_); }

void Vehicle6Dof::add_component(std::unique_ptr<BodyComponent> component) {
  reads_depth_ = reads_depth_ || component->reads_depth();
  components_.push_back(std::move(component));
  old_body_.invalidate();
}

void Vehicle6Dof::evaluate_dynamics(const EvalContext& ctx, ResidualSink& sink) const {
  // M_tot (nu_new - nu_old) inv_dt - [w_new Phi(new) + w_old Phi(old)] = 0 (model.md M24,
  // section 1); this call holds everything but the tow wrench, added per port below.
  // Every term reads the velocity through the water, (u, v, w) - [E] U_c (model.md M35): the
  // still-water equations of the relative motion, so a uniform current is a change of frame.
  // The components see their level's depth (body_component.hpp): the old level's is where the
  // body was placed (or, steady, the assumed depth); the new level's is level_depth.
  const TimeLevels& tl = ctx.time;
  const double* x_abs_old = ctx.state.old(state_);
  double old[kVehicleUnknowns];
  through_water(x_abs_old, water_.velocity_old, old);
  const bool has_components = !components_.empty();
  const double depth_old = tl.steady() ? steady_depth() : position_.z();
  const std::array<double, 6>& phi_old =
      tl.w_old != 0.0
          ? old_body_.get(old_key(x_abs_old, nullptr, tl.t_old, depth_old).data(),
                          [&](std::array<double, 6>& f) {
                            const double rate = has_components ? depth_rate(x_abs_old) : 0.0;
                            body_forces(BodyLevel<double>{x_abs_old, old, depth_old, rate, tl.t_old, false,
                                                          x_abs_old, depth_old, &tl},
                                        f.data());
                            double push[6];
                            water_push(x_abs_old, water_.acceleration_old, push);
                            for (int i = 0; i < 6; ++i) f[i] += push[i];
                          })
          : kNoForce;
  add_autodiff<kVehicleUnknowns>(ctx, sink, dynamics_, {state_}, [&](const auto* x_abs, auto* r) {
    using S = std::decay_t<decltype(x_abs[0])>;
    S x[kVehicleUnknowns];
    through_water(x_abs, water_.velocity_new, x);
    S phi[6];
    // Depth and its rate cost trigonometry in Dual<9>: only a body with components pays.
    const S depth = has_components ? level_depth(x_abs, x_abs_old, tl) : S(0.0);
    const S rate = has_components ? depth_rate(x_abs) : S(0.0);
    body_forces(BodyLevel<S>{x_abs, x, depth, rate, tl.t_new, true, x_abs_old, depth_old, &tl}, phi);
    if (!tl.steady()) {
      S push[6];
      water_push(x_abs, water_.acceleration_new, push);
      for (int i = 0; i < 6; ++i) phi[i] += push[i];
    }
    // The change of the velocity through the water: in a Runge-Kutta stage along the unknowns'
    // change (model.md M47), else the difference of the two levels.
    S change[kVehicleUnknowns];
    if (tl.stage) {
      S d[kVehicleUnknowns];
      for (int j = 0; j < kVehicleUnknowns; ++j) d[j] = x_abs[j] - x_abs_old[j];
      stage_change_through_water(x_abs, d, water_.velocity_new, water_.velocity_old, change);
    } else {
      for (int j = 0; j < kVehicleUnknowns; ++j) change[j] = x[j] - old[j];
    }
    for (int i = 0; i < 6; ++i) {
      S acc(0.0);
      if (tl.inv_dt != 0.0) {
        for (int j = 0; j < 6; ++j) acc += mass_(i, j) * change[j];
        acc *= tl.inv_dt;
      }
      r[i] = acc - (tl.w_new * phi[i] + tl.w_old * phi_old[i]);
    }
    // Steady: the roll of an axisymmetric vehicle towed on its axis is undetermined, its
    // roll-moment row identically zero (model.md 10.5), so that row pins the roll instead
    // (scaled so that the row's 1000 N m reads as 1 rad). The kinematic roll row stays: in a
    // steady state it is what sets p (to zero).
    if (tl.steady()) r[3] = kForceScale * (x[kRoll] - params_.steady_roll);
  });
}

void Vehicle6Dof::evaluate_port(const EvalContext& ctx, ResidualSink& sink, int i) const {
  const TimeLevels& tl = ctx.time;
  const CablePort& port = ports()[i];
  constexpr int kWidth = int(kVehicleUnknowns) + int(kCableUnknowns);

  // Tow force and moment, time-averaged like the rest of Phi (model.md M29, section 1).
  const double* x_old = ctx.state.old(state_);
  const double* y_old = ctx.state.old(port.node);
  const std::array<double, 6>& tow_old =
      tl.w_old != 0.0
          ? old_tow_[i].get(old_key(x_old, y_old, 0.0, 0.0).data(),
                            [&](std::array<double, 6>& f) { tow_wrench(i, x_old, y_old, f.data()); })
          : kNoForce;
  add_autodiff<kWidth>(ctx, sink, dynamics_, {state_, port.node}, [&](const auto* x, auto* r) {
    using S = std::decay_t<decltype(x[0])>;
    S f[6];
    tow_wrench(i, x, x + kVehicleUnknowns, f);
    for (int k = 0; k < 6; ++k) r[k] = -(tl.w_new * f[k] + tl.w_old * tow_old[k]);
  });

  // Kinematic coupling at the new level (model.md M8), or the steady closure.
  if (tl.steady() && port.closure) {
    port.closure->evaluate(ctx, sink, coupling_[i]);
    return;
  }
  const Eigen::Vector3d& rt = tow_point(i);
  const bool closes_loop = port.closure != nullptr;
  add_autodiff<kWidth>(ctx, sink, coupling_[i], {state_, port.node}, [&](const auto* x, auto* r) {
    using S = std::decay_t<decltype(x[0])>;
    const V3<S> vb{x[kU], x[kV], x[kW]}, om{x[kP], x[kQ], x[kR]};
    const V3<double> rtv{rt.x(), rt.y(), rt.z()};
    const V3<S> vp = port_velocity(port, x + kVehicleUnknowns);
    // A loop's closing end is matched in the inertial frame, the frame of its drift
    // correction (M37) added below; elsewhere in the body frame, as the vehicle's equations are.
    const V3<S> res = closes_loop ? vp - body_to_inertial(x[kRoll], x[kPitch], x[kYaw], vb + cross(om, rtv))
                                  : vb + cross(om, rtv) - inertial_to_body(x[kRoll], x[kPitch], x[kYaw], vp);
    for (int k = 0; k < 3; ++k) r[k] = res[k];
  });
  if (closes_loop) port.closure->evaluate(ctx, sink, coupling_[i], closure_drift_gain(tl));
}

void Vehicle6Dof::evaluate_kinematics(const EvalContext& ctx, ResidualSink& sink) const {
  // (Theta_new - Theta_old) inv_dt - [w_new K(new) + w_old K(old)] = 0 (model.md M28, section 1),
  // in every mode (the steady roll pin is in the dynamics block).
  const TimeLevels& tl = ctx.time;
  const double* old = ctx.state.old(state_);
  double k_old[3] = {0, 0, 0};
  if (tl.w_old != 0.0) euler_rates(old, k_old);
  add_autodiff<kVehicleUnknowns>(ctx, sink, kinematics_, {state_}, [&](const auto* x, auto* r) {
    using S = std::decay_t<decltype(x[0])>;
    S k[3];
    euler_rates(x, k);
    for (int i = 0; i < 3; ++i) {
      const S rate = tl.inv_dt != 0.0 ? (x[kRoll + i] - old[kRoll + i]) * tl.inv_dt : S(0.0);
      r[i] = rate - (tl.w_new * k[i] + tl.w_old * k_old[i]);
    }
  });
}

void Vehicle6Dof::accept(const EvalContext& ctx) {
  const double* x = ctx.state.cur(state_);
  if (!ctx.time.steady() && !ports().empty()) {
    // Integrate the tow point, whose velocity is the cable end's (coupling M8), with the
    // scheme's weights (docs/model.md section 4), and place the centre from it with the new
    // attitude: the track then stays on the cables to solver tolerance. Integrating the
    // centre's velocity instead would leave the O(dt^2) error of d([E]^T r_T)/dt.
    const CablePort& p = ports().front();
    const Eigen::Vector3d tow_new = to_eigen(port_velocity(p, ctx.state.cur(p.node)));
    const Eigen::Vector3d tow_old = to_eigen(port_velocity(p, ctx.state.old(p.node)));
    const Eigen::Vector3d tow =
        port_position(0) + ctx.time.dt() * (ctx.time.w_new * tow_new + ctx.time.w_old * tow_old);
    angles_ = {x[kRoll], x[kPitch], x[kYaw]};
    place(0, tow);
    return;
  }
  angles_ = {x[kRoll], x[kPitch], x[kYaw]};
}

void Vehicle6Dof::save_state(std::vector<double>& out) const {
  NodeElement::save_state(out);
  out.insert(out.end(), angles_.data(), angles_.data() + 3);
}

void Vehicle6Dof::save_stage_state(std::vector<double>& out) const {
  const Eigen::Vector3d tow = port_position(0);
  out.insert(out.end(), tow.data(), tow.data() + 3);
  out.insert(out.end(), angles_.data(), angles_.data() + 3);
}

void Vehicle6Dof::load_stage_state(const double*& in) {
  angles_ = Eigen::Vector3d(in[3], in[4], in[5]);
  place(0, Eigen::Vector3d(in[0], in[1], in[2]));
  in += 6;
}

void Vehicle6Dof::load_state(const double*& in) {
  NodeElement::load_state(in);
  angles_ = Eigen::Vector3d(in[0], in[1], in[2]);
  in += 3;
}

Eigen::Vector3d Vehicle6Dof::velocity(const StateView& state) const {
  const double* x = state.cur(state_);
  return to_eigen(body_to_inertial(x[kRoll], x[kPitch], x[kYaw], V3<double>{x[kU], x[kV], x[kW]}));
}

Eigen::Vector3d Vehicle6Dof::steady_external_force(const Eigen::Vector3d& U) const {
  const Eigen::Vector3d a = guess_attitude(params_);
  const Eigen::Matrix3d e = rotation_e(a);
  const Eigen::Vector3d vb = e * U;
  const double x[kVehicleUnknowns] = {vb.x(), vb.y(), vb.z(), 0, 0, 0, a.x(), a.y(), a.z()};
  double f[6];
  body_forces(x, 0.0, f);  // the components as in a steady solve, at the depth the body assumes
  return e.transpose() * Eigen::Vector3d(f[0], f[1], f[2]);
}

void Vehicle6Dof::guess(const Eigen::Vector3d& U, double* x, const std::vector<int>& offsets) const {
  const Eigen::Vector3d a = guess_attitude(params_);
  const Eigen::Vector3d vb = rotation_e(a) * U;
  double* s = x + offsets[state_.id];
  const double values[kVehicleUnknowns] = {vb.x(), vb.y(), vb.z(), 0, 0, 0, a.x(), a.y(), a.z()};
  std::copy(values, values + kVehicleUnknowns, s);
}

Eigen::Vector3d Vehicle6Dof::port_position(int i) const {
  return position_ + rotation_e(angles_).transpose() * tow_point(i);
}

void Vehicle6Dof::place(int i, const Eigen::Vector3d& p) {
  position_ = p - rotation_e(angles_).transpose() * tow_point(i);
}

std::vector<std::string> Vehicle6Dof::extra_columns() const {
  return {"u [m/s]",   "v [m/s]",    "w [m/s]",     "p [deg/s]", "q [deg/s]",
          "r [deg/s]", "roll [deg]", "pitch [deg]", "yaw [deg]"};
}

void Vehicle6Dof::extra_values(const StateView& state, std::vector<double>& out) const {
  const double* x = state.cur(state_);
  for (int i = 0; i < kVehicleUnknowns; ++i) out.push_back(i < kP ? x[i] : x[i] / kDeg);
}

// ---------------------------------------------------------------------------------------
// JSON (elements/vehicle6dof/README.md).

namespace {

/// Six numbers, or the default when absent.
std::array<double, 6> six_numbers(Params& p, const std::string& key, const std::array<double, 6>& def) {
  if (!p.has(key)) {
    p.accept(key);
    return def;
  }
  const std::vector<double> v = p.numbers(key);
  if (v.empty()) return def;  // problem already recorded
  if (v.size() != 6) {
    p.diagnostics().add(p.pointer(key),
                        "expected 6 numbers [X, Y, Z, K, M, N], got " + std::to_string(v.size()));
    return def;
  }
  std::array<double, 6> out;
  std::copy(v.begin(), v.end(), out.begin());
  return out;
}

void parse_added_mass(Params& p, VehicleParams& vp) {
  static const char* kNames[6] = {"X_udot", "Y_vdot", "Z_wdot", "K_pdot", "M_qdot", "N_rdot"};
  Params am = p.sub("added_mass");
  for (int i = 0; i < 6; ++i) {
    // Read unchecked, then checked here: the message says why the sign (the table's maximum 0
    // is the schema's).
    const double v = am.number(kNames[i], vp.added_mass[i]);
    if (v > 0.0) {
      am.diagnostics().add(am.pointer(kNames[i]),
                           "expected a number <= 0 (added-mass derivatives are negative, e.g. "
                           "X_udot = -0.0386 rho Vol)");
    } else {
      vp.added_mass[i] = v;
    }
  }
  am.finish();
}

/// `tow_points`: a non-empty list of {"id", "position"} with unique, non-empty ids; or the
/// single anonymous `tow_point` (not both).
void parse_tow_points(Params& p, VehicleParams& vp) {
  if (p.has("tow_point") && p.has("tow_points"))
    p.diagnostics().add(p.pointer("tow_points"), "give either tow_point or tow_points, not both");
  vp.tow_point = p.get<Eigen::Vector3d>("tow_point", vp.tow_point);
  const Json* list = p.raw("tow_points");
  if (!list) return;
  if (!list->is_array() || list->empty()) {
    p.diagnostics().add(p.pointer("tow_points"),
                        "expected a non-empty array of tow points {\"id\": ..., \"position\": [x, y, z]}");
    return;
  }
  for (std::size_t k = 0; k < list->size(); ++k) {
    Params entry((*list)[k], p.pointer("tow_points") + "/" + std::to_string(k), p.diagnostics(),
                 p.declared()->find("tow_points")->item->table.get());
    if (!(*list)[k].is_object()) continue;  // reported by Params
    TowPoint t;
    t.id = entry.get<std::string>("id");
    if (entry.has("id") && t.id.empty())
      entry.diagnostics().add(entry.pointer("id"), "expected a non-empty string");
    for (const TowPoint& other : vp.tow_points)
      if (!t.id.empty() && other.id == t.id)
        entry.diagnostics().add(entry.pointer("id"), "tow point id \"" + t.id + "\" given twice");
    t.position = entry.get<Eigen::Vector3d>("position");
    entry.finish();
    vp.tow_points.push_back(t);
  }
}

void check_positive_definite(Params& p, const std::string& what, const Eigen::MatrixXd& m,
                             const std::string& key) {
  Eigen::LLT<Eigen::MatrixXd> llt(m);
  if (llt.info() != Eigen::Success) p.diagnostics().add(p.pointer(key), what + " is not positive definite");
}

}  // namespace

VehicleParams parse_vehicle_params(Params& p, const Environment& env) {
  static const std::shared_ptr<const KeyTable> plain = vehicle_keys("vehicle6dof", "");
  if (!p.declared()) p.declare(plain.get());
  const double length = p.get<double>("length");
  const double diameter = p.get<double>("diameter");
  VehicleParams vp = VehicleParams::defaults(length, diameter, env);
  vp.mass = p.get<double>("mass", vp.mass);
  vp.weight = p.get<double>("weight", vp.mass * env.gravity);
  vp.buoyancy = p.get<double>("buoyancy", vp.buoyancy);
  vp.centre_of_gravity = p.get<Eigen::Vector3d>("centre_of_gravity");
  vp.centre_of_buoyancy = p.get<Eigen::Vector3d>("centre_of_buoyancy");
  if (p.has("mass") && !p.has("inertia")) {
    // Keep the solid-cylinder radii of gyration for a user-given mass.
    vp.inertia *= vp.mass / VehicleParams::defaults(length, diameter, env).mass;
  }
  const Eigen::Vector3d inertia = p.get<Eigen::Vector3d>("inertia", vp.inertia);
  if (inertia.minCoeff() > 0.0)
    vp.inertia = inertia;
  else
    p.diagnostics().add(p.pointer("inertia"), "expected 3 numbers > 0 [Ix, Iy, Iz] in kg m^2");
  vp.products = p.get<Eigen::Vector3d>("products_of_inertia");
  parse_added_mass(p, vp);
  if (p.has("X_uu") && p.has("axial_drag_coefficient"))
    p.diagnostics().add(p.pointer("X_uu"), "give either X_uu or axial_drag_coefficient, not both");
  if (p.has("X_uu")) {
    vp.x_uu = p.get<double>("X_uu");
    p.accept("axial_drag_coefficient");
  } else {
    const double cdx = p.get<double>("axial_drag_coefficient");
    vp.x_uu = 0.5 * env.water_density * cdx * 0.25 * kPi * diameter * diameter;
  }
  vp.crossflow_cd = p.get<double>("crossflow_drag_coefficient");
  parse_tow_points(p, vp);
  vp.quadrature_points = static_cast<int>(p.get<long>("quadrature_points"));
  vp.munk_terms = p.get<bool>("munk_terms");
  const std::string form = p.get<std::string>("added_mass_form");
  vp.added_mass_form = form == "inertial" ? AddedMassForm::kInertial : AddedMassForm::kPotential;
  if (vp.munk_terms && vp.added_mass_form == AddedMassForm::kInertial)
    p.diagnostics().add(p.pointer("munk_terms"),
                        "munk_terms adds the potential-flow added-mass terms; with added_mass_form "
                        "\"inertial\" the added mass already carries its own velocity terms (use one)");
  vp.control_forces = six_numbers(p, "control_forces", vp.control_forces);
  vp.steady_roll = p.get<double>("steady_roll") * kDeg;
  if (std::abs(vp.steady_roll) >= 0.5 * kPi)
    p.diagnostics().add(p.pointer("steady_roll"), "expected an angle in (-90, 90) degrees");

  // The rigid inertia tensor about the origin and the total mass matrix must be
  // positive definite, or the dynamics rows cannot be solved for the accelerations.
  Eigen::Matrix3d tensor;
  tensor << vp.inertia.x(), -vp.products.x(), -vp.products.z(), -vp.products.x(), vp.inertia.y(),
      -vp.products.y(), -vp.products.z(), -vp.products.y(), vp.inertia.z();
  check_positive_definite(p, "the inertia tensor [Ix -Ixy -Ixz; -Ixy Iy -Iyz; -Ixz -Iyz Iz]", tensor,
                          "products_of_inertia");
  check_positive_definite(p,
                          "the mass matrix (rigid body + added mass, with the centre of gravity "
                          "offset)",
                          vehicle_mass_matrix(vp), "centre_of_gravity");
  return vp;
}

}  // namespace cablenet
