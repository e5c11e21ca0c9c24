#pragma once
// Gathers every element's residual rows and Jacobian blocks into the fixed sparse
// pattern. Owns all storage; nothing is allocated per evaluation.
#include <Eigen/Core>
#include <vector>

#include "core/model.hpp"
#include "solver/dof_map.hpp"
#include "solver/sparsity.hpp"

namespace cablenet {

class Assembler {
 public:
  explicit Assembler(const Model& model);
  const DofMap& dofs() const { return dofs_; }
  const SparsityPattern& pattern() const { return pattern_; }

  /// Residual (and Jacobian values when `jacobian`) at iterate x, previous level x_old.
  void assemble(const TimeLevels& time, const Eigen::VectorXd& x, const Eigen::VectorXd& x_old,
                bool jacobian);
  const Eigen::VectorXd& residual() const { return residual_; }
  const std::vector<double>& values() const { return values_; }
  EvalContext context(const TimeLevels& time, const Eigen::VectorXd& x, const Eigen::VectorXd& x_old) const;

 private:
  const Model* model_;
  std::vector<const Element*> elements_;
  DofMap dofs_;
  SparsityPattern pattern_;
  Eigen::VectorXd residual_;
  std::vector<double> values_;
  ResidualSink sink_;
};

}  // namespace cablenet
