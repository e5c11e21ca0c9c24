#pragma once
// The element registry a topology or study of the Python module is built through (the
// registry rule, docs/architecture.md: one place picks it, everything below takes it as an
// argument): the shipped types and the plug-ins given as `plugins=`, loaded as the command
// line's --plugin loads them (docs/python.md, "Plug-ins").
#include <memory>
#include <string>
#include <vector>

#include "core/registry.hpp"

namespace cablenet::python {

/// The builtin registry with the libraries at `plugins` loaded, in order (with_plugins, origin
/// "plugins="): InputError with load_plugin's message when one cannot be used. Without plug-ins
/// the shared builtin registry itself, not a copy.
std::shared_ptr<const ElementRegistry> module_registry(const std::vector<std::string>& plugins);

}  // namespace cablenet::python
