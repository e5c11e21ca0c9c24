#include "core/key_schema.hpp"

#include <sstream>

namespace cablenet {

namespace {

std::string with_unit(const KeySpec& k) {
  std::string d = k.description;
  if (!k.unit.empty()) d += " [" + k.unit + "]";
  if (!k.derived_default.empty()) d += "; default: " + k.derived_default;
  return d;
}

void add_sign(const KeySpec& k, Json& s) {
  if (k.sign == Sign::kPositive) s["exclusiveMinimum"] = 0;
  if (k.sign == Sign::kNonNegative) s["minimum"] = 0;
}

std::string number_text(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

/// `leading` then the table's keys, then the ignored ones, into properties; the required list.
void fill_object(const KeyTable& table, Json& defs, const Json& leading,
                 const std::vector<std::string>& leading_required, Json& out) {
  out["type"] = "object";
  if (!table.description.empty()) out["description"] = table.description;
  Json props = leading;
  Json required = leading_required;
  for (const KeySpec& k : table.keys) {
    props[k.name] = key_schema(k, defs);
    if (k.is_required) required.push_back(k.name);
  }
  props.update(ignored_properties());
  out["properties"] = props;
  if (!required.empty()) out["required"] = required;
  out["additionalProperties"] = false;
  if (table.schema.is_object()) out.update(table.schema);
}

}  // namespace

Json ignored_properties() {
  return {{"$schema",
           {{"description",
             "Path or URL of this JSON Schema (relative to the file), for editors; ignored by cablenet"}}},
          {"description", {{"description", "Free text; ignored by cablenet"}}},
          {"comment", {{"description", "Free text; ignored by cablenet"}}}};
}

Json key_schema(const KeySpec& k, Json& defs) {
  Json s = Json::object();
  switch (k.kind) {
    case KeyKind::kNumber:
      s["$ref"] = "#/$defs/number";
      add_sign(k, s);
      if (k.minimum) s["minimum"] = *k.minimum;
      if (k.maximum) s["maximum"] = *k.maximum;
      break;
    case KeyKind::kInteger:
      s["type"] = "integer";
      s["minimum"] = static_cast<long>(*k.minimum);
      s["maximum"] = static_cast<long>(*k.maximum);
      break;
    case KeyKind::kBoolean:
      s["type"] = "boolean";
      break;
    case KeyKind::kString:
      s["type"] = "string";
      if (k.non_empty) s["minLength"] = 1;
      break;
    case KeyKind::kChoice:
      s["type"] = "string";
      s["enum"] = k.options;
      break;
    case KeyKind::kVec3:
      s["$ref"] = "#/$defs/vec3";
      break;
    case KeyKind::kNumbers: {
      Json item = {{"$ref", "#/$defs/number"}};
      add_sign(k, item);
      s = {{"type", "array"}, {"minItems", 1}, {"items", item}};
      break;
    }
    case KeyKind::kObject:
      if (k.table->name.empty()) {
        fill_object(*k.table, defs, Json::object(), {}, s);
      } else {
        if (!defs.contains(k.table->name)) {
          defs[k.table->name] = Json::object();  // reserved first: a table may refer to itself
          defs[k.table->name] = table_schema(*k.table, defs);
        }
        s["$ref"] = "#/$defs/" + k.table->name;
      }
      break;
    case KeyKind::kTagged:
      if (k.variants->name.empty()) {
        s = tagged_schema(*k.variants, defs);
      } else {
        if (!defs.contains(k.variants->name)) defs[k.variants->name] = tagged_schema(*k.variants, defs);
        s["$ref"] = "#/$defs/" + k.variants->name;
      }
      break;
    case KeyKind::kArray:
      s = {{"type", "array"}, {"minItems", 1}, {"items", key_schema(*k.item, defs)}};
      if (k.max_items) s["maxItems"] = *k.max_items;
      break;
    case KeyKind::kMap:
      s = {{"type", "object"}, {"minProperties", 1}, {"additionalProperties", key_schema(*k.item, defs)}};
      break;
    case KeyKind::kFree:
      break;
  }
  if (k.schema.is_object()) {
    s.update(k.schema);
    for (const auto& [key, value] : k.schema.items())
      if (value.is_null()) s.erase(key);  // a null in `schema` removes what the kind gave
  }
  if (!k.description.empty() || !k.unit.empty()) s["description"] = with_unit(k);
  if (!k.default_value.is_null()) s["default"] = k.default_value;
  return s;
}

Json table_schema(const KeyTable& table, Json& defs, const Json& leading,
                  const std::vector<std::string>& leading_required) {
  Json out = Json::object();
  fill_object(table, defs, leading, leading_required, out);
  return out;
}

Json tagged_schema(const TaggedTables& tagged, Json& defs, const Json& leading,
                   const std::vector<std::string>& leading_required) {
  Json out = {{"type", "object"}, {"required", {tagged.tag}}};
  out["properties"][tagged.tag] = {
      {"type", "string"}, {"enum", tagged.names()}, {"description", tagged.description}};
  Json all = Json::array();
  for (const auto& [name, table] : tagged.variants) {
    Json first = leading;
    first[tagged.tag] = {{"const", name}};
    std::vector<std::string> required = leading_required;
    required.push_back(tagged.tag);
    const std::string def = table->name.empty() ? tagged.tag + "_" + name : table->name;
    if (!defs.contains(def)) defs[def] = table_schema(*table, defs, first, required);
    all.push_back({{"if", {{"properties", {{tagged.tag, {{"const", name}}}}}, {"required", {tagged.tag}}}},
                   {"then", {{"$ref", "#/$defs/" + def}}}});
  }
  out["allOf"] = all;
  return out;
}

std::string key_value_words(const KeySpec& k) {
  std::string w;
  switch (k.kind) {
    case KeyKind::kNumber:
      w = k.sign == Sign::kPositive ? "number > 0" : k.sign == Sign::kNonNegative ? "number >= 0" : "number";
      if (k.minimum && k.maximum) w += " from " + number_text(*k.minimum) + " to " + number_text(*k.maximum);
      break;
    case KeyKind::kInteger:
      w = "integer from " + number_text(*k.minimum) + " to " + number_text(*k.maximum);
      break;
    case KeyKind::kBoolean:
      w = "true or false";
      break;
    case KeyKind::kString:
      w = "string";
      break;
    case KeyKind::kChoice:
      for (const std::string& o : k.options) w += (w.empty() ? "`" : ", `") + o + "`";
      w = "one of " + w;
      break;
    case KeyKind::kVec3:
      w = "[x, y, z]";
      break;
    case KeyKind::kNumbers:
      w = k.sign == Sign::kPositive ? "array of numbers > 0" : "array of numbers";
      break;
    case KeyKind::kObject:
      w = k.table->name.empty() ? "object" : "object (`" + k.table->name + "`)";
      break;
    case KeyKind::kTagged:
      w = "object by `" + k.variants->tag + "`";
      break;
    case KeyKind::kArray:
      w = "array of " + key_value_words(*k.item);
      break;
    case KeyKind::kMap:
      w = "object of named " + key_value_words(*k.item);
      break;
    case KeyKind::kFree:
      w = "see meaning";
      break;
  }
  if (!k.unit.empty() && k.unit != "-") w += " [" + k.unit + "]";
  return w;
}

std::string key_table_markdown(const KeyTable& table) {
  std::ostringstream o;
  o << "| key | value | default | meaning |\n|---|---|---|---|\n";
  for (const KeySpec& k : table.keys) {
    std::string def = k.is_required ? "required" : "";
    if (!k.default_value.is_null())
      def = k.default_value.is_number() ? number_text(k.default_value.get<double>()) : k.default_value.dump();
    if (def.empty() && (k.kind == KeyKind::kObject || k.kind == KeyKind::kTagged)) def = "its defaults";
    if (def.empty()) def = k.derived_default.empty() ? "none" : k.derived_default;
    std::string meaning = k.description;
    for (char& c : meaning)
      if (c == '|') c = '/';
    o << "| `" << k.name << "` | " << key_value_words(k) << " | " << def << " | " << meaning << " |\n";
  }
  return o.str();
}

}  // namespace cablenet
