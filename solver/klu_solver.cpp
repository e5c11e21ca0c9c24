#include "solver/klu_solver.hpp"

#include <stdexcept>

namespace cablenet {

namespace {
// Below this reciprocal pivot growth the pivots chosen for an earlier matrix are no
// longer trustworthy and KLU is asked to pivot afresh (SUNDIALS' KLU interface does the same).
constexpr double kMinPivotGrowth = 1e-10;
}  // namespace

KluSolver::KluSolver() {
  klu_defaults(&common_);
  scale_ = common_.scale;
}

KluSolver::~KluSolver() {
  free_numeric();
  if (symbolic_) klu_free_symbolic(&symbolic_, &common_);
}

void KluSolver::free_numeric() {
  if (numeric_) klu_free_numeric(&numeric_, &common_);
  numeric_ = nullptr;
  memory_ = Memory{};
}

void KluSolver::analyze(int n, const int* col_ptr, const int* row_index) {
  free_numeric();
  if (symbolic_) klu_free_symbolic(&symbolic_, &common_);
  n_ = n;
  col_ptr_ = col_ptr;
  row_index_ = row_index;
  symbolic_ = klu_analyze(n, const_cast<int*>(col_ptr), const_cast<int*>(row_index), &common_);
  if (!symbolic_)
    throw std::runtime_error("KLU symbolic analysis failed (status " + std::to_string(common_.status) + ")");
}

bool KluSolver::factor(const double* values, bool check_growth) {
  double* ax = const_cast<double*>(values);
  int* ap = const_cast<int*>(col_ptr_);
  int* ai = const_cast<int*>(row_index_);
  const int nnz = col_ptr_[n_];
  if (numeric_) {
    // The pivots are fixed: row scaling would only change rounding, so the refactorisation
    // is unscaled; scale < 0 also skips klu_scale's O(nnz) check of the (unchanged) pattern.
    common_.scale = -1;
    const bool ok = klu_refactor(ap, ai, ax, symbolic_, numeric_, &common_) && common_.status == KLU_OK;
    common_.scale = scale_;
    if (ok) {
      memory_.values.assign(values, values + nnz);
      memory_.refactored = true;
      if (!check_growth || !pivots_suspect(values)) {
        ++refactorisations_;
        return true;
      }
    }
    free_numeric();
  }
  numeric_ = klu_factor(ap, ai, ax, symbolic_, &common_);
  ++full_factorisations_;
  if (numeric_ == nullptr || common_.status != KLU_OK) return false;
  memory_.pivot_values.assign(values, values + nnz);
  memory_.values = memory_.pivot_values;
  memory_.refactored = false;
  return true;
}

bool KluSolver::restore(const Memory& m) {
  free_numeric();
  if (m.pivot_values.empty()) return true;
  const std::size_t nnz = static_cast<std::size_t>(col_ptr_[n_]);
  if (m.pivot_values.size() != nnz || m.values.size() != nnz) return false;
  int* ap = const_cast<int*>(col_ptr_);
  int* ai = const_cast<int*>(row_index_);
  // The same calls with the same settings as factor() made them.
  numeric_ = klu_factor(ap, ai, const_cast<double*>(m.pivot_values.data()), symbolic_, &common_);
  if (numeric_ == nullptr || common_.status != KLU_OK) return false;
  if (m.refactored) {
    common_.scale = -1;
    const bool ok =
        klu_refactor(ap, ai, const_cast<double*>(m.values.data()), symbolic_, numeric_, &common_) &&
        common_.status == KLU_OK;
    common_.scale = scale_;
    if (!ok) {
      free_numeric();
      return false;
    }
  }
  memory_ = m;
  return true;
}

bool KluSolver::pivots_suspect(const double* values) {
  if (!numeric_ || !memory_.refactored) return false;
  double* ax = const_cast<double*>(values);
  return !(klu_rgrowth(const_cast<int*>(col_ptr_), const_cast<int*>(row_index_), ax, symbolic_, numeric_,
                       &common_) &&
           common_.rgrowth > kMinPivotGrowth);
}

bool KluSolver::solve(double* rhs) {
  if (!numeric_) return false;
  return klu_solve(symbolic_, numeric_, n_, 1, rhs, &common_) != 0;
}

double KluSolver::rcond() {
  if (!numeric_) return 0.0;
  klu_rcond(symbolic_, numeric_, &common_);
  return common_.rcond;
}

}  // namespace cablenet
