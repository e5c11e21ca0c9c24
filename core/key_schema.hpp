#pragma once
// JSON Schema (draft 2020-12) and Markdown key tables generated from key declarations
// (core/key_table.hpp): the one source of the shipped schema and of docs/topology-format.md's
// key tables (`cablenet schema`, topologies/loader/topology_schema.hpp).
#include <string>

#include "core/key_table.hpp"

namespace cablenet {

/// The schema of one key's value; named tables (and named tagged objects) go into `defs` as
/// "#/$defs/NAME", once.
Json key_schema(const KeySpec& key, Json& defs);

/// The schema of an object with table's keys, and with `leading` (properties the caller reads
/// itself, such as a node's "id" and "type") before them; unknown keys refused.
Json table_schema(const KeyTable& table, Json& defs, const Json& leading = Json::object(),
                  const std::vector<std::string>& leading_required = {});

/// A tagged object's schema: the tag's enum, and per value an if/then to that variant's table.
/// `leading` goes into every variant (as for table_schema).
Json tagged_schema(const TaggedTables& tagged, Json& defs, const Json& leading = Json::object(),
                   const std::vector<std::string>& leading_required = {});

/// The entries "$schema", "description", "comment" every object accepts and ignores.
Json ignored_properties();

/// One Markdown table of the keys: | key | value | default | meaning |.
std::string key_table_markdown(const KeyTable& table);

/// How a value of the key is written, in words ("number > 0 [m]", "one of `a`, `b`").
std::string key_value_words(const KeySpec& key);

}  // namespace cablenet
