#pragma once
// The graph of a model: nodes joined by cables. A spanning forest rooted at every
// prescribed-motion node (ship, anchor) orders the steady-start guess (leaves first),
// the placement of nodes (roots first), and tells which cables close a loop and so
// need a geometric closure in the steady problem (docs/model.md, "Geometric closure").
#include <string>
#include <vector>

#include "core/model.hpp"

namespace cablenet {

struct SpanningForest {
  std::vector<int> order;                              ///< node indices, roots first, then breadth first
  std::vector<int> parent_link;                        ///< per node: link to its parent (-1 for roots)
  std::vector<int> root;                               ///< per node: its root node index
  std::vector<int> closing_links;                      ///< links not in the forest: each closes a loop
  std::vector<std::vector<int>> unreached_components;  ///< node indices of components with no root
};

/// Index of a node in model.nodes.
int node_index(const Model& model, const NodeElement* node);

/// Multi-source breadth-first forest over model.links (needs links filled, not ports).
SpanningForest build_forest(const Model& model);

/// Signed cable legs from node `n`'s root down to `n` along the forest.
std::vector<ClosurePath::Leg> path_from_root(const Model& model, const SpanningForest& forest, int n);

}  // namespace cablenet
