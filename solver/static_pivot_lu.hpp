#pragma once
// Numeric LU factorisation and solves with pivots fixed in advance: P A Q = L U block by
// block, with the row and column permutations, the block triangular form and the patterns
// of L and U taken from a KLU factorisation of an earlier matrix of the same pattern.
//
// Why not klu_refactor and klu_solve: for the small systems of a towed cable (255 unknowns
// for the paper's tow) KLU's packed per-block storage costs about twelve instructions per
// factor nonzero in a solve; here the patterns are plain compressed columns, sorted once, and
// the matrix entries go to their places through a scatter table built once (docs/performance.md,
// session 4). The arithmetic is the same left-looking elimination (Gilbert & Peierls, as KLU's
// kernel, without the search).
#include <klu.h>

#include <vector>

namespace cablenet {

class StaticPivotLu {
 public:
  /// Takes the permutations, blocks and factor patterns of KLU's factorisation `*numeric`
  /// of the n x n CSC pattern (col_ptr, row_index) and frees it (*numeric = null) once they
  /// are out. False if KLU cannot extract them (then *numeric is left to the caller).
  bool build(int n, const int* col_ptr, const int* row_index, klu_symbolic* symbolic, klu_numeric** numeric,
             klu_common* common);
  bool ready() const { return ready_; }
  /// Drops the factors and frees their storage, so that the next KLU factorisation (fresh
  /// pivots) does not coexist with them (peak memory: 3 MB at 18 000 unknowns).
  void clear();

  /// Factorises the matrix with values Ax (the pattern given to build()) on the fixed pivots;
  /// false when a pivot is zero or not finite.
  bool refactor(const double* values);
  /// Solves A x = b in place with the last refactor().
  void solve(double* rhs);
  /// Reciprocal pivot growth of the last refactor() of `values`: min over columns of
  /// max |A(:,j) in its block| / max |U(:,j)| (what klu_rgrowth computes, unscaled).
  double reciprocal_pivot_growth(const double* values) const;
  /// Diagonal blocks of the block triangular form.
  int blocks() const { return ready_ ? static_cast<int>(block_start_.size()) - 1 : 0; }
  /// Nonzeros of L and U (off the diagonal) and of the off-diagonal blocks.
  std::size_t factor_nonzeros() const {
    return lower_.rows.size() + upper_.rows.size() + offdiag_.rows.size();
  }

 private:
  /// A compressed-column matrix (pattern and values) in the permuted numbering.
  struct Columns {
    std::vector<int> start, rows;
    std::vector<double> values;
  };
  bool ready_ = false;
  int n_ = 0;
  std::vector<int> row_perm_;     ///< P: permuted row k is row row_perm_[k] of A
  std::vector<int> col_perm_;     ///< Q: permuted column k is column col_perm_[k] of A
  std::vector<int> block_start_;  ///< R: block b is permuted rows/columns [R[b], R[b+1])
  /// Per permuted column: the entries of A in it, as (index into values, permuted row).
  std::vector<int> scatter_start_, scatter_value_, scatter_row_;
  Columns lower_;    ///< L below the (unit) diagonal, within each diagonal block
  Columns upper_;    ///< U above the diagonal within each block, rows ascending
  Columns offdiag_;  ///< entries of P A Q above the diagonal blocks, in scatter order
  /// 1 / U's diagonal: the solve multiplies, a division would lengthen its dependency chain.
  std::vector<double> inverse_diagonal_;
  /// Per column: 1 when L(j+1, j) is stored (first in its column) / U(j-1, j) is (last), and
  /// their values (0 when not stored), which the solves keep in a register.
  std::vector<int> next_first_, previous_last_;
  std::vector<double> next_below_, previous_above_;
  std::vector<double> work_;        ///< the refactorisation's dense column, all zero between uses
  std::vector<double> solve_work_;  ///< the solves' permuted right-hand side
};

}  // namespace cablenet
