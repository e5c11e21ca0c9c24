#include "python/module_registry.hpp"

#include "core/plugins.hpp"

namespace cablenet::python {

std::shared_ptr<const ElementRegistry> module_registry(const std::vector<std::string>& plugins) {
  // builtin_registry() lives as long as the program: a pointer to it that owns nothing.
  if (plugins.empty())
    return std::shared_ptr<const ElementRegistry>(std::shared_ptr<void>(), &builtin_registry());
  return std::make_shared<const ElementRegistry>(with_plugins(builtin_registry(), plugins, "plugins="));
}

}  // namespace cablenet::python
