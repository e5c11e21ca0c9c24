#pragma once
// The steady start's first guess and the placing of nodes in space (model.md 6):
// leaves first, each cable integrates the steady equations from the body it carries
// up to the node that carries it; then positions from the roots down.
#include <Eigen/Core>

#include "core/model.hpp"
#include "core/network.hpp"
#include "solver/dof_map.hpp"

namespace cablenet {

/// Writes a first guess of every unknown into x for the steady tow of each root's velocity.
void guess_steady_state(const Model& model, const SpanningForest& forest, const DofMap& dofs,
                        Eigen::VectorXd& x);

/// Places every node from its root's position along the forest's cables.
void place_nodes(Model& model, const SpanningForest& forest, const StateView& state, double t0);

/// Position of each end of a link's cable reconstructed along the forest [m].
Eigen::Vector3d reconstructed_end(const CableLink& link, const StateView& state, bool at_end);

}  // namespace cablenet
