// The largest axial strain of the cable (docs/reliability.md, "Implausible strain"): the model
// is linearly elastic (model.md 2.1, strain e T with e = 1/EA) without any limit, so a cable far
// too short for its span "completes" at any tension; the results writer warns above 1%.
#include <algorithm>

#include "elements/cable/cable.hpp"

namespace cablenet {

double Cable::max_strain(const StateView& state) const {
  double worst = 0.0;
  for (const UnknownBlock& node : nodes_) worst = std::max(worst, state.cur(node)[kTension]);
  return worst / props_.axial_stiffness;
}

}  // namespace cablenet
