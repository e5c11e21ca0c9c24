#include "elements/foil/foil.hpp"

#include <cmath>

namespace cablenet {

Foil::Foil(std::string id, std::string where, const PointBodyParams& params, const FoilLift& lift)
    : PointBody(std::move(id), std::move(where), "foil", params, 1, 2), lift_(lift) {
  add_component(make_point_body_component(lift));
}

void Foil::extra_values(const StateView& state, std::vector<double>& out) const {
  constexpr double kDegree = 3.14159265358979323846 / 180.0;
  if (ports().empty()) {
    out.insert(out.end(), {lift_.angle / kDegree, 0.0});
    return;
  }
  static const TimeLevels kNow{};
  const V3<double> v = port_velocity(ports()[0], state.cur(ports()[0].node));
  const PointBodyLevel<double> level{v, v - water_velocity(), position_.z(), v.z, 0.0, true, &kNow};
  V3<double> f{};
  lift_(level, f);
  out.push_back(lift_.angle_of_attack(level) / kDegree);
  out.push_back(std::sqrt(dot(f, f)));
}

}  // namespace cablenet
