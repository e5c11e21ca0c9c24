#include "solver/steady_start.hpp"

#include <vector>

namespace cablenet {

Eigen::Vector3d reconstructed_end(const CableLink& link, const StateView& state, bool at_end) {
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> tensions;
  const Eigen::Vector3d start = link.start->port_position(link.start_port);
  link.cable->shape(state, start, positions, tensions);
  return at_end ? positions.back() : positions.front();
}

void place_nodes(Model& model, const StateView& state, double t0) {
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> tensions;
  walk_forest(
      model,
      [&](int i) {
        NodeElement* node = model.nodes[i].get();
        node->place(0, node->prescribed_position(t0));
      },
      [&](const ForestEdge& e) {
        NodeElement* node = model.nodes[e.node].get();
        const CableLink& link = *e.link;
        if (e.node_at_end) {
          link.cable->shape(state, link.start->port_position(link.start_port), positions, tensions);
          node->place(link.end_port, positions.back());
        } else {
          // The parent holds the cable's end: build the shape from the origin and shift it.
          link.cable->shape(state, Eigen::Vector3d::Zero(), positions, tensions);
          const Eigen::Vector3d shift = link.end->port_position(link.end_port) - positions.back();
          node->place(link.start_port, positions.front() + shift);
        }
      });
}

}  // namespace cablenet
