#include <memory>

#include "core/registry.hpp"
#include "elements/vehicle6dof/vehicle6dof.hpp"

namespace cablenet {

void register_vehicle_elements(ElementRegistry& registry) {
  registry.add_node(
      "vehicle6dof",
      "towed rigid vehicle, 6 DOF (Gertler & Hagen, cross-flow drag, hydrostatics; model.md section 10)",
      vehicle_keys(
          "vehicle6dof",
          "Towed rigid vehicle, 6 degrees of freedom, one cable end at each tow point: the single "
          "tow_point, or each of tow_points (Gertler & Hagen; model.md section 10; "
          "elements/vehicle6dof/README.md). Body frame: x aft for the default tow point, z down; angles "
          "in degrees"),
      [](const std::string& id, Params& p, const BuildContext& ctx) -> std::unique_ptr<NodeElement> {
        const Environment env = ctx.env ? *ctx.env : Environment{};
        const VehicleParams vp = parse_vehicle_params(p, env);
        p.finish();
        auto vehicle = std::make_unique<Vehicle6Dof>(id, p.pointer(), vp);
        // The water at the surface until the solver places the vehicle (exact for a uniform
        // current, docs/model.md M36).
        vehicle->set_water_velocity(env.current.at_depth(0.0));
        return vehicle;
      });
}

}  // namespace cablenet
