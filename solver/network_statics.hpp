#pragma once
// The steady start's first guess for any network (docs/model.md 5.1): the parts that hang
// from one node (a tow behind a ship, a body on a line) are integrated leaves first as
// before; the nodes that sit between two fixed points or on a loop (the "core": a
// junction of a span, a mooring's float, a body towed by two ships) get positions as
// unknowns, each cable between them is solved as a steady span between its placed ends
// (shooting, M31), and Newton moves the core nodes until every one of them is in force
// balance (M32). The Newton solve of the full discrete system then starts next to its
// solution.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "core/network.hpp"
#include "solver/dof_map.hpp"

namespace cablenet {

struct NetworkStaticsReport {
  int core_nodes = 0;   ///< free nodes with position unknowns
  int core_cables = 0;  ///< cables solved as spans between placed ends
  int iterations = 0;   ///< Newton iterations on the core positions
  double residual = 0.0;  ///< largest force imbalance of a core node / its force scale
  bool converged = true;
  std::string failure;  ///< why not, naming the node or cable (empty when converged)
  /// A buoyant body the guess puts above the surface (z < 0), named: no steady state under water.
  std::string above_surface;
  /// A span with no taut shape, named (CableBase::steady_span's kSlackSpan): a slack cable.
  std::string slack;
};

/// The model has no free surface: a buoyant free node above it (z < 0), described with what
/// to change, or "" when there is none (docs/model.md 5.1, "When there is none").
std::string buoyant_node_above_surface(const Model& model);

/// Writes a first guess of every unknown into x for the steady tow of each root's velocity
/// and places every node (forest order, docs/architecture.md).
NetworkStaticsReport guess_steady_state(Model& model, const DofMap& dofs, Eigen::VectorXd& x, double t0);

}  // namespace cablenet
