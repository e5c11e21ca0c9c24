// Factories of the point bodies "ball_depressor", "junction" and "drogue" (keys: README.md here).
#include <cmath>
#include <memory>

#include "core/registry.hpp"
#include "elements/point_body/point_body.hpp"

namespace cablenet {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::shared_ptr<const KeyTable> ball_depressor_keys() {
  return make_table(
      "node_ball_depressor", "Weighted sphere on exactly 1 cable end (model.md M23)",
      {positive_key("diameter", "m", "D, the sphere's diameter").required(),
       number_key("weight_in_water", "N", "w0, net downward force").required(),
       non_negative_key("drag_coefficient", "-", "C_DD on pi D^2/4").defaults_to(0.5),
       non_negative_key("added_mass_coefficient", "-", "C1: added mass C1 rho pi D^3/6").defaults_to(0.5),
       non_negative_key("mass", "kg", "m0, dry mass (required when the default is negative)")
           .defaults_from("w0/g + rho pi D^3/6")});
}

std::shared_ptr<const KeyTable> junction_keys() {
  return make_table(
      "node_junction",
      "Meeting point of 2 to 64 cable ends, optionally a lumped body (clump weight, float); "
      "elements/point_body/README.md",
      {non_negative_key("mass", "kg", "m_J").defaults_to(0.0),
       non_negative_key("added_mass", "kg", "m_aJ").defaults_to(0.0),
       number_key("weight_in_water", "N", "W_J, net downward force (negative: buoyant)").defaults_to(0.0),
       non_negative_key("drag_area", "m^2", "C_DJ S_J").defaults_to(0.0)});
}

std::shared_ptr<const KeyTable> drogue_keys() {
  return make_table("node_drogue",
                    "Drag body ending a cable's free tail; exactly 1 cable end (model.md section 3.5)",
                    {non_negative_key("drag_coefficient", "-", "Cd").required(),
                     positive_key("area", "m^2", "reference area; CdA = Cd area").required(),
                     non_negative_key("mass", "kg", "").defaults_to(0.0),
                     non_negative_key("added_mass", "kg", "").defaults_to(0.0),
                     number_key("weight_in_water", "N", "net downward force").defaults_to(0.0)});
}

Environment env_of(const BuildContext& ctx) { return ctx.env ? *ctx.env : Environment{}; }

/// The body, in the water at the surface until the solver places it (exact for a uniform
/// current, docs/model.md M36).
std::unique_ptr<NodeElement> in_water(std::unique_ptr<PointBody> body, const BuildContext& ctx) {
  body->set_water_velocity(env_of(ctx).current.at_depth(0.0));
  return body;
}

/// model.md M23: sphere of diameter D; drag on pi D^2/4, added mass C1 rho pi D^3/6.
std::unique_ptr<NodeElement> make_ball_depressor(const std::string& id, Params& p, const BuildContext& ctx) {
  const Environment env = env_of(ctx);
  const double diameter = p.get<double>("diameter");
  const double w0 = p.get<double>("weight_in_water");
  const double cdd = p.get<double>("drag_coefficient");
  const double c1 = p.get<double>("added_mass_coefficient");
  const double volume = kPi * diameter * diameter * diameter / 6.0;
  const double default_mass = w0 / env.gravity + env.water_density * volume;
  PointBodyParams b;
  b.water_density = env.water_density;
  b.gravity = env.gravity;
  b.weight_in_water = w0;
  b.drag_area = cdd * kPi * diameter * diameter / 4.0;
  b.added_mass = c1 * env.water_density * volume;
  if (p.has("mass")) {
    b.mass = p.get<double>("mass", 0.0);
  } else if (default_mass < 0.0) {
    p.diagnostics().add(p.pointer("weight_in_water"),
                        "implies a negative dry mass w0/g + rho pi D^3/6; give \"mass\" explicitly");
  } else {
    b.mass = default_mass;
  }
  p.accept("mass");
  p.finish();
  return in_water(std::make_unique<PointBody>(id, p.pointer(), "ball_depressor", b, 1, 1), ctx);
}

/// model.md M7: optional lumped body at a junction of 2..64 cable ends.
std::unique_ptr<NodeElement> make_junction(const std::string& id, Params& p, const BuildContext& ctx) {
  PointBodyParams b;
  b.water_density = env_of(ctx).water_density;
  b.gravity = env_of(ctx).gravity;
  b.mass = p.get<double>("mass");
  b.added_mass = p.get<double>("added_mass");
  b.weight_in_water = p.get<double>("weight_in_water");
  b.drag_area = p.get<double>("drag_area");
  p.finish();
  return in_water(std::make_unique<PointBody>(id, p.pointer(), "junction", b, 2, PointBody::kMaxPorts), ctx);
}

/// model.md section 3.5: the tail of a cable ends on a drag body with little or no mass.
std::unique_ptr<NodeElement> make_drogue(const std::string& id, Params& p, const BuildContext& ctx) {
  PointBodyParams b;
  b.water_density = env_of(ctx).water_density;
  b.gravity = env_of(ctx).gravity;
  const double cd = p.get<double>("drag_coefficient");
  const double area = p.get<double>("area");
  b.drag_area = cd * area;
  b.mass = p.get<double>("mass");
  b.added_mass = p.get<double>("added_mass");
  b.weight_in_water = p.get<double>("weight_in_water");
  p.finish();
  return in_water(std::make_unique<PointBody>(id, p.pointer(), "drogue", b, 1, 1), ctx);
}

}  // namespace

void register_point_body_elements(ElementRegistry& registry) {
  registry.add_node("ball_depressor",
                    "weighted sphere on one cable end: drag, weight in water, mass and added mass",
                    ball_depressor_keys(), make_ball_depressor);
  registry.add_node("junction",
                    "meeting point of 2 to 64 cable ends: velocity continuity and force balance, "
                    "optionally with a lumped mass, weight and drag (clump weight, float)",
                    junction_keys(), make_junction);
  registry.add_node("drogue", "drag body ending a cable's free tail (little or no mass)", drogue_keys(),
                    make_drogue);
}

}  // namespace cablenet
