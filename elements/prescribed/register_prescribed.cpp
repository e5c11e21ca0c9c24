#include "core/registry.hpp"

namespace cablenet {

// Placeholder until the element family lands.
void register_prescribed_elements(ElementRegistry& /*registry*/) {}

}  // namespace cablenet
