#pragma once
// What an element sees while it evaluates its equations: the time levels, the current
// Newton iterate and the previous level through block handles, and a sink that takes
// residual rows and Jacobian entries through slot tables (never global indices).
#include <cassert>
#include <vector>

#include "core/blocks.hpp"
#include "core/environment.hpp"

namespace cablenet {

enum class Mode {
  kTransient,  ///< one step of the box scheme from t_old to t_new
  kSteady,     ///< steady equations (with a pseudo-time term when inv_dt > 0)
};

/// Time discretisation of the current evaluation (model.md section 3).
/// Every time average is w_new * f(new) + w_old * f(old); w_new = alpha.
/// A steady evaluation has w_new = 1, w_old = 0 and inv_dt = 1/pseudo-step (0: pure steady).
struct TimeLevels {
  Mode mode = Mode::kTransient;
  double t_old = 0.0;   ///< [s]
  double t_new = 0.0;   ///< [s]
  double inv_dt = 0.0;  ///< 1/dt [1/s]
  double w_new = 0.5;   ///< weight of the new level (alpha)
  double w_old = 0.5;   ///< weight of the old level (1 - alpha)
  /// A stage of the three-stage implicit Runge-Kutta scheme (docs/model.md section 1.1): w_new
  /// = 1, w_old = 0, and the old level is the stage's starting value, a combination of the
  /// step's earlier stages, not a solution at t_old. What an element knows as a function of
  /// time (a prescribed path) it takes at t_new with its rate, never as a difference from t_old.
  bool stage = false;
  double dt() const { return inv_dt > 0.0 ? 1.0 / inv_dt : 0.0; }
  bool steady() const { return mode == Mode::kSteady; }
};

/// Read access to the unknowns by block. `cur` is the Newton iterate at the new level,
/// `old` the converged previous level (or previous pseudo-time iterate).
class StateView {
 public:
  StateView(const std::vector<int>& offsets, const double* cur, const double* old)
      : offsets_(&offsets), cur_(cur), old_(old) {}
  const double* cur(UnknownBlock b) const { return cur_ + (*offsets_)[b.id]; }
  const double* old(UnknownBlock b) const { return old_ + (*offsets_)[b.id]; }

 private:
  const std::vector<int>* offsets_;
  const double* cur_;
  const double* old_;
};

struct EvalContext {
  TimeLevels time;
  const Environment* env = nullptr;
  const BlockRegistry* blocks = nullptr;
  StateView state;
  int size(UnknownBlock b) const { return blocks->info(b).size(); }
  int size(EquationBlock e) const { return blocks->info(e).size(); }
};

/// Where residual rows and Jacobian entries go. Both the global sparse assembler and
/// the dense test harness fill this same structure: a residual vector with per-block
/// offsets, and a value array addressed through one slot table per (equation block,
/// unknown block) coupling, row-major (rows of the equation block x columns of the
/// unknown block).
class ResidualSink {
 public:
  struct Coupling {
    int unknown_block = -1;
    const int* slots = nullptr;
  };

  double* residual(EquationBlock e) { return residual_ + eq_offsets_[e.id]; }
  bool wants_jacobian() const { return values_ != nullptr; }
  double* values() { return values_; }
  /// Slot table of a declared coupling; a coupling that was not declared is a bug.
  const int* slots(EquationBlock e, UnknownBlock u) const {
    for (const Coupling& c : couplings_[e.id])
      if (c.unknown_block == u.id) return c.slots;
    assert(false && "write outside the declared couplings");
    return nullptr;
  }

  // Set up by the owner of the storage (solver/Assembler or tests).
  void bind(double* residual, const std::vector<int>& eq_offsets, double* values,
            const std::vector<std::vector<Coupling>>& couplings) {
    residual_ = residual;
    eq_offsets_ = eq_offsets.data();
    values_ = values;
    couplings_ = couplings.data();
  }
  void drop_jacobian() { values_ = nullptr; }
  void keep_jacobian(double* values) { values_ = values; }

 private:
  double* residual_ = nullptr;
  const int* eq_offsets_ = nullptr;
  double* values_ = nullptr;
  const std::vector<Coupling>* couplings_ = nullptr;
};

}  // namespace cablenet
