#include "core/network.hpp"

#include <algorithm>
#include <deque>

namespace cablenet {

int node_index(const Model& model, const NodeElement* node) {
  for (std::size_t i = 0; i < model.nodes.size(); ++i)
    if (model.nodes[i].get() == node) return static_cast<int>(i);
  return -1;
}

int own_port(const Model& model, int i) {
  const int l = model.forest.parent_link[i];
  if (l < 0) return 0;
  const CableLink& link = model.links[l];
  return link.end == model.nodes[i].get() ? link.end_port : link.start_port;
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

namespace {

/// Port of node `n` through which `link` attaches.
int port_at(const CableLink& link, const NodeElement* n) {
  return link.end == n ? link.end_port : link.start_port;
}

/// Adds to `closure`, with `sign`, the path from node n's root down to n that continues
/// through n's port `exit_port`: the forest cables, and every passage through a body from
/// the port it is entered by to the port it is left by.
void add_root_path(const Model& model, const SpanningForest& forest, int n, int exit_port, double sign,
                   ClosurePath& closure) {
  while (true) {
    const NodeElement* node = model.nodes[n].get();
    const int l = forest.parent_link[n];
    if (l < 0) return;  // a root: all its ports at its prescribed point
    const CableLink& link = model.links[l];
    const int entry_port = port_at(link, node);
    if (!node->attachment_points().empty() &&
        node->ports()[entry_port].attachment != node->ports()[exit_port].attachment)
      closure.bodies.push_back({node, entry_port, exit_port, sign});
    const bool n_is_end = link.end == node;
    closure.legs.push_back({link.cable, n_is_end ? sign : -sign});
    const NodeElement* up = n_is_end ? link.start : link.end;
    exit_port = port_at(link, up);
    n = node_index(model, up);
  }
}

}  // namespace

std::unique_ptr<ClosurePath> loop_closure(const Model& model, const SpanningForest& forest, int l) {
  // Root of a -> a -> (cable l) -> b -> root of b equals the separation of the two roots.
  const CableLink& link = model.links[l];
  const int a = node_index(model, link.start), b = node_index(model, link.end);
  auto closure = std::make_unique<ClosurePath>();
  closure->legs.push_back({link.cable, 1.0});
  add_root_path(model, forest, a, link.start_port, 1.0, *closure);
  add_root_path(model, forest, b, link.end_port, -1.0, *closure);
  closure->start_root = model.nodes[forest.root[a]].get();
  closure->end_root = model.nodes[forest.root[b]].get();
  return closure;
}

}  // namespace cablenet
