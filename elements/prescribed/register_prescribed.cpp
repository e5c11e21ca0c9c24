// Factories of the prescribed-motion nodes "ship" and "anchor" (keys: README.md here).
#include <memory>

#include "core/registry.hpp"
#include "elements/prescribed/motion.hpp"
#include "elements/prescribed/prescribed_node.hpp"

namespace cablenet {

namespace {

std::unique_ptr<NodeElement> make_ship(const std::string& id, Params& p, const BuildContext& ctx) {
  const Eigen::Vector3d base = p.vec3("position", Eigen::Vector3d::Zero());
  Params motion = p.object("motion", /*required=*/true);
  std::unique_ptr<MotionLaw> law = p.has("motion") ? parse_motion(motion, ctx) : nullptr;
  p.finish();
  return std::make_unique<PrescribedNode>(id, p.pointer(), "ship", base, std::move(law));
}

std::unique_ptr<NodeElement> make_anchor(const std::string& id, Params& p, const BuildContext&) {
  const Eigen::Vector3d base = p.vec3("position");
  p.finish();
  return std::make_unique<PrescribedNode>(id, p.pointer(), "anchor", base, std::make_unique<FixedMotion>());
}

}  // namespace

void register_prescribed_elements(ElementRegistry& registry) {
  registry.add_node("ship",
                    "tow point moving on a prescribed path (constant velocity, wave path, time series); "
                    "imposes each attached cable end's velocity",
                    make_ship);
  registry.add_node("anchor", "fixed point; imposes zero velocity on each attached cable end", make_anchor);
}

}  // namespace cablenet
