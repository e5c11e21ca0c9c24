#include "core/registry.hpp"

namespace cablenet {

// One line per shipped element family; each lives in its own folder.
void register_cable_elements(ElementRegistry& registry);       // elements/cable
void register_prescribed_elements(ElementRegistry& registry);  // elements/prescribed: ship, anchor
void register_point_body_elements(
    ElementRegistry& registry);  // elements/point_body: ball_depressor, junction, drogue
void register_vehicle_elements(ElementRegistry& registry);  // elements/vehicle6dof
void register_foil_elements(ElementRegistry& registry);     // elements/foil: paravane, bird, depressor

void register_builtin_elements(ElementRegistry& registry) {
  register_cable_elements(registry);
  register_prescribed_elements(registry);
  register_point_body_elements(registry);
  register_vehicle_elements(registry);
  register_foil_elements(registry);
}

const ElementRegistry& builtin_registry() {
  static const ElementRegistry registry = [] {
    ElementRegistry r;
    register_builtin_elements(r);
    return r;
  }();
  return registry;
}

}  // namespace cablenet
