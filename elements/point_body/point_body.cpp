#include "elements/point_body/point_body.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "core/autodiff.hpp"

namespace cablenet {

PointBody::PointBody(std::string id, std::string where, std::string type, const PointBodyParams& params,
                     int min_ports, int max_ports)
    : NodeElement(std::move(id), std::move(where)),
      type_(std::move(type)),
      params_(params),
      min_ports_(min_ports),
      max_ports_(max_ports),
      drag_factor_(0.5 * params.water_density * params.drag_area) {}

double PointBody::water_inertia() const {
  return std::max(0.0, params_.mass - params_.weight_in_water / params_.gravity) + params_.added_mass;
}

void PointBody::add_component(std::unique_ptr<PointBodyComponent> component) {
  reads_depth_ = reads_depth_ || component->reads_depth();
  components_.push_back(std::move(component));
}

std::optional<double> PointBody::steady_depth_hint() const { return first_depth_hint(components_); }

Eigen::Vector3d PointBody::steady_external_force(const Eigen::Vector3d& U) const {
  static const TimeLevels kSteady{Mode::kSteady, 0.0, 0.0, 0.0, 1.0, 0.0};
  const V3<double> u{U.x(), U.y(), U.z()};
  return to_eigen(level_force(PointBodyLevel<double>{u, u, steady_depth(), U.z(), 0.0, true, &kSteady}));
}

void PointBody::declare(BlockRegistry& blocks) {
  const auto& ports = this->ports();
  continuity_eqs_.clear();
  std::vector<UnknownBlock> all;
  for (const CablePort& p : ports)
    if (std::find(all.begin(), all.end(), p.node) == all.end()) all.push_back(p.node);
  for (std::size_t a = 1; a < ports.size(); ++a) {
    continuity_eqs_.push_back(
        blocks.add_equations(*this, "port " + std::to_string(a) + " continuity",
                             {"velocity continuity x", "velocity continuity y", "velocity continuity z"},
                             {1.0, 1.0, 1.0}, ports[a].condition_reads({ports[a].node, ports[0].node})));
  }
  const double f_ref = std::max(1000.0, std::abs(params_.weight_in_water));
  force_eq_ = blocks.add_equations(*this, "force balance", {"force x", "force y", "force z"},
                                   {f_ref, f_ref, f_ref}, all);
}

void PointBody::evaluate(const EvalContext& ctx, ResidualSink& sink) const {
  const auto& ports = this->ports();
  if (ports.empty()) return;
  const TimeLevels& tl = ctx.time;

  // Velocity continuity against port 0, at the new level only (model.md M7, section 1).
  for (std::size_t a = 1; a < ports.size(); ++a) {
    const CablePort& pa = ports[a];
    const CablePort& p0 = ports[0];
    const EquationBlock eq = continuity_eqs_[a - 1];
    if (tl.steady() && pa.closure) {
      pa.closure->evaluate(ctx, sink, eq);
      continue;
    }
    add_autodiff<2 * kCableUnknowns>(ctx, sink, eq, {pa.node, p0.node}, [&](const auto* y, auto* r) {
      const auto va = port_velocity(pa, y);
      const auto v0 = port_velocity(p0, y + kCableUnknowns);
      for (int i = 0; i < 3; ++i) r[i] = va[i] - v0[i];
    });
    if (pa.closure) pa.closure->evaluate(ctx, sink, eq, closure_drift_gain(tl));  // M37
  }

  // Force balance. A massless body is algebraic (new level only); a body with mass is
  // integrated trapezoidally with the scheme's weights (model.md section 1). In a steady
  // evaluation w_new = 1, w_old = 0 and inv_dt is the pseudo-time term (0: none).
  const double inertia = params_.mass + params_.added_mass;
  const bool dynamic = inertia > 0.0;
  const double wn = dynamic ? tl.w_new : 1.0;
  const double wo = dynamic ? tl.w_old : 0.0;
  const double m_rate = dynamic ? inertia * tl.inv_dt : 0.0;  // (m + ma)/dt [kg/s]
  // The old level's velocity, for the new level's depth (the one accept() places the body at).
  const V3<double> v0_old = port_velocity(ports[0], ctx.state.old(ports[0].node));
  const double z_old = position_.z();
  const V3<double> water_old = make_v3<double>(water_.velocity_old);
  const V3<double> water_new = make_v3<double>(water_.velocity_new);
  // The water's acceleration pushes the displaced water's mass and the added mass (model.md
  // M45): a known force at each level.
  const double pushed = tl.steady() ? 0.0 : water_inertia();
  const Eigen::Vector3d push = pushed * (wn * water_.acceleration_new + wo * water_.acceleration_old);

  // Each port's pull is its own 6-wide kernel; the body terms ride on port 0's.
  for (std::size_t a = 0; a < ports.size(); ++a) {
    const CablePort& p = ports[a];
    const bool body = (a == 0);
    // Everything that does not depend on the new level, as doubles.
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    if (wo != 0.0 || (body && m_rate != 0.0)) {
      const double* y_old = ctx.state.old(p.node);
      c = -wo * to_eigen(port_pull(p, y_old));
      if (body) {
        const V3<double> v_old = port_velocity(p, y_old);
        const PointBodyLevel<double> old{v_old, v_old - water_old, z_old, v_old.z, tl.t_old, false, &tl};
        if (!tl.stage) c -= m_rate * to_eigen(v_old);
        c -= wo * to_eigen(level_force(old));
      }
    }
    if (body) c -= push;
    add_autodiff<kCableUnknowns>(ctx, sink, force_eq_, {p.node}, [&](const auto* y, auto* r) {
      using S = std::decay_t<decltype(y[0])>;
      V3<S> res = (-wn) * port_pull(p, y);
      if (body) {
        const V3<S> v = port_velocity(p, y);
        // The new level's depth: steady, the assumed one (model.md 5.2); in a step, the
        // trapezoidal position update of accept() (model.md M5), exact in V_0,new.
        const S depth =
            tl.steady() ? S(steady_depth()) : z_old + tl.dt() * (tl.w_new * v.z + tl.w_old * v0_old.z);
        const PointBodyLevel<S> now{v, v - water_new, depth, v.z, tl.t_new, true, &tl};
        // Drag and lift on the velocity through the water (model.md M34), inertia on V itself.
        if (tl.stage) {  // the stage form of V(new) - V(old) (model.md M47)
          const double* y_old = ctx.state.old(p.node);
          S change[kCableUnknowns];
          for (int i = 0; i < kCableUnknowns; ++i) change[i] = y[i] - y_old[i];
          res = res + m_rate * port_velocity_change(p, y, change) - wn * level_force(now);
        } else {
          res = res + m_rate * v - wn * level_force(now);
        }
      }
      for (int i = 0; i < 3; ++i) r[i] = res[i] + c[i];
    });
  }
}

}  // namespace cablenet
