#pragma once
// environment.current (docs/topology-format.md, docs/model.md M34): a uniform velocity or a
// depth profile, validated with JSON pointers.
#include "core/environment.hpp"
#include "core/params.hpp"

namespace cablenet {

/// Reads `environment.current` from the environment object `env` (the key must be present).
/// Problems go to env's diagnostics; the current returned is then still water.
Current read_current(Params& env);

}  // namespace cablenet
