#pragma once
// One residual kernel, exact Jacobian by forward-mode autodiff (docs/architecture.md; Ceres'
// AutoDiffCostFunction is the model). A kernel is a generic callable
//     kernel(const S* x, S* r)
// where x is the concatenation of the listed unknown blocks at the new level and r the
// rows of the equation block (zero on entry). The helper instantiates it with Dual<W>
// when the sink wants a Jacobian and with double otherwise, and ADDS the result into
// the sink, so several calls may contribute to one equation block.
#include <array>
#include <cassert>
#include <initializer_list>

#include "core/dual.hpp"
#include "core/eval.hpp"

namespace cablenet {

inline constexpr int kMaxBlockRows = 16;
inline constexpr int kMaxKernelBlocks = 8;

/// Adds rows r (values and exact derivatives with respect to the concatenated blocks)
/// into the sink: the scatter half of add_autodiff, for elements that build their
/// Dual rows themselves (e.g. from per-node parts, elements/cable).
template <int W>
void add_dual_rows(const EvalContext& ctx, ResidualSink& sink, EquationBlock eq,
                   std::initializer_list<UnknownBlock> blocks, const Dual<W>* r) {
  const int rows = ctx.size(eq);
  double* res = sink.residual(eq);
  double* values = sink.values();
  int col0 = 0;
  for (UnknownBlock b : blocks) {
    const int n = ctx.size(b);
    const int* slots = sink.slots(eq, b);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < n; ++j) values[slots[i * n + j]] += r[i].d[col0 + j];
    col0 += n;
  }
  assert(col0 == W);
  for (int i = 0; i < rows; ++i) res[i] += r[i].v;
}

/// Adds residual rows without derivatives (a sink that does not want the Jacobian).
inline void add_rows(const EvalContext& ctx, ResidualSink& sink, EquationBlock eq, const double* r) {
  double* res = sink.residual(eq);
  for (int i = 0, n = ctx.size(eq); i < n; ++i) res[i] += r[i];
}

template <int W, class Kernel>
void add_autodiff(const EvalContext& ctx, ResidualSink& sink, EquationBlock eq,
                  std::initializer_list<UnknownBlock> blocks, Kernel&& kernel) {
  assert(ctx.size(eq) <= kMaxBlockRows);
  assert(static_cast<int>(blocks.size()) <= kMaxKernelBlocks);

  if (!sink.wants_jacobian()) {
    std::array<double, W> x{};
    int k = 0;
    for (UnknownBlock b : blocks) {
      const double* v = ctx.state.cur(b);
      for (int i = 0, n = ctx.size(b); i < n; ++i) x[k++] = v[i];
    }
    assert(k == W);
    std::array<double, kMaxBlockRows> r{};
    kernel(x.data(), r.data());
    add_rows(ctx, sink, eq, r.data());
    return;
  }

  std::array<Dual<W>, W> x;
  int k = 0;
  for (UnknownBlock b : blocks) {
    const double* v = ctx.state.cur(b);
    for (int i = 0, n = ctx.size(b); i < n; ++i, ++k) x[k] = Dual<W>::variable(v[i], k);
  }
  assert(k == W);
  std::array<Dual<W>, kMaxBlockRows> r;
  kernel(x.data(), r.data());
  add_dual_rows<W>(ctx, sink, eq, blocks, r.data());
}

/// Adds a residual that reads no unknowns (a pure function of time or of the old level).
inline void add_constant(const EvalContext& ctx, ResidualSink& sink, EquationBlock eq, const double* values) {
  double* res = sink.residual(eq);
  for (int i = 0, n = ctx.size(eq); i < n; ++i) res[i] += values[i];
}

}  // namespace cablenet
