// The towfish plug-in (README.md): registers "towfish", the paper's vehicle with a depth-keeping
// fin, into the program that loads it (`cablenet run --plugin towfish.so`, or the topology's
// "plugins" key).
#include "towfish.hpp"

#include <string>

#include "core/params.hpp"
#include "core/plugin_api.hpp"
#include "elements/vehicle6dof/vehicle_body.hpp"

namespace towfish {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Default gains (README.md, "Choosing the gains"). A PD law has no integral action, so a steady
// disturbance leaves a depth bias of about (disturbance) / K_p: the paper's tow rises 1.08 m from
// its still-water depth in the head-sea wave case (the finless vehicle: 87.39 m steady, 86.31 m
// mean over 300-600 s), and with the cable pulling the body back towards that depth the bias is
// 2.3 cm at K_p = 2 rad/m and 1.6 cm at 3 rad/m (measured), against a wave heave of 1-4 cm RMS.
// K_p = 3 rad/m (1.7 deg per cm) keeps the deflection in the wave case at a few degrees, inside
// the flat plate's linear range; the 15 deg limit acts in the start's larger errors only.
// K_d = 0.4 s damps the heave the stiff law would otherwise ring in. The fin: two 0.32 m x
// 0.32 m fins; CL_alpha of a wing of aspect ratio 2 (2 pi AR / (AR + 2) = pi): 1/2 rho U^2 A
// CL_alpha = 12.7 kN/rad at 6.28 m/s.
std::vector<cablenet::KeySpec> fin_keys() {
  using namespace cablenet;
  return {number_key("commanded_depth", "m", "The depth the fin holds (z down)").required(),
          non_negative_key("depth_gain", "rad/m", "K_p: fin deflection per metre of depth error")
              .defaults_to(3.0),
          non_negative_key("depth_rate_gain", "rad s/m", "K_d: fin deflection per m/s of depth rate")
              .defaults_to(0.4),
          positive_key("max_deflection", "deg", "The smooth (tanh) deflection limit, under 45 deg")
              .defaults_to(15.0)
              .with_schema({{"exclusiveMaximum", 45}}),
          positive_key("fin_area", "m^2", "Planform area of the fins together").defaults_to(0.2),
          positive_key("fin_lift_slope", "1/rad", "CL_alpha of the fins").defaults_to(3.14),
          vec3_key("fin_position", "m", "Where the fin's lift acts, body frame")
              .defaults_to(Json::array({0.2, 0.0, 0.0}))};
}

/// The fin's keys (fin_keys, README.md "Keys"), read after the vehicle's; unknown keys are
/// refused later by Params::finish with a did-you-mean.
std::vector<std::unique_ptr<cablenet::BodyComponent>> parse_fin(cablenet::Params& p,
                                                                const cablenet::VehicleParams& vehicle,
                                                                const cablenet::BuildContext&) {
  DepthKeepingFin fin;
  fin.commanded_depth = p.get<double>("commanded_depth");
  fin.depth_gain = p.get<double>("depth_gain");
  fin.rate_gain = p.get<double>("depth_rate_gain");
  fin.max_deflection = p.get<double>("max_deflection") * kDeg;  // JSON in degrees, as the vehicle's angles
  if (fin.max_deflection >= 45.0 * kDeg)
    p.diagnostics().add(
        p.pointer("max_deflection"),
        "expected an angle under 45 degrees (a flat plate's lift is linear only at small angles)");
  fin.area = p.get<double>("fin_area");
  fin.lift_slope = p.get<double>("fin_lift_slope");
  fin.position = p.get<Eigen::Vector3d>("fin_position");
  fin.water_density = vehicle.water_density;
  std::vector<std::unique_ptr<cablenet::BodyComponent>> out;
  out.push_back(cablenet::make_body_component(fin));
  return out;
}

}  // namespace

void register_towfish(cablenet::ElementRegistry& registry) {
  cablenet::register_vehicle_body(
      registry, "towfish",
      "the 6-DOF vehicle with a depth-keeping fin (PD law, smooth deflection limit; "
      "examples/custom_body)",
      "The paper's 6-DOF vehicle with a depth-keeping fin: a PD law on the depth error, a smooth deflection "
      "limit, "
      "the fin's lift and its pitch moment (examples/custom_body/README.md)",
      fin_keys(), parse_fin);
}

}  // namespace towfish

CABLENET_PLUGIN("towfish", "1.0", towfish::register_towfish)
