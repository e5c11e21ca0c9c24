#include "core/registry.hpp"
#include "elements/vehicle6dof/vehicle_body.hpp"

namespace cablenet {

void register_vehicle_elements(ElementRegistry& registry) {
  // The vehicle is the body built on itself without components.
  register_vehicle_body(
      registry, "vehicle6dof",
      "towed rigid vehicle, 6 DOF (Gertler & Hagen, cross-flow drag, hydrostatics; model.md section 10)",
      "Towed rigid vehicle, 6 degrees of freedom, one cable end at each tow point: the single tow_point, or "
      "each of "
      "tow_points (Gertler & Hagen; model.md section 10; elements/vehicle6dof/README.md). Body frame: x aft "
      "for the "
      "default tow point, z down; angles in degrees",
      {}, nullptr);
}

}  // namespace cablenet
