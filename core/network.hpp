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

/// The geometric closure (docs/model.md M9) of the loop that the closing link `l` makes with
/// the forest: its cable, the forest paths from the roots of its two ends, and the passages
/// through bodies whose ports attach at different points (a vehicle's bridle).
std::unique_ptr<ClosurePath> loop_closure(const Model& model, const SpanningForest& forest, int l);

}  // namespace cablenet
