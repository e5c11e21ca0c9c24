#include "solver/steady_start.hpp"

#include <vector>

namespace cablenet {

void guess_steady_state(const Model& model, const SpanningForest& forest, const DofMap& dofs,
                        Eigen::VectorXd& x) {
  const int n = static_cast<int>(model.nodes.size());
  const auto& offsets = dofs.unknown_offsets();
  std::vector<Eigen::Vector3d> child_pull(n, Eigen::Vector3d::Zero());
  auto velocity_of = [&](int i) { return model.nodes[forest.root[i]]->steady_velocity(); };

  for (int i = 0; i < n; ++i) model.nodes[i]->guess(velocity_of(i), x.data(), offsets);

  // Leaves first: every non-root node needs its parent cable to balance its own load
  // and the pull of the cables it carries.
  for (auto it = forest.order.rbegin(); it != forest.order.rend(); ++it) {
    const int i = *it;
    const int l = forest.parent_link[i];
    if (l < 0) continue;
    const CableLink& link = model.links[l];
    const NodeElement* node = model.nodes[i].get();
    const Eigen::Vector3d U = velocity_of(i);
    const Eigen::Vector3d needed = -(node->steady_external_force(U) + child_pull[i]);
    const CableEnd from = link.end == node ? CableEnd::kEnd : CableEnd::kStart;
    const Eigen::Vector3d on_parent = link.cable->guess_from(from, needed, U, x.data(), offsets);
    const int parent = node_index(model, from == CableEnd::kEnd ? link.start : link.end);
    child_pull[parent] += on_parent;
  }
}

Eigen::Vector3d reconstructed_end(const CableLink& link, const StateView& state, bool at_end) {
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> tensions;
  const Eigen::Vector3d start = link.start->port_position(link.start_port);
  link.cable->shape(state, start, positions, tensions);
  return at_end ? positions.back() : positions.front();
}

void place_nodes(Model& model, const SpanningForest& forest, const StateView& state, double t0) {
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> tensions;
  for (int i : forest.order) {
    NodeElement* node = model.nodes[i].get();
    const int l = forest.parent_link[i];
    if (l < 0) {
      node->place(0, node->prescribed_position(t0));
      continue;
    }
    const CableLink& link = model.links[l];
    if (link.end == node) {
      link.cable->shape(state, link.start->port_position(link.start_port), positions, tensions);
      node->place(link.end_port, positions.back());
    } else {
      // The parent holds the cable's end: build the shape from the origin and shift it.
      link.cable->shape(state, Eigen::Vector3d::Zero(), positions, tensions);
      const Eigen::Vector3d shift = link.end->port_position(link.end_port) - positions.back();
      node->place(link.start_port, positions.front() + shift);
    }
  }
}

}  // namespace cablenet
