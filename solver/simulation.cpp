#include "solver/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/diagnostics.hpp"
#include "core/network.hpp"
#include "core/out_of_memory.hpp"
#include "solver/network_statics.hpp"
#include "solver/simulation_checkpoint.hpp"
#include "solver/steady_depth.hpp"
#include "solver/steady_start.hpp"
#include "solver/step_oscillation.hpp"
#include "solver/water_velocity.hpp"

namespace cablenet {

Simulation::Simulation(Model& model, SolverSettings settings)
    : model_(&model), settings_(settings), assembler_(model), newton_(assembler_, settings.newton) {
  building("the solver's state vectors", [&] {
    const int n = assembler_.dofs().unknowns();
    x_ = Eigen::VectorXd::Zero(n);
    x_old_ = x_prev_ = x_prev2_ = x_prev3_ = x_guess_ = x_;
  });
}

TimeLevels Simulation::transient(double t_old, double dt) const {
  return TimeLevels{Mode::kTransient, t_old, t_old + dt, 1.0 / dt, settings_.alpha, 1.0 - settings_.alpha};
}

void Simulation::accept_all(const TimeLevels& time, const Eigen::VectorXd& x_new,
                            const Eigen::VectorXd& x_old) {
  const EvalContext ctx = assembler_.context(time, x_new, x_old);
  for (auto& c : model_->cables) c->accept(ctx);
  for (auto& n : model_->nodes) n->accept(ctx);
}

namespace {

constexpr int kMaxSteadyDepthPasses = 50;       ///< steady solves in a sheared current (M36)
constexpr double kSteadyDepthTolerance = 1e-9;  ///< [m] depth change at which they stop
/// [m] |placed - assumed| depth of a body that reads its depth at which the steady solve stops
/// (docs/model.md 5.2): well below anything a depth controller resolves, above the noise of the
/// placed depth (the solve's tolerance times the loop slope, measured under 1e-10 m).
constexpr double kAssumedDepthTolerance = 1e-8;

/// One sentence on the first guess (docs/model.md 5.1) for a failure message.
std::string guess_summary(const NetworkStaticsReport& s) {
  if (s.core_cables == 0) return "The first guess integrated every cable from the bodies it carries.";
  std::ostringstream m;
  m << "The first guess placed " << s.core_nodes << " node" << (s.core_nodes == 1 ? "" : "s") << " between "
    << s.core_cables << " spans";
  if (s.converged)
    m << " in force balance (" << s.iterations << " iterations).";
  else
    m << " but found no force balance: " << s.failure << ".";
  return m.str();
}

/// Cables whose first guess turns through their angle frame's pole (phi = +-90 deg), where
/// theta is undefined and the box scheme's angle differences break down (docs/model.md 5.1).
std::string near_pole_hint(const Model& model, const StateView& state) {
  std::string names;
  for (const auto& c : model.cables)
    for (UnknownBlock b : c->node_blocks())
      if (std::abs(state.cur(b)[kPhi]) > kNearPoleInclination) {
        names += (names.empty() ? "" : ", ") + ("cable '" + c->id() + "' (" + c->where() + ")");
        break;
      }
  if (names.empty()) return "";
  return " The first guess of " + names +
         " turns through the pole of its angle frame (vertical by default), where its azimuth is undefined; "
         "give "
         "it an \"angle_frame\": {\"pole\": [...]} along a direction its shape does not take (e.g. [0, 1, 0] "
         "for "
         "a cable that bends in the x-z plane).";
}

}  // namespace

SteadyReport Simulation::solve_steady() {
  SteadyReport report;
  const double t0 = time_;
  x_.setZero();
  SteadyDepths assumed(*model_);  // before the guess, which reads the depths they assume
  report.statics = guess_steady_state(*model_, assembler_.dofs(), x_, t0);
  if (!report.statics.slack.empty())
    throw SolverError(
        "slack cable in the steady state: " + report.statics.slack +
        ". This cable model cannot represent slack (T multiplies the angle derivatives and there is no "
        "regularisation).");
  if (!report.statics.above_surface.empty())
    throw SolverError("no steady state under water: " + report.statics.above_surface + ".");

  // Cables whose guess comes near their frame's pole measure their angles from another pole
  // (docs/model.md 5.1, "The angle frame").
  bool turned = false;
  for (auto& c : model_->cables) turned |= c->turn_pole_away(x_.data(), assembler_.dofs().unknown_offsets());
  if (turned) model_->refresh_port_frames();
  const std::string pole_hint = near_pole_hint(*model_, view());
  const TimeLevels pure{Mode::kSteady, t0, t0, 0.0, 1.0, 0.0};
  const bool sheared = model_->env.current.sheared();
  if (sheared) set_water(*model_, view(), WaterPrediction{}, depths_);
  assumed.start();  // bodies that read their depth without a hint assume where the guess put them
  double tau = settings_.steady.initial_pseudo_step;
  if (settings_.steady.method == "newton") {
    const NewtonResult r = newton_.solve(pure, x_, x_);
    report.newton_iterations = r.iterations;
    report.residual = r.residual;
    if (!r.converged)
      throw SolverError("steady state (plain Newton): " + r.failure + "; largest residual in " +
                        describe_row(r.worst_row) + ". " + guess_summary(report.statics) +
                        " The steady Jacobian may be singular; try \"method\": \"pseudo_transient\".");
  } else {
    continue_pseudo_transient(report, pure, tau, pole_hint);
  }
  polish_for_depths(report, pure, assumed);
  // slack check (docs/reliability.md): a steady state with a slack cable cannot be stepped.
  for (const auto& c : model_->cables)
    if (const std::optional<std::string> slack = c->slack_report(view(), kSlackTension))
      throw SolverError("slack cable in the steady state: " + *slack +
                        ". This cable model cannot represent slack (T multiplies the angle derivatives and "
                        "there is no regularisation).");
  accept_all(pure, x_, x_);
  place_nodes(*model_, view(), t0);
  // A sheared current is read at the depths of the last placement (M36), and bodies that read
  // their depth see an assumed one (docs/model.md 5.2): solve again until the shape and the
  // depths agree, the current by fixed point, the assumed depths by Newton steps on all of them (M42).
  for (int pass = 0; sheared || !assumed.empty(); ++pass) {
    const double change = sheared ? set_water(*model_, view(), WaterPrediction{}, depths_) : 0.0;
    const double mismatch = assumed.mismatch();
    if (change < kSteadyDepthTolerance && mismatch < kAssumedDepthTolerance) break;
    if (pass == kMaxSteadyDepthPasses) {
      std::ostringstream m;
      if (mismatch >= kAssumedDepthTolerance)
        m << "steady state: the depth a body's forces read did not reach the depth the cables place it at "
             "after "
          << pass << " solves (largest gap " << mismatch << " m; " << assumed.describe()
          << "). Tried: Newton steps on the assumed depths of all " << assumed.bodies().size()
          << " such bodies together from their commanded depths (or where the first guess placed them), with "
             "the loop's slope from the steady Jacobian, halving a step while the largest gap grew. A depth "
             "controller may have no "
             "steady depth within its deflection limit (check the commanded depth can be reached) or change "
             "too abruptly with depth (check its gains).";
      else
        m << "steady state in a sheared current: the depths of the shape did not settle after " << pass
          << " solves (last change " << change << " m). A current that changes fast with depth can push a "
          << "slack or light cable between shapes; check environment.current.profile.";
      throw SolverError(m.str());
    }
    ++report.depth_passes;
    if (mismatch >= kAssumedDepthTolerance) assumed.update([&] { return depth_sensitivity(pure, assumed); });
    if (settings_.steady.method == "newton") {
      const NewtonResult r = newton_.solve(pure, x_, x_);
      report.newton_iterations += r.iterations;
      if (!r.converged)
        throw SolverError("steady state at the depths of the last shape (plain Newton): " + r.failure);
    } else {
      continue_pseudo_transient(report, pure, tau, pole_hint);
    }
    polish_for_depths(report, pure, assumed);
    accept_all(pure, x_, x_);
    place_nodes(*model_, view(), t0);
  }
  // The guess checks this where its force balance converged; the full solve may still end there.
  if (const std::string above = buoyant_node_above_surface(*model_); !above.empty())
    throw SolverError("no steady state under water: " + above + ".");
  x_old_ = x_prev_ = x_;
  have_prev_ = false;
  levels_known_ = 1;
  return report;
}

void Simulation::polish_for_depths(SteadyReport& report, const TimeLevels& pure,
                                   const SteadyDepths& assumed) {
  // The placed depth D(d) of a body that reads its depth is only as exact as the solve: at the
  // Newton tolerance (1e-8 of a 1000 N force scale) a bird 100 m behind the ship on a 2.4 kN
  // lead-in is placed to about 4e-7 m (1e-5 N times L/T), above the 1e-8 m the iteration on d
  // asks for, and a solve whose residual a small change of d leaves below the tolerance does not
  // move at all; the depth iteration then stalls (docs/model.md 5.2). One more Newton
  // iteration (quadratic there) places it to round-off. Nothing changes without such bodies.
  if (assumed.empty()) return;
  x_guess_ = x_;
  const NewtonResult r = newton_.solve(pure, x_guess_, x_);
  report.newton_iterations += r.iterations;
  if (r.converged) x_ = x_guess_;
}

Eigen::MatrixXd Simulation::depth_sensitivity(const TimeLevels& pure, const SteadyDepths& depths) {
  // A body's assumed depth enters only its own rows: at the converged state R(x, d) = 0, so
  // dx/dd_j = -J^-1 dR/dd_j, and dD/dd_j is the placement's change along it (docs/model.md 5.2).
  // Each column costs a residual, a triangular solve and a placement: no steady solve.
  constexpr double kDepthStep = 1e-6;      ///< [m] per metre of depth, for dR/dd_j
  constexpr double kPlacementStep = 1e-3;  ///< [m] of assumed depth the placement is moved by
  const std::vector<NodeElement*>& bodies = depths.bodies();
  const int n = static_cast<int>(bodies.size());
  Eigen::MatrixXd slope = Eigen::MatrixXd::Zero(n, n);
  // A singular Jacobian leaves the slope zero: the step is then the fixed point's.
  if (!newton_.factor_at(pure, x_, x_)) return slope;
  const Eigen::VectorXd r0 = assembler_.residual();
  const Eigen::VectorXd z0 = depths.placed();
  const StateView moved(assembler_.dofs().unknown_offsets(), x_guess_.data(), x_guess_.data());
  Eigen::VectorXd dx;
  for (int j = 0; j < n; ++j) {
    const double d = bodies[j]->steady_depth();
    const double h = kDepthStep * std::max(1.0, std::abs(d));
    bodies[j]->assume_steady_depth(d + h);
    assembler_.assemble(pure, x_, x_, false);
    bodies[j]->assume_steady_depth(d);
    dx = (r0 - assembler_.residual()) / h;
    if (!newton_.solve_factored(dx)) continue;
    x_guess_ = x_ + kPlacementStep * dx;
    place_nodes(*model_, moved, pure.t_old);
    slope.col(j) = (depths.placed() - z0) / kPlacementStep;
  }
  place_nodes(*model_, view(), pure.t_old);
  return slope;
}

void Simulation::continue_pseudo_transient(SteadyReport& report, const TimeLevels& pure, double& tau,
                                           const std::string& pole_hint) {
  // Pseudo-transient continuation with switched evolution relaxation: the pseudo
  // step grows as the steady residual falls (model.md section 5).
  const double t0 = pure.t_old;
  const double tol = settings_.newton.tolerance;
  int row = -1;
  double r_prev = newton_.scaled_residual(pure, x_, x_, &row);
  report.residual = r_prev;
  while (r_prev >= tol) {
    if (report.pseudo_steps >= settings_.steady.max_pseudo_steps || tau < 1e-9) {
      std::ostringstream m;
      m << "steady state (pseudo-transient continuation) did not converge after " << report.pseudo_steps
        << " pseudo-time steps (last pseudo step " << tau << " s); scaled residual " << r_prev
        << ", largest in " << describe_row(row) << ". " << guess_summary(report.statics)
        << " Tried: pseudo-time steps from " << settings_.steady.initial_pseudo_step
        << " s, grown by the fall of the residual and cut to a quarter when Newton failed, down to 1e-9 s. "
        << "You can: check that each cable can reach between the points it joins and that the loads can be "
           "carried (a float held down, a weight held up); give the cables more segments; raise "
           "simulation.steady.max_pseudo_steps (now "
        << settings_.steady.max_pseudo_steps << ")." << pole_hint;
      throw SolverError(m.str());
    }
    x_old_ = x_;
    x_guess_ = x_;
    const TimeLevels pseudo{Mode::kSteady, t0, t0, 1.0 / tau, 1.0, 0.0};
    const NewtonResult r = newton_.solve(pseudo, x_guess_, x_old_);
    ++report.pseudo_steps;
    report.newton_iterations += r.iterations;
    if (!r.converged) {
      tau *= 0.25;
      continue;
    }
    x_ = x_guess_;
    const double res = newton_.scaled_residual(pure, x_, x_, &row);
    tau = std::min(settings_.steady.max_pseudo_step,
                   tau * std::clamp(r_prev / std::max(res, 1e-300), 0.5, 10.0));
    r_prev = res;
  }
  report.residual = r_prev;
}

bool Simulation::try_step(double dt, NewtonResult& result) {
  if (settings_.scheme == TimeScheme::kSdirk3) return try_stages(dt, result);
  const TimeLevels tl = transient(time_, dt);
  // A sheared current and the waves at each node's position predicted to the weighted level
  // of the step (M36, M44).
  if (model_->env.moving_water())
    set_water(*model_, view(),
              WaterPrediction{settings_.alpha * dt, time_, time_ + dt, !model_->env.waves.calm()}, depths_);
  if (settings_.extrapolate && have_prev_)
    x_guess_ = x_ + (dt / last_dt_) * (x_ - x_prev_);
  else
    x_guess_ = x_;
  result = newton_.solve(tl, x_guess_, x_);
  if (!result.converged) return false;
  check_level(x_guess_, x_, tl.t_new);
  accept_all(tl, x_guess_, x_);
  advance(x_guess_, tl.t_new, dt, result);
  return true;
}

void Simulation::check_level(const Eigen::VectorXd& x_new, const Eigen::VectorXd& x_from,
                             double t_new) const {
  // slack check (docs/reliability.md): a converged state with a non-finite value or a slack
  // cable (T <= 0 makes its rows singular, model.md M14) is not accepted; the run stops with
  // its results ending at the last good step.
  if (!x_new.allFinite())
    throw SolverError("Newton returned a non-finite state at t = " + std::to_string(t_new) +
                      " s; the step is not accepted.");
  const StateView new_state(assembler_.dofs().unknown_offsets(), x_new.data(), x_from.data());
  for (const auto& c : model_->cables)
    if (const std::optional<std::string> slack = c->slack_report(new_state, kSlackTension)) {
      std::ostringstream m;
      m << "slack cable at t = " << t_new << " s (step from " << time_ << " s): " << *slack
        << ". This cable model cannot continue through slack (T multiplies the angle derivatives and"
           " there is no regularisation), so the run stops at the last taut step.";
      throw SolverError(m.str());
    }
}

void Simulation::advance(const Eigen::VectorXd& x_new, double t_new, double dt, const NewtonResult& result) {
  x_prev3_.swap(x_prev2_);
  x_prev2_.swap(x_prev_);
  x_prev_ = x_;
  x_ = x_new;
  levels_known_ = std::min(levels_known_ + 1, 4);
  time_ = t_new;
  last_dt_ = dt;
  have_prev_ = true;
  ++stats_.steps;
  stats_.newton_iterations += result.iterations;
  stats_.max_iterations = std::max(stats_.max_iterations, result.iterations);
  stats_.worst_residual = std::max(stats_.worst_residual, result.residual);
  last_iterations_ = result.iterations;
  last_residual_ = result.residual;
}

void Simulation::step(double dt) {
  NewtonResult result;
  if (try_step(dt, result)) return;
  const std::string history = oscillation_report();  // before the sub-steps move the levels
  // If every halving fails (or a sub-step finds the cable slack), the sub-steps already
  // taken are rolled back, so the run ends at the last full step, the one its outputs
  // recorded; the retries stay counted.
  const SimulationCheckpoint start = save_checkpoint();
  try {
    retry_halving(dt, result, history);
  } catch (const SolverError&) {
    const long retries = stats_.retries;
    restore_checkpoint(start);
    stats_.retries = retries;
    throw;
  }
}

std::string Simulation::oscillation_report() const {
  // The three-stage scheme is L-stable: it has no undamped Nyquist mode for alpha to damp.
  if (levels_known_ < 4 || settings_.scheme == TimeScheme::kSdirk3) return "";
  const DofMap& dofs = assembler_.dofs();
  const std::optional<StepOscillation> o =
      step_oscillation({&x_, &x_prev_, &x_prev2_, &x_prev3_}, dofs.unknown_scales());
  if (!o) return "";
  std::ostringstream m;
  m << " Before it, " << dofs.describe_unknown(model_->blocks, o->unknown)
    << " alternated from step to step by +-" << o->alternating << " about a change of " << o->drift
    << " per step: the scheme's Nyquist mode, which "
    << "alpha = " << settings_.alpha << " damps too little at dt = " << last_dt_
    << " s (docs/model.md section 8); a larger simulation.alpha (0.53 to 0.55) or a longer dt damps it.";
  return m.str();
}

void Simulation::retry_halving(double dt, NewtonResult& result, const std::string& history) {
  // Halve the step down to dt / 2^max_step_halvings, then resume at the requested dt.
  std::vector<double> tried{dt};
  const double t_start = time_;
  const double t_target = time_ + dt;
  double h = dt;
  for (int k = 0; k < settings_.max_step_halvings; ++k) {
    h *= 0.5;
    tried.push_back(h);
    ++stats_.retries;
    bool ok = true;
    while (time_ < t_target - 1e-9 * dt) {
      if (!try_step(std::min(h, t_target - time_), result)) {
        ok = false;
        break;
      }
    }
    if (ok) return;
  }
  std::ostringstream m;
  m << "Newton did not converge at t = " << time_ << " s (step from " << t_start << " s to " << t_target
    << " s): " << result.failure << "; largest residual in " << describe_row(result.worst_row);
  if (std::isfinite(result.residual))
    m << " (scaled " << result.residual << ")";
  else
    m << " (not finite)";
  m << ". Tried dt =";
  for (double d : tried) m << ' ' << d;
  m << " s with up to " << settings_.newton.max_iterations << " Newton iterations each." << history;
  throw SolverError(m.str());
}

}  // namespace cablenet
