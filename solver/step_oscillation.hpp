#pragma once
// The step-to-step oscillation of a run's last levels: the Nyquist mode of the near-centred box
// scheme (docs/model.md section 8), which a failure message names.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

namespace cablenet {

/// The unknown that alternates most from one level to the next.
struct StepOscillation {
  int unknown = -1;          ///< its column
  double alternating = 0.0;  ///< |x_n - 3 x_n-1 + 3 x_n-2 - x_n-3| / 8: c of c (-1)^k [its unit]
  double drift = 0.0;        ///< |(x_n + x_n-1) - (x_n-2 + x_n-3)| / 4: its smooth change per step
};

/// Among the unknowns whose last three changes alternate in sign (up, down, up or down, up,
/// down: a smooth history resolved by more than four steps a period turns at most once in
/// three steps), the one whose alternating part is largest in units of its scale, if that part
/// is above `floor` scaled and larger than its drift. `levels` = x_n, x_n-1, x_n-2, x_n-3.
std::optional<StepOscillation> step_oscillation(const std::array<const Eigen::VectorXd*, 4>& levels,
                                                const std::vector<double>& scales, double floor = 1e-6);

}  // namespace cablenet
