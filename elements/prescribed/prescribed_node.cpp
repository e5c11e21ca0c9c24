#include "elements/prescribed/prescribed_node.hpp"

#include <algorithm>
#include <sstream>
#include <type_traits>

#include "core/autodiff.hpp"
#include "core/diagnostics.hpp"

namespace cablenet {

PrescribedNode::PrescribedNode(std::string id, std::string where, std::string type,
                               const Eigen::Vector3d& base, std::unique_ptr<MotionLaw> motion)
    : NodeElement(std::move(id), std::move(where)),
      type_(std::move(type)),
      base_(base),
      motion_(motion ? std::move(motion) : std::make_unique<FixedMotion>()) {
  position_ = prescribed_position(0.0);
}

Eigen::Vector3d PrescribedNode::prescribed_position(double t) const { return base_ + motion_->position(t); }

Eigen::Vector3d PrescribedNode::steady_velocity() const { return motion_->velocity(0.0); }

void PrescribedNode::check_run_length(double duration, Diagnostics& diag) const {
  const std::optional<MotionLaw::Horizon> h = motion_->horizon();
  if (!h || h->end >= duration) return;
  std::ostringstream m;
  m << h->source << " ends at t = " << h->end << " s, but the run lasts " << duration
    << " s (simulation.duration); extend the series, shorten the run, or set \"beyond_end\": \"hold\" "
       "in the motion to hold its last value";
  diag.add(h->pointer, m.str());
}

void PrescribedNode::declare(BlockRegistry& blocks) {
  eqs_.clear();
  const auto& ports = this->ports();
  for (std::size_t a = 0; a < ports.size(); ++a) {
    eqs_.push_back(blocks.add_equations(*this, "port " + std::to_string(a) + " velocity",
                                        {"velocity x", "velocity y", "velocity z"}, {1.0, 1.0, 1.0},
                                        ports[a].condition_reads({ports[a].node})));
  }
  track_gap_.assign(motion_->imposes_velocity() ? ports.size() : 0, Eigen::Vector3d::Zero());
}

void PrescribedNode::accept(const EvalContext& ctx) {
  NodeElement::accept(ctx);
  const TimeLevels& tl = ctx.time;
  for (std::size_t a = 0; a < track_gap_.size(); ++a) {
    if (tl.steady()) {  // the steady start puts every end on the path
      track_gap_[a].setZero();
      continue;
    }
    if (tl.stage) continue;  // a stage's end moves at the path's own rate: no gap opens
    const CablePort& port = ports()[a];
    const Eigen::Vector3d v_new = to_eigen(port_velocity(port, ctx.state.cur(port.node)));
    const Eigen::Vector3d v_old = to_eigen(port_velocity(port, ctx.state.old(port.node)));
    track_gap_[a] += motion_->position(tl.t_new) - motion_->position(tl.t_old) -
                     tl.dt() * (tl.w_new * v_new + tl.w_old * v_old);
  }
}

Eigen::Vector3d PrescribedNode::port_position(int a) const {
  if (track_gap_.empty()) return position();
  return position() - track_gap_.at(static_cast<std::size_t>(a));
}

void PrescribedNode::save_state(std::vector<double>& out) const {
  NodeElement::save_state(out);
  for (const Eigen::Vector3d& g : track_gap_) out.insert(out.end(), g.data(), g.data() + 3);
}

void PrescribedNode::load_state(const double*& in) {
  NodeElement::load_state(in);
  for (Eigen::Vector3d& g : track_gap_) {
    g = Eigen::Vector3d(in[0], in[1], in[2]);
    in += 3;
  }
}

void PrescribedNode::evaluate(const EvalContext& ctx, ResidualSink& sink) const {
  const auto& ports = this->ports();
  const TimeLevels& tl = ctx.time;
  for (std::size_t a = 0; a < ports.size(); ++a) {
    const CablePort& port = ports[a];
    const EquationBlock eq = eqs_[a];
    if (tl.steady() && port.closure) {
      port.closure->evaluate(ctx, sink, eq);
      continue;
    }
    // Residual = wn V(new) + c, with everything not at the new level folded into c.
    double wn = 1.0;
    Eigen::Vector3d c = -steady_velocity();
    if (tl.stage) {
      // A Runge-Kutta stage (docs/model.md section 1.1): the end moves at the path's rate at
      // the stage's time, the stage derivative of r(t) (the path is not differenced).
      c = -motion_->velocity(tl.t_new);
    } else if (!tl.steady() && motion_->imposes_velocity()) {
      // model.md M38: aim at the series, read (w_new - 1/2) dt early so that the weighted
      // mean of two targets is a linear series' step mean, and take up the whole predicted
      // track gap in this step.
      const Eigen::Vector3d target = motion_->velocity(tl.t_new - (tl.w_new - 0.5) * tl.dt());
      const Eigen::Vector3d v_old = to_eigen(port_velocity(port, ctx.state.old(port.node)));
      const Eigen::Vector3d step = motion_->position(tl.t_new) - motion_->position(tl.t_old) + track_gap_[a];
      c = -(1.0 - tl.w_new) * target + tl.w_old * v_old - step * tl.inv_dt;
    } else if (!tl.steady()) {
      // model.md M6: the trapezoidal integral of the tow-point velocity reproduces the path.
      wn = tl.w_new;
      const Eigen::Vector3d v_old = to_eigen(port_velocity(port, ctx.state.old(port.node)));
      c = tl.w_old * v_old - (motion_->position(tl.t_new) - motion_->position(tl.t_old)) * tl.inv_dt;
    }
    add_autodiff<kCableUnknowns>(ctx, sink, eq, {port.node}, [&](const auto* y, auto* r) {
      const auto v = port_velocity(port, y);
      for (int i = 0; i < 3; ++i) r[i] = wn * v[i] + c[i];
    });
    if (port.closure) port.closure->evaluate(ctx, sink, eq, closure_drift_gain(tl));  // M37
  }
}

}  // namespace cablenet
