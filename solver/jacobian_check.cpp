#include "solver/jacobian_check.hpp"

#include <algorithm>
#include <cmath>

namespace cablenet {

DenseEvaluator::DenseEvaluator(const BlockRegistry& blocks, std::vector<const Element*> elements)
    : blocks_(&blocks), elements_(std::move(elements)), dofs_(blocks) {
  const auto& eqs = blocks.equations();
  couplings_.resize(eqs.size());
  const int ncol = dofs_.unknowns();
  for (std::size_t e = 0; e < eqs.size(); ++e) {
    for (UnknownBlock u : eqs[e].reads) {
      std::vector<int> slots;
      const int rows = eqs[e].size(), cols = blocks.info(u).size();
      for (int i = 0; i < rows; ++i)
        for (int j = 0; j < cols; ++j)
          slots.push_back((dofs_.equation_offsets()[e] + i) * ncol + dofs_.unknown_offsets()[u.id] + j);
      slot_storage_.push_back(std::move(slots));
    }
  }
  std::size_t k = 0;
  for (std::size_t e = 0; e < eqs.size(); ++e)
    for (UnknownBlock u : eqs[e].reads) couplings_[e].push_back({u.id, slot_storage_[k++].data()});
}

Eigen::VectorXd DenseEvaluator::residual(const TimeLevels& time, const Environment& env,
                                         const Eigen::VectorXd& x, const Eigen::VectorXd& x_old) const {
  Eigen::VectorXd r = Eigen::VectorXd::Zero(dofs_.equations());
  ResidualSink sink;
  sink.bind(r.data(), dofs_.equation_offsets(), nullptr, couplings_);
  EvalContext ctx{time, &env, blocks_, StateView(dofs_.unknown_offsets(), x.data(), x_old.data())};
  for (const Element* e : elements_) e->evaluate(ctx, sink);
  return r;
}

Eigen::VectorXd DenseEvaluator::residual(const TimeLevels& time, const Environment& env,
                                         const Eigen::VectorXd& x, const Eigen::VectorXd& x_old,
                                         Eigen::MatrixXd& jacobian) const {
  Eigen::VectorXd r = Eigen::VectorXd::Zero(dofs_.equations());
  // Row-major dense storage so that slot = row * ncol + col.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> j =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>::Zero(dofs_.equations(),
                                                                                   dofs_.unknowns());
  ResidualSink sink;
  sink.bind(r.data(), dofs_.equation_offsets(), j.data(), couplings_);
  EvalContext ctx{time, &env, blocks_, StateView(dofs_.unknown_offsets(), x.data(), x_old.data())};
  for (const Element* e : elements_) e->evaluate(ctx, sink);
  jacobian = j;
  return r;
}

bool DenseEvaluator::couplings_cover(const Eigen::MatrixXd& fd, double tol, std::string* where) const {
  Eigen::MatrixXi declared = Eigen::MatrixXi::Zero(fd.rows(), fd.cols());
  const auto& eqs = blocks_->equations();
  for (std::size_t e = 0; e < eqs.size(); ++e)
    for (UnknownBlock u : eqs[e].reads)
      for (int i = 0; i < eqs[e].size(); ++i)
        for (int c = 0; c < blocks_->info(u).size(); ++c)
          declared(dofs_.equation_offsets()[e] + i, dofs_.unknown_offsets()[u.id] + c) = 1;
  for (int i = 0; i < fd.rows(); ++i)
    for (int c = 0; c < fd.cols(); ++c)
      if (!declared(i, c) && std::abs(fd(i, c)) > tol) {
        if (where)
          *where = dofs_.describe_equation(*blocks_, i) + " depends on undeclared " +
                   dofs_.describe_unknown(*blocks_, c);
        return false;
      }
  return true;
}

namespace {

/// Column c of the central-difference Jacobian with the absolute step `step`.
Eigen::VectorXd central_column(const DenseEvaluator& ev, const TimeLevels& time, const Environment& env,
                               const Eigen::VectorXd& x, const Eigen::VectorXd& x_old, int c, double step) {
  Eigen::VectorXd xp = x, xm = x;
  xp[c] += step;
  xm[c] -= step;
  return (ev.residual(time, env, xp, x_old) - ev.residual(time, env, xm, x_old)) / (2 * step);
}

}  // namespace

Eigen::MatrixXd central_difference_jacobian(const DenseEvaluator& ev, const TimeLevels& time,
                                            const Environment& env, const Eigen::VectorXd& x,
                                            const Eigen::VectorXd& x_old, double h) {
  const auto& scales = ev.dofs().unknown_scales();
  Eigen::MatrixXd j(ev.dofs().equations(), x.size());
  for (int c = 0; c < x.size(); ++c) j.col(c) = central_column(ev, time, env, x, x_old, c, h * scales[c]);
  return j;
}

JacobianCheck check_jacobian(const DenseEvaluator& ev, const BlockRegistry& blocks, const TimeLevels& time,
                             const Environment& env, const Eigen::VectorXd& x, const Eigen::VectorXd& x_old,
                             double h) {
  JacobianCheck out;
  Eigen::MatrixXd jad;
  const Eigen::VectorXd r0 = ev.residual(time, env, x, x_old, jad);
  out.finite = r0.allFinite() && jad.allFinite();
  const auto& scales = ev.dofs().unknown_scales();
  const auto& eq_scales = ev.dofs().equation_scales();
  auto central = [&](int c, double step) { return central_column(ev, time, env, x, x_old, c, step); };
  // Steps h/100 .. 10 h: an entry passes with the best of them, so neither round-off (small
  // steps) nor curvature (large steps) nor a nearby kink makes an exact derivative fail,
  // while a wrong derivative fails at every step.
  const double factors[] = {0.01, 0.1, 1.0, 10.0};
  Eigen::VectorXd best_err;
  for (int c = 0; c < x.size(); ++c) {
    best_err = Eigen::VectorXd::Constant(x.size() > 0 ? jad.rows() : 0, INFINITY);
    for (double f : factors) {
      const double step = f * h * scales[c];
      const Eigen::VectorXd col = central(c, step);
      // Drag terms such as v|v| are C1 but not C2 at v = 0, where central differences are
      // only first-order accurate; the linear extrapolation (4 D(h/4) - D(h))/3 removes that
      // error exactly and keeps smooth entries second-order.
      const Eigen::VectorXd quarter = central(c, 0.25 * step);
      if (!col.allFinite() || !quarter.allFinite()) out.finite = false;
      for (int i = 0; i < col.size(); ++i) {
        // Error relative to the entry, floored by the natural size of an entry of this row
        // and column so that round-off in near-zero entries does not count.
        const double floor = 1e-6 * eq_scales[i] / scales[c];
        const double extrapolated = (4.0 * quarter[i] - col[i]) / 3.0;
        const double diff = std::min(std::abs(jad(i, c) - col[i]), std::abs(jad(i, c) - extrapolated));
        best_err[i] = std::min(best_err[i], diff / (std::abs(col[i]) + floor));
      }
    }
    for (int i = 0; i < best_err.size(); ++i)
      if (!(best_err[i] <= out.max_error)) {
        out.max_error = best_err[i];
        out.worst = ev.dofs().describe_equation(blocks, i) + " / " + ev.dofs().describe_unknown(blocks, c);
      }
  }
  return out;
}

}  // namespace cablenet
