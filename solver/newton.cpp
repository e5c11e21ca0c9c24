#include "solver/newton.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/out_of_memory.hpp"

namespace cablenet {

// Reading the clock costs about as much as a small Jacobian row: only when asked for.
NewtonSolver::Clock::time_point NewtonSolver::stamp() const {
  return timed_ ? Clock::now() : Clock::time_point{};
}
void NewtonSolver::add_since(double& total, Clock::time_point t0) const {
  if (timed_) total += std::chrono::duration<double>(Clock::now() - t0).count();
}

NewtonSolver::NewtonSolver(Assembler& assembler, NewtonSettings settings)
    : assembler_(&assembler), settings_(settings) {
  const auto& p = assembler.pattern();
  building("the KLU symbolic analysis of the Jacobian",
           [&] { klu_.analyze(p.size(), p.column_pointers().data(), p.row_indices().data()); });
  const int n = assembler.dofs().unknowns();
  dx_.resize(n);
  x_trial_.resize(n);
  inv_eq_scale_.resize(assembler.dofs().equations());
  inv_unknown_scale_.resize(n);
  for (int i = 0; i < inv_eq_scale_.size(); ++i)
    inv_eq_scale_[i] = 1.0 / assembler.dofs().equation_scales()[i];
  for (int i = 0; i < n; ++i) inv_unknown_scale_[i] = 1.0 / assembler.dofs().unknown_scales()[i];
}

double NewtonSolver::residual_norm(int* row) const {
  const Eigen::VectorXd& r = assembler_->residual();
  double worst = 0.0;
  int worst_row = -1;
  for (int i = 0; i < r.size(); ++i) {
    const double v = std::abs(r[i]) * inv_eq_scale_[i];
    if (!(v <= worst)) {  // also catches NaN
      worst = std::isnan(v) ? INFINITY : v;
      worst_row = i;
      if (std::isnan(v)) break;
    }
  }
  if (row) *row = worst_row;
  return worst;
}

double NewtonSolver::scaled_residual(const TimeLevels& time, const Eigen::VectorXd& x,
                                     const Eigen::VectorXd& x_old, int* row) {
  assembler_->assemble(time, x, x_old, false);
  return residual_norm(row);
}

void NewtonSolver::assemble(const TimeLevels& time, const Eigen::VectorXd& x, const Eigen::VectorXd& x_old,
                            bool jacobian) {
  const auto t0 = stamp();
  assembler_->assemble(time, x, x_old, jacobian);
  add_since(timers_.assemble, t0);
}

bool NewtonSolver::factor_at(const TimeLevels& time, const Eigen::VectorXd& x, const Eigen::VectorXd& x_old) {
  assemble(time, x, x_old, true);
  forget_pivots_of_other_mode(time);
  factor_valid_ = building("the KLU factorisation of the Jacobian",
                           [&] { return klu_.factor(assembler_->values().data(), true); });
  factor_time_ = time;
  return factor_valid_;
}

bool NewtonSolver::solve_factored(Eigen::VectorXd& b) {
  return factor_valid_ && klu_.solve(b.data()) && b.allFinite();
}

bool NewtonSolver::restore(const Memory& m) {
  const bool ok = klu_.restore(m.klu);
  factor_valid_ = ok && m.factor_valid;
  factor_time_ = m.factor_time;
  return ok;
}

bool NewtonSolver::factor_matches(const TimeLevels& time) const {
  // The Jacobian depends on the step through 1/dt and the weights; the state moves it
  // only slowly, which the contraction test watches.
  return factor_valid_ && time.mode == factor_time_.mode && time.inv_dt == factor_time_.inv_dt &&
         time.w_new == factor_time_.w_new;
}

void NewtonSolver::forget_pivots_of_other_mode(const TimeLevels& time) {
  // Pivots chosen for the other mode's Jacobian can fill this one's factors to several times
  // what its own do (the seismic spread: 2.99 against 1.19 nnz(A), docs/performance.md): pivot
  // afresh once per change of mode.
  if (time.mode != factor_time_.mode) klu_.forget_pivots();
}

double NewtonSolver::line_search(const TimeLevels& time, const Eigen::VectorXd& x,
                                 const Eigen::VectorXd& x_old, double before, bool jacobian,
                                 NewtonResult& out) {
  // Ordinary Newton steps are taken whole; a step that makes the scaled residual worse
  // by a large factor is halved.
  double step = 1.0;
  for (int b = 0;; ++b) {
    x_trial_ = x + step * dx_;
    assemble(time, x_trial_, x_old, jacobian);
    out.residual = residual_norm(&out.worst_row);
    if ((std::isfinite(out.residual) && out.residual < 10.0 * before + settings_.tolerance) ||
        b >= settings_.max_backtracks)
      return step;
    step *= 0.5;
  }
}

NewtonResult NewtonSolver::solve(const TimeLevels& time, Eigen::VectorXd& x, const Eigen::VectorXd& x_old) {
  NewtonResult out;
  const double tol = settings_.tolerance;
  const double contraction = settings_.reuse_contraction;
  // The stopping test: the scaled residual and the estimated error both below the tolerance.
  const auto converged_at = [tol](const NewtonResult& r, double error) {
    return r.residual < tol && error < tol;
  };
  if (!settings_.reuse_jacobian || !factor_matches(time)) factor_valid_ = false;
  forget_pivots_of_other_mode(time);
  // `values_fresh`: the assembler holds the Jacobian at the current x, not yet factorised.
  bool values_fresh = !factor_valid_;
  assemble(time, x, x_old, values_fresh);
  out.residual = residual_norm(&out.worst_row);
  out.update = INFINITY;
  // Estimated distance to the solution after the last update: with the update
  // contraction theta, |x_k - x*| <= theta/(1-theta) |dx_k| (Hairer & Wanner IV.8); never
  // larger than the update itself, which is the plain test.
  double error = INFINITY, previous_update = INFINITY;
  for (;;) {
    if (!std::isfinite(out.residual)) {
      factor_valid_ = false;
      out.failure = "the residual is not finite";
      return out;
    }
    if (converged_at(out, error)) {
      out.converged = true;
      return out;
    }
    if (out.iterations >= settings_.max_iterations) {
      factor_valid_ = false;
      out.failure = "no convergence in " + std::to_string(settings_.max_iterations) + " iterations";
      return out;
    }
    const bool fresh = !factor_valid_;
    if (fresh) {
      if (!values_fresh) assemble(time, x, x_old, true);
      const auto t0 = stamp();
      // Modified Newton checks the pivots only when the step they give contracts poorly
      // (below); exact Newton overwrites the values before it could, so it checks here.
      factor_valid_ = building("the KLU factorisation of the Jacobian", [&] {
        return klu_.factor(assembler_->values().data(), !settings_.reuse_jacobian);
      });
      add_since(timers_.factor, t0);
      factor_time_ = time;
      ++out.jacobians;
      if (!factor_valid_) {
        out.failure = "the Jacobian is singular";
        return out;
      }
    }
    dx_ = -assembler_->residual();
    const auto t0 = stamp();
    const bool solved = klu_.solve(dx_.data());
    add_since(timers_.solve, t0);
    if (!solved || !dx_.allFinite()) {
      factor_valid_ = false;
      out.failure = "the linear solve failed";
      return out;
    }
    ++out.iterations;
    out.update = (dx_.cwiseAbs().cwiseProduct(inv_unknown_scale_)).maxCoeff();
    // No contraction is known from a first update (previous_update infinite): then the
    // estimate is the update itself.
    const double theta = std::isfinite(previous_update) ? out.update / previous_update : INFINITY;
    error = theta < 1.0 ? std::min(out.update, out.update * theta / (1.0 - theta)) : out.update;
    previous_update = out.update;
    const double before = out.residual;
    const int worst_before = out.worst_row;

    if (fresh) {
      // A Newton step with the exact Jacobian. Exact Newton evaluates the next Jacobian
      // with the trial residual; modified Newton only the residual.
      const bool exact = !settings_.reuse_jacobian;
      const double step = line_search(time, x, x_old, before, exact, out);
      if (step < 1.0) error = previous_update = INFINITY;
      out.update *= step;
      x = x_trial_;
      values_fresh = exact;
      if (exact || !(out.residual < contraction * before || converged_at(out, error))) {
        factor_valid_ = false;
        // A fresh Jacobian that contracts poorly may have been refactored on pivots gone
        // bad (the values are still the factorised ones): pivot afresh at the refresh.
        if (!exact && klu_.pivots_suspect(assembler_->values().data())) klu_.forget_pivots();
      }
      continue;
    }
    // A step with a reused Jacobian: kept when it contracts well; otherwise the Jacobian
    // is refreshed, at the trial point when it still made progress, else where we were.
    x_trial_ = x + dx_;
    assemble(time, x_trial_, x_old, false);
    out.residual = residual_norm(&out.worst_row);
    values_fresh = false;
    // Also kept when it contracts more slowly but two more steps at this rate reach the
    // tolerance: two residuals and solves cost less than a Jacobian and its factorisation;
    // and when this update already converged: a residual at the tolerance's floor says
    // nothing about the Jacobian (a near-steady tow would otherwise refresh every step).
    const double rate = out.residual / before;
    if (out.residual < contraction * before || (rate < 0.3 && out.residual * rate * rate < tol) ||
        converged_at(out, error)) {
      x = x_trial_;
      continue;
    }
    factor_valid_ = false;
    if (std::isfinite(out.residual) && out.residual < before) {
      x = x_trial_;
    } else {
      out.residual = before;
      out.worst_row = worst_before;
      out.update = error = previous_update = INFINITY;
      assemble(time, x, x_old, true);  // the refresh below reuses these values
      values_fresh = true;
    }
  }
}

}  // namespace cablenet
