#pragma once
// A body built from the 6-DOF vehicle and body components (body_component.hpp) under a JSON
// type name of its own: a towfish is the vehicle plus a depth-keeping fin
// (elements/vehicle6dof/README.md, "Body components"; examples/custom_body/).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/registry.hpp"
#include "elements/vehicle6dof/vehicle6dof.hpp"

namespace cablenet {

/// The vehicle with its own type() name; its components are added with add_component.
class VehicleBody final : public Vehicle6Dof {
 public:
  VehicleBody(std::string type, std::string id, std::string where, const VehicleParams& params)
      : Vehicle6Dof(std::move(id), std::move(where), params), type_(std::move(type)) {}
  std::string_view type() const override { return type_; }

 private:
  std::string type_;
};

/// Reads a body's own JSON keys (declared in `own_keys` of register_vehicle_body) with
/// Params::get, after the vehicle's keys were read, and returns its components. Problems go to
/// p's diagnostics; it does not call p.finish().
using BodyComponentParser = std::function<std::vector<std::unique_ptr<BodyComponent>>(
    Params& p, const VehicleParams& vehicle, const BuildContext& ctx)>;

/// Registers node type `type`: every key of vehicle6dof (elements/vehicle6dof/README.md) plus
/// `own_keys`, which `parse` reads (null: a vehicle without components); any other key is
/// refused with a did-you-mean (Params::finish). `description` is the type's in the schema.
void register_vehicle_body(ElementRegistry& registry, const std::string& type, std::string summary,
                           std::string description, std::vector<KeySpec> own_keys, BodyComponentParser parse);

}  // namespace cablenet
