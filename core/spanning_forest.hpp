#pragma once
// The spanning forest of a model's network, rooted at every prescribed-motion node (ship,
// anchor). The builder computes it once (core/network.hpp build_forest) and keeps it in the
// Model; the steady start, the placement of nodes and the results writer all read that one.
#include <vector>

namespace cablenet {

struct SpanningForest {
  std::vector<int> order;                              ///< node indices, roots first, then breadth first
  std::vector<int> parent_link;                        ///< per node: link to its parent (-1 for roots)
  std::vector<int> root;                               ///< per node: its root node index
  std::vector<int> closing_links;                      ///< links not in the forest: each closes a loop
  std::vector<std::vector<int>> unreached_components;  ///< node indices of components with no root
};

}  // namespace cablenet
