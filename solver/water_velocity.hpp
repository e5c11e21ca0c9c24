#pragma once
// The water's velocity at every cable mesh node and body, from where they are (docs/model.md
// M36): node positions are not Newton unknowns, so a sheared current is read at depths the
// solver predicts from the last accepted level and holds through a step.
#include <vector>

#include "core/model.hpp"
#include "core/network.hpp"

namespace cablenet {

/// Sets every element's water velocity (CableBase / NodeElement::set_water_velocity) to the
/// current at the depth z + lead * dz/dt of each mesh node and body, positions rebuilt along
/// the forest's cables from the placed nodes (M5), velocities from `state` (M36). `depths`
/// receives those depths (cables' mesh nodes, then nodes); returns the largest change from
/// the depths it held on entry (infinity when its size differs).
double set_water_velocity(Model& model, const StateView& state, double lead, std::vector<double>& depths);

}  // namespace cablenet
