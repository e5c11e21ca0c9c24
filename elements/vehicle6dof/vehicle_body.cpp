#include "elements/vehicle6dof/vehicle_body.hpp"

namespace cablenet {

void register_vehicle_body(ElementRegistry& registry, const std::string& type, std::string summary,
                           std::string description, std::vector<KeySpec> own_keys,
                           BodyComponentParser parse) {
  registry.add_node(
      type, std::move(summary), vehicle_keys(type, std::move(description), std::move(own_keys)),
      [type, parse = std::move(parse)](const std::string& id, Params& p,
                                       const BuildContext& ctx) -> std::unique_ptr<NodeElement> {
        const Environment env = ctx.env ? *ctx.env : Environment{};
        const VehicleParams vp = parse_vehicle_params(p, env);
        std::vector<std::unique_ptr<BodyComponent>> components;
        if (parse) components = parse(p, vp, ctx);
        p.finish();
        auto body = std::make_unique<VehicleBody>(type, id, p.pointer(), vp);
        for (auto& c : components) body->add_component(std::move(c));
        // As vehicle6dof: the water at the surface until the solver places the body (M36).
        body->set_water_velocity(env.current.at_depth(0.0));
        return body;
      });
}

}  // namespace cablenet
