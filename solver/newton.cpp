#include "solver/newton.hpp"

#include <chrono>
#include <cmath>

namespace cablenet {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

NewtonSolver::NewtonSolver(Assembler& assembler, NewtonSettings settings)
    : assembler_(&assembler), settings_(settings) {
  const auto& p = assembler.pattern();
  klu_.analyze(p.size(), p.column_pointers().data(), p.row_indices().data());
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

NewtonResult NewtonSolver::solve(const TimeLevels& time, Eigen::VectorXd& x, const Eigen::VectorXd& x_old) {
  NewtonResult out;
  const double tol = settings_.tolerance;
  auto t0 = Clock::now();
  assembler_->assemble(time, x, x_old, true);
  timers_.assemble += seconds_since(t0);
  out.residual = residual_norm(&out.worst_row);
  out.update = INFINITY;
  for (;;) {
    if (!std::isfinite(out.residual)) {
      out.failure = "the residual is not finite";
      return out;
    }
    if (out.residual < tol && out.update < tol) {
      out.converged = true;
      return out;
    }
    if (out.iterations >= settings_.max_iterations) {
      out.failure = "no convergence in " + std::to_string(settings_.max_iterations) + " iterations";
      return out;
    }
    t0 = Clock::now();
    const bool factored = klu_.factor(assembler_->values().data());
    timers_.factor += seconds_since(t0);
    if (!factored) {
      out.failure = "the Jacobian is singular";
      return out;
    }
    dx_ = -assembler_->residual();
    t0 = Clock::now();
    const bool solved = klu_.solve(dx_.data());
    timers_.solve += seconds_since(t0);
    if (!solved || !dx_.allFinite()) {
      out.failure = "the linear solve failed";
      return out;
    }
    ++out.iterations;
    out.update = (dx_.cwiseAbs().cwiseProduct(inv_unknown_scale_)).maxCoeff();

    // Backtrack while a full step makes the scaled residual worse by a large factor;
    // ordinary Newton steps are taken whole.
    double step = 1.0;
    const double before = out.residual;
    for (int b = 0;; ++b) {
      x_trial_ = x + step * dx_;
      t0 = Clock::now();
      assembler_->assemble(time, x_trial_, x_old, true);
      timers_.assemble += seconds_since(t0);
      out.residual = residual_norm(&out.worst_row);
      if ((std::isfinite(out.residual) && out.residual < 10.0 * before + tol) ||
          b >= settings_.max_backtracks)
        break;
      step *= 0.5;
    }
    x = x_trial_;
    out.update *= step;
  }
}

}  // namespace cablenet
