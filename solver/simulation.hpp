#pragma once
// The solver's front: a steady start (pseudo-transient continuation by default,
// model.md section 5) and one Newton solve per time step of the box scheme (model.md M2), with
// step halving when Newton fails. Owns the state vectors; elements stay stateless
// apart from the positions they integrate in accept().
#include <Eigen/Core>
#include <memory>
#include <string>

#include "core/model.hpp"
#include "solver/assembler.hpp"
#include "solver/network_statics.hpp"
#include "solver/newton.hpp"

namespace cablenet {

struct SteadySettings {
  std::string method = "pseudo_transient";  ///< or "newton" (plain Newton; needs a regular Jacobian)
  double initial_pseudo_step = 1.0;         ///< first pseudo-time step [s]; failures divide it by 4
  double max_pseudo_step = 1e8;             ///< [s]
  int max_pseudo_steps = 400;
};

/// How a time step is taken (docs/model.md section 1).
enum class TimeScheme {
  kBox,     ///< the box scheme: one solve a step, centred (alpha = 1/2) or off-centred
  kSdirk3,  ///< three implicit stages a step, third order and L-stable (docs/model.md 1.1)
};

/// The scheme's name in the topology format (`simulation.scheme`) and in summary.json.
inline const char* scheme_name(TimeScheme s) { return s == TimeScheme::kSdirk3 ? "sdirk3" : "box"; }

struct SolverSettings {
  TimeScheme scheme = TimeScheme::kBox;
  double alpha = 0.5;  ///< off-centring weight of the new level (0.5 = paper's box scheme)
  NewtonSettings newton;
  SteadySettings steady;
  int max_step_halvings = 6;  ///< retries with dt/2, dt/4, ... before giving up
  bool extrapolate = true;    ///< linear predictor from the last two levels
};

struct SteadyReport {
  NetworkStaticsReport statics;  ///< the first guess (docs/model.md 5.1)
  int pseudo_steps = 0;
  int newton_iterations = 0;
  double residual = 0.0;  ///< scaled max residual of the steady equations
  /// Solves repeated at the depths of the last shape: a sheared current (M36), bodies that read
  /// their depth (docs/model.md 5.2).
  int depth_passes = 0;
};

struct SimulationCheckpoint;  // solver/simulation_checkpoint.hpp
class SteadyDepths;           // solver/steady_depth.hpp

struct SolverStats {
  long steps = 0;
  long newton_iterations = 0;
  int max_iterations = 0;
  long retries = 0;  ///< step halvings
  double worst_residual = 0.0;
};

class Simulation {
 public:
  Simulation(Model& model, SolverSettings settings);
  Model& model() { return *model_; }
  const Assembler& assembler() const { return assembler_; }
  const SolverSettings& settings() const { return settings_; }

  /// Guesses the steady state from the network, solves it, places every node.
  SteadyReport solve_steady();
  /// Advances by dt (halving on failure; throws SolverError when it cannot).
  void step(double dt);
  /// Checkpoints (solver/simulation_checkpoint.cpp): copies out everything the next step
  /// depends on, the reused factorisation included, so a run resumed from it repeats this
  /// one bit for bit.
  SimulationCheckpoint save_checkpoint() const;
  /// Restores a checkpoint of this model (InputError naming any mismatch).
  void restore_checkpoint(const SimulationCheckpoint& c);

  double time() const { return time_; }
  const Eigen::VectorXd& state() const { return x_; }
  StateView view() const { return StateView(assembler_.dofs().unknown_offsets(), x_.data(), x_.data()); }
  const SolverStats& stats() const { return stats_; }
  /// KLU counts of the whole run (including the processes before a restored checkpoint).
  int klu_full_factorisations() const { return newton_.klu().full_factorisations() + klu_offset_[0]; }
  int klu_refactorisations() const { return newton_.klu().refactorisations() + klu_offset_[1]; }
  /// The factorisation itself, for its fill and block structure (cablenet bench).
  const KluSolver& klu() const { return newton_.klu(); }
  const NewtonTimers& newton_timers() const { return newton_.timers(); }
  void time_newton_phases(bool on) { newton_.time_phases(on); }
  int last_iterations() const { return last_iterations_; }
  double last_residual() const { return last_residual_; }
  /// A sentence on the step-to-step oscillation of the last four accepted levels, if they
  /// show one (solver/step_oscillation.hpp; a failed step's message ends with it); empty
  /// otherwise.
  std::string oscillation_report() const;
  /// "cable 'primary' segment 12, normal momentum": the equation at a global row.
  std::string describe_row(int row) const { return assembler_.dofs().describe_equation(model_->blocks, row); }

 private:
  bool try_step(double dt, NewtonResult& result);
  /// One step of the three-stage scheme (solver/simulation_stages.cpp, docs/model.md 1.1).
  bool try_stages(double dt, NewtonResult& result);
  /// Refuses a converged level x_new (from x_from, reaching t_new) that is not finite or
  /// has a slack cable: throws SolverError (docs/reliability.md).
  void check_level(const Eigen::VectorXd& x_new, const Eigen::VectorXd& x_from, double t_new) const;
  /// Makes x_new the accepted level at t_new after a step of dt.
  void advance(const Eigen::VectorXd& x_new, double t_new, double dt, const NewtonResult& result);
  /// Pseudo-time steps from x_ until the steady residual is below tolerance, from pseudo
  /// step tau (updated); throws SolverError naming what was tried.
  void continue_pseudo_transient(SteadyReport& report, const TimeLevels& pure, double& tau,
                                 const std::string& pole_hint);
  /// With bodies that read their depth: one more Newton iteration on the converged steady state,
  /// so that their placed depth is exact to round-off, not to the tolerance (docs/model.md 5.2).
  void polish_for_depths(SteadyReport& report, const TimeLevels& pure, const SteadyDepths& assumed);
  /// dD/dd of the bodies that read their depth at the converged steady state: the placed depths'
  /// change per metre of each assumed depth (docs/model.md 5.2). Leaves the Jacobian at x_
  /// factorised for the next solve and the nodes placed at x_.
  Eigen::MatrixXd depth_sensitivity(const TimeLevels& pure, const SteadyDepths& depths);
  /// The retries of a failed step: halvings down to the floor (throws SolverError, its
  /// message ending with `history`: what the last levels before the failure showed).
  void retry_halving(double dt, NewtonResult& result, const std::string& history);
  /// Every element's accept() of the level x_new reached from x_old.
  void accept_all(const TimeLevels& time, const Eigen::VectorXd& x_new, const Eigen::VectorXd& x_old);
  TimeLevels transient(double t_old, double dt) const;

  Model* model_;
  SolverSettings settings_;
  Assembler assembler_;
  NewtonSolver newton_;
  Eigen::VectorXd x_, x_old_, x_prev_, x_guess_;
  Eigen::VectorXd x_prev2_, x_prev3_;  ///< the levels before x_prev_, for oscillation_report()
  double time_ = 0.0, last_dt_ = 0.0;
  bool have_prev_ = false;
  int levels_known_ = 0;  ///< of x_, x_prev_, x_prev2_, x_prev3_: how many are consecutive accepted levels
  SolverStats stats_;
  int last_iterations_ = 0;
  double last_residual_ = 0.0;
  std::vector<double> depths_;  ///< where the water's velocity was last read (M36)
  int klu_offset_[2] = {0, 0};  ///< full, re-factorisations before a restored checkpoint
};

}  // namespace cablenet
