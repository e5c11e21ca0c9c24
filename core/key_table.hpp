#pragma once
// Key declarations: every JSON key an element type (or the loader) reads is declared once, in a
// KeyTable, with its kind, unit, default, range and description. Params reads a key through its
// declaration (Params::get, core/params.hpp), so the default and the range live only here, and
// the JSON Schema and the key tables of docs/topology-format.md are generated from the same
// tables (core/key_schema.hpp), plug-ins' types included.
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cablenet {

using Json = nlohmann::json;

enum class KeyKind {
  kNumber,   ///< a finite number (optionally signed or in a closed range)
  kInteger,  ///< an integer in [minimum, maximum]
  kBoolean,
  kString,   ///< any string (non-empty when `non_empty`)
  kChoice,   ///< one of `options`
  kVec3,     ///< three numbers
  kNumbers,  ///< a non-empty array of numbers (each signed as `sign` says)
  kObject,   ///< an object with the keys of `table`
  kTagged,   ///< an object whose `tag` key selects one of `variants` (a node's or a motion's "type")
  kArray,    ///< a non-empty array, each item as `item` says
  kMap,      ///< an object of named entries, each as `item` says ("cable_types")
  kFree,     ///< a value the schema describes by `schema` alone (read with Params::raw)
};

enum class Sign { kAny, kPositive, kNonNegative };

struct KeyTable;
struct KeySpec;

/// An object whose `tag` key names which table its other keys follow.
struct TaggedTables {
  std::string name;  ///< its $defs name in the schema; empty: written inline
  std::string tag = "type";
  std::string description;  ///< of the tag key
  std::vector<std::pair<std::string, std::shared_ptr<const KeyTable>>> variants;
  const KeyTable* find(const std::string& value) const;
  std::vector<std::string> names() const;
};

/// One declared key. Build it with the helpers below and the chained setters:
///   positive_key("diameter", "m", "D, the sphere's diameter").required()
///   non_negative_key("drag_coefficient", "-", "C_DD on pi D^2/4").defaults_to(0.5)
struct KeySpec {
  std::string name;
  KeyKind kind = KeyKind::kNumber;
  std::string unit;         ///< "m", "N", "deg", "-" (dimensionless); empty: not a quantity
  std::string description;  ///< what it is, in a line
  bool is_required = false;
  Json default_value;  ///< null: none
  std::string
      derived_default;  ///< a default computed from other keys, in words (Params::get with a fallback)
  Sign sign = Sign::kAny;
  std::optional<double> minimum, maximum;        ///< kNumber: closed range; kInteger: required bounds
  bool non_empty = false;                        ///< kString
  std::vector<std::string> options;              ///< kChoice
  std::shared_ptr<const KeyTable> table;         ///< kObject
  std::shared_ptr<const TaggedTables> variants;  ///< kTagged
  std::shared_ptr<const KeySpec> item;           ///< kArray, kMap
  std::optional<long> max_items;                 ///< kArray
  Json schema;  ///< JSON Schema keywords merged into the generated property (what the kind cannot say)

  KeySpec required() const;
  KeySpec defaults_to(Json value) const;
  /// The default is computed from other keys (the factory passes it to Params::get).
  KeySpec defaults_from(std::string words) const;
  KeySpec in_range(double lo, double hi) const;
  KeySpec with_schema(Json extra) const;
};

/// The keys of one JSON object: an element type's, or one of the loader's sections.
struct KeyTable {
  std::string name;         ///< its $defs name in the schema (node_drogue, simulation, ...)
  std::string description;  ///< the object, in a line
  std::vector<KeySpec> keys;
  Json schema;  ///< JSON Schema keywords for the object (oneOf of exclusive keys, conditions)
  const KeySpec* find(const std::string& key) const;
};

KeySpec number_key(std::string name, std::string unit, std::string description);
KeySpec positive_key(std::string name, std::string unit, std::string description);
KeySpec non_negative_key(std::string name, std::string unit, std::string description);
KeySpec integer_key(std::string name, long minimum, long maximum, std::string description);
KeySpec boolean_key(std::string name, std::string description);
KeySpec string_key(std::string name, std::string description);
KeySpec choice_key(std::string name, std::vector<std::string> options, std::string description);
KeySpec vec3_key(std::string name, std::string unit, std::string description);
KeySpec numbers_key(std::string name, std::string unit, std::string description);
KeySpec object_key(std::string name, std::shared_ptr<const KeyTable> table, std::string description);
KeySpec tagged_key(std::string name, std::shared_ptr<const TaggedTables> variants, std::string description);
KeySpec array_key(std::string name, KeySpec item, std::string description);
KeySpec map_key(std::string name, KeySpec item, std::string description);
KeySpec free_key(std::string name, Json schema, std::string description);

/// A table kept alive by shared_ptr, for object_key and the registry.
std::shared_ptr<const KeyTable> make_table(std::string name, std::string description,
                                           std::vector<KeySpec> keys, Json schema = Json());

/// The keys cablenet accepts in every object and ignores ($schema, description, comment).
bool ignored_key(const std::string& key);

}  // namespace cablenet
