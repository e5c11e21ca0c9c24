#include "elements/cable/cable.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "core/autodiff.hpp"
#include "core/frames.hpp"
#include "core/old_level_cache.hpp"

namespace cablenet {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Per-cable constants of the residual kernels (plain doubles, model.md section 2.1, M13, M14).
struct Coefficients {
  double m = 0.0;      ///< mass per length [kg/m]
  double m1 = 0.0;     ///< m + rho A [kg/m]
  double e = 0.0;      ///< 1/EA [1/N]
  double w = 0.0;      ///< submerged weight per length [N/m]
  double m_net = 0.0;  ///< m - rho A [kg/m]: the mass the water's acceleration leaves over (M45)
  double ct = 0.0;     ///< 1/2 rho pi d Ct [kg/m^2]
  double cn = 0.0;     ///< 1/2 rho d Cn [kg/m^2]
  V3<double> k_c;      ///< inertial down (+k) in the angle frame: [C]^T (0,0,1)
  bool paper_tdot = false;
  bool normal_acc = false;
  bool still = true;  ///< no current, no waves: the velocity through the water is (vt, vn, vb) itself
};

using NodeWater = CableNodeWater;

/// What the segment rows need from one node's unknowns y (model.md M14).
template <class S>
struct NodeTerms {
  CableFrame<S> f;  ///< t, n, b in the angle frame
  V3<S> v;          ///< velocity [D](vt, vn, vb), angle frame [m/s]
  V3<S> g;          ///< (1 + eT) t, angle frame (geometry, model.md M13)
  S q[3];           ///< rows 1, 5, 6 of Q (tangential, binormal, normal) [N/m]
  S vr[3];          ///< velocity relative to the water in (t, n, b) (model.md M34) [m/s]
};

/// `water`: the water at the node at this level, in the angle frame (model.md M34, M36, M44).
template <class S>
NodeTerms<S> node_terms(const Coefficients& c, const S* y, const NodeWater& water) {
  using std::sqrt;
  NodeTerms<S> out;
  out.f = cable_frame(y[kTheta], y[kPhi]);
  out.v = from_local(out.f, y[kVt], y[kVn], y[kVb]);
  // The velocity through the water, (vt, vn, vb) - [D]^T [C]^T U_c (model.md M34): drag and
  // the inertia rows both read it, so a uniform current is exactly a change of frame.
  if (c.still) {
    for (int i = 0; i < 3; ++i) out.vr[i] = y[kVt + i];
  } else {
    out.vr[0] = y[kVt] - dot(out.f.t, water.velocity);
    out.vr[1] = y[kVn] - dot(out.f.n, water.velocity);
    out.vr[2] = y[kVb] - dot(out.f.b, water.velocity);
  }
  const S stretch = 1.0 + c.e * y[kTension];
  out.g = stretch * out.f.t;
  // Drag of model.md M3 with the zero-safe functions of model.md M16; the weight's
  // local components use k_c so that a rotated angle frame is handled (model.md M11). In
  // waves the inertia rows read the relative velocity, so they carry m dU/dt where the
  // pressure field pushes rho A dU/dt: `load` = -w k_c + (m - rho A) dU/dt, minus the force
  // per length, is the submerged weight in the effective gravity g k - dU/dt (model.md M45).
  const V3<double> load = c.still ? (-c.w) * c.k_c : (-c.w) * c.k_c + c.m_net * water.acceleration;
  const S sq = sqrt(stretch);
  const S un = hypot_safe(out.vr[1], out.vr[2]);
  out.q[0] = dot(out.f.t, load) + c.ct * signed_square(out.vr[0]) * sq;
  out.q[1] = dot(out.f.b, load) + c.cn * out.vr[2] * un * sq;
  out.q[2] = dot(out.f.n, load) + c.cn * out.vr[1] * un * sq;
  return out;
}

/// Rows 1, 5, 6 of N(y) applied to dy (model.md M14, with the two flags), with the velocity
/// through the water vr (model.md M34) in place of (vt, vn, vb); dy's velocity entries are
/// differences of vr. `f` is the node's frame (its n_z = cos phi and t_z = sin phi, model.md M11).
template <class A, class S>
void n_apply(const Coefficients& c, const A* y, const A* vr, const CableFrame<A>& f, const S* dy, S* out) {
  const A cp = f.n.z, sp = f.t.z;
  const A vt = vr[0], vn = vr[1], vb = vr[2];
  // Momentum form (default): d/dt(m V + rho A V_N); the normal-acceleration form puts
  // the added mass on the normal acceleration only (model.md M14), changing 4 entries.
  const double a_tan = c.normal_acc ? c.m : c.m1;
  const A n15 = a_tan * vb * cp;
  const A n16 = -(a_tan * vn);
  const A n55 = c.normal_acc ? c.m1 * (vn * sp - vt * cp) : c.m1 * vn * sp - c.m * vt * cp;
  const A n66 = (c.normal_acc ? c.m1 : c.m) * vt;
  out[0] = c.m * dy[kVt] + n15 * dy[kTheta] + n16 * dy[kPhi];
  out[1] = c.m1 * dy[kVb] + n55 * dy[kTheta];
  out[2] = c.m1 * dy[kVn] - c.m1 * vb * sp * dy[kTheta] + n66 * dy[kPhi];
  if (c.paper_tdot) {
    // Paper's T-dot column (model.md M14 / section 12.1): -e (m vt, m1 vb, m1 vn) / (1 + eT).
    const A k = -c.e / (1.0 + c.e * y[kTension]);
    out[0] += k * c.m * vt * dy[kTension];
    out[1] += k * c.m1 * vb * dy[kTension];
    out[2] += k * c.m1 * vn * dy[kTension];
  }
}

/// What one node contributes to the rows of its two adjacent segments (model.md M14, M2
/// and 3.1): everything that depends on that node's unknowns alone, so that it is
/// computed once per node (and differentiated in Dual<6>) instead of once per segment end.
template <class S>
struct NodeContribution {
  S tension, theta, phi;
  S tension_nz;  ///< T n_z: the binormal row's coefficient of the theta difference
  V3<S> q;       ///< rows 1, 5, 6 of Q (tangential, binormal, normal) [N/m]
  V3<S> v;       ///< velocity in the angle frame [m/s]
  V3<S> dg;      ///< (1+eT) t at the new level minus the old level (inertial compatibility)
  V3<S> nd;      ///< Nbar (Y_new - Y_old), Nbar = w_new N(Y_new) + w_old N(Y_old)
};

/// The old-level values a node contributes (doubles; no derivatives), by reference to the
/// per-step cache (Cable::OldCache) instead of a copy: the evaluation loop passes them on.
struct OldNode {
  const NodeTerms<double>* terms = nullptr;
  const double* y = nullptr;
};

}  // namespace

