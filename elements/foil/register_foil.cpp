// The node type "foil" (elements/foil/README.md; docs/model.md M40): a point body
// (elements/point_body) with a lift component, on 1 cable end (a paravane, a hydrodynamic
// depressor) or in-line on 2 (a bird on a streamer).
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/registry.hpp"
#include "elements/foil/foil.hpp"

namespace cablenet {

void register_foil_elements(ElementRegistry& registry);

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

std::shared_ptr<const KeyTable> depth_control_keys() {
  return make_table(
      "foil_depth_control",
      "Smooth PD law on depth setting the angle of attack (model.md M40): "
      "alpha = trim_angle + max_deflection tanh((depth_gain (z - commanded_depth) + rate_gain dz/dt) / "
      "max_deflection)",
      {number_key("commanded_depth", "m", "z_c, the depth held (positive down)").required(),
       number_key("depth_gain", "deg/m", "K_p: angle per metre too deep").required(),
       number_key("rate_gain", "deg s/m", "K_d: angle per m/s of sinking").defaults_to(0.0),
       positive_key("max_deflection", "deg", "delta_max, the smooth limit's asymptote about the trim")
           .required(),
       number_key("trim_angle", "deg", "alpha_trim, the angle at the commanded depth at rest")
           .defaults_to(0.0)});
}

std::shared_ptr<const KeyTable> foil_keys() {
  return make_table(
      "node_foil",
      "Lift device on 1 cable end (paravane, hydrodynamic depressor) or in-line on 2 (a bird); "
      "elements/foil/README.md, model.md M40",
      {positive_key("area", "m^2", "A, the reference area of lift and drag").required(),
       array_key(
           "lift_curve",
           numbers_key("", "deg, -", "[angle of attack, CL]").with_schema({{"minItems", 2}, {"maxItems", 2}}),
           "CL against the angle of attack, [[deg, CL], ...], angles strictly increasing, at least 2 "
           "points; monotone cubic Hermite in between, linear beyond")
           .required()
           .with_schema({{"minItems", 2}}),
       choice_key("span", {"vertical", "horizontal"},
                  "The span axis: \"vertical\" (lift horizontal, to starboard of the motion for CL > 0: a "
                  "paravane) or \"horizontal\" across the flow (lift vertical, up for CL > 0: a bird, a "
                  "depressor); not with span_axis"),
       vec3_key("span_axis", "-",
                "A fixed span axis s in the inertial frame (lift along s x v_r); not with span"),
       number_key("angle", "deg", "The fixed angle of attack; not with depth_control"),
       object_key("depth_control", depth_control_keys(),
                  "The angle set by a PD law on depth; not with angle"),
       non_negative_key("drag_coefficient", "-", "Cd on area: drag 1/2 rho Cd A |v_r| v_r").defaults_to(0.0),
       non_negative_key("mass", "kg", "dry mass").defaults_to(0.0),
       non_negative_key("added_mass", "kg", "").defaults_to(0.0),
       number_key("weight_in_water", "N", "net downward force (negative: buoyant)").defaults_to(0.0)},
      Json::parse(R"({"allOf": [
        {"oneOf": [{"required": ["span"]}, {"required": ["span_axis"]}], "description": "give span or span_axis"},
        {"oneOf": [{"required": ["angle"]}, {"required": ["depth_control"]}], "description": "give angle or depth_control"}]})"));
}

/// `lift_curve`: at least 2 pairs [deg, CL] of finite numbers, angles strictly increasing.
std::shared_ptr<const LiftCurve> parse_lift_curve(Params& p) {
  const Json* table = p.raw("lift_curve");
  p.accept("lift_curve");
  const std::string where = p.pointer("lift_curve");
  const char* expected = "expected an array of at least 2 pairs [angle of attack in deg, CL]";
  if (!table) {
    p.diagnostics().add(where, std::string("missing; ") + expected);
    return nullptr;
  }
  if (!table->is_array() || table->size() < 2) {
    p.diagnostics().add(where, expected);
    return nullptr;
  }
  std::vector<double> angles, cl;
  for (std::size_t k = 0; k < table->size(); ++k) {
    const Json& row = (*table)[k];
    const std::string at = where + "/" + std::to_string(k);
    if (!row.is_array() || row.size() != 2 || !row[0].is_number() || !row[1].is_number() ||
        !std::isfinite(row[0].get<double>()) || !std::isfinite(row[1].get<double>()) ||
        std::abs(row[1].get<double>()) > 1e3) {
      p.diagnostics().add(at,
                          "expected a pair [angle of attack in deg, CL] of finite numbers (|CL| <= 1000)");
      return nullptr;
    }
    const double a = row[0].get<double>();
    if (a < -180.0 || a > 180.0) {
      p.diagnostics().add(at + "/0", "expected an angle in [-180, 180] deg");
      return nullptr;
    }
    if (!angles.empty() && a <= angles.back() / kDegree) {
      std::ostringstream m;
      m << "expected the angles strictly increasing (" << a << " deg after " << angles.back() / kDegree
        << " deg)";
      p.diagnostics().add(at + "/0", m.str());
      return nullptr;
    }
    angles.push_back(a * kDegree);
    cl.push_back(row[1].get<double>());
  }
  return std::make_shared<LiftCurve>(angles, cl);
}

