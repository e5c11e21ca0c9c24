#pragma once
// environment.waves (docs/topology-format.md, docs/model.md M44): regular deep-water wave
// components and the ramp that starts them, validated with JSON pointers.
#include <memory>

#include "core/environment.hpp"
#include "core/key_table.hpp"
#include "core/params.hpp"

namespace cablenet {

/// The key table of environment.waves.
std::shared_ptr<const KeyTable> waves_keys();

/// Reads `environment.waves` from the environment object `env` (the key must be present), with
/// the environment's gravity for the dispersion relation. Problems go to env's diagnostics;
/// the waves returned are then calm.
Waves read_waves(Params& env, double gravity);

}  // namespace cablenet