/// A node's old-level terms (frame, drag, weight), keyed on its six old unknowns.
/// The key also holds the water's velocity and acceleration at the node's old level, which a
/// sheared current or the waves change from step to step (model.md M36, M44).
struct Cable::OldCache : OldLevelCache<kCableUnknowns + 6, NodeTerms<double>> {};

namespace {

/// Fills `out` (every field: the slot is reused from node to node).
template <class S>
void node_contribution(const Coefficients& c, const TimeLevels& tl, const S* y, const NodeWater& water,
                       const OldNode& old, NodeContribution<S>& out) {
  const NodeTerms<S> t = node_terms(c, y, water);
  out.tension = y[kTension];
  out.theta = y[kTheta];
  out.phi = y[kPhi];
  out.tension_nz = y[kTension] * t.f.n.z;
  out.q = {t.q[0], t.q[1], t.q[2]};
  out.v = t.v;
  if (tl.inv_dt != 0.0) {
    S d[kCableUnknowns];
    for (int i = 0; i < kCableUnknowns; ++i) d[i] = y[i] - old.y[i];
    // The velocity differences through the water, each level in its own frame (model.md M34).
    if (!tl.stage || c.still) {
      if (!c.still)
        for (int i = 0; i < 3; ++i) d[kVt + i] = t.vr[i] - old.terms->vr[i];
    } else {
      // A Runge-Kutta stage: the change of vr = v - [D]^T U along the unknowns' change, the
      // water's own change being dt dU/dt (model.md M47); frame derivatives as for g below.
      const S ut = dot(t.f.t, water.velocity), un = dot(t.f.n, water.velocity),
              ub = dot(t.f.b, water.velocity);
      const V3<double> du = tl.dt() * water.acceleration;
      const S cp = t.f.n.z, sp = t.f.t.z;
      d[kVt] = d[kVt] - ((-(cp * ub)) * d[kTheta] + un * d[kPhi]) - dot(t.f.t, du);
      d[kVn] = d[kVn] - ((sp * ub) * d[kTheta] - ut * d[kPhi]) - dot(t.f.n, du);
      d[kVb] = d[kVb] - (cp * ut - sp * un) * d[kTheta] - dot(t.f.b, du);
    }
    S n_new[3];
    n_apply(c, y, t.vr, t.f, d, n_new);
    out.nd = {tl.w_new * n_new[0], tl.w_new * n_new[1], tl.w_new * n_new[2]};
    if (tl.w_old != 0.0) {
      S n_old[3];
      n_apply(c, old.y, old.terms->vr, old.terms->f, d, n_old);
      out.nd = out.nd + V3<S>{tl.w_old * n_old[0], tl.w_old * n_old[1], tl.w_old * n_old[2]};
    }
    if (tl.stage) {
      // A Runge-Kutta stage takes the change of g = (1 + eT) t along the unknowns' change, not
      // the difference of its values (model.md M47): t_theta = -cos(phi) b, t_phi = n.
      const S stretch = 1.0 + c.e * y[kTension];
      out.dg = (c.e * d[kTension]) * t.f.t + (-(stretch * t.f.n.z * d[kTheta])) * t.f.b +
               (stretch * d[kPhi]) * t.f.n;
    } else {
      out.dg = t.g - old.terms->g;
    }
  } else {
    out.nd = {S(0.0), S(0.0), S(0.0)};
    out.dg = out.nd;
  }
}

/// Steady-state part of one time level of the momentum rows: Mbar dY - dS Qbar
/// (rows 1, 5, 6 of model.md M14; Mbar, Qbar averaged over the two nodes).
template <class S>
V3<S> momentum_level(const NodeContribution<S>& a, const NodeContribution<S>& b, double ds) {
  const double h = 0.5 * ds;
  return {(b.tension - a.tension) - h * (a.q.x + b.q.x),
          -0.5 * (a.tension_nz + b.tension_nz) * (b.theta - a.theta) - h * (a.q.y + b.q.y),
          0.5 * (a.tension + b.tension) * (b.phi - a.phi) - h * (a.q.z + b.q.z)};
}

NodeContribution<double> old_contribution(const OldNode& o) {
  NodeContribution<double> out;
  out.tension = o.y[kTension];
  out.theta = o.y[kTheta];
  out.phi = o.y[kPhi];
  out.tension_nz = o.y[kTension] * o.terms->f.n.z;
  out.q = {o.terms->q[0], o.terms->q[1], o.terms->q[2]};
  out.v = o.terms->v;
  return out;
}

/// Residual of one segment (model.md M2 and M4) from its end nodes' contributions, rows
/// in the order declared: tangential momentum, compatibility x, y, z (angle frame),
/// binormal, normal momentum.
template <class S>
void segment_residual(const TimeLevels& tl, double ds, const NodeContribution<S>& a,
                      const NodeContribution<S>& b, const OldNode& ao, const OldNode& bo, S* r) {
  V3<S> mom = tl.w_new * momentum_level(a, b, ds);
  V3<S> comp = tl.w_new * (b.v - a.v);
  if (tl.w_old != 0.0) {
    const NodeContribution<double> oa = old_contribution(ao), ob = old_contribution(bo);
    mom = mom + tl.w_old * momentum_level(oa, ob, ds);
    comp = comp + tl.w_old * (ob.v - oa.v);
  }
  if (tl.inv_dt != 0.0) {
    // - dS/(2 dt) [Nbar_{j+1} (Y_{j+1}^new - Y_{j+1}^old) + Nbar_j (Y_j^new - Y_j^old)], and
    // the inertial-form compatibility: the time difference of (1+eT) t (model.md M4).
    const double k = 0.5 * ds * tl.inv_dt;
    mom = mom - k * (a.nd + b.nd);
    comp = comp - k * (a.dg + b.dg);
  }
  r[0] = mom.x;
  r[1] = comp.x;
  r[2] = comp.y;
  r[3] = comp.z;
  r[4] = mom.y;
  r[5] = mom.z;
}

/// A node contribution is differentiated with respect to its own node (NodeDual); a
/// segment's rows with respect to both of its nodes, node a in slots 0..5, b in 6..11.
using NodeDual = Dual<kCableUnknowns>;
using SegmentDual = Dual<2 * kCableUnknowns>;

NodeContribution<double> values_of(const NodeContribution<NodeDual>& x) {
  auto v3 = [](const V3<NodeDual>& a) { return V3<double>{a.x.v, a.y.v, a.z.v}; };
  return {x.tension.v, x.theta.v, x.phi.v, x.tension_nz.v, v3(x.q), v3(x.v), v3(x.dg), v3(x.nd)};
}

/// segment_residual with derivatives, straight from the two nodes' Dual<6> parts (node a's
/// derivatives into slots 0..5, node b's into 6..11): the values are segment_residual's in
/// double, and since every row is a linear combination of node terms plus the two products
/// of momentum_level, each row's derivative is a few scaled sums of the nodes' own
/// derivatives (no Dual<12> intermediates).
void segment_residual_dual(const TimeLevels& tl, double ds, const NodeContribution<NodeDual>& a,
                           const NodeContribution<NodeDual>& b, const OldNode& ao, const OldNode& bo,
                           SegmentDual* r) {
  double v[kCableUnknowns];
  segment_residual(tl, ds, values_of(a), values_of(b), ao, bo, v);
  const double wn = tl.w_new, h = 0.5 * ds;
  const double k = tl.inv_dt != 0.0 ? 0.5 * ds * tl.inv_dt : 0.0;
  // The two products: -1/2 (Tnz_a + Tnz_b)(theta_b - theta_a) and 1/2 (T_a + T_b)(phi_b - phi_a).
  const double dth = b.theta.v - a.theta.v, snz = a.tension_nz.v + b.tension_nz.v;
  const double dph = b.phi.v - a.phi.v, st = a.tension.v + b.tension.v;
  for (int i = 0; i < kCableUnknowns; ++i) r[i].v = v[i];
  // side = -1 for node a, +1 for node b (the sign of its difference terms).
  auto fill = [&](const NodeContribution<NodeDual>& n, double side, int off) {
    for (int i = 0; i < kCableUnknowns; ++i) {
      const double mx = side * n.tension.d[i] - h * n.q.x.d[i];
      const double my = -0.5 * (dth * n.tension_nz.d[i] + side * snz * n.theta.d[i]) - h * n.q.y.d[i];
      const double mz = 0.5 * (dph * n.tension.d[i] + side * st * n.phi.d[i]) - h * n.q.z.d[i];
      r[0].d[off + i] = wn * mx - k * n.nd.x.d[i];
      r[1].d[off + i] = wn * side * n.v.x.d[i] - k * n.dg.x.d[i];
      r[2].d[off + i] = wn * side * n.v.y.d[i] - k * n.dg.y.d[i];
      r[3].d[off + i] = wn * side * n.v.z.d[i] - k * n.dg.z.d[i];
      r[4].d[off + i] = wn * my - k * n.nd.y.d[i];
      r[5].d[off + i] = wn * mz - k * n.nd.z.d[i];
    }
  };
  fill(a, -1.0, 0);
  fill(b, 1.0, kCableUnknowns);
}

Coefficients make_coefficients(const CableProperties& p, const CableOptions& o, double rho, double w,
                               bool still) {
  Coefficients c;
  const double area = 0.25 * kPi * p.diameter * p.diameter;
  c.m = p.mass_per_length;
  c.m1 = p.mass_per_length + rho * area;
  c.e = 1.0 / p.axial_stiffness;
  c.w = w;
  c.m_net = p.mass_per_length - rho * area;
  c.ct = 0.5 * rho * kPi * p.diameter * p.tangential_drag;
  c.cn = 0.5 * rho * p.diameter * p.normal_drag;
  const Eigen::Matrix3d& C = o.angle_frame;
  c.k_c = {C(2, 0), C(2, 1), C(2, 2)};
  c.paper_tdot = o.paper_tdot_terms;
  c.normal_acc = o.normal_acceleration_added_mass;
  c.still = still;
  return c;
}

}  // namespace

