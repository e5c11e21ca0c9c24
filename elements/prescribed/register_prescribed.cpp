// Factories of the prescribed-motion nodes "ship" and "anchor" (keys: README.md here).
#include <memory>

#include "core/registry.hpp"
#include "elements/prescribed/motion.hpp"
#include "elements/prescribed/prescribed_node.hpp"

namespace cablenet {

namespace {

std::shared_ptr<const KeyTable> ship_keys() {
  return make_table(
      "node_ship", "Prescribed-motion tow point; 1 to 64 cable ends (elements/prescribed/README.md)",
      {vec3_key("position", "m",
                "Base position, inertial (z down); the tow point at t = 0 is position + r(0)")
           .defaults_to(Json::array({0.0, 0.0, 0.0})),
       tagged_key("motion", motion_keys(), "Prescribed motion law: an object with \"type\" and its keys")
           .required()});
}

std::shared_ptr<const KeyTable> anchor_keys() {
  return make_table("node_anchor", "Fixed point; 1 to 64 cable ends (elements/prescribed/README.md)",
                    {vec3_key("position", "m", "Fixed position, inertial (z down)").required()});
}

std::unique_ptr<NodeElement> make_ship(const std::string& id, Params& p, const BuildContext& ctx) {
  const Eigen::Vector3d base = p.get<Eigen::Vector3d>("position");
  Params motion = p.sub("motion");
  std::unique_ptr<MotionLaw> law = p.has("motion") ? parse_motion(motion, ctx) : nullptr;
  p.finish();
  return std::make_unique<PrescribedNode>(id, p.pointer(), "ship", base, std::move(law));
}

std::unique_ptr<NodeElement> make_anchor(const std::string& id, Params& p, const BuildContext&) {
  const Eigen::Vector3d base = p.get<Eigen::Vector3d>("position");
  p.finish();
  return std::make_unique<PrescribedNode>(id, p.pointer(), "anchor", base, std::make_unique<FixedMotion>());
}

}  // namespace

void register_prescribed_elements(ElementRegistry& registry) {
  registry.add_node("ship",
                    "tow point moving on a prescribed path (constant velocity, wave path, time series); "
                    "imposes each attached cable end's velocity",
                    ship_keys(), make_ship);
  registry.add_node("anchor", "fixed point; imposes zero velocity on each attached cable end", anchor_keys(),
                    make_anchor);
}

}  // namespace cablenet