/// True when exactly one of the exclusive keys a and b is given; else reports it (at b when
/// both are, at a when neither is) and marks both read.
bool exactly_one(Params& p, const std::string& a, const std::string& b, const std::string& what) {
  if (p.has(a) != p.has(b)) return true;
  p.diagnostics().add(p.pointer(p.has(a) ? b : a), "give exactly one of " + what);
  p.accept(a);
  p.accept(b);
  return false;
}

void parse_span(Params& p, FoilLift& lift) {
  if (!exactly_one(p, "span", "span_axis",
                   "\"span\" (\"vertical\" or \"horizontal\") and \"span_axis\" ([x, y, z])"))
    return;
  if (p.has("span")) {
    lift.span = p.get<std::string>("span") == "vertical" ? FoilSpan::kVertical : FoilSpan::kHorizontal;
    return;
  }
  const Eigen::Vector3d s = p.get<Eigen::Vector3d>("span_axis");
  if (!(s.norm() > 1e-12)) {
    p.diagnostics().add(p.pointer("span_axis"), "expected a non-zero vector");
    return;
  }
  lift.span = FoilSpan::kAxis;
  const Eigen::Vector3d u = s.normalized();
  lift.axis = {u.x(), u.y(), u.z()};
}

void parse_angle(Params& p, FoilLift& lift) {
  if (!exactly_one(p, "angle", "depth_control",
                   "\"angle\" (deg, fixed) and \"depth_control\" (a PD law on depth)"))
    return;
  if (p.has("angle")) {
    lift.angle = p.get<double>("angle") * kDegree;
    return;
  }
  Params c = p.sub("depth_control");
  lift.controlled = true;
  lift.control.commanded_depth = c.get<double>("commanded_depth");
  lift.control.depth_gain = c.get<double>("depth_gain") * kDegree;
  lift.control.rate_gain = c.get<double>("rate_gain") * kDegree;
  lift.control.max_deflection = c.get<double>("max_deflection") * kDegree;
  lift.control.trim_angle = c.get<double>("trim_angle") * kDegree;
  c.finish();
}

std::unique_ptr<NodeElement> make_foil(const std::string& id, Params& p, const BuildContext& ctx) {
  const Environment env = ctx.env ? *ctx.env : Environment{};
  const double area = p.get<double>("area");
  FoilLift lift;
  lift.half_rho_area = 0.5 * env.water_density * area;
  lift.curve = parse_lift_curve(p);
  parse_span(p, lift);
  parse_angle(p, lift);
  PointBodyParams b;
  b.water_density = env.water_density;
  b.gravity = env.gravity;
  b.drag_area = p.get<double>("drag_coefficient") * area;
  b.mass = p.get<double>("mass");
  b.added_mass = p.get<double>("added_mass");
  b.weight_in_water = p.get<double>("weight_in_water");
  p.finish();
  if (!lift.curve)
    lift.curve = std::make_shared<LiftCurve>(std::vector<double>{0.0, 1.0},
                                             std::vector<double>{0.0, 0.0});  // reported
  auto body = std::make_unique<Foil>(id, p.pointer(), b, lift);
  // In the water at the surface until the solver places it (exact for a uniform current, M36).
  body->set_water_velocity(env.current.at_depth(0.0));
  return body;
}

}  // namespace

void register_foil_elements(ElementRegistry& registry) {
  registry.add_node(
      "foil",
      "lift device on one cable end (paravane, hydrodynamic depressor) or in-line on two (a bird): "
      "mass, added mass, weight, drag and a lift 1/2 rho A CL(alpha) |v_r|^2 across the flow, the "
      "angle fixed or set by a PD law on depth",
      foil_keys(), make_foil);
}

}  // namespace cablenet
