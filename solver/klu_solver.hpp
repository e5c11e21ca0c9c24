#pragma once
// A thin wrapper of SuiteSparse KLU used properly (DESIGN.md): symbolic analysis once
// per pattern, a full factorisation first, klu_refactor after (same pivots, no row
// scaling: with the pivots fixed it would not change them), and a fresh factorisation
// when the reciprocal pivot growth says the old pivots went bad. The growth check is an
// O(nnz) pass; callers that can tell a bad factorisation from its Newton step (modified
// Newton) ask for it only then (pivots_suspect).
#include <klu.h>

#include <vector>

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
  /// True when the last factor() reused earlier pivots (klu_refactor) and the reciprocal
  /// pivot growth of that factorisation of `values` (the same values) is below 1e-10.
  bool pivots_suspect(const double* values);
  /// Solves A x = b in place.
  bool solve(double* rhs);
  /// Reciprocal condition estimate of the last factorisation (cheap).
  double rcond();
  int full_factorisations() const { return full_factorisations_; }
  int refactorisations() const { return refactorisations_; }
  /// Drops the numeric factorisation and its pivots: the next factor() chooses pivots afresh.
  void forget_pivots() { free_numeric(); }

  /// What the current factorisation was computed from: the values of the last full
  /// factorisation (which chose the pivots) and of the last factor() (refactorised with
  /// those pivots). Both empty when there is no factorisation. KLU's factors are a
  /// deterministic function of these, so restore() rebuilds them bit for bit (checkpoints).
  struct Memory {
    std::vector<double> pivot_values, values;
    bool refactored = false;  ///< values were refactorised (else they are pivot_values, factorised)
  };
  const Memory& memory() const { return memory_; }
  /// Rebuilds the factorisation a memory() describes; false if KLU refuses it.
  bool restore(const Memory& m);

 private:
  void free_numeric();
  klu_common common_;
  klu_symbolic* symbolic_ = nullptr;
  klu_numeric* numeric_ = nullptr;
  int n_ = 0;
  const int* col_ptr_ = nullptr;
  const int* row_index_ = nullptr;
  int scale_ = 2;  ///< KLU's row scaling of full factorisations (its default, max)
  int full_factorisations_ = 0;
  int refactorisations_ = 0;
  Memory memory_;
};

}  // namespace cablenet
