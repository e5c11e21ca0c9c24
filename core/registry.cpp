#include "core/registry.hpp"

namespace cablenet {

namespace {

/// The factory reading through its table whoever calls it (the builder, a test, a plug-in that
/// registers a built-in factory under another name).
template <class Factory>
Factory declaring(std::shared_ptr<const KeyTable> keys, Factory f) {
  return
      [keys = std::move(keys), f = std::move(f)](const std::string& id, Params& p, const BuildContext& ctx) {
        p.declare(keys.get());
        return f(id, p, ctx);
      };
}

}  // namespace

void ElementRegistry::add_node(const std::string& type, std::string summary,
                               std::shared_ptr<const KeyTable> keys, NodeFactory f) {
  add_node(type, std::move(summary), declaring(keys, std::move(f)));
  keys_[type] = std::move(keys);
}

void ElementRegistry::add_cable(const std::string& type, std::string summary,
                                std::shared_ptr<const KeyTable> keys, CableFactory f) {
  add_cable(type, std::move(summary), declaring(keys, std::move(f)));
  keys_[type] = std::move(keys);
}

std::shared_ptr<const KeyTable> ElementRegistry::keys(const std::string& type) const {
  const auto it = keys_.find(type);
  return it == keys_.end() ? nullptr : it->second;
}

void ElementRegistry::add_node(const std::string& type, std::string summary, NodeFactory f) {
  if (has(type)) throw DuplicateElementType(type);
  nodes_[type] = std::move(f);
  summaries_[type] = std::move(summary);
}

void ElementRegistry::add_cable(const std::string& type, std::string summary, CableFactory f) {
  if (has(type)) throw DuplicateElementType(type);
  cables_[type] = std::move(f);
  summaries_[type] = std::move(summary);
}

const NodeFactory* ElementRegistry::node(const std::string& type) const {
  auto it = nodes_.find(type);
  return it == nodes_.end() ? nullptr : &it->second;
}

const CableFactory* ElementRegistry::cable(const std::string& type) const {
  auto it = cables_.find(type);
  return it == cables_.end() ? nullptr : &it->second;
}

std::vector<std::string> ElementRegistry::node_types() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : nodes_) out.push_back(k);
  return out;
}

std::vector<std::string> ElementRegistry::cable_types() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : cables_) out.push_back(k);
  return out;
}

const std::string& ElementRegistry::summary(const std::string& type) const { return summaries_.at(type); }

}  // namespace cablenet
