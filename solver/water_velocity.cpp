#include "solver/water_velocity.hpp"

#include <cmath>
#include <limits>
#include <optional>

namespace cablenet {

double set_water(Model& model, const StateView& state, const WaterPrediction& step,
                 std::vector<double>& depths) {
  const Environment& env = model.env;
  std::optional<WaveStep> waves;
  if (step.waves) waves.emplace(env.waves, step.t_old, step.t_new);
  auto water_at = [&](const Eigen::Vector3d& r) {
    WaterLevels w = env.water_at(r, waves ? &*waves : nullptr);
    if (step.stage) {  // the stage derivative of the water's velocity is dU/dt at t_new (M47)
      w.velocity_old = w.velocity_new - (step.t_new - step.t_old) * w.acceleration_new;
      w.acceleration_old = w.acceleration_new;
    }
    return w;
  };
  std::vector<double> z;
  std::vector<Eigen::Vector3d> positions;
  std::vector<WaterLevels> water;
  std::vector<double> tensions;
  for (const CableLink& link : model.links) {
    link.cable->shape(state, link.start->port_position(link.start_port), positions, tensions);
    const std::vector<UnknownBlock>& blocks = link.cable->node_blocks();
    const CablePort port = link.cable->port(CableEnd::kStart);  // its angle frame [C]
    water.resize(blocks.size());
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      Eigen::Vector3d r = positions[k];
      if (step.lead != 0.0) {
        const Eigen::Vector3d v = to_eigen(port_velocity(port, state.cur(blocks[k])));
        r += step.lead * v;
        if (step.previous)
          r += step.curve * (v - to_eigen(port_velocity(port, step.previous->cur(blocks[k]))));
      }
      z.push_back(r.z());
      water[k] = water_at(r);
    }
    link.cable->set_water(water);
  }
  for (const auto& node : model.nodes) {
    Eigen::Vector3d r = node->position();
    if (step.lead != 0.0 && !node->ports().empty()) {
      const Eigen::Vector3d v = node->velocity(state);
      r += step.lead * v;
      if (step.previous) r += step.curve * (v - node->velocity(*step.previous));
    }
    z.push_back(r.z());
    node->set_water(water_at(r));
  }
  double change = depths.size() == z.size() ? 0.0 : std::numeric_limits<double>::infinity();
  if (depths.size() == z.size())
    for (std::size_t i = 0; i < z.size(); ++i) change = std::max(change, std::abs(z[i] - depths[i]));
  depths = std::move(z);
  return change;
}

}  // namespace cablenet
