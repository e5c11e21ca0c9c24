#include "core/key_table.hpp"

namespace cablenet {

const KeyTable* TaggedTables::find(const std::string& value) const {
  for (const auto& [name, table] : variants)
    if (name == value) return table.get();
  return nullptr;
}

std::vector<std::string> TaggedTables::names() const {
  std::vector<std::string> out;
  for (const auto& [name, table] : variants) out.push_back(name);
  return out;
}

KeySpec KeySpec::required() const {
  KeySpec k = *this;
  k.is_required = true;
  return k;
}

KeySpec KeySpec::defaults_to(Json value) const {
  KeySpec k = *this;
  k.default_value = std::move(value);
  return k;
}

KeySpec KeySpec::defaults_from(std::string words) const {
  KeySpec k = *this;
  k.derived_default = std::move(words);
  return k;
}

KeySpec KeySpec::in_range(double lo, double hi) const {
  KeySpec k = *this;
  k.minimum = lo;
  k.maximum = hi;
  return k;
}

KeySpec KeySpec::with_schema(Json extra) const {
  KeySpec k = *this;
  k.schema = std::move(extra);
  return k;
}

const KeySpec* KeyTable::find(const std::string& key) const {
  for (const KeySpec& k : keys)
    if (k.name == key) return &k;
  return nullptr;
}

namespace {

KeySpec make(std::string name, KeyKind kind, std::string unit, std::string description) {
  KeySpec k;
  k.name = std::move(name);
  k.kind = kind;
  k.unit = std::move(unit);
  k.description = std::move(description);
  return k;
}

}  // namespace

KeySpec number_key(std::string name, std::string unit, std::string description) {
  return make(std::move(name), KeyKind::kNumber, std::move(unit), std::move(description));
}

KeySpec positive_key(std::string name, std::string unit, std::string description) {
  KeySpec k = number_key(std::move(name), std::move(unit), std::move(description));
  k.sign = Sign::kPositive;
  return k;
}

KeySpec non_negative_key(std::string name, std::string unit, std::string description) {
  KeySpec k = number_key(std::move(name), std::move(unit), std::move(description));
  k.sign = Sign::kNonNegative;
  return k;
}

KeySpec integer_key(std::string name, long minimum, long maximum, std::string description) {
  KeySpec k = make(std::move(name), KeyKind::kInteger, "", std::move(description));
  k.minimum = static_cast<double>(minimum);
  k.maximum = static_cast<double>(maximum);
  return k;
}

KeySpec boolean_key(std::string name, std::string description) {
  return make(std::move(name), KeyKind::kBoolean, "", std::move(description));
}

KeySpec string_key(std::string name, std::string description) {
  return make(std::move(name), KeyKind::kString, "", std::move(description));
}

KeySpec choice_key(std::string name, std::vector<std::string> options, std::string description) {
  KeySpec k = make(std::move(name), KeyKind::kChoice, "", std::move(description));
  k.options = std::move(options);
  return k;
}

KeySpec vec3_key(std::string name, std::string unit, std::string description) {
  return make(std::move(name), KeyKind::kVec3, std::move(unit), std::move(description));
}

KeySpec numbers_key(std::string name, std::string unit, std::string description) {
  return make(std::move(name), KeyKind::kNumbers, std::move(unit), std::move(description));
}

KeySpec object_key(std::string name, std::shared_ptr<const KeyTable> table, std::string description) {
  KeySpec k = make(std::move(name), KeyKind::kObject, "", std::move(description));
  k.table = std::move(table);
  return k;
}

KeySpec tagged_key(std::string name, std::shared_ptr<const TaggedTables> variants, std::string description) {
  KeySpec k = make(std::move(name), KeyKind::kTagged, "", std::move(description));
  k.variants = std::move(variants);
  return k;
}

KeySpec array_key(std::string name, KeySpec item, std::string description) {
  KeySpec k = make(std::move(name), KeyKind::kArray, "", std::move(description));
  k.item = std::make_shared<const KeySpec>(std::move(item));
  return k;
}

KeySpec map_key(std::string name, KeySpec item, std::string description) {
  KeySpec k = make(std::move(name), KeyKind::kMap, "", std::move(description));
  k.item = std::make_shared<const KeySpec>(std::move(item));
  return k;
}

KeySpec free_key(std::string name, Json schema, std::string description) {
  KeySpec k = make(std::move(name), KeyKind::kFree, "", std::move(description));
  k.schema = std::move(schema);
  return k;
}

std::shared_ptr<const KeyTable> make_table(std::string name, std::string description,
                                           std::vector<KeySpec> keys, Json schema) {
  auto t = std::make_shared<KeyTable>();
  t->name = std::move(name);
  t->description = std::move(description);
  t->keys = std::move(keys);
  t->schema = std::move(schema);
  return t;
}

bool ignored_key(const std::string& key) {
  return key == "$schema" || key == "description" || key == "comment";
}

}  // namespace cablenet
