#pragma once
// Newton's method on the assembled system with KLU, and the scaled convergence test
// of model.md section 7: both the scaled update and the scaled residual below tolerance.
// By default the factorised Jacobian is kept across iterations and time steps while
// the residual contracts fast (modified Newton, docs/performance.md); it is refreshed
// the moment convergence slows, the step size changes, or a step fails. Exact Newton
// (a fresh Jacobian every iteration) is the option "jacobian": "exact".
#include <Eigen/Core>
#include <chrono>
#include <string>

#include "solver/assembler.hpp"
#include "solver/klu_solver.hpp"

namespace cablenet {

struct NewtonSettings {
  double tolerance = 1e-8;  ///< on max |dx_k|/scale_k and max |F_i|/scale_i
  int max_iterations = 25;
  int max_backtracks = 6;      ///< halvings of a step that increases the scaled residual
  bool reuse_jacobian = true;  ///< modified Newton; false = exact Newton
  /// With a reused Jacobian, a step must shrink the scaled residual by this factor or
  /// the Jacobian is refreshed at the current iterate.
  double reuse_contraction = 0.05;
};

struct NewtonResult {
  bool converged = false;
  int iterations = 0;     ///< linear solves
  int jacobians = 0;      ///< Jacobian evaluations and factorisations
  double residual = 0.0;  ///< final scaled max residual
  double update = 0.0;    ///< last scaled max update
  int worst_row = -1;     ///< equation with the largest scaled residual
  std::string failure;    ///< why it stopped, when it did not converge
};

/// Where Newton's time goes (for the benchmark), accumulated over all solves.
struct NewtonTimers {
  double assemble = 0.0;  ///< residual + Jacobian evaluation and scatter [s]
  double factor = 0.0;    ///< KLU (re)factorisation [s]
  double solve = 0.0;     ///< KLU triangular solves [s]
};

class NewtonSolver {
 public:
  NewtonSolver(Assembler& assembler, NewtonSettings settings);
  /// Solves g(x) = 0 for the evaluation `time`, starting from x (updated in place).
  NewtonResult solve(const TimeLevels& time, Eigen::VectorXd& x, const Eigen::VectorXd& x_old);
  /// Scaled max residual at x (assembles without the Jacobian); worst row in *row.
  double scaled_residual(const TimeLevels& time, const Eigen::VectorXd& x, const Eigen::VectorXd& x_old,
                         int* row = nullptr);
  /// Assembles and factorises the Jacobian at x, kept for the next solve's reuse (the steady
  /// depth iteration's linearisation, docs/model.md 5.2); false when it is singular. The
  /// assembler then holds the residual at x.
  bool factor_at(const TimeLevels& time, const Eigen::VectorXd& x, const Eigen::VectorXd& x_old);
  /// Solves J y = b in place with the factorisation of factor_at; false when it fails.
  bool solve_factored(Eigen::VectorXd& b);
  /// The factorisation kept for reuse and what it was computed for, so that a run resumed
  /// from a checkpoint takes the same iterations as the uninterrupted one.
  struct Memory {
    bool factor_valid = false;
    TimeLevels factor_time;
    KluSolver::Memory klu;
  };
  Memory memory() const { return {factor_valid_, factor_time_, klu_.memory()}; }
  /// Restores a memory(); false (and no reusable factorisation) if KLU refuses it.
  bool restore(const Memory& m);
  const NewtonSettings& settings() const { return settings_; }
  NewtonSettings& settings() { return settings_; }
  const KluSolver& klu() const { return klu_; }
  /// Accumulate timers() (off by default: the benchmark turns it on).
  void time_phases(bool on) { timed_ = on; }
  const NewtonTimers& timers() const { return timers_; }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point stamp() const;
  void add_since(double& total, Clock::time_point t0) const;
  double residual_norm(int* row) const;
  void assemble(const TimeLevels& time, const Eigen::VectorXd& x, const Eigen::VectorXd& x_old,
                bool jacobian);
  bool factor_matches(const TimeLevels& time) const;
  /// Before a factorisation for `time`: drops the pivots chosen for the other mode's Jacobian
  /// (the steady one has no mass terms), whose fill the pivot growth check cannot see.
  void forget_pivots_of_other_mode(const TimeLevels& time);
  /// Exact-Newton step from x along dx_, halving while the residual grows badly; leaves
  /// the trial point in x_trial_ and the residual there in the assembler.
  double line_search(const TimeLevels& time, const Eigen::VectorXd& x, const Eigen::VectorXd& x_old,
                     double before, bool jacobian, NewtonResult& out);
  Assembler* assembler_;
  NewtonSettings settings_;
  KluSolver klu_;
  NewtonTimers timers_;
  bool timed_ = false;
  Eigen::VectorXd dx_, x_trial_, inv_eq_scale_, inv_unknown_scale_;
  bool factor_valid_ = false;  ///< klu_ holds a factorisation usable for the current solve
  TimeLevels factor_time_{};   ///< the time levels the factorised Jacobian was evaluated for
};

}  // namespace cablenet
