#pragma once
// ElementRegistry: JSON "type" string -> factory. One explicit register_builtin_elements()
// adds the shipped types; a plug-in (core/plugin_api.hpp) calls the same add_*().
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/data_file.hpp"
#include "core/element.hpp"
#include "core/environment.hpp"
#include "core/key_table.hpp"
#include "core/params.hpp"

namespace cablenet {

/// Physical properties shared by cables of one named type (topology "cable_types").
struct CableType {
  std::string name;
  double mass_per_length = 0.0;  ///< m [kg/m] per unit unstretched length
  double diameter = 0.0;         ///< d [m]
  double tangential_drag = 0.0;  ///< Ct (multiplies pi d, model.md M3)
  double normal_drag = 0.0;      ///< Cn
  double axial_stiffness = 0.0;  ///< EA [N]; e = 1/EA
  double breaking_load = 0.0;    ///< [N]; 0: not given (docs/topology-format.md)
};

/// What a factory may use besides its own JSON object.
struct BuildContext {
  const Environment* env = nullptr;
  const std::map<std::string, CableType>* cable_types = nullptr;
  std::string base_dir;  ///< folder of the topology file, for relative data paths
  /// Where an element notes every data file it reads (a time series; read_data_file,
  /// core/data_file.hpp): a checkpoint records their hashes, so `--resume` refuses a file
  /// changed since the run started, and a run refuses one inside its results folder.
  std::vector<DataFile>* data_files = nullptr;
};

using NodeFactory =
    std::function<std::unique_ptr<NodeElement>(const std::string& id, Params& p, const BuildContext& ctx)>;
using CableFactory =
    std::function<std::unique_ptr<CableBase>(const std::string& id, Params& p, const BuildContext& ctx)>;

/// add_node / add_cable of a type name the registry already has.
struct DuplicateElementType : std::logic_error {
  explicit DuplicateElementType(const std::string& type)
      : std::logic_error("element type registered twice: " + type), type(type) {}
  std::string type;
};

/// A plug-in loaded into a registry (core/plugins.hpp).
struct PluginRecord {
  std::string path;  ///< canonical (absolute) path of the shared library
  std::string hash;  ///< FNV-1a 64 of its bytes, hex: a resumed run refuses a rebuilt one
  std::string name;  ///< the plug-in's own name and version (core/plugin_api.hpp)
  std::string version;
  std::vector<std::string> types;  ///< the element types it added
};

class ElementRegistry {
 public:
  /// A type with its key declarations (core/key_table.hpp): the factory's Params reads through
  /// `keys` (the builder has read "id" and "type" already), and `cablenet schema` describes the
  /// type from them. `keys->description` is the schema's description of the type.
  void add_node(const std::string& type, std::string summary, std::shared_ptr<const KeyTable> keys,
                NodeFactory f);
  /// ... a cable model, selected by a cable's "element" (the builder has read "id", "from", "to",
  /// "from_point", "to_point" and "element").
  void add_cable(const std::string& type, std::string summary, std::shared_ptr<const KeyTable> keys,
                 CableFactory f);
  /// A type that declares no keys (plug-ins written before key declarations): its factory reads
  /// with the plain getters, and the schema accepts any keys on it.
  void add_node(const std::string& type, std::string summary, NodeFactory f);
  void add_cable(const std::string& type, std::string summary, CableFactory f);
  /// The declared keys of a type; null when it declares none.
  std::shared_ptr<const KeyTable> keys(const std::string& type) const;
  const NodeFactory* node(const std::string& type) const;
  const CableFactory* cable(const std::string& type) const;
  std::vector<std::string> node_types() const;
  std::vector<std::string> cable_types() const;
  const std::string& summary(const std::string& type) const;
  bool has(const std::string& type) const { return nodes_.count(type) || cables_.count(type); }
  /// The plug-ins whose types this registry holds, in the order they were loaded.
  const std::vector<PluginRecord>& plugins() const { return plugins_; }
  void add_plugin(PluginRecord record) { plugins_.push_back(std::move(record)); }

 private:
  std::map<std::string, NodeFactory> nodes_;
  std::map<std::string, CableFactory> cables_;
  std::map<std::string, std::string> summaries_;
  std::map<std::string, std::shared_ptr<const KeyTable>> keys_;
  std::vector<PluginRecord> plugins_;
};

/// Adds every element type shipped with cablenet (elements/register_builtin.cpp).
void register_builtin_elements(ElementRegistry& registry);
/// A registry of exactly the shipped types, built once (for loaders that add no plug-in).
const ElementRegistry& builtin_registry();

}  // namespace cablenet