Eigen::Matrix3d angle_frame_from_pole(const Eigen::Vector3d& pole) {
  const double len = pole.norm();
  if (!(len > 0.0) || !std::isfinite(len)) throw std::invalid_argument("angle frame pole must be nonzero");
  const Eigen::Vector3d p = pole / len;
  // Helper axis far from the pole; i for poles near k, so that pole = k gives [C] = I.
  const Eigen::Vector3d a = std::abs(p.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = (a - a.dot(p) * p).normalized();
  const Eigen::Vector3d e2 = p.cross(e1);
  Eigen::Matrix3d C;
  C.col(0) = e1;
  C.col(1) = e2;
  C.col(2) = p;
  return C;
}

Cable::Cable(std::string id, std::string where, CableProperties props, std::vector<double> segment_lengths,
             const Environment& env, CableOptions opts)
    : CableBase(std::move(id), std::move(where)),
      props_(props),
      opts_(opts),
      segment_lengths_(std::move(segment_lengths)),
      rho_(env.water_density),
      g_(env.gravity),
      current_(env.current),
      still_(env.still()) {
  const std::string who = "cable '" + this->id() + "': ";
  if (!(props_.mass_per_length > 0.0) || !(props_.diameter > 0.0) || !(props_.axial_stiffness > 0.0) ||
      !(props_.tangential_drag >= 0.0) || !(props_.normal_drag >= 0.0))
    throw std::invalid_argument(who + "needs m, d, EA > 0 and Ct, Cn >= 0");
  if (segment_lengths_.empty()) throw std::invalid_argument(who + "needs at least one segment");
  for (double ds : segment_lengths_) {
    if (!(ds > 0.0) || !std::isfinite(ds)) throw std::invalid_argument(who + "segment lengths must be > 0");
    length_ += ds;
  }
  const double area = 0.25 * kPi * props_.diameter * props_.diameter;
  w_ = (props_.mass_per_length - rho_ * area) * g_;
}

Cable::~Cable() = default;

double Cable::max_length() const {
  const double strain =
      props_.breaking_load > 0.0 ? props_.breaking_load / props_.axial_stiffness : kDefaultBreakingStrain;
  return length_ * (1.0 + strain);
}

double Cable::tension_scale() const { return std::max(1000.0, std::abs(w_) * length_); }

void Cable::declare(BlockRegistry& blocks) {
  nodes_.clear();
  segment_eqs_.clear();
  const double t_ref = tension_scale();
  for (int j = 0; j <= segments(); ++j)
    nodes_.push_back(
        blocks.add_unknowns(*this, "node " + std::to_string(j),
                            {"T [N]", "vt [m/s]", "vn [m/s]", "vb [m/s]", "theta [rad]", "phi [rad]"},
                            {t_ref, 1.0, 1.0, 1.0, 1.0, 1.0}));
  for (int j = 0; j < segments(); ++j)
    segment_eqs_.push_back(blocks.add_equations(*this, "segment " + std::to_string(j),
                                                {"tangential momentum", "compatibility x", "compatibility y",
                                                 "compatibility z", "binormal momentum", "normal momentum"},
                                                {t_ref, 1.0, 1.0, 1.0, t_ref, t_ref},
                                                {nodes_[j], nodes_[j + 1]}));
  old_cache_.assign(nodes_.size(), OldCache{});
  // Until the solver places the nodes (model.md M36), the water at the surface: exact for a
  // uniform current.
  set_water_velocity(std::vector<Eigen::Vector3d>(nodes_.size(), current_.at_depth(0.0)));
}

void Cable::set_water(const std::vector<WaterLevels>& inertial) {
  water_old_.resize(inertial.size());
  water_new_.resize(inertial.size());
  const Eigen::Matrix3d Ct = opts_.angle_frame.transpose();
  for (std::size_t k = 0; k < inertial.size(); ++k) {
    const WaterLevels& w = inertial[k];
    water_old_[k] = {make_v3<double>(Ct * w.velocity_old), make_v3<double>(Ct * w.acceleration_old)};
    water_new_[k] = {make_v3<double>(Ct * w.velocity_new), make_v3<double>(Ct * w.acceleration_new)};
  }
}

void Cable::set_angle_frame(const Eigen::Matrix3d& frame) {
  const Eigen::Matrix3d old_to_new = frame.transpose() * opts_.angle_frame;
  for (auto* level : {&water_old_, &water_new_})
    for (NodeWater& w : *level)
      w = {make_v3<double>(old_to_new * to_eigen(w.velocity)),
           make_v3<double>(old_to_new * to_eigen(w.acceleration))};
  opts_.angle_frame = frame;
  old_cache_.assign(old_cache_.size(), OldCache{});
}

void Cable::evaluate(const EvalContext& ctx, ResidualSink& sink) const {
  // One pass along the cable with a two-node window: each node's contribution is
  // computed once and shared by the segments on either side of it.
  const Coefficients c = make_coefficients(props_, opts_, rho_, w_, still_);
  const TimeLevels& tl = ctx.time;
  const bool need_old = tl.w_old != 0.0 || tl.inv_dt != 0.0;
  auto old_node = [&](int k) {
    OldNode o;
    if (need_old) {
      o.y = ctx.state.old(nodes_[k]);
      std::array<double, kCableUnknowns + 6> key;
      std::copy(o.y, o.y + kCableUnknowns, key.begin());
      const NodeWater& water = water_old_[k];
      for (int i = 0; i < 3; ++i) {
        key[kCableUnknowns + i] = water.velocity[i];
        key[kCableUnknowns + 3 + i] = water.acceleration[i];
      }
      o.terms = &old_cache_[k].get(key.data(),
                                   [&](NodeTerms<double>& terms) { terms = node_terms(c, o.y, water); });
    }
    return o;
  };
  // Two slots, used alternately for the segment's first and second node, so that a node's
  // contribution is not copied when the window moves on.
  OldNode old[2] = {old_node(0), {}};
  if (!sink.wants_jacobian()) {
    NodeContribution<double> node[2];
    node_contribution(c, tl, ctx.state.cur(nodes_[0]), water_new_[0], old[0], node[0]);
    for (int j = 0; j < segments(); ++j) {
      const int a = j & 1, b = a ^ 1;
      old[b] = old_node(j + 1);
      node_contribution(c, tl, ctx.state.cur(nodes_[j + 1]), water_new_[j + 1], old[b], node[b]);
      double r[kCableUnknowns];
      segment_residual(tl, segment_lengths_[j], node[a], node[b], old[a], old[b], r);
      add_rows(ctx, sink, segment_eqs_[j], r);
    }
    return;
  }
  auto contribution = [&](int k, const OldNode& o, NodeContribution<NodeDual>& out) {
    const double* v = ctx.state.cur(nodes_[k]);
    NodeDual y[kCableUnknowns];
    for (int i = 0; i < kCableUnknowns; ++i) y[i] = NodeDual::variable(v[i], i);
    node_contribution(c, tl, y, water_new_[k], o, out);
  };
  NodeContribution<NodeDual> node[2];
  contribution(0, old[0], node[0]);
  for (int j = 0; j < segments(); ++j) {
    const int a = j & 1, b = a ^ 1;
    old[b] = old_node(j + 1);
    contribution(j + 1, old[b], node[b]);
    SegmentDual r[kCableUnknowns];
    segment_residual_dual(tl, segment_lengths_[j], node[a], node[b], old[a], old[b], r);
    add_dual_rows<2 * kCableUnknowns>(ctx, sink, segment_eqs_[j], {nodes_[j], nodes_[j + 1]}, r);
  }
}

CablePort Cable::port(CableEnd end) const {
  CablePort p;
  p.cable = this;
  p.end = end;
  if (!nodes_.empty()) p.node = end == CableEnd::kStart ? nodes_.front() : nodes_.back();
  p.frame = opts_.angle_frame;
  p.closure = nullptr;
  return p;
}

void Cable::add_chord(const EvalContext& ctx, ResidualSink& sink, EquationBlock eq, double sign) const {
  // sum_j dS_j/2 (G_j + G_{j+1}) = sum_k W_k G_k with trapezoid weights
  // W_k = (dS_{k-1} + dS_k)/2, G = [C] (1 + eT) t inertial (model.md M5).
  const double e = 1.0 / props_.axial_stiffness;
  const Eigen::Matrix3d& C = opts_.angle_frame;
  const int n = segments();
  for (int k = 0; k <= n; ++k) {
    const double wk = 0.5 * ((k > 0 ? segment_lengths_[k - 1] : 0.0) + (k < n ? segment_lengths_[k] : 0.0));
    const double coef = sign * wk;
    add_autodiff<kCableUnknowns>(ctx, sink, eq, {nodes_[k]}, [&](const auto* y, auto* r) {
      using S = std::decay_t<decltype(y[0])>;
      const CableFrame<S> f = cable_frame(y[kTheta], y[kPhi]);
      const V3<S> g = apply(C, (coef * (1.0 + e * y[kTension])) * f.t);
      r[0] = g.x;
      r[1] = g.y;
      r[2] = g.z;
    });
  }
}

void Cable::shape(const StateView& state, const Eigen::Vector3d& start,
                  std::vector<Eigen::Vector3d>& positions, std::vector<double>& tensions) const {
  const double e = 1.0 / props_.axial_stiffness;
  const int n = segments();
  positions.resize(n + 1);
  tensions.resize(n + 1);
  auto stretched_tangent = [&](int k) {
    const double* y = state.cur(nodes_[k]);
    const CableFrame<double> f = cable_frame(y[kTheta], y[kPhi]);
    return Eigen::Vector3d(opts_.angle_frame * to_eigen((1.0 + e * y[kTension]) * f.t));
  };
  Eigen::Vector3d g_prev = stretched_tangent(0);
  positions[0] = start;
  tensions[0] = state.cur(nodes_[0])[kTension];
  for (int k = 1; k <= n; ++k) {
    const Eigen::Vector3d g = stretched_tangent(k);
    positions[k] = positions[k - 1] + 0.5 * segment_lengths_[k - 1] * (g_prev + g);
    tensions[k] = state.cur(nodes_[k])[kTension];
    g_prev = g;
  }
}

}  // namespace cablenet
