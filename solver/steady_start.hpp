#pragma once
// Placing nodes in space along the forest's cables, roots first (the steady start's guess
// itself is solver/network_statics.hpp).
#include <Eigen/Core>

#include "core/model.hpp"
#include "core/network.hpp"
#include "solver/dof_map.hpp"

namespace cablenet {

/// Places every node from its root's position along the model's forest (walk_forest).
void place_nodes(Model& model, const StateView& state, double t0);

/// Position of each end of a link's cable reconstructed along the forest [m].
Eigen::Vector3d reconstructed_end(const CableLink& link, const StateView& state, bool at_end);

}  // namespace cablenet
