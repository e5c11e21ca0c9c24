#pragma once
// The loader's own sections of a topology (the top level, environment, cable_types, simulation,
// output), declared once like an element's keys (core/key_table.hpp): the loader reads through
// these tables and `cablenet schema` describes them (topologies/loader/topology_schema.hpp).
#include <memory>

#include "core/key_table.hpp"

namespace cablenet {

const KeyTable& topology_keys();     ///< the top level ("nodes" and "cables" are the registry's)
const KeyTable& environment_keys();  ///< "environment"
const KeyTable& cable_type_keys();   ///< each entry of "cable_types"

}  // namespace cablenet
