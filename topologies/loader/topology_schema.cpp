#include "topologies/loader/topology_schema.hpp"

#include <sstream>

#include "core/key_schema.hpp"
#include "topologies/loader/topology_keys.hpp"

namespace cablenet {

namespace {

Json id_schema() {
  return {
      {"type", "string"},
      {"minLength", 1},
      {"maxLength", 64},
      {"pattern", "^([A-Za-z0-9 _.+()-]|[^\\u0000-\\u007f])+$"},
      {"description",
       "Unique name among all nodes and cables (used in messages, output file names and cables' from/to)"}};
}

/// A type that declares no keys (registered without a table): any keys, described as such.
std::shared_ptr<const KeyTable> undeclared(const std::string& name, const std::string& summary) {
  return make_table(name,
                    summary + " (the type declares no keys; any are accepted here, its factory checks them)",
                    {}, {{"additionalProperties", true}});
}

std::shared_ptr<const KeyTable> keys_of(const ElementRegistry& registry, const std::string& type,
                                        const std::string& def_name) {
  const std::shared_ptr<const KeyTable> k = registry.keys(type);
  if (!k) return undeclared(def_name, registry.summary(type));
  auto named = std::make_shared<KeyTable>(*k);
  named->name = def_name;
  return named;
}

TaggedTables node_tables(const ElementRegistry& registry) {
  TaggedTables nodes;
  nodes.name = "node";
  nodes.description = "Node type (the built-in ones and those of the plug-ins loaded)";
  for (const std::string& type : registry.node_types())
    nodes.variants.emplace_back(type, keys_of(registry, type, "node_" + type));
  return nodes;
}

Json cable_schema(const ElementRegistry& registry, Json& defs) {
  Json leading = {
      {"id", id_schema()},
      {"from", {{"type", "string"}, {"description", "Id of the node at s = 0"}}},
      {"to", {{"type", "string"}, {"description", "Id of the node at s = length (a different node)"}}}};
  for (const char* end : {"from_point", "to_point"})
    leading[end] = {
        {"type", "string"},
        {"description", std::string("Attachment point of the '") + (end[0] == 'f' ? "from" : "to") +
                            "' node this end takes (a vehicle's tow point id); only for nodes with several"}};
  leading["element"] = {{"type", "string"},
                        {"enum", registry.cable_types()},
                        {"description", "Cable model"},
                        {"default", "cable"}};
  const std::vector<std::string> required = {"id", "from", "to"};
  const std::vector<std::string> types = registry.cable_types();
  if (types.size() == 1 && types[0] == "cable")
    return table_schema(*keys_of(registry, "cable", "cable"), defs, leading, required);
  Json all = Json::array();
  for (const std::string& type : types) {
    const std::string def = type == "cable" ? "cable_cable" : "cable_" + type;
    Json first = leading;
    first["element"] = {{"const", type}};
    defs[def] = table_schema(*keys_of(registry, type, def), defs, first, required);
    Json when = {{"properties", {{"element", {{"const", type}}}}}};
    if (type != "cable") when["required"] = {"element"};  // an absent "element" is "cable"
    all.push_back({{"if", when}, {"then", {{"$ref", "#/$defs/" + def}}}});
  }
  return {{"type", "object"}, {"properties", {{"element", leading["element"]}}}, {"allOf", all}};
}

/// A heading, the table's keys, then the tables of its objects, each under its key path.
void emit(std::ostringstream& o, const std::string& heading, const std::string& path, const KeyTable& table) {
  o << "### " << heading << "\n\n";
  if (!table.description.empty()) o << table.description << ".\n\n";
  if (table.keys.empty()) {
    o << "(no keys of its own)\n\n";
    return;
  }
  o << key_table_markdown(table) << "\n";
  for (const KeySpec& k : table.keys) {
    const bool many = k.kind == KeyKind::kArray || k.kind == KeyKind::kMap;
    const KeySpec& inner = many ? *k.item : k;
    const std::string at = (path.empty() ? "" : path + ".") + k.name +
                           (k.kind == KeyKind::kArray ? "[i]"
                            : k.kind == KeyKind::kMap ? ".NAME"
                                                      : "");
    if (inner.kind == KeyKind::kObject && !inner.table->keys.empty())
      emit(o, "`" + at + "`", at, *inner.table);
    if (inner.kind == KeyKind::kTagged)
      for (const auto& [name, variant] : inner.variants->variants)
        emit(o, "`" + at + "` with `\"" + inner.variants->tag + "\": \"" + name + "\"`", at, *variant);
  }
}

}  // namespace

Json topology_schema(const ElementRegistry& registry) {
  Json defs = Json::object();
  defs["number"] = {
      {"type", "number"},
      {"minimum", -1e20},
      {"maximum", 1e20},
      {"description", "A finite number of magnitude at most 1e20 (larger values overflow in the equations)"}};
  defs["vec3"] = {
      {"type", "array"}, {"minItems", 3}, {"maxItems", 3}, {"items", {{"$ref", "#/$defs/number"}}}};
  defs["node"] = tagged_schema(node_tables(registry), defs, {{"id", id_schema()}}, {"id"});
  defs["cable"] = cable_schema(registry, defs);
  Json root = table_schema(topology_keys(), defs);
  root["properties"]["nodes"].update(
      {{"type", "array"}, {"minItems", 1}, {"items", {{"$ref", "#/$defs/node"}}}});
  root["properties"]["cables"].update(
      {{"type", "array"}, {"minItems", 1}, {"items", {{"$ref", "#/$defs/cable"}}}});
  Json out = {
      {"$schema", "https://json-schema.org/draft/2020-12/schema"},
      {"title", "cablenet topology"},
      {"description",
       "A cablenet topology file (docs/topology-format.md). SI units; angles in degrees; inertial frame x, y "
       "horizontal, z down. Generated by `cablenet schema` from the key declarations of the loader and of "
       "every element type; tests/reliability/schema_check.py keeps the shipped file equal to it."}};
  out.update(root);
  out["$defs"] = defs;
  return out;
}

std::string topology_key_tables(const ElementRegistry& registry) {
  std::ostringstream o;
  KeyTable top = topology_keys();
  top.description = "The top level of a topology file";
  emit(o, "Top level", "", top);
  for (const auto& [type, table] : node_tables(registry).variants)
    emit(o, "`nodes[i]` with `\"type\": \"" + type + "\"`", "nodes[i]", *table);
  for (const std::string& type : registry.cable_types())
    emit(o, "`cables[i]` with `\"element\": \"" + type + "\"`", "cables[i]",
         *keys_of(registry, type, "cable_" + type));
  return o.str();
}

}  // namespace cablenet
