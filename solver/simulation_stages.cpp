// Simulation::try_stages: one time step of the three-stage L-stable SDIRK scheme
// (docs/model.md section 1.1, M47). Stage i solves the backward-Euler box step of length
// gamma dt that ends at t_n + c_i dt, from the starting value
//
//     Yhat_i = y_n + sum_{j<i} (a_ij / gamma) (Y_j - Yhat_j),
//
// (Y_j - Yhat_j = gamma dt k_j, the stage derivatives). The elements evaluate their box rows at
// w_new = 1, w_old = 0 in their stage form (TimeLevels::stage: a time difference of a nonlinear
// function taken along the unknowns' change); what they integrate outside the unknowns
// (Element::save_stage_state) is combined the same way. The scheme is stiffly accurate: the
// last stage is the new level.
#include <array>

#include "solver/element_states.hpp"
#include "solver/sdirk3.hpp"
#include "solver/simulation.hpp"
#include "solver/water_velocity.hpp"

namespace cablenet {

namespace {

/// start + sum_{j<i} (a_ij / gamma) increments[j]: a stage's starting value.
template <class V>
V stage_start(const V& start, const std::array<V, sdirk3::kStages>& increments, int i) {
  V out = start;
  for (int j = 0; j < i; ++j) {
    const double f = sdirk3::kA[i][j] / sdirk3::kGamma;
    for (std::size_t k = 0; k < static_cast<std::size_t>(out.size()); ++k) out[k] += f * increments[j][k];
  }
  return out;
}

}  // namespace

bool Simulation::try_stages(double dt, NewtonResult& result) {
  const double h = sdirk3::kGamma * dt;
  // The elements' states exactly (to restore them) and as the stages combine them (M47).
  const std::vector<double> states_n = save_element_states(*model_), stage_n = save_stage_states(*model_);
  std::array<Eigen::VectorXd, sdirk3::kStages> dx;  // Y_j - Yhat_j
  std::array<std::vector<double>, sdirk3::kStages> ds;
  Eigen::VectorXd start, level;
  result = NewtonResult{};
  result.converged = true;
  for (int i = 0; i < sdirk3::kStages; ++i) {
    const double t_stage = time_ + sdirk3::kC[i] * dt;
    const TimeLevels tl{Mode::kTransient, t_stage - h, t_stage, 1.0 / h, 1.0, 0.0, true};
    // The water at the positions predicted from the step's start to the stage's time (M36).
    if (i > 0) load_element_states(*model_, states_n);
    // To second order in the lead from the last step's change of velocity, so that the water
    // is read where the stage is to third order in dt.
    if (model_->env.moving_water()) {
      const double lead = sdirk3::kC[i] * dt;
      WaterPrediction p{lead, tl.t_old, tl.t_new, !model_->env.waves.calm(), true};
      const StateView previous(assembler_.dofs().unknown_offsets(), x_prev_.data(), x_prev_.data());
      if (have_prev_) {
        p.previous = &previous;
        p.curve = 0.5 * lead * lead / last_dt_;
      }
      set_water(*model_, view(), p, depths_);
    }
    start = stage_start(x_, dx, i);
    const std::vector<double> stage_states = stage_start(stage_n, ds, i);
    if (i > 0) load_stage_states(*model_, stage_states);
    // Guess: the last step's slope for the first stage, the previous stage's derivative after.
    if (i > 0)
      level = start + dx[i - 1];
    else if (settings_.extrapolate && have_prev_)
      level = x_ + (sdirk3::kC[0] * dt / last_dt_) * (x_ - x_prev_);
    else
      level = x_;
    const NewtonResult r = newton_.solve(tl, level, start);
    result.iterations += r.iterations;
    result.jacobians += r.jacobians;
    result.residual = std::max(result.residual, r.residual);
    result.update = r.update;
    if (!r.converged) {
      const int iterations = result.iterations;
      result = r;
      result.iterations = iterations;
      result.failure += " (stage " + std::to_string(i + 1) + " of 3)";
      load_element_states(*model_, states_n);
      return false;
    }
    try {
      check_level(level, start, t_stage);
    } catch (...) {
      load_element_states(*model_, states_n);
      throw;
    }
    accept_all(tl, level, start);
    dx[i] = level - start;
    ds[i] = save_stage_states(*model_);
    for (std::size_t k = 0; k < ds[i].size(); ++k) ds[i][k] -= stage_states[k];
  }
  advance(level, time_ + dt, dt, result);
  return true;
}

}  // namespace cablenet
