#include "solver/static_pivot_lu.hpp"

#include <algorithm>
#include <cmath>

namespace cablenet {

namespace {

/// Keeps the entries of the CSC matrix (start, rows) that `keep(row, column)` accepts, in
/// `out`, with each column's rows ascending when `sorted`.
template <class Keep>
void filter_columns(int n, const std::vector<int>& start, const std::vector<int>& rows, Keep keep,
                    bool sorted, std::vector<int>& out_start, std::vector<int>& out_rows) {
  out_start.assign(n + 1, 0);
  out_rows.clear();
  for (int j = 0; j < n; ++j) {
    for (int p = start[j]; p < start[j + 1]; ++p)
      if (keep(rows[p], j)) out_rows.push_back(rows[p]);
    if (sorted) std::sort(out_rows.begin() + out_start[j], out_rows.end());
    out_start[j + 1] = static_cast<int>(out_rows.size());
  }
}

}  // namespace

void StaticPivotLu::clear() { *this = StaticPivotLu(); }

bool StaticPivotLu::build(int n, const int* col_ptr, const int* row_index, klu_symbolic* symbolic,
                          klu_numeric** numeric, klu_common* common) {
  clear();
  n_ = n;
  const int nblocks = symbolic->nblocks;
  std::vector<int> lp(n + 1), li((*numeric)->lnz), up(n + 1), ui((*numeric)->unz);
  row_perm_.resize(n);
  col_perm_.resize(n);
  block_start_.resize(nblocks + 1);
  {
    // KLU extracts patterns only with their values; both, and KLU's own factors, are freed
    // before ours are built, so that three copies of the factors never coexist (peak memory).
    std::vector<double> lx(li.size()), ux(ui.size());
    if (!klu_extract(*numeric, symbolic, lp.data(), li.data(), lx.data(), up.data(), ui.data(), ux.data(),
                     nullptr, nullptr, nullptr, row_perm_.data(), col_perm_.data(), nullptr,
                     block_start_.data(), common))
      return false;
  }
  klu_free_numeric(numeric, common);

  // Block of each permuted column, and the inverse row permutation.
  std::vector<int> block_first(n), row_inverse(n);
  for (int b = 0; b < nblocks; ++b)
    for (int k = block_start_[b]; k < block_start_[b + 1]; ++k) block_first[k] = block_start_[b];
  for (int k = 0; k < n; ++k) row_inverse[row_perm_[k]] = k;

  // L and U without their diagonals; U's rows ascending, the order of left-looking elimination.
  filter_columns(
      n, lp, li, [](int i, int j) { return i > j; }, false, lower_.start, lower_.rows);
  filter_columns(
      n, up, ui, [](int i, int j) { return i < j; }, true, upper_.start, upper_.rows);
  std::vector<int>().swap(li);
  std::vector<int>().swap(ui);
  // The solves carry the entry next to the diagonal (L(j+1, j), U(j-1, j)) in a register:
  // it is on the dependency chain from one column to the next, which a store and a reload
  // would lengthen. So L(j+1, j) goes first in its column (the elimination does not mind the
  // order of L's rows) and U(j-1, j) is last in its ascending column anyway.
  next_first_.assign(n, 0);
  previous_last_.assign(n, 0);
  for (int j = 0; j < n; ++j) {
    const auto begin = lower_.rows.begin() + lower_.start[j], end = lower_.rows.begin() + lower_.start[j + 1];
    const auto next = std::find(begin, end, j + 1);
    if (next != end) {
      std::iter_swap(begin, next);
      next_first_[j] = 1;
    }
    previous_last_[j] =
        upper_.start[j + 1] > upper_.start[j] && upper_.rows[upper_.start[j + 1] - 1] == j - 1;
  }
  lower_.values.assign(lower_.rows.size(), 0.0);
  upper_.values.assign(upper_.rows.size(), 0.0);
  next_below_.assign(n, 0.0);
  previous_above_.assign(n, 0.0);

  // Where each entry of A goes: its permuted column's dense work vector (rows within the
  // diagonal block) or the off-diagonal block part.
  scatter_start_.assign(n + 1, 0);
  scatter_value_.clear();
  scatter_row_.clear();
  offdiag_.start.assign(n + 1, 0);
  offdiag_.rows.clear();
  for (int j = 0; j < n; ++j) {
    const int column = col_perm_[j];
    for (int p = col_ptr[column]; p < col_ptr[column + 1]; ++p) {
      const int row = row_inverse[row_index[p]];
      scatter_value_.push_back(p);
      scatter_row_.push_back(row);
      if (row < block_first[j]) offdiag_.rows.push_back(row);
    }
    scatter_start_[j + 1] = static_cast<int>(scatter_value_.size());
    offdiag_.start[j + 1] = static_cast<int>(offdiag_.rows.size());
  }
  offdiag_.values.assign(offdiag_.rows.size(), 0.0);
  inverse_diagonal_.assign(n, 0.0);
  work_.assign(n, 0.0);
  solve_work_.assign(n, 0.0);
  ready_ = true;
  return true;
}

bool StaticPivotLu::refactor(const double* values) {
  double* w = work_.data();
  const int* li = lower_.rows.data();
  double* lx = lower_.values.data();
  const int* ui = upper_.rows.data();
  double* ux = upper_.values.data();
  double* fx = offdiag_.values.data();
  int f = 0;
  bool ok = true;
  for (std::size_t b = 0; b + 1 < block_start_.size(); ++b) {
    const int first = block_start_[b];
    for (int j = first; j < block_start_[b + 1]; ++j) {
      for (int s = scatter_start_[j]; s < scatter_start_[j + 1]; ++s) {
        const int row = scatter_row_[s];
        if (row >= first)
          w[row] = values[scatter_value_[s]];
        else
          fx[f++] = values[scatter_value_[s]];
      }
      // x = L \ A(:,j) over the rows of U(:,j), in ascending (topological) order.
      for (int q = upper_.start[j]; q < upper_.start[j + 1]; ++q) {
        const int k = ui[q];
        const double ukj = w[k];
        w[k] = 0.0;
        ux[q] = ukj;
        for (int t = lower_.start[k]; t < lower_.start[k + 1]; ++t) w[li[t]] -= lx[t] * ukj;
      }
      const double pivot = w[j];
      w[j] = 0.0;
      if (!(pivot != 0.0 && std::isfinite(pivot))) ok = false;
      const double inverse = 1.0 / pivot;
      inverse_diagonal_[j] = inverse;
      for (int t = lower_.start[j]; t < lower_.start[j + 1]; ++t) {
        lx[t] = w[li[t]] * inverse;
        w[li[t]] = 0.0;
      }
      next_below_[j] = next_first_[j] ? lx[lower_.start[j]] : 0.0;
      previous_above_[j] = previous_last_[j] ? ux[upper_.start[j + 1] - 1] : 0.0;
    }
  }
  return ok;
}

void StaticPivotLu::solve(double* rhs) {
  double* y = solve_work_.data();
  for (int k = 0; k < n_; ++k) y[k] = rhs[row_perm_[k]];
  const int* li = lower_.rows.data();
  const double* lx = lower_.values.data();
  const int* ui = upper_.rows.data();
  const double* ux = upper_.values.data();
  const int* fi = offdiag_.rows.data();
  const double* fx = offdiag_.values.data();
  // Block back substitution: the last block first, then its coupling to earlier blocks.
  for (std::size_t b = block_start_.size() - 1; b-- > 0;) {
    const int first = block_start_[b], end = block_start_[b + 1];
    double carry = 0.0;  // L(j, j-1) y_j-1, not yet taken from y_j
    for (int j = first; j < end; ++j) {
      const double yj = y[j] - carry;
      y[j] = yj;
      for (int t = lower_.start[j] + next_first_[j]; t < lower_.start[j + 1]; ++t) y[li[t]] -= lx[t] * yj;
      carry = next_below_[j] * yj;
    }
    carry = 0.0;  // U(j, j+1) x_j+1, not yet taken from y_j
    for (int j = end - 1; j >= first; --j) {
      const double xj = (y[j] - carry) * inverse_diagonal_[j];
      y[j] = xj;
      for (int q = upper_.start[j]; q < upper_.start[j + 1] - previous_last_[j]; ++q) y[ui[q]] -= ux[q] * xj;
      carry = previous_above_[j] * xj;
    }
    for (int j = first; j < end; ++j) {
      const double yj = y[j];
      for (int t = offdiag_.start[j]; t < offdiag_.start[j + 1]; ++t) y[fi[t]] -= fx[t] * yj;
    }
  }
  for (int k = 0; k < n_; ++k) rhs[col_perm_[k]] = y[k];
}

double StaticPivotLu::reciprocal_pivot_growth(const double* values) const {
  double growth = 1.0;
  for (std::size_t b = 0; b + 1 < block_start_.size(); ++b) {
    const int first = block_start_[b];
    for (int j = first; j < block_start_[b + 1]; ++j) {
      double a_max = 0.0, u_max = 1.0 / std::abs(inverse_diagonal_[j]);
      for (int s = scatter_start_[j]; s < scatter_start_[j + 1]; ++s)
        if (scatter_row_[s] >= first) a_max = std::max(a_max, std::abs(values[scatter_value_[s]]));
      for (int q = upper_.start[j]; q < upper_.start[j + 1]; ++q)
        u_max = std::max(u_max, std::abs(upper_.values[q]));
      if (u_max > 0.0) growth = std::min(growth, a_max / u_max);
    }
  }
  return growth;
}

}  // namespace cablenet
