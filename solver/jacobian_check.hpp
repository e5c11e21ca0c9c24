#pragma once
// The gradient checker every element goes through (tests/conformance): assembles the
// residual and the autodiff Jacobian densely, and compares with central differences.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "core/element.hpp"
#include "solver/dof_map.hpp"

namespace cablenet {

/// Dense evaluation of a set of elements; the test-side twin of the sparse Assembler,
/// sharing ResidualSink and the slot-table convention.
class DenseEvaluator {
 public:
  DenseEvaluator(const BlockRegistry& blocks, std::vector<const Element*> elements);
  const DofMap& dofs() const { return dofs_; }
  /// Residual only.
  Eigen::VectorXd residual(const TimeLevels& time, const Environment& env, const Eigen::VectorXd& x,
                           const Eigen::VectorXd& x_old) const;
  /// Residual and autodiff Jacobian (rows: equations, columns: unknowns).
  Eigen::VectorXd residual(const TimeLevels& time, const Environment& env, const Eigen::VectorXd& x,
                           const Eigen::VectorXd& x_old, Eigen::MatrixXd& jacobian) const;
  /// True when every Jacobian entry lies inside a declared coupling.
  bool couplings_cover(const Eigen::MatrixXd& fd_jacobian, double tol, std::string* where) const;

 private:
  const BlockRegistry* blocks_;
  std::vector<const Element*> elements_;
  DofMap dofs_;
  std::vector<std::vector<int>> slot_storage_;
  std::vector<std::vector<ResidualSink::Coupling>> couplings_;
};

struct JacobianCheck {
  double max_error = 0.0;  ///< max |J_ad - J_fd| / (|J_fd| + scale)
  std::string worst;       ///< "equation ... / unknown ..."
  bool finite = true;      ///< no NaN/Inf in residual or Jacobian
};

/// Central-difference Jacobian at x with the step h * scale_k for unknown k: the matrix
/// couplings_cover is given, built from the same differences check_jacobian compares with.
Eigen::MatrixXd central_difference_jacobian(const DenseEvaluator& ev, const TimeLevels& time,
                                            const Environment& env, const Eigen::VectorXd& x,
                                            const Eigen::VectorXd& x_old, double h = 1e-6);

/// Compares autodiff with central differences at x (steps h_k = f h scale_k, f = 0.01 .. 10,
/// each with its exact-at-a-kink extrapolation; an entry passes with the best of them). The
/// one metric of every conformance test: |J_ad - J_fd| / (|J_fd| + 1e-6 scale_row / scale_col).
JacobianCheck check_jacobian(const DenseEvaluator& ev, const BlockRegistry& blocks, const TimeLevels& time,
                             const Environment& env, const Eigen::VectorXd& x, const Eigen::VectorXd& x_old,
                             double h = 1e-6);

}  // namespace cablenet
