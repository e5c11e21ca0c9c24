// Slack detection for the Ablow & Schechter cable (docs/reliability.md, "Slack cables").
// Rows 5 and 6 of model.md M14 carry T as the coefficient of the angle derivatives
// (det M = -T^2 cos(phi)): at T = 0 the angles of a segment are undetermined, and below
// it the equations describe a rope in compression, which is not physics. The scheme has
// no regularisation for it, so the solver stops at the first step that has a slack node.
#include <cmath>
#include <sstream>

#include "elements/cable/cable.hpp"

namespace cablenet {

std::optional<std::string> Cable::slack_report(const StateView& state, double slack_tension) const {
  // The slackest node (a non-finite tension counts as the worst), and how many are slack.
  int worst = -1, slack = 0;
  double worst_T = 0.0, worst_s = 0.0, s = 0.0;  // s: unstretched arclength of node j [m]
  for (int j = 0; j < static_cast<int>(nodes_.size()); ++j) {
    if (j > 0) s += segment_lengths_[j - 1];
    const double T = state.cur(nodes_[j])[kTension];
    if (T > slack_tension) continue;  // false for NaN too
    ++slack;
    if (worst < 0 || (std::isfinite(worst_T) && !(T >= worst_T))) {
      worst = j;
      worst_T = T;
      worst_s = s;
    }
  }
  if (worst < 0) return std::nullopt;
  std::ostringstream m;
  m << "cable '" << id() << "' mesh node " << worst << " (s = " << worst_s << " m of " << length_
    << " m) has tension " << worst_T << " N";
  if (slack > 1)
    m << " (" << slack << " of its " << nodes_.size() << " nodes are at or below " << slack_tension << " N)";
  return m.str();
}

}  // namespace cablenet
