#include "solver/assembler.hpp"

#include <algorithm>

#include "core/out_of_memory.hpp"

namespace cablenet {

Assembler::Assembler(const Model& model) try
    : model_(&model), elements_(model.elements()), dofs_(model.blocks), pattern_(model.blocks, dofs_) {
  residual_ = Eigen::VectorXd::Zero(dofs_.equations());
  values_.assign(pattern_.nonzeros(), 0.0);
  sink_.bind(residual_.data(), dofs_.equation_offsets(), values_.data(), pattern_.couplings());
  if (fault_injected("the Jacobian pattern")) throw std::bad_alloc();
} catch (const std::bad_alloc&) {
  throw OutOfMemory("the Jacobian pattern (the unknowns' numbering, the sparse matrix and its values)");
}

EvalContext Assembler::context(const TimeLevels& time, const Eigen::VectorXd& x,
                               const Eigen::VectorXd& x_old) const {
  return EvalContext{time, &model_->env, &model_->blocks,
                     StateView(dofs_.unknown_offsets(), x.data(), x_old.data())};
}

void Assembler::assemble(const TimeLevels& time, const Eigen::VectorXd& x, const Eigen::VectorXd& x_old,
                         bool jacobian) {
  residual_.setZero();
  if (jacobian) {
    std::fill(values_.begin(), values_.end(), 0.0);
    sink_.keep_jacobian(values_.data());
  } else {
    sink_.drop_jacobian();
  }
  const EvalContext ctx = context(time, x, x_old);
  for (const Element* e : elements_) e->evaluate(ctx, sink_);
}

}  // namespace cablenet
