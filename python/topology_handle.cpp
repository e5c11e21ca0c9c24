#include "python/topology_handle.hpp"

#include "core/diagnostics.hpp"

namespace cablenet::python {

TopologyHandle TopologyHandle::from_file(const std::string& path, Registry registry,
                                         std::vector<Override> overrides) {
  TopologyHandle h;
  h.path_ = path;
  h.registry_ = std::move(registry);
  h.overrides_ = std::move(overrides);
  h.loaded_ = std::make_shared<const Topology>(h.load());
  return h;
}

TopologyHandle TopologyHandle::from_text(std::string text, std::string label, std::string base_dir,
                                         Registry registry, std::vector<Override> overrides) {
  TopologyHandle h;
  h.registry_ = std::move(registry);
  h.text_ = std::move(text);
  h.label_ = std::move(label);
  h.base_dir_ = std::move(base_dir);
  h.overrides_ = std::move(overrides);
  h.loaded_ = std::make_shared<const Topology>(h.load());
  return h;
}

Topology TopologyHandle::load_with(const std::vector<Override>& overrides, const Json& simulation) const {
  if (is_file()) return load_topology(path_, *registry_, simulation, overrides);
  return load_topology_text(text_, label_, base_dir_, *registry_, simulation, overrides);
}

Topology TopologyHandle::load(const Json& simulation) const { return load_with(overrides_, simulation); }

std::string TopologyHandle::get(const std::string& path) const {
  const Json& doc = loaded_->source;
  Diagnostics diag(file());
  const std::string at = resolve_override_path(doc, path, diag);
  if (!at.empty() && !doc.contains(Json::json_pointer(at))) diag.add(path, "no such value in the topology");
  diag.throw_if_any();
  return doc[Json::json_pointer(at)].dump();
}

void TopologyHandle::set(const std::string& path, const std::string& json_value) {
  // The value's text is JSON made by the module from a Python value, so a parse failure is
  // a value JSON cannot hold (NaN, infinity).
  const Json value = Json::parse(json_value, nullptr, false);
  if (value.is_discarded())
    throw InputError(file() + ": " + path + ": expected a value JSON can hold, got " + json_value);
  std::vector<Override> overrides = overrides_;
  overrides.push_back(Override{path, value});
  loaded_ = std::make_shared<const Topology>(load_with(overrides, Json::object()));
  overrides_ = std::move(overrides);
}

}  // namespace cablenet::python
