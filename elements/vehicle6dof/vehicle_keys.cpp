// The JSON keys of "vehicle6dof" (elements/vehicle6dof/README.md), declared once: the reader
// (parse_vehicle_params) reads through them and `cablenet schema` describes them.
#include "elements/vehicle6dof/vehicle6dof.hpp"

namespace cablenet {

namespace {

std::shared_ptr<const KeyTable> added_mass_keys() {
  auto derivative = [](const char* name, const char* unit, const char* default_words) {
    KeySpec k = number_key(name, unit, std::string(name) + ", <= 0").defaults_from(default_words);
    k.maximum = 0.0;
    return k;
  };
  return make_table(
      "", "Added-mass derivatives, each <= 0 (model.md M25, section 10.7)",
      {derivative("X_udot", "kg", "-0.0386 rho Vol"), derivative("Y_vdot", "kg", "-rho pi (D/2)^2 L"),
       derivative("Z_wdot", "kg", "-rho pi (D/2)^2 L"), derivative("K_pdot", "kg m^2", "0"),
       derivative("M_qdot", "kg m^2", "-rho pi (D/2)^2 L^3/12"),
       derivative("N_rdot", "kg m^2", "-rho pi (D/2)^2 L^3/12")});
}

std::shared_ptr<const KeyTable> tow_point_keys() {
  KeySpec id =
      string_key("id",
                 "Name of the tow point (unique in this vehicle), as cables' from_point / to_point give it")
          .required();
  id.non_empty = true;
  return make_table("", "", {id, vec3_key("position", "m", "r_T, body frame").required()});
}

}  // namespace

std::vector<KeySpec> vehicle_key_specs() {
  return {
      positive_key("length", "m", "L").defaults_to(2.0),
      positive_key("diameter", "m", "Dv").defaults_to(0.3),
      positive_key("mass", "kg", "m").defaults_from("rho Vol, neutrally buoyant; Vol = pi (D/2)^2 L"),
      non_negative_key("weight", "N", "W, acts at the centre of gravity").defaults_from("m g"),
      non_negative_key("buoyancy", "N", "B, acts at the centre of buoyancy").defaults_from("rho g Vol"),
      vec3_key("centre_of_gravity", "m",
               "(xG, yG, zG), body frame; the mass matrix must stay positive definite")
          .defaults_to(Json::array({0.0, 0.0, 0.0})),
      vec3_key("centre_of_buoyancy", "m", "(xB, yB, zB), body frame")
          .defaults_to(Json::array({0.0, 0.0, 0.0})),
      vec3_key("inertia", "kg m^2", "(Ix, Iy, Iz) about the origin, each > 0")
          .defaults_from("solid cylinder, scaled with a given mass")
          .with_schema({{"$ref", nullptr},
                        {"type", "array"},
                        {"minItems", 3},
                        {"maxItems", 3},
                        {"items", {{"$ref", "#/$defs/number"}, {"exclusiveMinimum", 0}}}}),
      vec3_key("products_of_inertia", "kg m^2",
               "(Ixy, Iyz, Ixz); the inertia tensor must be positive definite")
          .defaults_to(Json::array({0.0, 0.0, 0.0})),
      object_key("added_mass", added_mass_keys(), "Added-mass derivatives (model.md M25, section 10.7)"),
      non_negative_key("axial_drag_coefficient", "-",
                       "CDx on pi D^2/4; X_uu = 1/2 rho CDx pi D^2/4 (not with X_uu)")
          .defaults_to(0.85),
      non_negative_key("X_uu", "kg/m", "Axial drag X_uu, instead of axial_drag_coefficient (not both)"),
      non_negative_key("crossflow_drag_coefficient", "-", "CDv on the projected area Dv dx").defaults_to(1.2),
      vec3_key("tow_point", "m",
               "r_T, body frame, of the one anonymous tow point (one cable); not with tow_points")
          .defaults_from("[-L/2, 0, 0]"),
      array_key("tow_points", object_key("", tow_point_keys(), ""),
                "Named tow points (a bridle), instead of tow_point: one cable end each, bound by the cable's "
                "from_point / to_point; ids non-empty and unique"),
      integer_key("quadrature_points", 16, 256, "Gauss-Legendre points of the cross-flow integrals")
          .defaults_to(16),
      boolean_key("munk_terms",
                  "Add the added-mass Coriolis/Munk terms -C_A(nu) nu (added_mass_form \"potential\" only)")
          .defaults_to(false),
      choice_key("added_mass_form", {"potential", "inertial"},
                 "How the added mass enters: \"potential\" (Kirchhoff; only in M_tot unless munk_terms) or "
                 "\"inertial\" (carried with the rotation like rigid mass at the origin); "
                 "elements/vehicle6dof/README.md")
          .defaults_to("potential"),
      numbers_key("control_forces", "N, N m",
                  "Constant control forces [X, Y, Z] and moments [K, M, N], body frame")
          .defaults_to(Json::array({0.0, 0.0, 0.0, 0.0, 0.0, 0.0}))
          .with_schema({{"minItems", 6}, {"maxItems", 6}}),
      number_key("steady_roll", "deg", "Roll pinned by the steady solve, in (-90, 90)")
          .defaults_to(0.0)
          .with_schema({{"exclusiveMinimum", -90}, {"exclusiveMaximum", 90}}),
  };
}

Json vehicle_key_conditions() {
  return Json::parse(R"({"allOf": [
    {"not": {"required": ["X_uu", "axial_drag_coefficient"]}, "description": "give either X_uu or axial_drag_coefficient, not both"},
    {"not": {"required": ["tow_point", "tow_points"]}, "description": "give either tow_point or tow_points, not both"},
    {"not": {"required": ["munk_terms", "added_mass_form"],
             "properties": {"munk_terms": {"const": true}, "added_mass_form": {"const": "inertial"}}},
     "description": "munk_terms is for the potential form only"}]})");
}

std::shared_ptr<const KeyTable> vehicle_keys(const std::string& type, std::string description,
                                             std::vector<KeySpec> more) {
  std::vector<KeySpec> keys = vehicle_key_specs();
  for (KeySpec& k : more) keys.push_back(std::move(k));
  return make_table("node_" + type, std::move(description), std::move(keys), vehicle_key_conditions());
}

}  // namespace cablenet
