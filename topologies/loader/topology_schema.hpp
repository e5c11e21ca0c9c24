#pragma once
// The topology format's JSON Schema and key tables, generated from the key declarations of the
// loader's sections (topology_keys.hpp) and of every element type in a registry, plug-ins'
// included (`cablenet schema`). The shipped topologies/cablenet.schema.json is this output for
// the built-in registry; tests/reliability/schema_check.py keeps the two equal.
#include <string>

#include "core/registry.hpp"

namespace cablenet {

Json topology_schema(const ElementRegistry& registry);

/// docs/topology-format.md's generated section: one Markdown table per section and type.
std::string topology_key_tables(const ElementRegistry& registry);

}  // namespace cablenet
