#include "core/registry.hpp"

namespace cablenet {

// Placeholder until the element family lands.
void register_point_body_elements(ElementRegistry& /*registry*/) {}

}  // namespace cablenet
