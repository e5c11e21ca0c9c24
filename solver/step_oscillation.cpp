#include "solver/step_oscillation.hpp"

#include <cmath>

namespace cablenet {

std::optional<StepOscillation> step_oscillation(const std::array<const Eigen::VectorXd*, 4>& levels,
                                                const std::vector<double>& scales, double floor) {
  const Eigen::VectorXd &x0 = *levels[0], &x1 = *levels[1], &x2 = *levels[2], &x3 = *levels[3];
  StepOscillation worst;
  double worst_scaled = floor;
  for (Eigen::Index i = 0; i < x0.size(); ++i) {
    const double d1 = x0[i] - x1[i], d2 = x1[i] - x2[i], d3 = x2[i] - x3[i];
    if (!(d1 * d2 < 0.0 && d2 * d3 < 0.0)) continue;
    // x = c (-1)^k + v k: the third difference is 8 c (-1)^k and blind to the drift v.
    const double alternating = std::abs(d1 - 2.0 * d2 + d3) / 8.0;
    const double drift = 0.25 * std::abs((x0[i] + x1[i]) - (x2[i] + x3[i]));
    const double scaled = alternating / scales[static_cast<std::size_t>(i)];
    if (scaled > worst_scaled && alternating > drift) {
      worst_scaled = scaled;
      worst = {static_cast<int>(i), alternating, drift};
    }
  }
  if (worst.unknown < 0) return std::nullopt;
  return worst;
}

}  // namespace cablenet
