#include "core/network.hpp"

#include <algorithm>
#include <deque>

namespace cablenet {

int node_index(const Model& model, const NodeElement* node) {
  for (std::size_t i = 0; i < model.nodes.size(); ++i)
    if (model.nodes[i].get() == node) return static_cast<int>(i);
  return -1;
}

SpanningForest build_forest(const Model& model) {
  const int n = static_cast<int>(model.nodes.size());
  SpanningForest f;
  f.parent_link.assign(n, -1);
  f.root.assign(n, -1);
  std::vector<std::vector<int>> adjacent(n);
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    adjacent[node_index(model, model.links[l].start)].push_back(static_cast<int>(l));
    adjacent[node_index(model, model.links[l].end)].push_back(static_cast<int>(l));
  }
  std::vector<bool> in_tree(model.links.size(), false);
  std::deque<int> queue;
  for (int i = 0; i < n; ++i)
    if (model.nodes[i]->prescribed()) {
      f.root[i] = i;
      queue.push_back(i);
      f.order.push_back(i);
    }
  while (!queue.empty()) {
    const int a = queue.front();
    queue.pop_front();
    for (int l : adjacent[a]) {
      if (in_tree[l]) continue;
      const CableLink& link = model.links[l];
      const int b =
          node_index(model, link.start) == a ? node_index(model, link.end) : node_index(model, link.start);
      if (f.root[b] >= 0) continue;
      in_tree[l] = true;
      f.parent_link[b] = l;
      f.root[b] = f.root[a];
      f.order.push_back(b);
      queue.push_back(b);
    }
  }
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    const int a = node_index(model, model.links[l].start), b = node_index(model, model.links[l].end);
    if (!in_tree[l] && f.root[a] >= 0 && f.root[b] >= 0) f.closing_links.push_back(static_cast<int>(l));
  }
  // Components without any prescribed node: collect them for an error message.
  std::vector<bool> seen(n, false);
  for (int i = 0; i < n; ++i) {
    if (f.root[i] >= 0 || seen[i]) continue;
    std::vector<int> comp;
    std::deque<int> q{i};
    seen[i] = true;
    while (!q.empty()) {
      const int a = q.front();
      q.pop_front();
      comp.push_back(a);
      for (int l : adjacent[a]) {
        const int s = node_index(model, model.links[l].start), e = node_index(model, model.links[l].end);
        for (int b : {s, e})
          if (!seen[b]) {
            seen[b] = true;
            q.push_back(b);
          }
      }
    }
    f.unreached_components.push_back(comp);
  }
  return f;
}

std::vector<ClosurePath::Leg> path_from_root(const Model& model, const SpanningForest& forest, int n) {
  std::vector<ClosurePath::Leg> legs;
  while (forest.parent_link[n] >= 0) {
    const CableLink& link = model.links[forest.parent_link[n]];
    const bool n_is_end = link.end == model.nodes[n].get();
    legs.push_back({link.cable, n_is_end ? 1.0 : -1.0});
    n = node_index(model, n_is_end ? link.start : link.end);
  }
  std::reverse(legs.begin(), legs.end());
  return legs;
}

}  // namespace cablenet
