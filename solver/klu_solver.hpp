#pragma once
// The sparse direct solver: SuiteSparse KLU chooses the ordering (symbolic analysis once
// per pattern, docs/architecture.md "Solver") and the pivots (a full factorisation with partial pivoting);
// the factorisations after it reuse those pivots, as klu_refactor would, but in StaticPivotLu's plain
// compressed columns, where a refactorisation costs a fifth less than klu_refactor and a solve half of
// klu_solve's on cable systems (docs/performance.md). Fresh pivots are chosen when the reciprocal pivot
// growth says the old ones went bad. The growth check is an O(nnz) pass; callers that can tell a bad
// factorisation from its Newton step (modified Newton) ask for it only then (pivots_suspect).
#include <klu.h>

#include <memory>
#include <vector>

#include "solver/static_pivot_lu.hpp"

namespace cablenet {

class KluSolver {
 public:
  KluSolver();
  ~KluSolver();
  KluSolver(const KluSolver&) = delete;
  KluSolver& operator=(const KluSolver&) = delete;

  /// Symbolic analysis of an n x n CSC pattern (arrays must outlive the solver).
  void analyze(int n, const int* col_ptr, const int* row_index);
  /// Numeric factorisation of values Ax; false when the matrix is singular. With
  /// `check_growth`, a refactorisation whose reciprocal pivot growth is below 1e-10 is
  /// replaced by a full factorisation with fresh pivots.
  bool factor(const double* values, bool check_growth = true);
  /// True when the last factor() reused earlier pivots and the reciprocal pivot growth of
  /// that factorisation of `values` (the same values) is below 1e-10.
  bool pivots_suspect(const double* values) const;
  /// Solves A x = b in place.
  bool solve(double* rhs);
  const StaticPivotLu& factors() const { return lu_; }
  int full_factorisations() const { return full_factorisations_; }
  int refactorisations() const { return refactorisations_; }
  /// Drops the numeric factorisation and its pivots: the next factor() chooses pivots afresh.
  void forget_pivots();

  /// What the current factorisation was computed from: the values of the last full
  /// factorisation (which chose the pivots) and of the last factor() (refactorised with
  /// those pivots). Both null when there is no factorisation. The factors are a
  /// deterministic function of these, so restore() rebuilds them bit for bit (checkpoints).
  /// The matrices are shared, not copied: a checkpoint holding a Memory costs no copy of
  /// them (two at 30 000 segments are 35 MB), and the solver writes new values into a
  /// matrix of its own while a Memory still holds the old one.
  struct Memory {
    using Matrix = std::shared_ptr<const std::vector<double>>;
    Matrix pivot_values;
    Matrix values;            ///< the same matrix as pivot_values unless refactored
    bool refactored = false;  ///< values were refactorised (else they are pivot_values, factorised)
  };
  Memory memory() const { return {pivot_values_, values_, refactored_}; }
  /// Rebuilds the factorisation a memory() describes; false if KLU refuses it.
  bool restore(const Memory& m);

 private:
  /// KLU's factorisation of `values` with partial pivoting; lu_ takes its pivots and patterns.
  bool pivot(const double* values);
  klu_common common_;
  klu_symbolic* symbolic_ = nullptr;
  StaticPivotLu lu_;
  int n_ = 0;
  const int* col_ptr_ = nullptr;
  const int* row_index_ = nullptr;
  int full_factorisations_ = 0;
  int refactorisations_ = 0;
  /// memory(): mutable here, so that the solver writes in place while nothing else holds them.
  std::shared_ptr<std::vector<double>> pivot_values_, values_;
  bool refactored_ = false;
};

}  // namespace cablenet
