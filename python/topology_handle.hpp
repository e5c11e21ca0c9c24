#pragma once
// A topology as `import cablenet` holds it (docs/python.md): where it comes from (a file, or
// JSON text made from a dict), the element registry it is built through (the plug-ins given
// with it) and the --set changes made to it, with the last load of all three -- validated, so a
// change that makes the topology invalid is refused when it is made. Every simulation builds
// its own model from it again (a Model holds the positions its elements integrate, so two
// simulations never share one), through the same registry.
#include <memory>
#include <string>
#include <vector>

#include "core/registry.hpp"
#include "topologies/loader/overrides.hpp"
#include "topologies/loader/topology.hpp"

namespace cablenet::python {

class TopologyHandle {
 public:
  using Registry = std::shared_ptr<const ElementRegistry>;

  /// Reads and validates the file, built through `registry` (InputError listing every problem).
  static TopologyHandle from_file(const std::string& path, Registry registry,
                                  std::vector<Override> overrides);
  /// The same from JSON text: `label` names it in messages, `base_dir` resolves the data
  /// files it names (a time series).
  static TopologyHandle from_text(std::string text, std::string label, std::string base_dir,
                                  Registry registry, std::vector<Override> overrides);

  /// Loads and builds it again, `simulation` ({"duration": ..., "dt": ..., "alpha": ...})
  /// replacing the file's values as the command line's --duration, --dt, --alpha do.
  Topology load(const Json& simulation = Json::object()) const;

  /// The value at a --set path (`/nodes/ship/motion/speed`), as JSON text; InputError when the
  /// path does not resolve or names no value.
  std::string get(const std::string& path) const;
  /// Adds the override PATH = VALUE (VALUE as JSON text) and reloads: InputError, and the
  /// topology left as it was, when the path does not resolve or the value fails a check.
  void set(const std::string& path, const std::string& json_value);

  bool is_file() const { return !path_.empty(); }
  /// The file's path, or the label of text.
  const std::string& file() const { return is_file() ? path_ : label_; }
  const std::string& name() const { return loaded_->name; }
  const std::vector<Override>& overrides() const { return overrides_; }
  /// The plug-ins its registry was given (not those of the topology's own "plugins" key).
  const std::vector<PluginRecord>& plugins() const { return registry_->plugins(); }
  /// The topology with the overrides applied, as JSON text.
  std::string source() const { return loaded_->source.dump(); }
  /// The last load (validated).
  const Topology& topology() const { return *loaded_; }

 private:
  TopologyHandle() = default;
  Topology load_with(const std::vector<Override>& overrides, const Json& simulation) const;

  std::string path_;                     ///< from a file: its path
  std::string text_, label_, base_dir_;  ///< from text
  Registry registry_;
  std::vector<Override> overrides_;
  std::shared_ptr<const Topology> loaded_;
};

}  // namespace cablenet::python
