#include "topologies/loader/steady_feasibility.hpp"

#include <cstdio>
#include <functional>
#include <limits>
#include <queue>
#include <sstream>
#include <string>
#include <vector>

namespace cablenet {

namespace {

std::string vector_text(const Eigen::Vector3d& v) {
  char buf[96];
  // + 0.0 prints -0 as 0.
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", v.x() + 0.0, v.y() + 0.0, v.z() + 0.0);
  return buf;
}

std::string describe(const NodeElement& n) { return std::string(n.type()) + " \"" + n.id() + "\""; }

/// Longest chain of cables from `source`: Dijkstra on max_length(), keeping the link that
/// reached each node so that the path can be named.
struct Reach {
  std::vector<double> length;
  std::vector<int> via_link;
};

Reach reach_from(const Model& model, int source) {
  const int n = static_cast<int>(model.nodes.size());
  Reach r{std::vector<double>(n, std::numeric_limits<double>::infinity()), std::vector<int>(n, -1)};
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  r.length[source] = 0.0;
  queue.push({0.0, source});
  while (!queue.empty()) {
    const auto [d, a] = queue.top();
    queue.pop();
    if (d > r.length[a]) continue;
    // Paths stop at prescribed nodes: each one fixes its own position.
    if (a != source && model.nodes[a]->prescribed()) continue;
    for (std::size_t l = 0; l < model.links.size(); ++l) {
      const CableLink& link = model.links[l];
      const int s = node_index(model, link.start), e = node_index(model, link.end);
      if (s != a && e != a) continue;
      const int b = s == a ? e : s;
      const double through = d + link.cable->max_length();
      if (through < r.length[b]) {
        r.length[b] = through;
        r.via_link[b] = static_cast<int>(l);
        queue.push({through, b});
      }
    }
  }
  return r;
}

}  // namespace

void check_steady_feasibility(const Model& model, const SpanningForest& forest, Diagnostics& diag) {
  const int n = static_cast<int>(model.nodes.size());
  for (int i = 0; i < n; ++i) {
    const NodeElement& root = *model.nodes[i];
    if (!root.prescribed()) continue;
    // Every prescribed node of a network must move with one steady velocity: the forest
    // roots every free node at one of them, and a closing cable ties two roots together.
    for (int l : forest.closing_links) {
      const CableLink& link = model.links[l];
      const int a = forest.root[node_index(model, link.start)], b = forest.root[node_index(model, link.end)];
      if (a != i || b == i) continue;
      const NodeElement& other = *model.nodes[b];
      const Eigen::Vector3d dv = other.steady_velocity() - root.steady_velocity();
      if (dv.norm() > 1e-9 * std::max(1.0, root.steady_velocity().norm()))
        diag.add(other.where(), describe(other) + " moves at " + vector_text(other.steady_velocity()) +
                                    " m/s at the start but " + describe(root) + ", joined to it by cables, at " +
                                    vector_text(root.steady_velocity()) +
                                    " m/s: a steady start needs one common velocity for all the prescribed "
                                    "nodes of a network (the cables between them would have to stretch for ever)");
    }
    // Two fixed points that no chain of cables between them can bridge, even stretched to
    // its breaking load.
    const Reach r = reach_from(model, i);
    for (int j = i + 1; j < n; ++j) {
      const NodeElement& other = *model.nodes[j];
      if (!other.prescribed() || !std::isfinite(r.length[j])) continue;
      const double gap = (other.prescribed_position(0.0) - root.prescribed_position(0.0)).norm();
      if (r.length[j] >= gap) continue;
      std::ostringstream m;
      m << describe(root) << " and " << describe(other) << " are " << gap
        << " m apart, but the longest chain of cables between them reaches only " << r.length[j]
        << " m stretched to breaking (";
      for (int k = j, first = 1; k != i; first = 0) {
        const CableLink& link = model.links[r.via_link[k]];
        m << (first ? "" : ", ") << "cable \"" << link.cable->id() << "\" at " << link.cable->where() << ": "
          << link.cable->length() << " m, at most " << link.cable->max_length() << " m";
        k = node_index(model, link.start) == k ? node_index(model, link.end) : node_index(model, link.start);
      }
      m << "); lengthen the cables or bring the points closer (a cable type's breaking_load sets how far it "
           "stretches)";
      diag.add(other.where(), m.str());
    }
  }
}

}  // namespace cablenet
