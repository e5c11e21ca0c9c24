#pragma once
// The graph of a model: nodes joined by cables. A spanning forest rooted at every
// prescribed-motion node (ship, anchor) orders the steady-start guess (leaves first),
// the placement of nodes (roots first), and tells which cables close a loop and so
// need a geometric closure in the steady problem (docs/model.md, "Geometric closure").
#include <memory>
#include <string>
#include <vector>

#include "core/model.hpp"

namespace cablenet {

/// Index of a node in model.nodes.
int node_index(const Model& model, const NodeElement* node);

/// Multi-source breadth-first forest over model.links (needs links filled, not ports). The
/// builder stores it in Model::forest; everything else reads that one.
SpanningForest build_forest(const Model& model);

/// A node's parent cable in the model's forest, seen from the node.
struct ForestEdge {
  int node = -1;    ///< index in model.nodes
  int parent = -1;  ///< the node at the cable's other end
  const CableLink* link = nullptr;
  bool node_at_end = false;  ///< the node holds the cable's end (its parent the start)
  int own_port = -1;         ///< the node's port on the cable
  int parent_port = -1;      ///< the parent's port on the cable
};

/// The port of node `i` on its parent cable in the model's forest (0 for a root).
int own_port(const Model& model, int i);

/// The one walk that rebuilds positions along the model's forest: roots first
/// (`at_root(i)`), then every other node after its parent (`along(edge)`), so that a node's
/// position follows from its parent's along the cable between them. The place_nodes of the
/// steady start and the results writer's reconstruction both walk through it.
template <class AtRoot, class Along>
void walk_forest(const Model& model, AtRoot&& at_root, Along&& along) {
  const SpanningForest& f = model.forest;
  for (int i : f.order) {
    const int l = f.parent_link[i];
    if (l < 0) {
      at_root(i);
      continue;
    }
    const CableLink& link = model.links[l];
    const bool at_end = link.end == model.nodes[i].get();
    along(ForestEdge{i, node_index(model, at_end ? link.start : link.end), &link, at_end,
                     at_end ? link.end_port : link.start_port, at_end ? link.start_port : link.end_port});
  }
}

/// The geometric closure (docs/model.md M9) of the loop that the closing link `l` makes with
/// the forest: its cable, the forest paths from the roots of its two ends, and the passages
/// through bodies whose ports attach at different points (a vehicle's bridle).
std::unique_ptr<ClosurePath> loop_closure(const Model& model, const SpanningForest& forest, int l);

}  // namespace cablenet
