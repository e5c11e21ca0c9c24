#include "solver/klu_solver.hpp"

#include <new>
#include <stdexcept>

namespace cablenet {

namespace {
// Below this reciprocal pivot growth the pivots chosen for an earlier matrix are no
// longer trustworthy and KLU is asked to pivot afresh (SUNDIALS' KLU interface does the same).
constexpr double kMinPivotGrowth = 1e-10;

/// Puts the n values v into `held`: in place, unless another owner (a checkpoint's Memory,
/// or the other matrix of the pair) still reads the matrix it holds.
void keep(std::shared_ptr<std::vector<double>>& held, const double* v, std::size_t n) {
  if (!held || held.use_count() > 1) held = std::make_shared<std::vector<double>>();
  held->assign(v, v + n);
}
}  // namespace

KluSolver::KluSolver() { klu_defaults(&common_); }

KluSolver::~KluSolver() {
  if (symbolic_) klu_free_symbolic(&symbolic_, &common_);
}

void KluSolver::forget_pivots() {
  lu_.clear();
  pivot_values_.reset();
  values_.reset();
  refactored_ = false;
}

void KluSolver::analyze(int n, const int* col_ptr, const int* row_index) {
  forget_pivots();
  if (symbolic_) klu_free_symbolic(&symbolic_, &common_);
  n_ = n;
  col_ptr_ = col_ptr;
  row_index_ = row_index;
  symbolic_ = klu_analyze(n, const_cast<int*>(col_ptr), const_cast<int*>(row_index), &common_);
  if (!symbolic_ && common_.status == KLU_OUT_OF_MEMORY) throw std::bad_alloc();  // the caller says of what
  if (!symbolic_)
    throw std::runtime_error("KLU symbolic analysis failed (status " + std::to_string(common_.status) + ")");
}

bool KluSolver::factor(const double* values, bool check_growth) {
  const std::size_t nnz = static_cast<std::size_t>(col_ptr_[n_]);
  if (lu_.ready()) {
    if (lu_.refactor(values)) {
      keep(values_, values, nnz);
      refactored_ = true;
      if (!check_growth || !pivots_suspect(values)) {
        ++refactorisations_;
        return true;
      }
    }
    forget_pivots();
  }
  ++full_factorisations_;
  if (!pivot(values) || !lu_.refactor(values)) {
    forget_pivots();
    return false;
  }
  keep(pivot_values_, values, nnz);
  values_ = pivot_values_;  // not refactored: one matrix, held twice
  refactored_ = false;
  return true;
}

bool KluSolver::pivot(const double* values) {
  klu_numeric* numeric = klu_factor(const_cast<int*>(col_ptr_), const_cast<int*>(row_index_),
                                    const_cast<double*>(values), symbolic_, &common_);
  if (!numeric && common_.status == KLU_OUT_OF_MEMORY) throw std::bad_alloc();
  const bool ok = numeric != nullptr && common_.status == KLU_OK &&
                  lu_.build(n_, col_ptr_, row_index_, symbolic_, &numeric, &common_);
  // Only the pivots and patterns are kept (build frees KLU's factors): lu_ recomputes them.
  if (numeric) klu_free_numeric(&numeric, &common_);
  return ok;
}

bool KluSolver::restore(const Memory& m) {
  forget_pivots();
  if (!m.pivot_values || m.pivot_values->empty()) return true;
  const std::vector<double>& pivot_values = *m.pivot_values;
  const std::vector<double>& values = m.refactored && m.values ? *m.values : pivot_values;
  const std::size_t nnz = static_cast<std::size_t>(col_ptr_[n_]);
  if (pivot_values.size() != nnz || values.size() != nnz) return false;
  // The same calls as factor() made: pivots from pivot_values, factors of values.
  if (!pivot(pivot_values.data()) || !lu_.refactor(values.data())) {
    forget_pivots();
    return false;
  }
  // Copies (the next factor() writes into them); the checkpoint's are freed after the restore.
  keep(pivot_values_, pivot_values.data(), nnz);
  if (m.refactored)
    keep(values_, values.data(), nnz);
  else
    values_ = pivot_values_;
  refactored_ = m.refactored;
  return true;
}

bool KluSolver::pivots_suspect(const double* values) const {
  if (!lu_.ready() || !refactored_) return false;
  return !(lu_.reciprocal_pivot_growth(values) > kMinPivotGrowth);
}

bool KluSolver::solve(double* rhs) {
  if (!lu_.ready()) return false;
  lu_.solve(rhs);
  return true;
}

}  // namespace cablenet
