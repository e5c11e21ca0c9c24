#include "solver/water_velocity.hpp"

#include <cmath>
#include <limits>

namespace cablenet {

double set_water_velocity(Model& model, const StateView& state, double lead, std::vector<double>& depths) {
  const Current& current = model.env.current;
  std::vector<double> z;
  std::vector<Eigen::Vector3d> positions, water;
  std::vector<double> tensions;
  for (const CableLink& link : model.links) {
    link.cable->shape(state, link.start->port_position(link.start_port), positions, tensions);
    const std::vector<UnknownBlock>& blocks = link.cable->node_blocks();
    const CablePort port = link.cable->port(CableEnd::kStart);  // its angle frame [C]
    water.resize(blocks.size());
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      const double vz = lead != 0.0 ? port_velocity(port, state.cur(blocks[k])).z : 0.0;
      z.push_back(positions[k].z() + lead * vz);
      water[k] = current.at_depth(z.back());
    }
    link.cable->set_water_velocity(water);
  }
  for (const auto& node : model.nodes) {
    const double vz = lead != 0.0 && !node->ports().empty() ? node->velocity(state).z() : 0.0;
    z.push_back(node->position().z() + lead * vz);
    node->set_water_velocity(current.at_depth(z.back()));
  }
  double change = depths.size() == z.size() ? 0.0 : std::numeric_limits<double>::infinity();
  if (depths.size() == z.size())
    for (std::size_t i = 0; i < z.size(); ++i) change = std::max(change, std::abs(z[i] - depths[i]));
  depths = std::move(z);
  return change;
}

}  // namespace cablenet
